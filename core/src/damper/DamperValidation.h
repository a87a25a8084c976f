#pragma once
// Internal argument checks of the damper area: every failure is an InputError naming the field.

#include <torsion/core/Error.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace torsion::core::damper_detail {

[[noreturn]] inline void fail(const std::string &field, const std::string &message)
{
    throw InputError(InputLocation{{}, 0, 0, field}, message);
}

[[nodiscard]] inline std::string number(double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

inline void requireFinite(double value, const char *field)
{
    if (!std::isfinite(value))
        fail(field, "expected a finite number, found " + number(value));
}

inline void requirePositive(double value, const char *field)
{
    if (!std::isfinite(value) || !(value > 0.0))
        fail(field, "expected a finite number > 0, found " + number(value));
}

inline void requireNonNegative(double value, const char *field)
{
    if (!std::isfinite(value) || value < 0.0)
        fail(field, "expected a finite number >= 0, found " + number(value));
}

} // namespace torsion::core::damper_detail
