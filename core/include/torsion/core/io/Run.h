#pragma once
// The run model: one measurement of a damper (metadata + channels), as loaded from a run file.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// Metadata of a run: the documented keys with typed accessors plus every other key as text.
///
/// Known keys (units in the key): `ring`, `fluid`, `kinematicViscosity_m2_s`, `density_kg_m3`,
/// `ringInertia_kg_m2`, `temperature_K`, `load`, `speed_rpm` (steady runs),
/// `pulses_per_rev_casing`, `pulses_per_rev_ring` (generally `pulses_per_rev_<channel>`),
/// `notes`. Numeric keys are validated when set (finite, > 0; pulse counts integers >= 1).
/// Unknown keys are kept verbatim in file order. All keys are optional; a computation that needs
/// one calls require*() and gets an InputError naming the key and the run's file.
/// A value type; not synchronised (const use from several threads is fine).
class RunMetadata
{
public:
    struct Entry
    {
        std::string key;
        std::string value;     ///< as written (trimmed)
        std::int64_t line = 0; ///< 1-based line in the source file, 0 = not from a file
    };

    /// Source file of the run (used in error messages); empty for runs built in memory.
    [[nodiscard]] const std::string &sourceFile() const noexcept { return m_sourceFile; }
    void setSourceFile(std::string file) { m_sourceFile = std::move(file); }

    /// Sets (or replaces) a key from text. Known numeric keys are checked; on a bad value an
    /// InputError at `line` of sourceFile() with field = key says what was expected.
    void set(std::string_view key, std::string_view value, std::int64_t line = 0);
    /// Sets a numeric key from a number (written with the shortest round-trip representation).
    void setNumber(std::string_view key, double value);
    /// Removes a key; no-op when absent.
    void remove(std::string_view key);

    /// Raw text of any key, nullopt when absent.
    [[nodiscard]] std::optional<std::string> text(std::string_view key) const;
    /// Any key parsed as a finite number ('.' decimal, locale-independent); nullopt when absent,
    /// InputError when present but not a number.
    [[nodiscard]] std::optional<double> number(std::string_view key) const;
    [[nodiscard]] bool contains(std::string_view key) const { return find(key) != nullptr; }
    /// All entries in insertion (file) order.
    [[nodiscard]] const std::vector<Entry> &entries() const noexcept { return m_entries; }

    // Typed accessors of the documented keys (nullopt when absent).
    [[nodiscard]] std::optional<std::string> ring() const { return text("ring"); }
    [[nodiscard]] std::optional<std::string> fluid() const { return text("fluid"); }
    [[nodiscard]] std::optional<std::string> load() const { return text("load"); }
    [[nodiscard]] std::optional<std::string> notes() const { return text("notes"); }
    [[nodiscard]] std::optional<double> kinematicViscosity_m2_s() const;
    [[nodiscard]] std::optional<double> density_kg_m3() const;
    [[nodiscard]] std::optional<double> ringInertia_kg_m2() const;
    [[nodiscard]] std::optional<double> temperature_K() const;
    [[nodiscard]] std::optional<double> speed_rpm() const;
    /// Stripes (pulses) per revolution of `channel` from `pulses_per_rev_<channel>`; the channel
    /// `tacho` defaults to 1 when the key is absent.
    [[nodiscard]] std::optional<int> pulsesPerRev(std::string_view channel) const;

    /// The number under `key` or InputError "missing metadata key '<key>' (needed for
    /// <purpose>)" located at sourceFile() with field = key.
    [[nodiscard]] double requireNumber(std::string_view key, std::string_view purpose) const;
    /// pulsesPerRev(channel) or the same kind of InputError naming `pulses_per_rev_<channel>`.
    [[nodiscard]] int requirePulsesPerRev(std::string_view channel, std::string_view purpose) const;

    /// True for the keys whose value must be a number (validated by set()).
    [[nodiscard]] static bool isNumericKey(std::string_view key);

private:
    [[nodiscard]] const Entry *find(std::string_view key) const;

    std::string m_sourceFile;
    std::vector<Entry> m_entries;
};

/// What a sampled channel column holds (column suffix in run files).
enum class SampledQuantity {
    Displacement_rad, ///< `_rad`: torsional angular displacement [rad]
    Speed_rad_s,      ///< `_rad_s`: angular speed [rad/s]
    Speed_rpm,        ///< `_rpm`: angular speed [r/min]
};

/// Column suffix without the underscore: "rad", "rad_s", "rpm".
[[nodiscard]] std::string_view unitSuffix(SampledQuantity quantity) noexcept;

/// A channel sampled on the run's shared time base (Run::time_s).
struct SampledChannel
{
    std::string name; ///< "casing", "ring", "tacho", ...
    SampledQuantity quantity = SampledQuantity::Displacement_rad;
    std::vector<double> values; ///< one value per Run::time_s sample, unit per `quantity`
};

/// A pulse channel: the time stamps of the detected stripe edges, strictly increasing [s].
struct PulseChannel
{
    std::string name;
    std::vector<double> edges_s;
};

/// A run = metadata + channels. Sampled channels share one strictly increasing time base;
/// pulse channels carry their own edge times. A channel name appears at most once over both
/// kinds. Conventional names: `casing`, `ring`, optional `tacho` (one pulse per revolution).
/// A value type; const use from several threads is safe.
struct Run
{
    RunMetadata metadata;
    std::vector<double> time_s; ///< shared time base of `sampled` [s]; empty when none
    std::vector<SampledChannel> sampled;
    std::vector<PulseChannel> pulses;

    [[nodiscard]] const SampledChannel *sampledChannel(std::string_view name) const;
    [[nodiscard]] const PulseChannel *pulseChannel(std::string_view name) const;
    [[nodiscard]] bool hasChannel(std::string_view name) const
    {
        return sampledChannel(name) || pulseChannel(name);
    }
    /// Names of all channels, sampled first, in file order.
    [[nodiscard]] std::vector<std::string> channelNames() const;
    /// sourceFile() of the metadata (for messages).
    [[nodiscard]] const std::string &sourceFile() const noexcept { return metadata.sourceFile(); }

    /// Checks the invariants above (equal lengths, monotonic time/edges, finite values, unique
    /// names, at least one channel) and throws InputError at sourceFile() naming the channel.
    /// Importers call it; call it yourself on runs built in memory.
    void validate() const;
};

/// Where a ring inertia used in identification came from.
enum class RingInertiaSource { Metadata, Override, Catalogue };

/// A resolved ring inertia and its origin.
struct ResolvedRingInertia
{
    double inertia_kg_m2 = 0.0;
    RingInertiaSource source = RingInertiaSource::Metadata;
};

} // namespace torsion::core
