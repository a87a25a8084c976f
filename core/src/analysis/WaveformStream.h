#pragma once
// The waveform of a run analysis (RunWaveform, detail::waveformOf) made while the angle tracks
// are pushed in pieces, for analyseRunFile(): the same bits as analyseRun() gives, without the
// record's tracks or its resampled signal at the analysis' density. What it keeps is the
// waveform itself (the result) and about one and a half cycles of each channel.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/signal/CycleMeanStream.h>
#include <torsion/core/signal/OrderTrackStream.h>

#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <span>

namespace torsion::core::detail {

class WaveformStream
{
public:
    /// The waveform of the tracks pushed to `tracks` (the analysis resampled with `analysis`).
    /// At the analysis' density it takes the samples of `tracks` as they are made (the pushes
    /// below then do nothing); otherwise it resamples the tracks again at its own density.
    /// `grown` (may be empty) is AnalysisControl::waveformGrown. Its errors come out of
    /// finish(), after the tracks' (those of waveformOf() come after the tracks' too).
    WaveformStream(TwoChannelTrackStream &tracks, const ResampleOptions &analysis,
                   std::function<void(const RunWaveform &)> grown);
    ~WaveformStream();
    WaveformStream(const WaveformStream &) = delete;
    WaveformStream &operator=(const WaveformStream &) = delete;

    /// The same pushes as to the track stream, after them.
    void pushCasing(std::span<const double> time_s, std::span<const double> angle_rad);
    void pushRing(std::span<const double> time_s, std::span<const double> angle_rad);
    /// After the track stream's finish(): the waveform. Throws what waveformOf() throws.
    [[nodiscard]] RunWaveform finish();

private:
    void take(std::size_t first, std::span<const double> time_s, std::span<const double> casing,
              std::span<const double> ring, const TwoChannelResampleStream &from);
    template <typename F> void guarded(F &&f);

    std::unique_ptr<TwoChannelResampleStream> m_own;  ///< null: the tracks' samples are taken
    const TwoChannelResampleStream *m_from = nullptr; ///< null after an error
    std::unique_ptr<CycleMeanStream> m_casingMean, m_ringMean;
    std::function<void(const RunWaveform &)> m_grown;
    RunWaveform m_waveform;
    std::exception_ptr m_error;
    TwoChannelTrackStream *m_tapped = nullptr; ///< whose sink this is (cleared when it goes)
};

} // namespace torsion::core::detail
