#pragma once
// The JSON forms of the run analysis' results: one writer per result type, used by the CLI and by
// every other JSON output of them (campaign, exports), so a key is spelled once. JSON keys keep the
// file formats' spelling (snake_case, `_hz`). A number that is not finite (an unknown standard
// error, k of an exactly locked ring) is written as null. Thread-safe (pure functions).

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/io/JsonText.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <string>
#include <vector>

namespace torsion::core {

/// A number, or null when it is NaN or infinite.
[[nodiscard]] QJsonValue jsonNumber(double value);

/// Numbers as a JSON array, each through jsonNumber (null where not finite).
[[nodiscard]] QJsonArray jsonNumbers(const std::vector<double> &values);

/// Strings as a JSON array (warnings).
[[nodiscard]] QJsonArray jsonStrings(const std::vector<std::string> &strings);

/// "metadata", "override" or "catalogue".
[[nodiscard]] const char *ringInertiaSourceName(RingInertiaSource source);

/// The one JSON form of the k/c result: order, speed_rpm, frequency_hz, casing_amplitude_rad,
/// ring_amplitude_rad, amplitude_ratio, phase_lag_rad, stiffness_Nm_per_rad, damping_Nms_per_rad,
/// stiffness_uncertainty_Nm_per_rad, damping_uncertainty_Nms_per_rad, ill_conditioned,
/// conditioning_note, tape_limited.
[[nodiscard]] QJsonObject damperPointToJson(const DamperPoint &point);

/// The inverse of damperPointToJson: order, speed_rpm and frequency_hz are required, every other
/// number may be null or missing (NaN). Throws
/// InputError with `file` and the field `pointer` + "/<key>" for a missing or malformed value.
[[nodiscard]] DamperPoint damperPointFromJson(const QJsonObject &object, const std::string &pointer,
                                              const std::string &file);

/// damperPointToJson() of each point, in order.
[[nodiscard]] QJsonArray damperPointsToJson(const std::vector<DamperPoint> &points);

/// Per identified order: {order, points: [damperPointToJson per block]}.
[[nodiscard]] QJsonArray identifiedTracksToJson(const std::vector<IdentifiedTrack> &tracks);

/// {speed_rpm, cycles, analysed_s, channels: {<channel>: [{order, frequency_hz, amplitude_rad,
/// phase_rad, amplitude_stderr_rad, phase_stderr_rad}]}, warnings}.
[[nodiscard]] QJsonObject harmonicsToJson(const RunHarmonics &harmonics);

/// Tracks of up to this many numbers in all are laid out one channel per thread.
inline constexpr std::size_t kJsonLaidOutInParallelUpTo_numbers = 500'000;

/// Writes {channels: {<channel>: [{order, speed_rpm: [...], amplitude_rad: [...], phase_rad:
/// [...], amplitude_stderr_rad: [...]}]}, warnings} with the members of `extra` added, as the
/// QJsonObject of these members would print (keys sorted, JsonText.h), without building the
/// arrays as JSON values first. The order maps are not written. Up to
/// kJsonLaidOutInParallelUpTo_numbers, the channels after the first are laid out in memory on
/// threads of their own (the same text); more are written as they are laid out.
void writeTracksJson(JsonTextWriter &out, const RunTracks &tracks, QJsonObject extra = {});

} // namespace torsion::core
