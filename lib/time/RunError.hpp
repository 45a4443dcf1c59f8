#pragma once
// A run that cannot go on: a particle left the domain, a value became NaN. The message
// names the particle (id, position, velocity) and the time.
#include <stdexcept>
#include <string>

namespace marea {

class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace marea
