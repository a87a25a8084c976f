// Cuts through an analysed run (RunCuts.h): lookups in the result's order maps, no analysis.
#include <torsion/core/analysis/RunCuts.h>

#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace torsion::core {

const OrderMap *channelMap(const RunResult &result, const std::string &channel)
{
    for (const ChannelTracks &c : result.tracks.channels)
        if (c.channel == channel)
            return c.map.blockCount() > 0 && c.map.binCount() > 0 ? &c.map : nullptr;
    return nullptr;
}

OrderTrack cutOrder(const OrderMap &map, double order)
{
    const std::size_t bins = map.binCount();
    if (bins == 0 || map.blockCount() == 0 || map.amplitude_rad.size() != bins * map.blockCount())
        throw InputError({{}, 0, 0, "order map"}, "no order map to cut an order from");
    if (map.phase_rad.size() != map.amplitude_rad.size())
        throw InputError({{}, 0, 0, "order map"}, "the order map carries no phases");
    const double step = bins > 1 ? map.orders[1] - map.orders[0] : 1.0;
    const double index = std::round((order - map.orders.front()) / step);
    if (!std::isfinite(order) || index < 0.0 || index > static_cast<double>(bins - 1))
        throw InputError({{}, 0, 0, "order"}, "order " + std::to_string(order) +
                                                  " is outside the order map (" +
                                                  std::to_string(map.orders.front()) + " to " +
                                                  std::to_string(map.orders.back()) + ")");
    const auto bin = static_cast<std::size_t>(index);
    OrderTrack t;
    t.order = map.orders[bin];
    t.speed_rpm = map.speed_rpm;
    for (std::size_t b = 0; b < map.blockCount(); ++b) {
        t.amplitude_rad.push_back(map.at(b, bin));
        t.phase_rad.push_back(map.phaseAt(b, bin));
    }
    t.amplitudeStdErr_rad.assign(map.blockCount(), std::numeric_limits<double>::quiet_NaN());
    return t;
}

std::size_t nearestBlock(std::span<const double> blockSpeed_rpm, double speed_rpm)
{
    if (blockSpeed_rpm.empty())
        throw InputError({{}, 0, 0, "speed"}, "no analysis block to choose a speed from");
    std::size_t best = 0;
    for (std::size_t b = 1; b < blockSpeed_rpm.size(); ++b)
        if (std::abs(blockSpeed_rpm[b] - speed_rpm) < std::abs(blockSpeed_rpm[best] - speed_rpm))
            best = b;
    return best;
}

double speedAtTime(const OrderMap &map, double time_s)
{
    const std::vector<double> &t = map.time_s;
    const std::vector<double> &s = map.speed_rpm;
    const std::size_t n = std::min(t.size(), s.size());
    if (n == 0)
        return std::numeric_limits<double>::quiet_NaN();
    if (time_s <= t.front())
        return s.front();
    if (time_s >= t[n - 1])
        return s[n - 1];
    const auto hi = static_cast<std::size_t>(
        std::upper_bound(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n), time_s) -
        t.begin());
    const std::size_t lo = hi - 1;
    const double f = (time_s - t[lo]) / (t[hi] - t[lo]);
    return s[lo] + f * (s[hi] - s[lo]);
}

std::vector<double> timesAtSpeed(const OrderMap &map, double speed_rpm)
{
    const std::vector<double> &t = map.time_s;
    const std::vector<double> &s = map.speed_rpm;
    const std::size_t n = std::min(t.size(), s.size());
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
        if (s[i] == speed_rpm) {
            if (i == 0 || s[i - 1] != speed_rpm) // a plateau counts once
                out.push_back(t[i]);
            continue;
        }
        if (i + 1 < n && s[i + 1] != speed_rpm && (s[i] < speed_rpm) != (s[i + 1] < speed_rpm))
            out.push_back(t[i] + (speed_rpm - s[i]) / (s[i + 1] - s[i]) * (t[i + 1] - t[i]));
    }
    return out;
}

} // namespace torsion::core
