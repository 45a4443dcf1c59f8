#pragma once
// Seconds of CPU time this process has used, all its threads together (OpenFOAM's ExecutionTime).
// The run's log prints it; core/CoreLoad subtracts it from its cores' busy time.

namespace marea {

double processCpuSeconds();

} // namespace marea
