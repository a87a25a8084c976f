// The moving cycle mean of a record in pieces (CycleMeanStream.h) and removeCycleMean() on it.
#include <torsion/core/signal/CycleMeanStream.h>

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>

#include <algorithm>
#include <string>

namespace torsion::core {

CycleMeanStream::CycleMeanStream(int samplesPerCycle)
{
    if (samplesPerCycle < 1)
        throw InputError({"", 0, 0, "samplesPerCycle"},
                         "samples per cycle must be at least 1, got " +
                             std::to_string(samplesPerCycle));
    m_window = static_cast<std::size_t>(samplesPerCycle);
}

void CycleMeanStream::moveWindow(std::size_t start)
{
    // Window sums are taken about the record's first value (a tape's angle origin would
    // otherwise dominate every sum) and made afresh at every whole cycle, so that the rounding
    // of the running update does not accumulate over a long record: S(s) is a function of s
    // alone, whatever pieces the record came in.
    const auto at = [&](std::size_t i) { return m_kept[i - m_base] - m_origin; };
    const auto fresh = [&](std::size_t s) {
        double sum = 0.0;
        for (std::size_t i = s; i < s + m_window; ++i)
            sum += at(i);
        return sum;
    };
    if (!m_summed) {
        m_start = 0;
        m_sum = fresh(0);
        m_summed = true;
    }
    while (m_start < start) {
        ++m_start;
        m_sum = m_start % m_window == 0 ? fresh(m_start)
                                        : m_sum + at(m_start + m_window - 1) - at(m_start - 1);
    }
}

void CycleMeanStream::drain(std::size_t end, std::size_t lastStart, std::vector<double> &out)
{
    const std::size_t half = m_window / 2;
    const auto window = static_cast<double>(m_window);
    for (; m_next < end; ++m_next) {
        moveWindow(std::min(m_next > half ? m_next - half : 0, lastStart));
        out.push_back((m_kept[m_next - m_base] - m_origin) - m_sum / window);
    }
    // Kept: the window's first sample on (the next move reads it), in large steps.
    const std::size_t drop = m_start - m_base;
    if (drop > 4096 && drop > m_kept.size() / 2) {
        m_kept.erase(m_kept.begin(), m_kept.begin() + static_cast<std::ptrdiff_t>(drop));
        m_base = m_start;
    }
}

void CycleMeanStream::push(std::span<const double> values, std::vector<double> &out)
{
    if (values.empty())
        return;
    if (m_count == 0)
        m_origin = values.front();
    m_kept.insert(m_kept.end(), values.begin(), values.end());
    m_count += values.size();
    // With more than a cycle the record is no short one: sample j is known once its window
    // [j - half, j - half + window) has come (the last starts are clamped only at the end).
    if (m_count > m_window)
        drain(std::min(m_count, m_count - m_window + m_window / 2 + 1), m_count - m_window, out);
}

void CycleMeanStream::finish(std::vector<double> &out)
{
    if (m_count == 0)
        return;
    if (m_count > m_window) {
        drain(m_count, m_count - m_window, out);
        return;
    }
    // Less than a cycle: nothing left yet, the plain mean goes.
    double mean = 0.0;
    for (double v : m_kept)
        mean += v;
    mean /= static_cast<double>(m_count);
    for (double v : m_kept)
        out.push_back(v - mean);
    m_next = m_count;
}

std::vector<double> removeCycleMean(std::span<const double> values, int samplesPerCycle)
{
    CycleMeanStream stream(samplesPerCycle);
    std::vector<double> out;
    out.reserve(values.size());
    stream.push(values, out);
    stream.finish(out);
    return out;
}

} // namespace torsion::core
