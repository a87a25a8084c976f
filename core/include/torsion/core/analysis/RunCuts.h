#pragma once
// Cuts through an analysed run for the cursors of the views: one order of an order map against
// speed (amplitude and phase, for any bin of the map, not only the tracked orders), the block
// nearest a speed (the order spectrum "at the speed"), and the run's speed trace (block mean
// speed at the block centre times) read both ways, time -> speed and speed -> times.
// Everything is read from a RunResult; nothing is re-analysed. Pure functions, thread-safe.

#include <torsion/core/analysis/RunAnalysis.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace torsion::core {

/// The order map of `channel` in `result.tracks`; null when the channel was not tracked or its
/// map was not computed (RunAnalysisSettings::computeOrderMap, RunOutputs::orderMap).
[[nodiscard]] const OrderMap *channelMap(const RunResult &result, const std::string &channel);

/// Amplitude [rad] and phase [rad] of one order against block speed [r/min], cut from `map`: the
/// map bin nearest `order` (OrderTrack::order is that bin's order, bins are 1/B apart for blocks
/// of B revolutions), one point per block in the map's block order. The phase follows the
/// OrderEstimate convention (OrderMap::phase_rad), so at a tracked order the cut equals the
/// track. amplitudeStdErr_rad is NaN (the map carries no error estimate). Throws InputError when
/// the map is empty, has no phases, or `order` lies more than half a bin outside it.
[[nodiscard]] OrderTrack cutOrder(const OrderMap &map, double order);

/// Index of the block whose mean speed [r/min] is nearest `speed_rpm` (the first of equally
/// near ones). Throws InputError for an empty list.
[[nodiscard]] std::size_t nearestBlock(std::span<const double> blockSpeed_rpm, double speed_rpm);

/// The run's engine speed [r/min] at `time_s` from the speed trace of `map` (block mean speeds
/// at the block centre times): linear between block centres, the first (last) block's speed
/// before (after) them. NaN for a map without blocks.
[[nodiscard]] double speedAtTime(const OrderMap &map, double time_s);

/// Every instant [s] where the speed trace of `map` (linear between block centres) passes
/// `speed_rpm`, ascending: once for a run-up, twice for a run up and down again. A block centre
/// at exactly that speed counts once, a plateau at it once (its start). Empty when the trace
/// never reaches the speed.
[[nodiscard]] std::vector<double> timesAtSpeed(const OrderMap &map, double speed_rpm);

} // namespace torsion::core
