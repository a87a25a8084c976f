#pragma once
// The check that a record of times (edges, instants, angles) is usable: every value finite and
// above the one before. Shared by the run's validation (io) and the signal functions.

#include <cmath>
#include <limits>
#include <span>

namespace torsion::core::detail {

/// One branch-free pass (vectorised): t finite and strictly increasing, t[0] above `previous`
/// (-inf: none). A NaN fails every comparison; an infinity is caught by the finite bound. Callers
/// look for the offending index only when this is false.
[[nodiscard]] inline bool
finiteAndIncreasing(std::span<const double> t,
                    double previous = -std::numeric_limits<double>::infinity())
{
    constexpr double kMax = std::numeric_limits<double>::max();
    bool ok = t.empty() || (std::abs(t[0]) <= kMax && t[0] > previous);
    for (std::size_t i = 1; i < t.size(); ++i)
        ok &= int(t[i] > t[i - 1]) & int(std::abs(t[i]) <= kMax);
    return ok;
}

} // namespace torsion::core::detail
