#pragma once

#include <cstddef>

namespace torsion::widgets {

/// An axis of evenly spaced values, first + i * step: a record's x that need not be stored (the
/// crank angle of a waveform sampled at equal steps of the mean rotation).
struct EvenlySpaced
{
    double first = 0.0;
    double step = 0.0;
    [[nodiscard]] double at(std::size_t i) const { return first + step * double(i); }
    friend bool operator==(const EvenlySpaced &, const EvenlySpaced &) = default;
};

} // namespace torsion::widgets
