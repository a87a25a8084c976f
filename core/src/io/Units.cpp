#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <numbers>

namespace torsion::core {

namespace {

constexpr double kPi = std::numbers::pi;

struct UnitRow
{
    const char *spelling;  ///< compared after normalise()
    const char *canonical; ///< first spelling of the unit
    Dimension dimension;
    double factor;
    double offset;
    bool caseSensitive; ///< "ms" vs "Ms", "mrad": kept exact; most units are case-insensitive
};

// The one table. Factors: value_SI = value * factor + offset.
constexpr std::array kUnits{
    // angle [rad]
    UnitRow{"rad", "rad", Dimension::Angle, 1.0, 0.0, false},
    UnitRow{"radian", "rad", Dimension::Angle, 1.0, 0.0, false},
    UnitRow{"radians", "rad", Dimension::Angle, 1.0, 0.0, false},
    UnitRow{"mrad", "mrad", Dimension::Angle, 1e-3, 0.0, false},
    UnitRow{"urad", "urad", Dimension::Angle, 1e-6, 0.0, false},
    UnitRow{"\xC2\xB5rad", "urad", Dimension::Angle, 1e-6, 0.0, false},
    UnitRow{"deg", "deg", Dimension::Angle, kPi / 180.0, 0.0, false},
    UnitRow{"degree", "deg", Dimension::Angle, kPi / 180.0, 0.0, false},
    UnitRow{"degrees", "deg", Dimension::Angle, kPi / 180.0, 0.0, false},
    UnitRow{"\xC2\xB0", "deg", Dimension::Angle, kPi / 180.0, 0.0, false},
    UnitRow{"rev", "rev", Dimension::Angle, 2.0 * kPi, 0.0, false},
    UnitRow{"revolution", "rev", Dimension::Angle, 2.0 * kPi, 0.0, false},
    UnitRow{"revolutions", "rev", Dimension::Angle, 2.0 * kPi, 0.0, false},
    // angular speed [rad/s]
    UnitRow{"rad/s", "rad/s", Dimension::AngularSpeed, 1.0, 0.0, false},
    UnitRow{"rad_s", "rad/s", Dimension::AngularSpeed, 1.0, 0.0, false},
    UnitRow{"rad s-1", "rad/s", Dimension::AngularSpeed, 1.0, 0.0, false},
    UnitRow{"rpm", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"r/min", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"rev/min", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"1/min", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"u/min", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"min-1", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"min^-1", "rpm", Dimension::AngularSpeed, 2.0 * kPi / 60.0, 0.0, false},
    UnitRow{"deg/s", "deg/s", Dimension::AngularSpeed, kPi / 180.0, 0.0, false},
    UnitRow{"rev/s", "rev/s", Dimension::AngularSpeed, 2.0 * kPi, 0.0, false},
    UnitRow{"rps", "rev/s", Dimension::AngularSpeed, 2.0 * kPi, 0.0, false},
    // time [s]
    UnitRow{"s", "s", Dimension::Time, 1.0, 0.0, false},
    UnitRow{"sec", "s", Dimension::Time, 1.0, 0.0, false},
    UnitRow{"second", "s", Dimension::Time, 1.0, 0.0, false},
    UnitRow{"seconds", "s", Dimension::Time, 1.0, 0.0, false},
    UnitRow{"ms", "ms", Dimension::Time, 1e-3, 0.0, true},
    UnitRow{"msec", "ms", Dimension::Time, 1e-3, 0.0, false},
    UnitRow{"us", "us", Dimension::Time, 1e-6, 0.0, false},
    UnitRow{"\xC2\xB5s", "us", Dimension::Time, 1e-6, 0.0, false}, // micro sign
    UnitRow{"\xCE\xBCs", "us", Dimension::Time, 1e-6, 0.0, false}, // Greek mu
    UnitRow{"ns", "ns", Dimension::Time, 1e-9, 0.0, false},
    UnitRow{"min", "min", Dimension::Time, 60.0, 0.0, true},
    // frequency [Hz]
    UnitRow{"Hz", "Hz", Dimension::Frequency, 1.0, 0.0, false},
    UnitRow{"1/s", "Hz", Dimension::Frequency, 1.0, 0.0, false},
    UnitRow{"kHz", "kHz", Dimension::Frequency, 1e3, 0.0, false},
    UnitRow{"MHz", "MHz", Dimension::Frequency, 1e6, 0.0, true},
    // temperature [K]
    UnitRow{"K", "K", Dimension::Temperature, 1.0, 0.0, false},
    UnitRow{"kelvin", "K", Dimension::Temperature, 1.0, 0.0, false},
    UnitRow{"degC", "degC", Dimension::Temperature, 1.0, 273.15, false},
    UnitRow{"\xC2\xB0"
            "C",
            "degC", Dimension::Temperature, 1.0, 273.15, false},
    UnitRow{"C", "degC", Dimension::Temperature, 1.0, 273.15, true},
    UnitRow{"celsius", "degC", Dimension::Temperature, 1.0, 273.15, false},
    // kinematic viscosity [m^2/s]
    UnitRow{"m2/s", "m2/s", Dimension::KinematicViscosity, 1.0, 0.0, false},
    UnitRow{"m^2/s", "m2/s", Dimension::KinematicViscosity, 1.0, 0.0, false},
    UnitRow{"mm2/s", "mm2/s", Dimension::KinematicViscosity, 1e-6, 0.0, false},
    UnitRow{"mm^2/s", "mm2/s", Dimension::KinematicViscosity, 1e-6, 0.0, false},
    UnitRow{"cSt", "cSt", Dimension::KinematicViscosity, 1e-6, 0.0, false},
    UnitRow{"St", "St", Dimension::KinematicViscosity, 1e-4, 0.0, true},
    // density [kg/m^3]
    UnitRow{"kg/m3", "kg/m3", Dimension::Density, 1.0, 0.0, false},
    UnitRow{"kg/m^3", "kg/m3", Dimension::Density, 1.0, 0.0, false},
    UnitRow{"g/cm3", "g/cm3", Dimension::Density, 1e3, 0.0, false},
    UnitRow{"g/cm^3", "g/cm3", Dimension::Density, 1e3, 0.0, false},
    // inertia [kg m^2]
    UnitRow{"kg m2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    UnitRow{"kg*m2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    UnitRow{"kg m^2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    UnitRow{"kg*m^2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    UnitRow{"kgm2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    UnitRow{"kg_m2", "kg m2", Dimension::Inertia, 1.0, 0.0, false},
    // voltage [V]
    UnitRow{"V", "V", Dimension::Voltage, 1.0, 0.0, false},
    UnitRow{"volt", "V", Dimension::Voltage, 1.0, 0.0, false},
    UnitRow{"volts", "V", Dimension::Voltage, 1.0, 0.0, false},
    UnitRow{"mV", "mV", Dimension::Voltage, 1e-3, 0.0, true},
    // counter ticks [1]
    UnitRow{"ticks", "ticks", Dimension::Ticks, 1.0, 0.0, false},
    UnitRow{"tick", "ticks", Dimension::Ticks, 1.0, 0.0, false},
    UnitRow{"counts", "ticks", Dimension::Ticks, 1.0, 0.0, false},
    UnitRow{"count", "ticks", Dimension::Ticks, 1.0, 0.0, false},
    // dimensionless
    UnitRow{"1", "1", Dimension::Dimensionless, 1.0, 0.0, false},
    UnitRow{"-", "1", Dimension::Dimensionless, 1.0, 0.0, false},
};

std::string_view trimBlanks(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

/// Strips one pair of surrounding brackets and blanks: "[deg]" "(rpm)" "{s}" " deg ".
std::string_view stripBrackets(std::string_view s)
{
    s = trimBlanks(s);
    if (s.size() >= 2 &&
        ((s.front() == '[' && s.back() == ']') || (s.front() == '(' && s.back() == ')') ||
         (s.front() == '{' && s.back() == '}')))
        s = trimBlanks(s.substr(1, s.size() - 2));
    return s;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b)
{
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
               return std::tolower(x) == std::tolower(y);
           });
}

} // namespace

const char *dimensionName(Dimension d) noexcept
{
    switch (d) {
    case Dimension::Angle:
        return "angle";
    case Dimension::AngularSpeed:
        return "angular_speed";
    case Dimension::Time:
        return "time";
    case Dimension::Frequency:
        return "frequency";
    case Dimension::Temperature:
        return "temperature";
    case Dimension::KinematicViscosity:
        return "kinematic_viscosity";
    case Dimension::Density:
        return "density";
    case Dimension::Inertia:
        return "inertia";
    case Dimension::Voltage:
        return "voltage";
    case Dimension::Ticks:
        return "ticks";
    case Dimension::Dimensionless:
        return "dimensionless";
    }
    return "dimensionless";
}

const char *siUnitText(Dimension d) noexcept
{
    switch (d) {
    case Dimension::Angle:
        return "rad";
    case Dimension::AngularSpeed:
        return "rad/s";
    case Dimension::Time:
        return "s";
    case Dimension::Frequency:
        return "Hz";
    case Dimension::Temperature:
        return "K";
    case Dimension::KinematicViscosity:
        return "m2/s";
    case Dimension::Density:
        return "kg/m3";
    case Dimension::Inertia:
        return "kg m2";
    case Dimension::Voltage:
        return "V";
    case Dimension::Ticks:
        return "ticks";
    case Dimension::Dimensionless:
        return "1";
    }
    return "1";
}

std::optional<UnitInfo> findUnit(std::string_view text, std::optional<Dimension> expected)
{
    const std::string_view s = stripBrackets(text);
    if (s.empty())
        return std::nullopt;
    // Hz stands for rev/s where a speed is expected (a tacho frequency, "speed [Hz]").
    if (expected == Dimension::AngularSpeed && equalsIgnoreCase(s, "hz"))
        return UnitInfo{"Hz", Dimension::AngularSpeed, 2.0 * kPi, 0.0};
    const auto match = [&](bool exact) -> const UnitRow * {
        for (const UnitRow &u : kUnits) {
            if (expected && u.dimension != *expected)
                continue;
            if (exact ? s == u.spelling : (!u.caseSensitive && equalsIgnoreCase(s, u.spelling)))
                return &u;
        }
        return nullptr;
    };
    const UnitRow *u = match(true);
    if (!u)
        u = match(false);
    if (!u)
        return std::nullopt;
    return UnitInfo{u->canonical, u->dimension, u->factor, u->offset};
}

std::vector<std::string> knownUnits(Dimension d)
{
    std::vector<std::string> out;
    for (const UnitRow &u : kUnits)
        if (u.dimension == d && std::find(out.begin(), out.end(), u.canonical) == out.end())
            out.emplace_back(u.canonical);
    if (d == Dimension::AngularSpeed)
        out.emplace_back("Hz");
    return out;
}

UnitInfo requireUnit(std::string_view text, Dimension expected, const std::string &file,
                     const std::string &field)
{
    if (auto u = findUnit(text, expected))
        return *u;
    std::string known;
    for (const std::string &k : knownUnits(expected))
        known += (known.empty() ? "" : ", ") + k;
    const auto other = findUnit(text);
    std::string message;
    if (stripBrackets(text).empty())
        message = std::string("no unit given; expected a unit of ") + dimensionName(expected) +
                  " (" + known + ")";
    else if (other)
        message = "unit '" + std::string(text) + "' is a unit of " +
                  dimensionName(other->dimension) + ", expected one of " + dimensionName(expected) +
                  " (" + known + ")";
    else
        message = "unknown unit '" + std::string(text) + "'; expected a unit of " +
                  dimensionName(expected) + " (" + known + ")";
    throw InputError({file, 0, 0, field}, message);
}

std::string unitFromLabel(std::string_view label)
{
    label = trimBlanks(label);
    if (label.empty())
        return {};
    const char close = label.back();
    const char open = close == ']' ? '[' : close == ')' ? '(' : close == '}' ? '{' : '\0';
    if (!open)
        return {};
    const std::size_t at = label.rfind(open);
    if (at == std::string_view::npos)
        return {};
    return std::string(trimBlanks(label.substr(at + 1, label.size() - at - 2)));
}

std::string labelWithoutUnit(std::string_view label)
{
    label = trimBlanks(label);
    if (unitFromLabel(label).empty() && !label.empty() &&
        !(label.back() == ']' || label.back() == ')' || label.back() == '}'))
        return std::string(label);
    const char close = label.empty() ? '\0' : label.back();
    const char open = close == ']' ? '[' : close == ')' ? '(' : close == '}' ? '{' : '\0';
    const std::size_t at = open ? label.rfind(open) : std::string_view::npos;
    if (at == std::string_view::npos)
        return std::string(label);
    return std::string(trimBlanks(label.substr(0, at)));
}

} // namespace torsion::core
