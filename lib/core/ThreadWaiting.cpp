#include "core/ThreadWaiting.hpp"

#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace marea {

void settleThreadWaiting(char** argv)
{
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
    // The marker stops a second restart if exec gives the program back without the setting.
    if (std::getenv("MAREA_THREAD_WAITING_SET")) return;
    // Under valgrind the restarted program would run without it.
    if (const char* preload = std::getenv("LD_PRELOAD"); preload && std::strstr(preload, "vgpreload")) return;
    setenv("GOMP_SPINCOUNT", "10000", 0);
    setenv("MAREA_THREAD_WAITING_SET", "1", 0);
    execv("/proc/self/exe", argv);
    // exec failed (no /proc): run on with libgomp's own setting.
}

} // namespace marea
