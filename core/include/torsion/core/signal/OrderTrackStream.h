#pragma once
// Casing and ring angle tracks pushed in pieces (e.g. decoded while a file is read block by
// block), resampled on the casing's mean rotation and cut into order-track blocks as they arrive:
// what resampleTwoChannel() followed by trackOrdersTwoChannel() computes on the whole tracks
// (TwoChannelResampleStream, then the blocks),
// with the same arithmetic in the same order, so the results are the same bit for bit. It keeps a
// few engine cycles of each track, the cycle-boundary knots and the per-block results, never the
// tracks or the resampled signal.
// Thread-safety: one object per thread.

#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/ResampleStream.h>

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace torsion::core {

class TwoChannelTrackStream
{
public:
    /// Throws what resampleTwoChannel() throws for the options and the tracks' shape.
    TwoChannelTrackStream(const TrackSummary &casing, const TrackSummary &ring,
                          const ResampleOptions &resample, const TrackOptions &tracks);
    ~TwoChannelTrackStream();
    TwoChannelTrackStream(const TwoChannelTrackStream &) = delete;
    TwoChannelTrackStream &operator=(const TwoChannelTrackStream &) = delete;

    /// MeanRotation's check of a reference track: ComputationError unless it covers 2 whole
    /// cycles (a run analysis makes it of its reference before anything else).
    static void requireWholeCycles(const TrackSummary &reference, double cycleAngle_rad);

    /// The next samples of each track (time [s] strictly increasing, angle [rad]); the two
    /// tracks may arrive in any interleaving.
    void pushCasing(std::span<const double> time_s, std::span<const double> angle_rad);
    void pushRing(std::span<const double> time_s, std::span<const double> angle_rad);
    /// After every sample of both tracks: the tracks trackOrdersTwoChannel() gives. Throws what
    /// resampleTwoChannel() and trackOrdersTwoChannel() throw.
    [[nodiscard]] TwoChannelOrderTracks finish();

    /// The resampling under the tracks: its constants, and a sink that sees every resampled
    /// sample once (a waveform at the analysis' density needs no resampling of its own).
    [[nodiscard]] const TwoChannelResampleStream &resampling() const;
    void setSampleSink(TwoChannelResampleStream::Sink sink);

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core
