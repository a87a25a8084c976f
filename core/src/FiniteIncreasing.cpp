#include "FiniteIncreasing.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace torsion::core::detail {

// Every record the analysis is given or builds (edges, instants, angles: 10^6 values a channel
// for a minute) is checked with this, a few times along the way. Counted as failures so that
// the compiler vectorises it; GCC does that only with AVX2's comparisons of doubles, so on
// x86-64 an AVX2 copy is made beside the baseline one and the loader picks it where the
// processor has AVX2 (the same comparisons: the result does not depend on the copy).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) &&                  \
    !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx2", "default")))
#endif
bool finiteAndIncreasing(std::span<const double> t, double previous)
{
    constexpr double kMax = std::numeric_limits<double>::max();
    if (t.empty())
        return true;
    const double *const v = t.data();
    const std::size_t n = t.size();
    std::uint64_t failures = (std::abs(v[0]) <= kMax && v[0] > previous) ? 0 : 1;
    for (std::size_t i = 1; i < n; ++i) {
        failures += v[i] > v[i - 1] ? 0 : 1;
        failures += std::abs(v[i]) <= kMax ? 0 : 1;
    }
    return failures == 0;
}

} // namespace torsion::core::detail
