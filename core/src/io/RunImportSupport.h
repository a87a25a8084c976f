#pragma once
// Private to the import (RunImport.cpp: importRun, loadRunFile; SuggestProfile.cpp:
// suggestProfile): the run metadata keys with a physical unit, and lower case.

#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <cctype>
#include <numbers>
#include <string>
#include <string_view>

namespace torsion::core::importdetail {

inline constexpr double kRadPerSecondPerRpm = 2.0 * std::numbers::pi / 60.0;

inline std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

/// Run metadata keys with a physical unit: their dimension and the factor from SI to the key's
/// own unit (speed_rpm is in r/min, everything else SI).
struct KeyUnit
{
    const char *key;
    Dimension dimension;
    double fromSI;
};
inline constexpr KeyUnit kKeyUnits[] = {
    {"kinematic_viscosity_m2_s", Dimension::KinematicViscosity, 1.0},
    {"density_kg_m3", Dimension::Density, 1.0},
    {"ring_inertia_kg_m2", Dimension::Inertia, 1.0},
    {"temperature_K", Dimension::Temperature, 1.0},
    {"speed_rpm", Dimension::AngularSpeed, 1.0 / kRadPerSecondPerRpm},
};

[[nodiscard]] inline const KeyUnit *keyUnit(std::string_view key)
{
    for (const KeyUnit &k : kKeyUnits)
        if (key == k.key)
            return &k;
    return nullptr;
}

} // namespace torsion::core::importdetail
