// analyseRunFile: analyseRun()'s order tracks of a run CSV pulse file read block by block in three
// passes (RunFileAnalysis.h). The run it works on is a skeleton (metadata and channel names, no
// edges) so that the analysis area's own functions (orders, cycle, fluid, identification input,
// error context, tracks, identification per block, grids) run as in analyseRun().
#include <torsion/core/analysis/RunFileAnalysis.h>

#include "analysis/AnalysisDetail.h"

#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/OrderTrackStream.h>
#include <torsion/core/signal/PulseGeometryPass.h>
#include <torsion/core/signal/PulseRepairPass.h>

#include <QFileInfo>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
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
    std::size_t index = 0; ///< in the reader's channels
};

/// The blocks of a pulse file read on a second thread, at most two ahead of their use: the
/// parsing of the next block overlaps the work on this one. Errors of the file come out of next()
/// in file order, after the blocks before them.
class BlockQueue
{
public:
    explicit BlockQueue(const QString &path) : m_reader(path)
    {
        m_thread = std::jthread([this](std::stop_token stop) { produce(stop); });
    }
    ~BlockQueue()
    {
        m_thread.request_stop();
        {
            const std::lock_guard lock(m_mutex); // the producer is waiting or sees the stop
        }
        m_ready.notify_all();
    }
    BlockQueue(const BlockQueue &) = delete;
    BlockQueue &operator=(const BlockQueue &) = delete;

    [[nodiscard]] const RunMetadata &metadata() const { return m_reader.metadata(); }
    /// The next block's edges per channel and the channels so far; false at the end.
    bool next(std::vector<std::vector<double>> &edges, std::vector<std::string> &names)
    {
        std::unique_lock lock(m_mutex);
        m_ready.wait(lock, [&] { return !m_queue.empty(); });
        Item item = std::move(m_queue.front());
        m_queue.pop_front();
        m_ready.notify_all();
        lock.unlock();
        if (item.failure)
            std::rethrow_exception(item.failure);
        names = std::move(item.names);
        edges = std::move(item.edges);
        return !item.end;
    }

private:
    struct Item
    {
        std::vector<std::vector<double>> edges;
        std::vector<std::string> names;
        bool end = false;
        std::exception_ptr failure;
    };

    void produce(std::stop_token stop)
    {
        while (!stop.stop_requested()) {
            Item item;
            try {
                item.end = !m_reader.next(item.edges);
                item.names = m_reader.channels();
            } catch (...) {
                item.failure = std::current_exception();
            }
            const bool last = item.end || item.failure;
            std::unique_lock lock(m_mutex);
            m_ready.wait(lock, [&] { return m_queue.size() < 2 || stop.stop_requested(); });
            m_queue.push_back(std::move(item));
            m_ready.notify_all();
            if (last)
                return;
        }
    }

    PulseCsvReader m_reader;
    std::mutex m_mutex;
    std::condition_variable m_ready;
    std::deque<Item> m_queue;
    std::jthread m_thread; ///< last: stopped and joined before the rest goes
};

/// Reads the file once, giving each block's edges of the two channels to `take(channel, edges)`.
/// False when the file has a channel that is neither of them nor a tacho (not streamed).
template <typename Take>
bool readBlocks(const QString &path, std::vector<Channel> &channels, Run *skeleton, Take &&take)
{
    BlockQueue blocks(path);
    if (skeleton)
        skeleton->metadata = blocks.metadata();
    std::vector<std::vector<double>> block;
    std::vector<std::string> names;
    std::size_t known = 0;
    while (blocks.next(block, names)) {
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

/// Pass 2, until every channel's geometry pass holds (a second round when a joint was not
/// where its first revolutions put it).
void findGeometry(const QString &path, const Run &run, std::vector<Channel> &channels)
{
    while (true) {
        for (Channel &c : channels) {
            const PulseRepairSummary first = c.repair->summary();
            c.geometry.emplace(c.options, first, c.jointInterval);
            c.repair.emplace(c.options, first.rawEdges);
            c.firstEdge = 0.0;
        }
        bool started[2] = {false, false};
        (void)readBlocks(path, channels, nullptr, [&](Channel &c, std::span<const double> e) {
            guarded(run, c, [&] {
                c.repair->push(e);
                std::vector<double> &out = c.repair->repaired();
                if (!out.empty()) {
                    const std::size_t k = static_cast<std::size_t>(&c - channels.data());
                    if (!started[k])
                        c.firstEdge = out.front();
                    started[k] = true;
                    c.lastEdge = out.back();
                }
                c.geometry->push(out);
                out.clear();
            });
        });
        bool complete = true;
        for (Channel &c : channels) {
            guarded(run, c, [&] {
                c.repair->finish();
                std::vector<double> &out = c.repair->repaired();
                if (!out.empty())
                    c.lastEdge = out.back();
                c.geometry->push(out);
                out.clear();
                c.geometry->finish();
            });
            if (!c.failure && !c.geometry->complete()) {
                c.jointInterval = c.geometry->jointInterval();
                complete = false;
            }
        }
        rethrowFirst(channels);
        if (complete)
            break;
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

/// Pass 3: the angles of the repaired edges into the track stream; its tracks.
TwoChannelOrderTracks trackPass(const QString &path, const Run &run, std::vector<Channel> &channels,
                                TwoChannelTrackStream &stream)
{
    std::vector<StripeAngles> angles;
    for (Channel &c : channels) {
        angles.emplace_back(c.decoded.geometry, c.geometry->jointInterval());
        const std::size_t raw = c.repair->summary().rawEdges;
        c.repair.emplace(c.options, raw);
    }
    std::vector<double> angle;
    const auto push = [&](Channel &c) {
        const std::size_t k = static_cast<std::size_t>(&c - channels.data());
        std::vector<double> &out = c.repair->repaired();
        angle.resize(out.size());
        for (double &a : angle)
            a = angles[k].next();
        // A knot's slope is the casing's mean rotation (analyseRun's reference, its context).
        detail::inChannel(run, channels[0].name, [&] {
            if (k == 0)
                stream.pushCasing(out, angle);
            else
                stream.pushRing(out, angle);
        });
        out.clear();
    };
    (void)readBlocks(path, channels, nullptr, [&](Channel &c, std::span<const double> e) {
        c.repair->push(e);
        push(c);
    });
    for (Channel &c : channels) {
        c.repair->finish();
        push(c);
    }
    return detail::inChannel(run, channels[0].name + "+" + channels[1].name,
                             [&] { return stream.finish(); });
}

} // namespace

std::optional<RunResult> analyseRunFile(const QString &path, const RunAnalysisSettings &settings,
                                        const RunOutputs &outputs, const AnalysisControl &control)
{
    const bool wantTracks = outputs.tracks || outputs.orderMap || outputs.campbell;
    if (outputs.harmonics || outputs.waveform || !wantTracks ||
        settings.casingChannel == settings.ringChannel || settings.casingChannel == "tacho" ||
        settings.ringChannel == "tacho" || !PulseCsvReader::isPulseCsv(path))
        return std::nullopt;
    std::vector<Channel> channels(2);
    channels[0].name = settings.casingChannel;
    channels[1].name = settings.ringChannel;
    for (Channel &c : channels)
        c.index = std::numeric_limits<std::size_t>::max();

    // --- pass 1: the file's rows; each channel's repairs -----------------------------------------
    // A pulse row has at least 4 bytes ("c,1\n"): a bound of the edges, which bounds the repairs
    // the first pass keeps before it knows the record's length.
    const auto edgesAtMost = static_cast<std::size_t>(QFileInfo(path).size() / 4) + 1;
    Run run;
    bool prepared = false;
    const bool streamable =
        readBlocks(path, channels, &run, [&](Channel &c, std::span<const double> e) {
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
                c.repair->repaired().clear();
            });
        });
    if (!streamable || !run.pulseChannel(channels[0].name) || !run.pulseChannel(channels[1].name))
        return std::nullopt;
    detail::checkStop(control);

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
        guarded(run, c, [&] { c.repair->finish(); });
    rethrowFirst(channels);
    findGeometry(path, run, channels);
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
    TwoChannelOrderTracks two = trackPass(path, run, channels, *stream);

    std::optional<TwoChannelOrderTracks> pair;
    result.tracks.warnings = decodedWarnings;
    detail::addPairTracks(result.tracks, channels[0].name, channels[1].name, std::move(two), pair);
    detail::finishTracks(result, settings, outputs, pair, id);
    if (!noIdentification.empty())
        result.warnings.push_back(noIdentification);
    return result;
}

} // namespace torsion::core
