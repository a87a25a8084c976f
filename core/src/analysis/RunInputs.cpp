// What a run analysis takes from outside the signals: the ring inertia and the fluid state, each
// in the precedence override, run metadata, built-in catalogue (RunOverrides).
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>

#include <cmath>

namespace torsion::core {

namespace {

double checkedOverride(const Run &run, double value, const char *field, const char *what,
                       const char *unit)
{
    if (!std::isfinite(value) || value <= 0.0)
        throw InputError({run.sourceFile(), 0, 0, field}, std::string("the ") + what +
                                                              " override must be a positive "
                                                              "number [" +
                                                              unit + "]");
    return value;
}

} // namespace

ResolvedRingInertia resolveRingInertia(const Run &run, std::optional<double> override_kg_m2)
{
    if (override_kg_m2)
        return {
            checkedOverride(run, *override_kg_m2, "ring_inertia_kg_m2", "ring inertia", "kg m^2"),
            RingInertiaSource::Override};
    if (const auto fromMeta = run.metadata.ringInertia_kg_m2())
        return {*fromMeta, RingInertiaSource::Metadata};
    const auto id = run.metadata.ring();
    if (!id)
        throw InputError({run.sourceFile(), 0, 0, "ring_inertia_kg_m2"},
                         "missing metadata key 'ring_inertia_kg_m2' (needed for the "
                         "identification): give it in the run file, pass --ring-inertia, or "
                         "name a catalogue ring with 'ring'");
    try {
        return {DamperCatalogue::builtIn().ring(*id).inertia_kg_m2, RingInertiaSource::Catalogue};
    } catch (const InputError &e) {
        throw InputError({run.sourceFile(), 0, 0, "ring"}, e.message());
    }
}

RunFluid resolveFluid(const Run &run, const RunOverrides &overrides)
{
    const auto id = run.metadata.fluid();
    const FluidSpec *listed = id ? DamperCatalogue::builtIn().findFluid(*id) : nullptr;
    RunFluid f;
    if (overrides.kinematicViscosity_m2_s)
        f.kinematicViscosity_m2_s =
            checkedOverride(run, *overrides.kinematicViscosity_m2_s, "kinematic_viscosity_m2_s",
                            "kinematic viscosity", "m^2/s");
    else if (const auto meta = run.metadata.kinematicViscosity_m2_s())
        f.kinematicViscosity_m2_s = *meta;
    else if (listed)
        f.kinematicViscosity_m2_s = listed->kinematicViscosity_m2_s;

    if (const auto meta = run.metadata.density_kg_m3())
        f.density_kg_m3 = *meta;
    else if (listed)
        f.density_kg_m3 = listed->density_kg_m3;

    if (overrides.temperature_K)
        f.temperature_K =
            checkedOverride(run, *overrides.temperature_K, "temperature_K", "temperature", "K");
    else if (const auto meta = run.metadata.temperature_K())
        f.temperature_K = *meta;
    return f;
}

} // namespace torsion::core
