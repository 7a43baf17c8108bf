// throwkit::walking -- argument checks shared by the sources (internal header).
#pragma once

#include <throwkit/walking/errors.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace throwkit::walking::detail
{

/// pi (not every libc defines M_PI under -std=c++17).
inline constexpr double kPi = 3.14159265358979323846;

inline std::string formatNumber(double value)
{
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

/// \throws WalkingInputError "<name> must be a finite number > 0 (got v)".
inline void requirePositive(const char* name, double value)
{
    if (!std::isfinite(value) || value <= 0.0)
    {
        throw WalkingInputError(std::string(name) + " must be a finite number > 0 (got " + formatNumber(value) + ")");
    }
}

/// \throws WalkingInputError "<name> must be a finite number >= 0 (got v)".
inline void requireNonNegative(const char* name, double value)
{
    if (!std::isfinite(value) || value < 0.0)
    {
        throw WalkingInputError(std::string(name) + " must be a finite number >= 0 (got " + formatNumber(value) +
                                ")");
    }
}

/// \throws WalkingInputError "<name> must be a finite number (got v)".
inline void requireFinite(const std::string& name, double value)
{
    if (!std::isfinite(value))
    {
        throw WalkingInputError(name + " must be a finite number (got " + formatNumber(value) + ")");
    }
}

}  // namespace throwkit::walking::detail
