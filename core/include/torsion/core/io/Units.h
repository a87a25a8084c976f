#pragma once
// The one unit table of TorsionBench: unit text as acquisition systems write it -> SI.
// An unknown unit is an error, never a guess.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// What a unit measures; each has one SI unit (in brackets).
enum class Dimension {
    Angle,              ///< [rad]
    AngularSpeed,       ///< [rad/s]
    Time,               ///< [s]
    Frequency,          ///< [Hz]
    Temperature,        ///< [K]
    KinematicViscosity, ///< [m^2/s]
    Density,            ///< [kg/m^3]
    Inertia,            ///< [kg m^2]
    Voltage,            ///< [V]
    Ticks,              ///< counter ticks [1]; seconds through the counter clock
    Dimensionless,      ///< [1]
};

/// Stable lower-case name ("angle", "angular_speed", ...).
[[nodiscard]] const char *dimensionName(Dimension d) noexcept;
/// SI unit text of a dimension ("rad", "rad/s", "s", ...).
[[nodiscard]] const char *siUnitText(Dimension d) noexcept;

/// A unit: value_SI = value * factor + offset.
struct UnitInfo
{
    std::string canonical; ///< canonical spelling ("deg", "rpm", "us", "degC")
    Dimension dimension = Dimension::Dimensionless;
    double factor = 1.0;
    double offset = 0.0;
};

/// Looks a unit text up, forgiving what exports write: surrounding brackets "[deg]" "(rpm)",
/// blanks, case where unambiguous ("RPM", "Deg"), spellings (deg, °, degree(s); rpm, r/min,
/// 1/min, U/min, rev/min; us, µs, μs; m2/s, cSt, mm2/s; degC, °C, C). "Hz" is a Frequency;
/// findUnit("Hz", AngularSpeed) gives rev/s (2 pi rad/s). nullopt when unknown or when it is not
/// of `expected` (if given).
[[nodiscard]] std::optional<UnitInfo> findUnit(std::string_view text,
                                               std::optional<Dimension> expected = std::nullopt);

/// Like findUnit(text, expected) but throws InputError(where, ...) saying which units of that
/// dimension are known when the unit is unknown or of another dimension. `where` describes the
/// place for the message ("profile.json (/channels/1/unit)"): pass the InputLocation fields.
[[nodiscard]] UnitInfo requireUnit(std::string_view text, Dimension expected,
                                   const std::string &file, const std::string &field);

/// Canonical spellings known for a dimension (for messages and GUI pickers), in table order.
[[nodiscard]] std::vector<std::string> knownUnits(Dimension d);

/// The unit text of a channel name or header cell: "TV casing [deg]" -> "deg", "Speed (rpm)" ->
/// "rpm", "casing_rad" -> "" (run CSV suffixes are not parsed here). Empty when none.
[[nodiscard]] std::string unitFromLabel(std::string_view label);
/// The label without its bracketed unit, trimmed: "TV casing [deg]" -> "TV casing".
[[nodiscard]] std::string labelWithoutUnit(std::string_view label);

} // namespace torsion::core
