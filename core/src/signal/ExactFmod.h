#pragma once
// std::fmod, bit for bit, for the reduction of large angles to a turn: a quotient and one fused
// multiply-add instead of glibc's long division (about 20 ns for an angle of 10^6 rad).

#include <cmath>

namespace torsion::core::detail {

/// std::fmod(x, y) for finite x and y > 0, every bit of it (the sign and a zero's sign too).
/// The remainder of the true quotient's integer part n is exactly representable, so
/// fma(-n, y, |x|) gives it exactly. While the quotient is below 2^52 its rounding can only
/// reach an integer from below (an integer there is a double, and rounding keeps order), so n
/// taken from it is at most one too large, and then the remainder comes out negative. Larger
/// quotients go to std::fmod.
[[nodiscard]] inline double exactFmod(double x, double y)
{
    const double ax = std::abs(x);
    if (!(ax >= y))
        return x;
    const double q = ax / y;
    if (!(q < 0x1p52))
        return std::fmod(x, y);
    const double n = std::trunc(q);
    double r = std::fma(-n, y, ax);
    if (r < 0.0)
        r = std::fma(-(n - 1.0), y, ax);
    return std::copysign(r, x);
}

} // namespace torsion::core::detail
