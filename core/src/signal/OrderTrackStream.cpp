// Two angle tracks pushed in pieces -> their resampling on the casing's mean rotation
// (TwoChannelResampleStream) -> order-track blocks (OrderTrackStream.h) with TwoChannelBlocks, the
// whole-track path's own block arithmetic.
#include <torsion/core/signal/OrderTrackStream.h>

#include "OrderTrackDetail.h"
#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <exception>
#include <optional>
#include <string>

namespace torsion::core {

struct TwoChannelTrackStream::Impl
{
    Impl(const TrackSummary &casing, const TrackSummary &ring, const ResampleOptions &resample,
         const TrackOptions &tracks)
        : samples(casing, ring, resample), trackOptions(tracks)
    {}

    TwoChannelResampleStream samples;
    TrackOptions trackOptions;
    // The blocks.
    std::optional<detail::TwoChannelBlocks> blocks;
    std::exception_ptr optionsError;
    std::size_t nextBlock = 0;

    void addBlocks(bool atEnd);
    [[nodiscard]] AngleDomainSignal shape(const TrackSummary &s) const
    {
        AngleDomainSignal a;
        a.cycleAngle_rad = samples.cycleAngle_rad();
        a.samplesPerCycle = samples.samplesPerCycle();
        a.startAngle_rad = samples.startAngle_rad();
        a.tapeStdErrOrder1_rad = s.tapeStdErrOrder1_rad;
        a.tapeStripesPerRevolution = s.tapeStripesPerRevolution;
        return a;
    }
};

void TwoChannelTrackStream::Impl::addBlocks(bool atEnd)
{
    if (!blocks && !optionsError && samples.started()) {
        try {
            blocks.emplace(shape(samples.casing()), shape(samples.ring()), trackOptions);
        } catch (...) {
            optionsError = std::current_exception();
        }
    }
    if (!blocks)
        return;
    const auto P = static_cast<std::size_t>(samples.samplesPerCycle());
    const std::size_t length = blocks->blockCycles() * P;
    const std::size_t made = samples.made();
    while (true) {
        const std::size_t first = nextBlock * blocks->hop() * P;
        const std::size_t base = samples.windowBase();
        const std::span<const double> time = samples.time_s();
        // The block's end is the next sample's instant, or the last boundary's at the end.
        double end = 0.0;
        if (first + length < made)
            end = time[first + length - base];
        else if (atEnd && first + length == made)
            end = samples.endTime_s();
        else
            break;
        const std::size_t at = first - base;
        blocks->add(first, time[at], end, time[at + length / 2], samples.casing_rad(),
                    samples.ring_rad(), at);
        ++nextBlock;
    }
    samples.release(nextBlock * blocks->hop() * P);
}

TwoChannelTrackStream::TwoChannelTrackStream(const TrackSummary &casing, const TrackSummary &ring,
                                             const ResampleOptions &resample,
                                             const TrackOptions &tracks)
    : m(std::make_unique<Impl>(casing, ring, resample, tracks))
{}

TwoChannelTrackStream::~TwoChannelTrackStream() = default;

void TwoChannelTrackStream::requireWholeCycles(const TrackSummary &reference, double cycleAngle_rad)
{
    detail::requireWholeCycles(reference.frontAngle_rad, reference.backAngle_rad,
                               reference.frontTime_s, reference.backTime_s, cycleAngle_rad);
}

void TwoChannelTrackStream::pushCasing(std::span<const double> time_s,
                                       std::span<const double> angle_rad)
{
    m->samples.pushCasing(time_s, angle_rad);
    m->addBlocks(false);
}

void TwoChannelTrackStream::pushRing(std::span<const double> time_s,
                                     std::span<const double> angle_rad)
{
    m->samples.pushRing(time_s, angle_rad);
    m->addBlocks(false);
}

TwoChannelOrderTracks TwoChannelTrackStream::finish()
{
    Impl &d = *m;
    d.samples.end();
    d.addBlocks(true);
    const std::size_t cycles = d.samples.wholeCycles();
    if (d.optionsError)
        std::rethrow_exception(d.optionsError);
    const double tEnd = d.samples.endTime_s();
    const TrackSummary &casing = d.samples.casing(), &ring = d.samples.ring();
    std::vector<SignalWarning> casingWarnings = casing.warnings;
    std::vector<SignalWarning> ringWarnings = ring.warnings;
    const double tStart = d.samples.firstInstant_s();
    if (auto note =
            detail::truncationNote(tStart, tEnd, casing.frontTime_s, casing.backTime_s, cycles))
        casingWarnings.push_back(std::move(*note));
    if (auto note = detail::truncationNote(tStart, tEnd, ring.frontTime_s, ring.backTime_s, cycles))
        ringWarnings.push_back(std::move(*note));
    return d.blocks->finish(cycles, casingWarnings, ringWarnings);
}

const TwoChannelResampleStream &TwoChannelTrackStream::resampling() const
{
    return m->samples;
}

void TwoChannelTrackStream::setSampleSink(TwoChannelResampleStream::Sink sink)
{
    m->samples.setSink(std::move(sink));
}

} // namespace torsion::core
