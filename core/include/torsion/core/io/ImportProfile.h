#pragma once
// Import profiles: how the channels of a foreign measurement file become a TorsionBench run.
//
// A profile (JSON, "format": "torsionbench-import", "version": 1; every key is described in the
// README, section "Import profiles") says which source channel plays which role (casing, ring,
// optional speed reference, optional once-per-revolution tacho), what quantity and unit each
// holds (scale and offset first: value = raw * scale + offset, then the unit to SI), the pulses
// per revolution, the time base, and the run metadata as literals or taken from file fields.
// Units come from the one table in Units.h; an unknown unit is an error.

#include <torsion/core/io/Run.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/SourceChannels.h>
#include <torsion/core/io/Units.h>

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace torsion::core {

/// The role of a mapped channel; also the channel's name in the imported run.
enum class ChannelRole { Casing, Ring, Speed, Tacho };
/// "casing", "ring", "speed", "tacho".
[[nodiscard]] const char *channelRoleName(ChannelRole role) noexcept;
[[nodiscard]] std::optional<ChannelRole> channelRoleFromName(std::string_view name) noexcept;

/// What a source channel holds.
enum class SourceQuantity {
    AngularDisplacement, ///< sampled angle (rad, mrad, deg, rev)
    AngularSpeed,        ///< sampled speed (rad/s, rpm, Hz = rev/s)
    PulseEdgeTimes,      ///< one value per stripe edge: its time (s, ms, us)
    PulseCounterTicks,   ///< one value per stripe edge in ticks of a counter clock (Hz)
    TachoSquareWave,     ///< a sampled square wave (V); edges found by thresholding
};
/// "angular_displacement", "angular_speed", "pulse_edge_times", "pulse_counter_ticks",
/// "tacho_square_wave".
[[nodiscard]] const char *sourceQuantityName(SourceQuantity q) noexcept;
[[nodiscard]] std::optional<SourceQuantity> sourceQuantityFromName(std::string_view name) noexcept;
/// The dimension of the unit a source quantity is given in: angle, angular speed, time, counter
/// ticks, or voltage (tacho square wave).
[[nodiscard]] Dimension sourceQuantityDimension(SourceQuantity q) noexcept;

/// Counter values: edge time stamps (cumulative ticks) or periods between edges (ticks).
enum class CounterMode { Timestamps, Periods };

/// One mapped channel.
struct ChannelMapping
{
    ChannelRole role = ChannelRole::Casing;
    std::string source; ///< SourceChannel id (or unique name) in the file
    SourceQuantity quantity = SourceQuantity::AngularDisplacement;
    std::string unit; ///< unit of (raw * scale + offset); must fit the quantity
    double scale = 1.0;
    double offset = 0.0;
    std::optional<int> pulsesPerRev;       ///< pulse quantities: stripes (pulses) per revolution
    std::optional<double> counterClock_Hz; ///< PulseCounterTicks: the counter's time base [Hz]
    CounterMode counterMode = CounterMode::Timestamps;
    /// TachoSquareWave: threshold in `unit` after scale/offset; nullopt = halfway between the
    /// channel's 5th and 95th percentile.
    std::optional<double> threshold;

    bool operator==(const ChannelMapping &) const = default;
};

/// Where the time of sampled channels comes from.
struct TimeBase
{
    enum class Kind {
        File,     ///< the file's own (dt and start per channel, or the channel's time channel)
        Channel,  ///< a named time channel of the file
        Explicit, ///< start_s + dt_s given here (e.g. an audio file whose rate is wrong)
    };
    Kind kind = Kind::File;
    std::string channel;    ///< Kind::Channel: source id of the time channel
    std::string unit = "s"; ///< Kind::Channel: its unit (s, ms, us)
    double start_s = 0.0;   ///< Kind::Explicit
    double dt_s = 0.0;      ///< Kind::Explicit, > 0

    bool operator==(const TimeBase &) const = default;
};

/// One run metadata key: a literal, or a field of the file (file-level, or of a channel).
struct MetadataSource
{
    std::string key;                    ///< run metadata key ("ring", "temperature_K", ...)
    std::optional<std::string> literal; ///< the value as text
    std::string field;                  ///< file metadata key to take the value from
    std::string channel;                ///< with `field`: take it from this channel's properties
    /// Unit of the value (a literal number or the field's), converted to the key's SI unit
    /// (temperature_K from degC, kinematicViscosity_m2_s from cSt, ...); empty = already SI.
    std::string unit;

    bool operator==(const MetadataSource &) const = default;
};

struct ImportProfile
{
    std::string sourceFile; ///< profile file for messages (empty: built in memory / inline)
    std::string name;       ///< free text, shown in the GUI
    std::string reader;     ///< registry name of the reader; empty = detect from the file
    ReaderOptions readerOptions;
    std::vector<ChannelMapping> channels; ///< at most one per role
    TimeBase timeBase;
    std::vector<MetadataSource> metadata;

    [[nodiscard]] const ChannelMapping *mapping(ChannelRole role) const;

    bool operator==(const ImportProfile &) const = default;
};

/// Parses a profile. InputError with the file and JSON pointer ("/channels/ring/unit") for every
/// problem: not JSON, wrong "format", a later "version", unknown role/quantity/unit, a unit that
/// does not fit the quantity, missing pulses_per_rev or counter_clock_Hz, unknown keys.
[[nodiscard]] ImportProfile parseImportProfile(const QByteArray &json,
                                               const std::string &fileForErrors);
[[nodiscard]] ImportProfile loadImportProfile(const QString &path);
/// The profile as a JSON object (what formatImportProfile writes; campaigns store it inline).
[[nodiscard]] QJsonObject importProfileToJson(const ImportProfile &profile);
/// Parses a profile already parsed as JSON; `pointerPrefix` is prepended to JSON pointers in
/// errors ("/runs/3/profile" when inline in a campaign).
[[nodiscard]] ImportProfile importProfileFromJson(const QJsonObject &object,
                                                  const std::string &fileForErrors,
                                                  const std::string &pointerPrefix = {});
/// Canonical JSON text of a profile (parseImportProfile(formatImportProfile(p)) equals p but for
/// sourceFile).
[[nodiscard]] QByteArray formatImportProfile(const ImportProfile &profile);
/// Writes formatImportProfile atomically. InputError naming the path on failure.
void saveImportProfile(const ImportProfile &profile, const QString &path);

/// A profile proposed from channel names, units and properties.
struct SuggestedProfile
{
    ImportProfile profile;
    bool complete = false;          ///< casing and ring are mapped with known units
    std::vector<std::string> notes; ///< why each role was chosen, and what is missing
};

/// Proposes a profile: roles from names (case-insensitive `casing`/`damper`/`hub` -> casing,
/// `ring`/`inertia` -> ring, `speed`/`rpm`/`drehzahl` -> speed, `tacho`/`trigger`/`1pr` -> tacho),
/// quantities and units from the unit text ([deg], (rpm), a units row ...), the time base from a
/// time channel or the file's intervals. For a file whose headers name a casing and a ring angle
/// and a speed channel in rpm, the result is complete and imports as it is.
[[nodiscard]] SuggestedProfile suggestProfile(const ChannelCatalogue &catalogue);

/// A run imported from a foreign file.
struct ImportedRun
{
    Run run;
    std::string reader;                ///< registry name of the reader used
    std::vector<std::string> warnings; ///< reader warnings and plausibility checks
};

/// Reads the mapped channels of `path` with the profile's reader (or the detected one), converts
/// them to SI and builds a validated Run: displacement -> `<role>` sampled in rad, speed -> in
/// rad/s, pulses -> `<role>` edge times [s] with `pulses_per_rev_<role>`, the tacho square wave
/// thresholded to rising-edge times (linear interpolation). Mapped sampled channels must share
/// one time base (the speed reference is interpolated onto it, with a warning, when it does not).
/// A steady run of displacement channels without `speed_rpm` gets it from the speed channel's
/// mean. Plausibility warnings: an angle that never changes, a negative or zero speed, edges
/// not increasing. InputError naming the file, the profile field and what was expected.
[[nodiscard]] ImportedRun importRun(const QString &path, const ImportProfile &profile);
/// The same with a given reader (the profile's `reader` is not consulted).
[[nodiscard]] ImportedRun importRun(const QString &path, const ImportProfile &profile,
                                    const RunReader &reader);

/// Loads any run file: a native one (run CSV v1, TorsionBench MAT) directly, any other through
/// `profile`, or, when none is given, through suggestProfile() when the suggestion is complete
/// (a warning says so) and an InputError listing what the suggestion lacks otherwise.
[[nodiscard]] ImportedRun loadRunFile(const QString &path, const ImportProfile *profile = nullptr);

} // namespace torsion::core
