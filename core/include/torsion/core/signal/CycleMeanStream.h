#pragma once
// removeCycleMean() (AngleResampler.h) on a record that arrives in pieces: a value leaves as soon
// as the window of its cycle mean is complete (about half a cycle after it), the last ones when
// the record ends. removeCycleMean() is this stream over the whole record, so both give the same
// bits. It keeps about one and a half cycles of the record.
// Thread-safety: one object per thread.

#include <cstddef>
#include <span>
#include <vector>

namespace torsion::core {

class CycleMeanStream
{
public:
    /// InputError for samplesPerCycle < 1.
    explicit CycleMeanStream(int samplesPerCycle);

    /// Appends `values` to the record; the values whose result is known now go to the end of
    /// `out`, in order.
    void push(std::span<const double> values, std::vector<double> &out);
    /// The record ends: the rest of the results go to the end of `out`.
    void finish(std::vector<double> &out);

private:
    /// Moves the window start to `start` (its sum kept up to date).
    void moveWindow(std::size_t start);
    /// Emits results up to (not including) sample `end`, each with window start
    /// min(j - half, lastStart).
    void drain(std::size_t end, std::size_t lastStart, std::vector<double> &out);

    std::size_t m_window = 1;
    std::vector<double> m_kept; ///< samples [m_base, m_count) of the record
    std::size_t m_base = 0;
    std::size_t m_count = 0;
    std::size_t m_next = 0; ///< the next sample to emit
    double m_origin = 0.0;  ///< the first sample: values are summed about it
    std::size_t m_start = 0;
    double m_sum = 0.0; ///< sum of (value - origin) over [m_start, m_start + window)
    bool m_summed = false;
};

} // namespace torsion::core
