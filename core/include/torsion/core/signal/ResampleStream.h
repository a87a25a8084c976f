#pragma once
// Casing and ring angle tracks pushed in pieces (e.g. decoded while a file is read block by
// block), resampled on the casing's mean rotation as they arrive: the samples
// resampleTwoChannel() gives for the whole tracks, with the same arithmetic in the same order, so
// the same bits. It keeps a few engine cycles of each track, the cycle-boundary knots and the
// samples its owner has not released, never the whole tracks. The order-track stream
// (OrderTrackStream.h) and the streamed waveform of a run analysis are built on it.
// Thread-safety: one object per thread.

#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/AngleTrack.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace torsion::core {

/// What a pass before the samples knows of a whole angle track (AngleTrack without samples).
struct TrackSummary
{
    std::size_t samples = 0;
    double frontTime_s = 0.0;
    double backTime_s = 0.0;
    double frontAngle_rad = 0.0;
    double backAngle_rad = 0.0;
    std::vector<SignalWarning> warnings;
    double tapeStdErrOrder1_rad = 0.0;
    int tapeStripesPerRevolution = 0;
};

class TwoChannelResampleStream
{
public:
    /// New samples j = first .. first + time_s.size() - 1 of the resampled record: instants [s]
    /// and both displacements [rad] (resampleTwoChannel()'s time_s and displacement_rad).
    using Sink =
        std::function<void(std::size_t first, std::span<const double> time_s,
                           std::span<const double> casing_rad, std::span<const double> ring_rad)>;

    /// Throws what resampleTwoChannel() throws for the options and the tracks' shape.
    TwoChannelResampleStream(const TrackSummary &casing, const TrackSummary &ring,
                             const ResampleOptions &options);
    ~TwoChannelResampleStream();
    TwoChannelResampleStream(const TwoChannelResampleStream &) = delete;
    TwoChannelResampleStream &operator=(const TwoChannelResampleStream &) = delete;

    /// Called with every run of new samples, in order, as soon as they are made (before the
    /// push that made them returns); may be empty.
    void setSink(Sink sink);

    /// The next samples of each track (time [s] strictly increasing, angle [rad]); the two
    /// tracks may arrive in any interleaving. Throws what MeanRotation throws of the knots.
    void pushCasing(std::span<const double> time_s, std::span<const double> angle_rad);
    void pushRing(std::span<const double> time_s, std::span<const double> angle_rad);
    /// After every sample of both tracks: the last samples. InputError when fewer samples came
    /// than announced.
    void end();
    /// After end(): the whole cycles resampled; the ComputationError of resampleTwoChannel()
    /// when the channels have none in common.
    [[nodiscard]] std::size_t wholeCycles() const;

    /// The samples kept: [windowBase(), made()) of the record.
    [[nodiscard]] std::size_t windowBase() const;
    [[nodiscard]] std::size_t made() const;
    [[nodiscard]] std::span<const double> time_s() const;
    [[nodiscard]] std::span<const double> casing_rad() const;
    [[nodiscard]] std::span<const double> ring_rad() const;
    /// The owner needs no sample before `keepFrom` (<= made()) any more; they go in large steps.
    void release(std::size_t keepFrom);

    [[nodiscard]] int samplesPerCycle() const;
    [[nodiscard]] double cycleAngle_rad() const;
    /// Whether sample 0 is placed (the first usable cycle boundary is known).
    [[nodiscard]] bool started() const;
    /// theta_m of sample 0, a cycle boundary (once started()).
    [[nodiscard]] double startAngle_rad() const;
    /// The instant of sample 0 (once made() > 0).
    [[nodiscard]] double firstInstant_s() const;
    /// After end() with whole cycles: the instant the last cycle ends (the next boundary).
    [[nodiscard]] double endTime_s() const;
    /// Samples the record can have at most (one less cycle than the casing's boundaries).
    [[nodiscard]] std::size_t maxSamples() const;
    [[nodiscard]] const TrackSummary &casing() const;
    [[nodiscard]] const TrackSummary &ring() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core
