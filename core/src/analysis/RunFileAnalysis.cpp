// analyseRunFile: analyseRun()'s order tracks of a run CSV pulse file read block by block, in
// two passes after a count of its rows (RunFileAnalysis.h). The run it works on is a skeleton
// (metadata and channel names, no edges) so that the analysis area's own functions (orders, cycle,
// fluid, identification input, error context, tracks, identification per block, grids) run as in
// analyseRun().
#include <torsion/core/analysis/RunFileAnalysis.h>

#include "analysis/AnalysisDetail.h"
#include "analysis/WaveformStream.h"
#include "io/EdgeScratch.h"

#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/OrderTrackStream.h>
#include <torsion/core/signal/PulseGeometryPass.h>
#include <torsion/core/signal/PulseRepairPass.h>

#include <QFileInfo>

#include <algorithm>
#include <exception>
#include <limits>
#include <thread>

namespace torsion::core {

namespace {

/// One of the two analysed channels through the passes.
struct Channel
{
    std::string name;
    PulseDecoderOptions options;
    std::exception_ptr failure; ///< the first error of its decoding (with the run's context)
    std::optional<PulseRepairPass> repair;
    std::optional<PulseGeometryPass> geometry;
    std::optional<std::size_t> jointInterval;
    PulseDecodeResult decoded; ///< without the track
    double firstEdge = 0.0;
    double lastEdge = 0.0;
    bool started = false;  ///< firstEdge is set
    bool pending = false;  ///< its geometry is in the pass being read
    std::size_t slot = 0;  ///< 0 casing, 1 ring
    std::size_t index = 0; ///< in the reader's channels
};

/// Threads the reader may use (AnalysisControl::threads, 0 = every core).
int readerThreads(const AnalysisControl &control)
{
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return control.threads > 0 ? std::min(control.threads, cores) : cores;
}

/// Text per block read: a few hundred thousand edges, small against the 300 MB an hour-long
/// record may take, large enough that the workers rarely wait for each other.
constexpr std::size_t kBlockBytes = std::size_t(4) << 20;

/// Reads the file once (parsed on readerThreads()), giving each block's edges of the two channels
/// to `take(channel, edges)`. False when the file has a channel that is neither of them nor a tacho
/// (not streamed). Throws AnalysisCancelled between blocks on a stop request.
template <typename Take>
bool readBlocks(const QString &path, const AnalysisControl &control, std::vector<Channel> &channels,
                Run *skeleton, Take &&take)
{
    PulseCsvReader reader(path, kBlockBytes, readerThreads(control));
    if (skeleton)
        skeleton->metadata = reader.metadata();
    std::vector<std::vector<double>> block;
    std::vector<std::string> names;
    std::size_t known = 0;
    while (reader.next(block)) {
        detail::checkStop(control);
        names = reader.channels();
        for (std::size_t k = known; k < names.size(); ++k) {
            auto it = std::find_if(channels.begin(), channels.end(),
                                   [&](const Channel &c) { return c.name == names[k]; });
            if (it != channels.end())
                it->index = k;
            else if (names[k] != "tacho")
                return false;
        }
        known = names.size();
        for (Channel &c : channels)
            if (c.index < block.size())
                take(c, std::span<const double>(block[c.index]));
    }
    if (skeleton)
        for (const std::string &name : names)
            skeleton->pulses.push_back({name, {}});
    return true;
}

/// A later pass: each block of the two channels as pass 1 read it, from the scratch copy of
/// their edges when it holds them all, else from the file again.
template <typename Take>
void readAgain(const QString &path, const AnalysisControl &control, std::vector<Channel> &channels,
               detail::EdgeScratch &scratch, Take &&take)
{
    if (!scratch.usable()) {
        (void)readBlocks(path, control, channels, nullptr, take);
        return;
    }
    std::uint32_t slot = 0;
    std::vector<double> edges;
    while (scratch.next(slot, edges)) {
        detail::checkStop(control);
        take(channels[slot], std::span<const double>(edges));
    }
}

/// Runs f() with the run's context on errors; the first error of the channel is kept.
template <typename F> void guarded(const Run &run, Channel &c, F &&f)
{
    if (c.failure)
        return;
    try {
        detail::inChannel(run, c.name, std::forward<F>(f));
    } catch (...) {
        c.failure = std::current_exception();
    }
}

/// decodeRun(): the channels' errors in their order.
void rethrowFirst(const std::vector<Channel> &channels)
{
    for (const Channel &c : channels)
        if (c.failure)
            std::rethrow_exception(c.failure);
}

/// Repaired edges of channel c out of its repair pass into its geometry pass (the first and
/// last kept for the track's summary).
void toGeometry(Channel &c)
{
    std::vector<double> &out = c.repair->repaired();
    if (!out.empty()) {
        if (!c.started)
            c.firstEdge = out.front();
        c.started = true;
        c.lastEdge = out.back();
    }
    c.geometry->push(out);
    out.clear();
}

/// After pass 1: the geometry of every channel whose pass beside the repairs did not hold (the
/// row count was not the repaired length, or the joint was not where its first revolutions
/// put it), in further passes (a second round when the joint was not where the first
/// revolutions put it); then each channel's decoding but the angles.
void findGeometry(const QString &path, const AnalysisControl &control, const Run &run,
                  std::vector<Channel> &channels, detail::EdgeScratch &scratch)
{
    while (true) {
        bool again = false;
        for (Channel &c : channels) {
            c.pending = !c.geometry || !c.geometry->complete();
            if (!c.pending)
                continue;
            again = true;
            const PulseRepairSummary first = c.repair->summary();
            c.geometry.emplace(c.options, first, c.jointInterval);
            c.repair.emplace(c.options, first.rawEdges);
            c.started = false;
        }
        if (!again)
            break;
        readAgain(path, control, channels, scratch, [&](Channel &c, std::span<const double> e) {
            if (c.pending)
                guarded(run, c, [&] {
                    c.repair->push(e);
                    toGeometry(c);
                });
        });
        for (Channel &c : channels) {
            if (!c.pending)
                continue;
            guarded(run, c, [&] {
                c.repair->finish();
                toGeometry(c);
                c.geometry->finish();
            });
            if (!c.failure && !c.geometry->complete())
                c.jointInterval = c.geometry->jointInterval();
        }
        rethrowFirst(channels);
    }
    for (Channel &c : channels)
        guarded(run, c, [&] { c.decoded = c.geometry->result(); });
    rethrowFirst(channels);
}

TrackSummary summaryOf(const Channel &c)
{
    const StripeAngles angles(c.decoded.geometry, c.geometry->jointInterval());
    TrackSummary s;
    s.samples = c.repair->summary().repairedEdges;
    s.frontTime_s = c.firstEdge;
    s.backTime_s = c.lastEdge;
    s.frontAngle_rad = angles.at(0);
    s.backAngle_rad = angles.at(s.samples - 1);
    s.warnings = c.decoded.track.warnings;
    s.tapeStdErrOrder1_rad = c.decoded.track.tapeStdErrOrder1_rad;
    s.tapeStripesPerRevolution = c.decoded.track.tapeStripesPerRevolution;
    return s;
}

/// Pass 3: the angles of the repaired edges into the track stream (and the waveform's, when
/// `waveform` is asked for); its tracks.
TwoChannelOrderTracks trackPass(const QString &path, const Run &run, std::vector<Channel> &channels,
                                TwoChannelTrackStream &stream, RunWaveform *waveform,
                                const ResampleOptions &resample, const AnalysisControl &control,
                                detail::EdgeScratch &scratch)
{
    std::optional<detail::WaveformStream> wave;
    if (waveform)
        wave.emplace(stream, resample, control.waveformGrown);
    // A channel with nothing repaired is its own repaired train (every interval kept its edges):
    // its edges go on as read, without the repair pass again.
    std::vector<StripeAngles> angles;
    std::vector<bool> asRead;
    for (Channel &c : channels) {
        angles.emplace_back(c.decoded.geometry, c.geometry->jointInterval());
        const PulseRepairSummary &s = c.repair->summary();
        asRead.push_back(s.missingEdgesInserted == 0 && s.extraEdgesRemoved == 0 &&
                         s.repairedEdges == s.rawEdges);
        const std::size_t raw = s.rawEdges;
        c.repair.emplace(c.options, raw);
    }
    std::vector<double> angle;
    const auto push = [&](Channel &c, std::span<const double> edges) {
        const std::size_t k = c.slot;
        angle.resize(edges.size());
        for (double &a : angle)
            a = angles[k].next();
        // A knot's slope is the casing's mean rotation (analyseRun's reference, its context).
        detail::inChannel(run, channels[0].name, [&] {
            if (k == 0)
                stream.pushCasing(edges, angle);
            else
                stream.pushRing(edges, angle);
        });
        if (wave && k == 0)
            wave->pushCasing(edges, angle);
        else if (wave)
            wave->pushRing(edges, angle);
    };
    const auto pushRepaired = [&](Channel &c) {
        std::vector<double> &out = c.repair->repaired();
        push(c, out);
        out.clear();
    };
    readAgain(path, control, channels, scratch, [&](Channel &c, std::span<const double> e) {
        if (asRead[c.slot]) {
            push(c, e);
        } else {
            c.repair->push(e);
            pushRepaired(c);
        }
    });
    for (Channel &c : channels) {
        if (asRead[c.slot])
            continue;
        c.repair->finish();
        pushRepaired(c);
    }
    const std::string pair = channels[0].name + "+" + channels[1].name;
    TwoChannelOrderTracks tracks = detail::inChannel(run, pair, [&] { return stream.finish(); });
    if (wave) {
        // analyseRun() stops before the waveform too.
        detail::checkStop(control);
        *waveform = detail::inChannel(run, pair, [&] { return wave->finish(); });
    }
    return tracks;
}

} // namespace

std::optional<RunResult> analyseRunFile(const QString &path, const RunAnalysisSettings &settings,
                                        const RunOutputs &outputs, const AnalysisControl &control)
{
    const bool wantTracks = outputs.tracks || outputs.orderMap || outputs.campbell;
    if (outputs.harmonics || !wantTracks || settings.casingChannel == settings.ringChannel ||
        settings.casingChannel == "tacho" || settings.ringChannel == "tacho" ||
        !PulseCsvReader::isPulseCsv(path))
        return std::nullopt;
    std::vector<Channel> channels(2);
    channels[0].name = settings.casingChannel;
    channels[1].name = settings.ringChannel;
    for (std::size_t k = 0; k < channels.size(); ++k) {
        channels[k].slot = k;
        channels[k].index = std::numeric_limits<std::size_t>::max();
    }

    // --- pass 1: the file's rows; each channel's repairs and, beside them, its geometry -------
    // A pulse row has at least 4 bytes ("c,1\n"): a bound of the edges, which bounds the repairs
    // the first pass keeps before it knows the record's length. The geometry needs the repaired
    // length from the start: the rows counted (without reading a number) are a guess that holds
    // unless an edge is repaired (then pass 2 redoes it), so that a clean record is decoded in one
    // read of the file.
    const auto edgesAtMost = static_cast<std::size_t>(QFileInfo(path).size() / 4) + 1;
    const std::vector<std::uint64_t> rows =
        PulseCsvReader::countRows(path, {channels[0].name, channels[1].name},
                                  readerThreads(control), std::size_t(4) << 20, control.stop);
    detail::checkStop(control); // the count ends early on a stop
    Run run;
    bool prepared = false;
    detail::EdgeScratch scratch(static_cast<std::uint32_t>(channels.size()), rows[0] + rows[1]);
    const bool streamable =
        readBlocks(path, control, channels, &run, [&](Channel &c, std::span<const double> e) {
            scratch.append(static_cast<std::uint32_t>(c.slot), e);
            if (!prepared) {
                // The decoder's options need the metadata: read with the first block.
                for (Channel &ch : channels)
                    guarded(run, ch, [&] {
                        ch.options.stripesPerRevolution = run.metadata.requirePulsesPerRev(
                            ch.name, "decoding the pulse channel '" + ch.name + "'");
                        ch.options.correction = settings.stripeCorrection;
                        ch.repair.emplace(ch.options, 0, edgesAtMost);
                    });
                prepared = true;
            }
            guarded(run, c, [&] {
                c.repair->push(e);
                if (!c.geometry && !c.repair->repaired().empty()) {
                    // The repair pass knows the joint's width before its first repaired edge.
                    PulseRepairSummary guess = c.repair->summary();
                    guess.repairedEdges = static_cast<std::size_t>(rows[c.slot]);
                    c.geometry.emplace(c.options, guess);
                }
                if (c.geometry)
                    toGeometry(c);
            });
        });
    if (!streamable || !run.pulseChannel(channels[0].name) || !run.pulseChannel(channels[1].name))
        return std::nullopt;
    detail::checkStop(control);
    scratch.finish();

    // --- what analyseRun() does before decoding
    // ----------------------------------------------------
    RunResult result;
    result.file = run.sourceFile();
    const std::vector<double> orders = detail::requestedOrders(run, settings);
    const double cycle = detail::cycleAngle(run, settings);
    result.fluid = resolveFluid(run, settings.overrides);
    std::string noIdentification;
    std::optional<detail::IdentificationInput> id;
    if (outputs.identification && outputs.tracks)
        id = detail::identificationInput(run, settings, outputs.requireIdentification,
                                         result.ringInertia, noIdentification);

    // --- decoding: the end of pass 1, pass 2
    // ---------------------------------------------------------
    for (Channel &c : channels)
        guarded(run, c, [&] {
            c.repair->finish();
            if (c.geometry) {
                toGeometry(c);
                c.geometry->finish();
                c.geometry->settle(c.repair->summary());
            }
        });
    rethrowFirst(channels);
    findGeometry(path, control, run, channels, scratch);
    detail::checkStop(control);
    std::vector<std::string> decodedWarnings;
    for (const Channel &c : channels)
        detail::appendWarnings(decodedWarnings, c.name, c.decoded.track.warnings);
    result.warnings = decodedWarnings;

    // --- pass 3: angles, the reference's mean rotation, resampling, tracks -----------------------
    const TrackSummary casing = summaryOf(channels[0]), ring = summaryOf(channels[1]);
    detail::inChannel(run, channels[0].name,
                      [&] { TwoChannelTrackStream::requireWholeCycles(casing, cycle); });
    ResampleOptions ro = detail::resampleOptions(settings, cycle, orders);
    ro.parallel = control.threads != 1;
    TrackOptions to = detail::trackOptions(settings, outputs, orders);
    to.parallel = control.threads != 1;
    std::optional<TwoChannelTrackStream> stream;
    detail::inChannel(run, channels[0].name + "+" + channels[1].name,
                      [&] { stream.emplace(casing, ring, ro, to); });
    TwoChannelOrderTracks two =
        trackPass(path, run, channels, *stream, outputs.waveform ? &result.waveform : nullptr, ro,
                  control, scratch);

    std::optional<TwoChannelOrderTracks> pair;
    result.tracks.warnings = decodedWarnings;
    detail::addPairTracks(result.tracks, channels[0].name, channels[1].name, std::move(two), pair);
    detail::finishTracks(result, settings, outputs, pair, id);
    if (!noIdentification.empty())
        result.warnings.push_back(noIdentification);
    return result;
}

} // namespace torsion::core
