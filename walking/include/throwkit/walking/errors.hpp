// throwkit::walking -- the one error type of the walking module.
#pragma once

#include <stdexcept>
#include <string>

namespace throwkit::walking
{

/// Bad input to a walking generator: a non-positive height, period or term count, a malformed footstep plan,
/// a step beyond the leg's reach. The message names the parameter (as the library calls it, e.g.
/// `comHeight`, `steps[3]`) and says why. The CLI maps it to exit code 2 and the matching flag or file field.
/// (The walking module depends on Eigen only, so it cannot throw throwkit::InputError from robots.)
class WalkingInputError : public std::invalid_argument
{
public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace throwkit::walking
