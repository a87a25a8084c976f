// The streamed waveform (WaveformStream.h): resampled samples -> crank angle, both channels about
// their cycle mean (CycleMeanStream), appended as they come.
#include "analysis/WaveformStream.h"

#include "analysis/AnalysisDetail.h"

#include <utility>

namespace torsion::core::detail {

template <typename F> void WaveformStream::guarded(F &&f)
{
    if (m_error)
        return;
    try {
        f();
    } catch (...) {
        m_error = std::current_exception();
        m_from = nullptr;
    }
}

WaveformStream::WaveformStream(TwoChannelTrackStream &tracks, const ResampleOptions &analysis,
                               std::function<void(const RunWaveform &)> grown)
    : m_grown(std::move(grown))
{
    guarded([&] {
        const ResampleOptions options = waveformOptions(analysis);
        const TwoChannelResampleStream &shared = tracks.resampling();
        if (options.samplesPerCycle == shared.samplesPerCycle()) {
            m_from = &shared;
            m_tapped = &tracks;
            tracks.setSampleSink([this](std::size_t first, std::span<const double> t,
                                        std::span<const double> casing,
                                        std::span<const double> ring) {
                guarded([&] { take(first, t, casing, ring, *m_from); });
            });
        } else {
            m_own =
                std::make_unique<TwoChannelResampleStream>(shared.casing(), shared.ring(), options);
            m_from = m_own.get();
            m_own->setSink([this](std::size_t first, std::span<const double> t,
                                  std::span<const double> casing, std::span<const double> ring) {
                take(first, t, casing, ring, *m_own);
                m_own->release(m_own->made()); // the cycle means keep what they need
            });
        }
        m_casingMean = std::make_unique<CycleMeanStream>(m_from->samplesPerCycle());
        m_ringMean = std::make_unique<CycleMeanStream>(m_from->samplesPerCycle());
        // The whole record at once: no vector is moved while it grows, none holds twice what
        // it needs (pages reserved and not written are not memory in use).
        const std::size_t most = m_from->maxSamples();
        for (std::vector<double> *v :
             {&m_waveform.time_s, &m_waveform.casing_rad, &m_waveform.ring_rad})
            v->reserve(most);
    });
}

WaveformStream::~WaveformStream()
{
    if (m_tapped)
        m_tapped->setSampleSink({});
}

void WaveformStream::take(std::size_t first, std::span<const double> time_s,
                          std::span<const double> casing, std::span<const double> ring,
                          const TwoChannelResampleStream &from)
{
    RunWaveform &w = m_waveform;
    if (first == 0) {
        // waveformOf()'s angles: the start boundary plus j steps.
        w.startAngle_rad = from.startAngle_rad();
        w.angleStep_rad = from.cycleAngle_rad() / static_cast<double>(from.samplesPerCycle());
    }
    w.time_s.insert(w.time_s.end(), time_s.begin(), time_s.end());
    const std::size_t before = w.casing_rad.size();
    m_casingMean->push(casing, w.casing_rad);
    m_ringMean->push(ring, w.ring_rad);
    if (m_grown && w.casing_rad.size() > before)
        m_grown(w);
}

void WaveformStream::pushCasing(std::span<const double> time_s, std::span<const double> angle_rad)
{
    if (m_own)
        guarded([&] { m_own->pushCasing(time_s, angle_rad); });
}

void WaveformStream::pushRing(std::span<const double> time_s, std::span<const double> angle_rad)
{
    if (m_own)
        guarded([&] { m_own->pushRing(time_s, angle_rad); });
}

RunWaveform WaveformStream::finish()
{
    if (m_own)
        guarded([&] {
            m_own->end();
            (void)m_own->wholeCycles();
        });
    if (m_error)
        std::rethrow_exception(m_error);
    RunWaveform &w = m_waveform;
    m_casingMean->finish(w.casing_rad);
    m_ringMean->finish(w.ring_rad);
    w.cycleMeanRemoved = true;
    if (m_grown)
        m_grown(w);
    return std::move(m_waveform);
}

} // namespace torsion::core::detail
