// What the run views show, computed in core so that the views only map: the waveform on the
// casing's mean rotation, the block of largest casing response, the order map on the views'
// grid and its Campbell (frequency) regrid.
#include "analysis/AnalysisDetail.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace torsion::core {

AmplitudeGrid orderGrid(const OrderMap &map)
{
    AmplitudeGrid g;
    g.speed_rpm = map.speed_rpm;
    if (map.binCount() == 0 || !std::is_sorted(g.speed_rpm.begin(), g.speed_rpm.end()))
        return g;
    g.yMin = map.orders.front();
    g.yMax = map.orders.back();
    g.rows = map.binCount();
    // OrderMap: [block * bins + bin]; grid: [row(bin) * columns + column(block)].
    g.amplitude_rad.resize(g.rows * map.blockCount());
    for (std::size_t b = 0; b < map.blockCount(); ++b)
        for (std::size_t k = 0; k < map.binCount(); ++k)
            g.amplitude_rad[k * map.blockCount() + b] = map.at(b, k);
    return g;
}

AmplitudeGrid campbellGrid(const OrderMap &map, std::size_t rows)
{
    if (rows < 2)
        throw InputError({{}, 0, 0, "rows"}, "a Campbell grid needs at least 2 rows");
    AmplitudeGrid g;
    g.speed_rpm = map.speed_rpm;
    if (map.binCount() < 2 || g.speed_rpm.empty() ||
        !std::is_sorted(g.speed_rpm.begin(), g.speed_rpm.end()))
        return g;
    const double binWidth = map.orders[1] - map.orders[0];
    const double fMax = map.orders.back() * g.speed_rpm.back() / 60.0;
    g.rows = rows;
    g.yMin = 0.0;
    g.yMax = fMax;
    g.amplitude_rad.assign(rows * map.blockCount(), detail::kNaN);
    for (std::size_t r = 0; r < rows; ++r) {
        const double f = fMax * static_cast<double>(r) / static_cast<double>(rows - 1);
        for (std::size_t b = 0; b < map.blockCount(); ++b) {
            // Order n is at frequency n speed / 60: the row's frequency is order 60 f / speed.
            const double bin = std::round((60.0 * f / map.speed_rpm[b] - map.orders[0]) / binWidth);
            if (bin >= 0.0 && bin < static_cast<double>(map.binCount()))
                g.amplitude_rad[r * map.blockCount() + b] =
                    map.at(b, static_cast<std::size_t>(bin));
        }
    }
    return g;
}

namespace detail {

std::size_t peakBlockOf(const RunTracks &tracks, const std::string &casingChannel)
{
    const ChannelTracks *casing = nullptr;
    for (const ChannelTracks &c : tracks.channels)
        if (c.channel == casingChannel)
            casing = &c;
    if (!casing || casing->tracks.empty())
        return 0;
    const std::size_t blocks = casing->tracks.front().speed_rpm.size();
    std::size_t best = 0;
    double bestSum = -1.0;
    for (std::size_t b = 0; b < blocks; ++b) {
        double sum = 0.0;
        for (const OrderTrack &t : casing->tracks)
            sum += b < t.amplitude_rad.size() ? t.amplitude_rad[b] : 0.0;
        if (sum > bestSum) {
            bestSum = sum;
            best = b;
        }
    }
    return best;
}

ResampleOptions waveformOptions(const ResampleOptions &analysis)
{
    ResampleOptions options = analysis;
    const int analysisDensity =
        analysis.samplesPerCycle > 0
            ? analysis.samplesPerCycle
            : chooseSamplesPerCycle(analysis.maxOrder, analysis.cycleAngle_rad);
    options.samplesPerCycle =
        std::max(analysisDensity,
                 chooseSamplesPerCycle(ResampleOptions{}.maxOrder, analysis.cycleAngle_rad));
    return options;
}

RunWaveform waveformOf(const Run &run, const DecodedRun &decoded, const ResampledRun *resampled,
                       const ResampleOptions &analysisOptions, const MeanRotation &casingRotation)
{
    const ResampleOptions options = waveformOptions(analysisOptions);
    std::optional<TwoChannelAngleSignal> own;
    const TwoChannelAngleSignal *two = nullptr;
    if (resampled && resampled->pair &&
        resampled->pair->casing.samplesPerCycle == options.samplesPerCycle) {
        two = &*resampled->pair;
    } else {
        own = inChannel(run, decoded.casing->name + "+" + decoded.ring->name, [&] {
            return resampleTwoChannel(decoded.casing->track, decoded.ring->track, casingRotation,
                                      options);
        });
        two = &*own;
    }
    const std::size_t n = std::min(two->casing.time_s.size(), two->ring.displacement_rad.size());
    const int perCycle = two->casing.samplesPerCycle;
    RunWaveform w;
    w.time_s.assign(two->casing.time_s.begin(),
                    two->casing.time_s.begin() + static_cast<std::ptrdiff_t>(n));
    w.startAngle_rad = two->casing.startAngle_rad;
    w.angleStep_rad = two->casing.cycleAngle_rad / static_cast<double>(std::max(1, perCycle));
    w.casing_rad =
        removeCycleMean(std::span<const double>(two->casing.displacement_rad.data(), n), perCycle);
    w.ring_rad =
        removeCycleMean(std::span<const double>(two->ring.displacement_rad.data(), n), perCycle);
    w.cycleMeanRemoved = true;
    return w;
}

} // namespace detail

} // namespace torsion::core
