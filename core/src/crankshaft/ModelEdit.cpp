#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/core/Error.h>

#include "crankshaft/DamperFluidLaw.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace torsion::core {

namespace {

/// Where a quantity lives: the JSON pointer of the model file and a readable owner.
struct Target
{
    std::string pointer; ///< e.g. "/stations/3/inertia_kg_m2"
    std::string owner;   ///< e.g. "station 3 ('cylinder 2')"
};

std::string numberText(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

[[noreturn]] void fail(ModelQuantity q, const Target &t, const std::string &what)
{
    throw InputError(InputLocation{{}, 0, 0, t.pointer},
                     std::string(modelQuantityName(q)) + " of " + t.owner + ": " + what);
}

/// Checks `index` for `q` and returns where the value lives (throws InputError when absent).
Target locate(const CrankshaftModel &m, ModelQuantity q, int index)
{
    const std::string i = std::to_string(index);
    switch (q) {
    case ModelQuantity::StationInertia:
    case ModelQuantity::StationDamping: {
        const char *key =
            q == ModelQuantity::StationInertia ? "/inertia_kg_m2" : "/damping_Nms_per_rad";
        Target t{"/stations/" + i + key, "station " + i};
        if (index < 0 || static_cast<size_t>(index) >= m.stations.size())
            fail(q, t,
                 "index out of range (the model has " + std::to_string(m.stations.size()) +
                     " stations)");
        t.owner += " ('" + m.stations[static_cast<size_t>(index)].name + "')";
        return t;
    }
    case ModelQuantity::ShaftStiffness:
    case ModelQuantity::ShaftDamping: {
        const char *key =
            q == ModelQuantity::ShaftStiffness ? "/stiffness_Nm_per_rad" : "/damping_Nms_per_rad";
        Target t{"/shafts/" + i + key, "shaft " + i};
        if (index < 0 || static_cast<size_t>(index) >= m.shafts.size())
            fail(q, t,
                 "index out of range (the model has " + std::to_string(m.shafts.size()) +
                     " shafts)");
        return t;
    }
    case ModelQuantity::RingInertia:
    case ModelQuantity::DamperStiffness:
    case ModelQuantity::DamperDamping: {
        const char *key = q == ModelQuantity::RingInertia       ? "/ring_inertia_kg_m2"
                          : q == ModelQuantity::DamperStiffness ? "/stiffness_Nm_per_rad"
                                                                : "/damping_Nms_per_rad";
        const Target t{std::string("/damper") + key, "damper " + i};
        if (!m.damper)
            fail(q, t, "the model has no damper");
        if (index != 0)
            fail(q, t, "index out of range (a model has one damper, index 0)");
        return t;
    }
    }
    throw InputError(InputLocation{},
                     "unknown model quantity " + std::to_string(static_cast<int>(q)));
}

bool mustBePositive(ModelQuantity q)
{
    return q == ModelQuantity::StationInertia || q == ModelQuantity::ShaftStiffness ||
           q == ModelQuantity::RingInertia;
}

DamperCoefficients damperShown(const CrankshaftModel &m)
{
    const DamperModel &d = *m.damper;
    if (!d.law)
        return d.constant;
    return d.coefficients(2.0 * std::numbers::pi * damperReferenceFrequency_Hz(m));
}

} // namespace

double damperReferenceFrequency_Hz(const CrankshaftModel &model)
{
    validateModel(model);
    const ModalResult locked = computeModes(model, RingCoupling::Locked);
    for (double f : locked.naturalFrequencies_Hz)
        if (f > 0.0)
            return f;
    // Unreachable for a valid model (two or more stations on positive springs).
    throw ComputationError("damper reference frequency: the ring-locked chain has no elastic mode");
}

std::string_view modelQuantityName(ModelQuantity quantity)
{
    switch (quantity) {
    case ModelQuantity::StationInertia:
        return "station inertia [kg m^2]";
    case ModelQuantity::StationDamping:
        return "station absolute damping [N m s/rad]";
    case ModelQuantity::ShaftStiffness:
        return "shaft stiffness [N m/rad]";
    case ModelQuantity::ShaftDamping:
        return "shaft relative damping [N m s/rad]";
    case ModelQuantity::RingInertia:
        return "damper ring inertia [kg m^2]";
    case ModelQuantity::DamperStiffness:
        return "damper stiffness k [N m/rad]";
    case ModelQuantity::DamperDamping:
        return "damper damping c [N m s/rad]";
    }
    return "unknown model quantity";
}

double modelValue(const CrankshaftModel &model, ModelQuantity quantity, int index)
{
    (void)locate(model, quantity, index);
    const auto u = static_cast<size_t>(index);
    switch (quantity) {
    case ModelQuantity::StationInertia:
        return model.stations[u].inertia_kg_m2;
    case ModelQuantity::StationDamping:
        return model.stations[u].damping_Nms_per_rad;
    case ModelQuantity::ShaftStiffness:
        return model.shafts[u].stiffness_Nm_per_rad;
    case ModelQuantity::ShaftDamping:
        return model.shafts[u].damping_Nms_per_rad;
    case ModelQuantity::RingInertia:
        return model.damper->ringInertia_kg_m2;
    case ModelQuantity::DamperStiffness:
        return damperShown(model).stiffness_Nm_per_rad;
    case ModelQuantity::DamperDamping:
        return damperShown(model).damping_Nms_per_rad;
    }
    return 0.0; // unreachable: locate() rejected the quantity
}

void setModelValue(CrankshaftModel &model, ModelQuantity quantity, int index, double value)
{
    const Target t = locate(model, quantity, index);
    if (!std::isfinite(value))
        fail(quantity, t, "expected a finite number, found " + numberText(value));
    if (mustBePositive(quantity) && value <= 0.0)
        fail(quantity, t, "expected a value > 0, found " + numberText(value));
    if (value < 0.0)
        fail(quantity, t, "expected a value >= 0, found " + numberText(value));
    const auto u = static_cast<size_t>(index);
    switch (quantity) {
    case ModelQuantity::StationInertia:
        model.stations[u].inertia_kg_m2 = value;
        return;
    case ModelQuantity::StationDamping:
        model.stations[u].damping_Nms_per_rad = value;
        return;
    case ModelQuantity::ShaftStiffness:
        model.shafts[u].stiffness_Nm_per_rad = value;
        return;
    case ModelQuantity::ShaftDamping:
        model.shafts[u].damping_Nms_per_rad = value;
        return;
    case ModelQuantity::RingInertia:
        model.damper->ringInertia_kg_m2 = value;
        return;
    case ModelQuantity::DamperStiffness:
    case ModelQuantity::DamperDamping: {
        // The coefficient not edited keeps the value the table showed (computed before any
        // change, so that a failure leaves the model as it was).
        DamperCoefficients kc = damperShown(model);
        if (quantity == ModelQuantity::DamperStiffness)
            kc.stiffness_Nm_per_rad = value;
        else
            kc.damping_Nms_per_rad = value;
        DamperModel &d = *model.damper;
        d.law = {};
        d.fluidReference.reset();
        d.constant = kc;
        return;
    }
    }
}

bool setDamperFluidModes(CrankshaftModel &model, const std::string &fluid,
                         const std::vector<MaxwellMode> &modes)
{
    if (!model.damper || !model.damper->fluidReference ||
        model.damper->fluidReference->fluid != fluid)
        return false;
    (void)MaxwellFluid(modes); // validates (InputError names the mode)
    DamperFluidReference reference = *model.damper->fluidReference;
    reference.modes = modes;
    DamperModel d = *model.damper;
    d.fluidReference = std::move(reference);
    resolveFluidLaw(d, "/damper/fluid_model", {});
    model.damper = std::move(d);
    return true;
}

} // namespace torsion::core
