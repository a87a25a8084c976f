#pragma once
// What a measurement file holds, before any mapping: the channel catalogue a reader lists from the
// file's headers, and the raw channel data it reads. Values are in the file's own units (after the
// file's own scaling, e.g. TDMS DAQmx scalers or a UFF record's values); the import profile
// (ImportProfile.h) says what they mean and converts them to SI.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace torsion::core {

/// A reader's guess of what a channel holds, from its name and unit (import suggestions start
/// from it; nothing is computed from a guess without a profile saying so).
enum class QuantityGuess {
    Unknown,
    Time,                ///< a time (abscissa) channel: s, ms, us, or absolute date-time
    AngularDisplacement, ///< rad, mrad, deg, rev
    AngularSpeed,        ///< rad/s, rpm, Hz (rev/s)
    PulseEdgeTimes,      ///< time stamps of stripe edges
    PulseCounterTicks,   ///< edge time stamps or periods in counter-clock ticks
    TachoSquareWave,     ///< an analogue once-per-revolution (or N-per-rev) square wave, volts
};

/// Stable text of a guess ("angular_displacement", ...), as used in `inspect --json`.
[[nodiscard]] const char *quantityGuessName(QuantityGuess guess) noexcept;

/// The guess a unit alone allows (Units.h): an angle unit -> AngularDisplacement, a speed unit ->
/// AngularSpeed, counter ticks -> PulseCounterTicks, anything else (time, volts, unknown) ->
/// Unknown: a time or voltage channel needs its name or layout to say more, which the reader knows.
[[nodiscard]] QuantityGuess guessFromUnit(const std::string &unit);

/// The sample interval [s] a file states as an interval (`isRate` false) or as a sample rate
/// [Hz] (both already in SI): nullopt unless the interval is positive and finite (a positive
/// rate below 1 / DBL_MAX, a subnormal one for instance, has no finite interval). The readers
/// that take SourceChannel::dt_s from a dt or rate field (MAT, delimited, HDF5, TDMS) call it.
[[nodiscard]] std::optional<double> sampleIntervalFrom(double value, bool isRate);

/// One key/value pair of file or channel metadata (TDMS property, HDF5 attribute, UFF id line,
/// CSV preamble line, MAT char field), value as text; numbers in shortest round-trip form.
struct SourceProperty
{
    std::string key;
    std::string value;

    bool operator==(const SourceProperty &) const = default;
};

/// One channel as listed from the file's headers (no bulk data read).
struct SourceChannel
{
    /// Unique key of the channel in its file, used by profiles and read(): the channel name when
    /// that is unique in the file, otherwise "group/name" (TDMS group, HDF5 path, MAT struct,
    /// UFF record number). Readers document their id rule.
    std::string id;
    std::string group; ///< TDMS group, HDF5 parent path, MAT struct, "record 3"; may be empty
    std::string name;  ///< channel name as written in the file
    std::string unit;  ///< unit text as written (trimmed of brackets), empty when the file has none
    std::int64_t samples = 0; ///< number of values
    /// Even sample interval [s] when the file gives one (wf_increment, UFF abscissa increment,
    /// WAV sample rate); nullopt when the channel is sampled against a time channel or explicit
    /// abscissa values (then `timeChannel` names it, or the channel carries its own x values).
    std::optional<double> dt_s;
    double start_s = 0.0;        ///< time of the first sample [s] when dt_s is set
    std::string timeChannel;     ///< id of the time channel this one is sampled against, if any
    bool hasOwnAbscissa = false; ///< explicit x values per sample (UFF58 uneven abscissa)
    QuantityGuess guess = QuantityGuess::Unknown;
    std::vector<SourceProperty> properties; ///< channel-level metadata, file order
};

/// Everything a reader lists about a file from its headers.
struct ChannelCatalogue
{
    std::string reader; ///< registry name of the reader that listed it ("tdms", "delimited", ...)
    std::string file;   ///< path as given
    std::vector<SourceChannel> channels;
    std::vector<SourceProperty> metadata; ///< file-level metadata, file order
    std::vector<std::string> warnings;    ///< e.g. "segment 12 truncated: 3 of 5 chunks intact"

    /// The channel with this id, else the unique channel with this name; nullptr when neither.
    [[nodiscard]] const SourceChannel *find(const std::string &idOrName) const;
    /// Value of a file-level metadata key (exact match), nullopt when absent.
    [[nodiscard]] std::optional<std::string> property(const std::string &key) const;
};

/// The data of one channel, read from the file.
struct ChannelData
{
    std::string id;             ///< as in SourceChannel::id
    std::vector<double> values; ///< in the file's unit (SourceChannel::unit)
    /// Explicit abscissa per value [file's abscissa unit, converted to s by the reader where the
    /// file states the unit] when the channel has its own (UFF58 uneven); empty otherwise.
    std::vector<double> abscissa_s;
    std::optional<double> dt_s; ///< as in SourceChannel
    double start_s = 0.0;
};

} // namespace torsion::core
