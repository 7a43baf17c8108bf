// throwkit::robots -- error types shared by every module.
#pragma once

#include <stdexcept>
#include <string>

namespace throwkit
{

/// Bad input: a malformed file, an unknown name, an out-of-range value. The CLI maps it to exit code 2.
/// The message names the file, field or flag and says why.
class InputError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// A well-formed request that cannot be met (no throw found, unreachable speed). The CLI maps it to exit 1.
class InfeasibleError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

}  // namespace throwkit
