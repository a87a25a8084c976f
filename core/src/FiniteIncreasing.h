#pragma once
// The check that a record of times (edges, instants, angles) is usable: every value finite and
// above the one before. Shared by the run's validation (io) and the signal functions.

#include <limits>
#include <span>

namespace torsion::core::detail {

/// Whether t is finite and strictly increasing and t[0] is above `previous` (-inf: none). A NaN
/// fails every comparison; an infinity is caught by the finite bound. One pass without
/// branches, vectorised where the processor allows; callers look for the offending index only
/// when this is false.
[[nodiscard]] bool finiteAndIncreasing(std::span<const double> t,
                                       double previous = -std::numeric_limits<double>::infinity());

} // namespace torsion::core::detail
