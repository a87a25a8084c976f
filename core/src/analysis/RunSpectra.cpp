// Harmonics of steady runs and order tracks of run-ups from the resampled channels (analysis
// area): the signal area's estimates turned into the run analysis' result types.
#include "analysis/AnalysisDetail.h"

#include <cmath>
#include <numbers>

namespace torsion::core::detail {

namespace {

OrderHarmonic toHarmonic(const OrderEstimate &e, double meanSpeed_rad_s)
{
    OrderHarmonic h;
    h.order = e.order;
    h.frequency_Hz = e.order * meanSpeed_rad_s / (2.0 * std::numbers::pi);
    h.amplitude_rad = e.amplitude_rad();
    h.phase_rad = e.phase_rad();
    h.amplitudeStdErr_rad = std::isfinite(e.componentStdErr_rad) ? e.amplitudeStdErr_rad() : kNaN;
    h.phaseStdErr_rad =
        std::isfinite(e.componentStdErr_rad) && h.amplitude_rad > 0.0 ? e.phaseStdErr_rad() : kNaN;
    return h;
}

ChannelHarmonics toChannel(const std::string &name, const std::vector<OrderEstimate> &estimates,
                           double meanSpeed_rad_s)
{
    ChannelHarmonics c{name, {}};
    for (const OrderEstimate &e : estimates)
        c.orders.push_back(toHarmonic(e, meanSpeed_rad_s));
    return c;
}

ChannelTracks toChannelTracks(const std::string &name, const std::vector<double> &orders,
                              const std::vector<TrackBlock> &blocks,
                              const std::vector<OrderEstimate> &values, OrderMap map)
{
    ChannelTracks c{name, {}, std::move(map)};
    for (std::size_t k = 0; k < orders.size(); ++k) {
        OrderTrack t;
        t.order = orders[k];
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            const OrderEstimate &e = values[b * orders.size() + k];
            t.speed_rpm.push_back(blocks[b].speed_rpm);
            t.amplitude_rad.push_back(e.amplitude_rad());
            t.phase_rad.push_back(e.phase_rad());
            t.amplitudeStdErr_rad.push_back(
                std::isfinite(e.componentStdErr_rad) ? e.amplitudeStdErr_rad() : kNaN);
        }
        c.tracks.push_back(std::move(t));
    }
    return c;
}

} // namespace

RunHarmonics harmonicsOf(const Run &run, const DecodedRun &decoded, const ResampledRun &resampled,
                         const HarmonicOptions &options, const AnalysisControl &control)
{
    RunHarmonics result;
    result.warnings = decoded.warnings;
    bool speedSet = false;
    if (resampled.pair) {
        const std::string &casing = decoded.casing->name;
        const std::string &ring = decoded.ring->name;
        const TwoChannelOrderSpectrum two = inChannel(run, casing + "+" + ring, [&] {
            return analyseOrdersTwoChannel(*resampled.pair, options);
        });
        result.speed_rpm = two.speed_rpm;
        result.cycles = static_cast<int>(two.cycles);
        result.analysed_s = static_cast<double>(two.cycles) * resampled.options.cycleAngle_rad /
                            two.meanSpeed_rad_s;
        result.channels.push_back(toChannel(casing, two.casing, two.meanSpeed_rad_s));
        result.channels.push_back(toChannel(ring, two.ring, two.meanSpeed_rad_s));
        appendWarnings(result.warnings, casing, two.warnings, {casing, ring});
        speedSet = true;
    }
    // Named references, not a structured binding: clang 14 cannot capture bindings in lambdas.
    for (const auto &single : resampled.singles) {
        const std::string &name = single.first;
        const AngleDomainSignal &signal = single.second;
        checkStop(control);
        const OrderSpectrum s =
            inChannel(run, name, [&] { return analyseOrders(signal, options); });
        // The run's speed and length are those of the common reference.
        if (!speedSet || name == decoded.reference->name) {
            result.speed_rpm = s.speed_rpm;
            result.cycles = static_cast<int>(s.cycles);
            result.analysed_s = s.endTime_s - s.startTime_s;
            speedSet = true;
        }
        result.channels.push_back(toChannel(name, s.orders, s.meanSpeed_rad_s));
        appendWarnings(result.warnings, name, s.warnings);
    }
    return result;
}

void addPairTracks(RunTracks &result, const std::string &casing, const std::string &ring,
                   TwoChannelOrderTracks two, std::optional<TwoChannelOrderTracks> &pair)
{
    result.channels.push_back(
        toChannelTracks(casing, two.orders, two.blocks, two.casing, std::move(two.casingMap)));
    result.channels.push_back(
        toChannelTracks(ring, two.orders, two.blocks, two.ring, std::move(two.ringMap)));
    appendWarnings(result.warnings, casing, two.warnings, {casing, ring});
    pair = std::move(two);
}

RunTracks tracksOf(const Run &run, const DecodedRun &decoded, const ResampledRun &resampled,
                   const TrackOptions &options, const AnalysisControl &control,
                   const StageProgress &progress, std::optional<TwoChannelOrderTracks> &pair)
{
    RunTracks result;
    result.warnings = decoded.warnings;
    const double channels = static_cast<double>(decoded.channels.size());
    double done = 0.0;
    progress.at(0.0);
    if (resampled.pair) {
        const std::string &casing = decoded.casing->name;
        const std::string &ring = decoded.ring->name;
        addPairTracks(result, casing, ring,
                      inChannel(run, casing + "+" + ring,
                                [&] { return trackOrdersTwoChannel(*resampled.pair, options); }),
                      pair);
        done += 2.0;
        progress.at(done / channels);
    }
    for (const auto &single : resampled.singles) {
        const std::string &name = single.first;
        const AngleDomainSignal &signal = single.second;
        checkStop(control);
        OrderTracks t = inChannel(run, name, [&] { return trackOrders(signal, options); });
        result.channels.push_back(
            toChannelTracks(name, t.orders, t.blocks, t.values, std::move(t.map)));
        appendWarnings(result.warnings, name, t.warnings);
        done += 1.0;
        progress.at(done / channels);
    }
    return result;
}

} // namespace torsion::core::detail
