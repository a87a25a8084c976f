#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

namespace torsion::core {

namespace {

[[noreturn]] void fail(const std::string &file, const std::string &field, const std::string &msg)
{
    throw InputError(InputLocation{file, 0, 0, field}, msg);
}

std::string numberText(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

void requirePositive(double v, const std::string &file, const std::string &field, const char *what)
{
    if (!std::isfinite(v) || v <= 0.0)
        fail(file, field, std::string("expected ") + what + " > 0, found " + numberText(v));
}

void requireNonNegative(double v, const std::string &file, const std::string &field,
                        const char *what)
{
    if (!std::isfinite(v) || v < 0.0)
        fail(file, field, std::string("expected ") + what + " >= 0, found " + numberText(v));
}

} // namespace

double DamperModel::wettedArea_m2() const
{
    if (ringOuterRadius_m <= 0.0 || ringWidth_m <= 0.0)
        return 0.0;
    const double ro = ringOuterRadius_m, ri = std::max(ringInnerRadius_m, 0.0);
    return 2.0 * std::numbers::pi * (ro * ro - ri * ri) +
           2.0 * std::numbers::pi * ringWidth_m * (ro + ri);
}

double EngineData::pistonArea_m2() const
{
    return 0.25 * std::numbers::pi * bore_m * bore_m;
}

double EngineData::imepAt(double speed_rpm) const
{
    if (imepCurve.empty())
        return imep_Pa;
    if (speed_rpm <= imepCurve.front().first)
        return imepCurve.front().second;
    if (speed_rpm >= imepCurve.back().first)
        return imepCurve.back().second;
    const auto hi = std::upper_bound(imepCurve.begin(), imepCurve.end(), speed_rpm,
                                     [](double v, const auto &p) { return v < p.first; });
    const auto lo = hi - 1;
    const double t = (speed_rpm - lo->first) / (hi->first - lo->first);
    return lo->second + t * (hi->second - lo->second);
}

std::vector<double> EngineData::firingAngles_rad() const
{
    const auto z = static_cast<size_t>(std::max(cylinders, 0));
    std::vector<double> out(z, 0.0);
    const double deg = std::numbers::pi / 180.0;
    if (!firingAngles_deg.empty()) {
        if (firingAngles_deg.size() != z)
            fail({}, "/engine/firing_angles_deg",
                 "expected one firing angle per cylinder (" + std::to_string(z) + "), found " +
                     std::to_string(firingAngles_deg.size()));
        for (size_t i = 0; i < z; ++i)
            out[i] = firingAngles_deg[i] * deg;
        return out;
    }
    if (firingOrder.size() != z)
        fail({}, "/engine/firing_order",
             "expected a firing order of " + std::to_string(z) + " cylinders");
    const double interval = (strokes == 2 ? 360.0 : 720.0) / static_cast<double>(z);
    for (size_t k = 0; k < z; ++k) {
        const int c = firingOrder[k];
        if (c < 1 || c > cylinders)
            fail({}, "/engine/firing_order/" + std::to_string(k),
                 "cylinder number out of range 1.." + std::to_string(cylinders));
        out[static_cast<size_t>(c - 1)] = static_cast<double>(k) * interval * deg;
    }
    return out;
}

int CrankshaftModel::stationIndex(const std::string &stationName) const
{
    for (size_t i = 0; i < stations.size(); ++i)
        if (stations[i].name == stationName)
            return static_cast<int>(i);
    return -1;
}

int CrankshaftModel::damperStation() const
{
    return damper ? stationIndex(damper->station) : -1;
}

std::vector<int> CrankshaftModel::cylinderStations() const
{
    int z = engine ? engine->cylinders : 0;
    for (const Station &s : stations)
        z = std::max(z, s.cylinder);
    std::vector<int> out(static_cast<size_t>(z), -1);
    for (size_t i = 0; i < stations.size(); ++i)
        if (stations[i].cylinder > 0)
            out[static_cast<size_t>(stations[i].cylinder - 1)] = static_cast<int>(i);
    return out;
}

double CrankshaftModel::totalInertia_kg_m2() const
{
    double sum = 0.0;
    for (const Station &s : stations)
        sum += s.inertia_kg_m2;
    return sum;
}

namespace {

// Names, inertias and cylinder numbers of the stations; returns the cylinder numbers carried.
std::set<int> validateStations(const CrankshaftModel &model, const std::string &file)
{
    if (model.stations.size() < 2)
        fail(file, "/stations",
             "expected at least 2 stations, found " + std::to_string(model.stations.size()));
    std::set<std::string> names;
    std::set<int> cylinders;
    for (size_t i = 0; i < model.stations.size(); ++i) {
        const Station &s = model.stations[i];
        const std::string p = "/stations/" + std::to_string(i);
        if (s.name.empty())
            fail(file, p + "/name", "expected a non-empty station name");
        if (!names.insert(s.name).second)
            fail(file, p + "/name", "duplicate station name '" + s.name + "'");
        requirePositive(s.inertia_kg_m2, file, p + "/inertia_kg_m2", "an inertia [kg m^2]");
        requireNonNegative(s.damping_Nms_per_rad, file, p + "/damping_Nms_per_rad",
                           "a damping [N m s/rad]");
        if (s.cylinder < 0)
            fail(file, p + "/cylinder", "expected a cylinder number >= 1");
        if (s.cylinder > 0) {
            if (model.engine && s.cylinder > model.engine->cylinders)
                fail(file, p + "/cylinder",
                     "cylinder " + std::to_string(s.cylinder) + " but the engine has " +
                         std::to_string(model.engine->cylinders) + " cylinders");
            if (!cylinders.insert(s.cylinder).second)
                fail(file, p + "/cylinder",
                     "cylinder " + std::to_string(s.cylinder) + " appears on two stations");
        }
    }
    return cylinders;
}

void validateShafts(const CrankshaftModel &model, const std::string &file)
{
    if (model.shafts.size() + 1 != model.stations.size())
        fail(file, "/shafts",
             "expected " + std::to_string(model.stations.size() - 1) +
                 " shafts (one fewer than stations), found " + std::to_string(model.shafts.size()));
    for (size_t i = 0; i < model.shafts.size(); ++i) {
        const Shaft &s = model.shafts[i];
        const std::string p = "/shafts/" + std::to_string(i);
        requirePositive(s.stiffness_Nm_per_rad, file, p + "/stiffness_Nm_per_rad",
                        "a stiffness [N m/rad]");
        requireNonNegative(s.damping_Nms_per_rad, file, p + "/damping_Nms_per_rad",
                           "a damping [N m s/rad]");
        requireNonNegative(s.lossFactor, file, p + "/loss_factor", "a loss factor");
        requireNonNegative(s.diameter_m, file, p + "/diameter_m", "a diameter [m]");
    }
}

void validateDamper(const CrankshaftModel &model, const std::string &file)
{
    const DamperModel &d = *model.damper;
    if (model.stationIndex(d.station) < 0)
        fail(file, "/damper/station", "unknown station '" + d.station + "'");
    requirePositive(d.ringInertia_kg_m2, file, "/damper/ring_inertia_kg_m2",
                    "a ring inertia [kg m^2]");
    if (!d.law) {
        requireNonNegative(d.constant.stiffness_Nm_per_rad, file, "/damper/stiffness_Nm_per_rad",
                           "a stiffness [N m/rad]");
        requireNonNegative(d.constant.damping_Nms_per_rad, file, "/damper/damping_Nms_per_rad",
                           "a damping [N m s/rad]");
    }
    requireNonNegative(d.ringOuterRadius_m, file, "/damper/ring_outer_radius_m", "a radius [m]");
    requireNonNegative(d.ringInnerRadius_m, file, "/damper/ring_inner_radius_m", "a radius [m]");
    requireNonNegative(d.ringWidth_m, file, "/damper/ring_width_m", "a width [m]");
    if (d.ringOuterRadius_m > 0.0 && d.ringInnerRadius_m >= d.ringOuterRadius_m)
        fail(file, "/damper/ring_inner_radius_m",
             "expected an inner radius below the outer radius");
}

// Cylinder count, strokes and crank-train geometry.
void validateEngineGeometry(const EngineData &e, const std::string &file)
{
    if (e.cylinders < 1 || e.cylinders > 24)
        fail(file, "/engine/cylinders",
             "expected 1..24 cylinders, found " + std::to_string(e.cylinders));
    if (e.strokes != 2 && e.strokes != 4)
        fail(file, "/engine/strokes", "expected 2 or 4, found " + std::to_string(e.strokes));
    requirePositive(e.bore_m, file, "/engine/bore_m", "a bore [m]");
    requirePositive(e.stroke_m, file, "/engine/stroke_m", "a stroke [m]");
    requirePositive(e.conrodLength_m, file, "/engine/conrod_length_m", "a conrod length [m]");
    if (e.conrodLength_m <= e.crankRadius_m())
        fail(file, "/engine/conrod_length_m",
             "expected a conrod longer than the crank radius " + numberText(e.crankRadius_m()) +
                 " m");
    requireNonNegative(e.reciprocatingMass_kg, file, "/engine/reciprocating_mass_kg",
                       "a mass [kg]");
    requireNonNegative(e.crankcasePressure_Pa, file, "/engine/crankcase_pressure_Pa",
                       "a pressure [Pa]");
}

// Firing order (or explicit angles), and a station for every cylinder.
void validateFiring(const EngineData &e, const std::set<int> &cylinders, const std::string &file)
{
    if (e.firingAngles_deg.empty()) {
        if (e.firingOrder.size() != static_cast<size_t>(e.cylinders))
            fail(file, "/engine/firing_order",
                 "expected " + std::to_string(e.cylinders) + " cylinder numbers, found " +
                     std::to_string(e.firingOrder.size()));
        std::set<int> seen;
        for (size_t k = 0; k < e.firingOrder.size(); ++k) {
            const int c = e.firingOrder[k];
            const std::string p = "/engine/firing_order/" + std::to_string(k);
            if (c < 1 || c > e.cylinders)
                fail(file, p,
                     "expected a cylinder number 1.." + std::to_string(e.cylinders) + ", found " +
                         std::to_string(c));
            if (!seen.insert(c).second)
                fail(file, p, "cylinder " + std::to_string(c) + " fires twice");
        }
    } else if (e.firingAngles_deg.size() != static_cast<size_t>(e.cylinders)) {
        fail(file, "/engine/firing_angles_deg",
             "expected one angle per cylinder (" + std::to_string(e.cylinders) + ")");
    }
    for (int c = 1; c <= e.cylinders; ++c)
        if (!cylinders.count(c))
            fail(file, "/stations",
                 "no station carries cylinder " + std::to_string(c) +
                     " (set \"cylinder\" on its crank throw)");
}

// IMEP (single value or curve over speed) and the parameters of the excitation source.
void validateExcitation(const EngineData &e, const std::string &file)
{
    const bool needsImep =
        e.source == ExcitationSource::Wiebe || e.source == ExcitationSource::HarmonicTable;
    if (needsImep && e.imepCurve.empty())
        requirePositive(e.imep_Pa, file, "/engine/excitation/imep_Pa", "an IMEP [Pa]");
    for (size_t k = 0; k < e.imepCurve.size(); ++k) {
        const std::string p = "/engine/excitation/imep_curve/" + std::to_string(k);
        requirePositive(e.imepCurve[k].first, file, p + "/0", "a speed [r/min]");
        requireNonNegative(e.imepCurve[k].second, file, p + "/1", "an IMEP [Pa]");
        if (k > 0 && e.imepCurve[k].first <= e.imepCurve[k - 1].first)
            fail(file, p + "/0", "expected speeds in ascending order");
    }
    if (e.source == ExcitationSource::Wiebe) {
        const WiebeParameters &w = e.wiebe;
        const std::string p = "/engine/excitation/wiebe";
        requirePositive(e.compressionRatio - 1.0, file, "/engine/compression_ratio",
                        "a compression ratio - 1");
        requirePositive(w.duration_deg, file, p + "/duration_deg", "a duration [deg]");
        requireNonNegative(w.shapeFactor, file, p + "/shape_factor", "a shape factor");
        requirePositive(w.efficiencyFactor, file, p + "/efficiency_factor", "an efficiency factor");
        requirePositive(w.polytropicExponent - 1.0, file, p + "/polytropic_exponent",
                        "an exponent - 1");
        requirePositive(w.intakePressure_Pa, file, p + "/intake_pressure_Pa", "a pressure [Pa]");
    }
    if (e.source == ExcitationSource::PressureTrace && e.pressureTraceFile.empty())
        fail(file, "/engine/excitation/file", "expected the pressure trace file name");
}

} // namespace

void validateModel(const CrankshaftModel &model, const std::string &file)
{
    const std::set<int> cylinders = validateStations(model, file);
    validateShafts(model, file);
    if (model.damper)
        validateDamper(model, file);
    if (model.engine) {
        const EngineData &e = *model.engine;
        validateEngineGeometry(e, file);
        validateFiring(e, cylinders, file);
        validateExcitation(e, file);
    } else {
        for (size_t i = 0; i < model.stations.size(); ++i)
            if (model.stations[i].cylinder > 0)
                fail(file, "/stations/" + std::to_string(i) + "/cylinder",
                     "a cylinder number needs the \"engine\" section");
    }
}

} // namespace torsion::core
