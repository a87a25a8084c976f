#pragma once
// Internals of the order analysis (signal area, not installed): the two-channel order tracks
// block by block as the resampled samples of a streamed record arrive (OrderTrackStream.h), with
// trackOrdersTwoChannel()'s arithmetic.

#include <torsion/core/signal/OrderAnalysis.h>

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace torsion::core::detail {

class TwoChannelBlocks
{
public:
    /// `casing`, `ring`: the resampled signals' constants (cycle angle, samples per cycle, start
    /// angle, tape fields; no samples). Throws what trackOrdersTwoChannel() throws for the
    /// options.
    TwoChannelBlocks(const AngleDomainSignal &casing, const AngleDomainSignal &ring,
                     const TrackOptions &options);
    ~TwoChannelBlocks();

    [[nodiscard]] std::size_t blockCycles() const;
    [[nodiscard]] std::size_t hop() const;
    /// The block of blockCycles() cycles from sample `firstSample` of the whole signal, whose
    /// samples are casing[offset..] and ring[offset..]; its start, end and middle times.
    void add(std::size_t firstSample, double start_s, double end_s, double centre_s,
             std::span<const double> casing, std::span<const double> ring, std::size_t offset);
    /// After the last block: the tracks of a signal of `cycles` whole cycles with the signals'
    /// warnings (ComputationError for fewer cycles than a block).
    [[nodiscard]] TwoChannelOrderTracks finish(std::size_t cycles,
                                               const std::vector<SignalWarning> &casingWarnings,
                                               const std::vector<SignalWarning> &ringWarnings);

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core::detail
