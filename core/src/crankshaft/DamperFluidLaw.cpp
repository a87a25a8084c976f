#include "crankshaft/DamperFluidLaw.h"

#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/damper/DamperGeometry.h>
#include <torsion/core/damper/MaxwellFluid.h>
#include <torsion/core/Error.h>

#include <memory>

namespace torsion::core {

void resolveFluidLaw(DamperModel &damper, const std::string &pointer, const std::string &file)
{
    const DamperFluidReference &ref = *damper.fluidReference;
    const DamperCatalogue &catalogue = DamperCatalogue::builtIn();
    const RingSpec *ring = catalogue.findRing(ref.ring);
    if (!ring) {
        std::string known;
        for (const std::string &id : catalogue.ringIds())
            known += (known.empty() ? "" : ", ") + id;
        throw InputError(InputLocation{file, 0, 0, pointer + "/ring"},
                         "unknown ring '" + ref.ring + "' (catalogue: " + known + ")");
    }
    const FluidSpec *fluid = catalogue.findFluid(ref.fluid);
    if (!fluid) {
        std::string known;
        for (const std::string &id : catalogue.fluidIds())
            known += (known.empty() ? "" : ", ") + id;
        throw InputError(InputLocation{file, 0, 0, pointer + "/fluid"},
                         "unknown fluid '" + ref.fluid + "' (catalogue: " + known + ")");
    }
    if (ref.relaxationTime_s < 0.0)
        throw InputError(InputLocation{file, 0, 0, pointer + "/relaxation_time_s"},
                         "expected a relaxation time >= 0 s");
    DamperGaps gaps = catalogue.gaps(*ring);
    if (ref.lateralGap_m > 0.0)
        gaps.lateralGap_m = ref.lateralGap_m;
    if (ref.outerGap_m > 0.0)
        gaps.outerPeripheralGap_m = ref.outerGap_m;
    if (ref.innerGap_m > 0.0)
        gaps.innerPeripheralGap_m = ref.innerGap_m;

    double kg = 0.0;
    std::shared_ptr<const MaxwellFluid> model;
    try {
        kg = damperConstant(ring->dimensions, gaps);
        std::vector<MaxwellMode> modes = ref.modes;
        if (modes.empty())
            modes.push_back({fluid->dynamicViscosity_Pa_s(), ref.relaxationTime_s});
        model = std::make_shared<const MaxwellFluid>(std::move(modes));
    } catch (const InputError &e) {
        throw InputError(InputLocation{file, 0, 0, pointer + e.location().field}, e.message());
    }
    if (damper.ringInertia_kg_m2 <= 0.0)
        damper.ringInertia_kg_m2 = ring->inertia_kg_m2;
    if (damper.ringOuterRadius_m <= 0.0 && damper.ringWidth_m <= 0.0) {
        damper.ringOuterRadius_m = ring->dimensions.outerRadius_m;
        damper.ringInnerRadius_m = ring->dimensions.innerRadius_m;
        damper.ringWidth_m = ring->dimensions.width_m;
    }
    damper.law = [model, kg](double omega) { return damperCoefficients(*model, kg, omega); };
    // constant keeps the low-frequency limit for displays that want one number.
    damper.constant = damperCoefficients(*model, kg, 0.0);
}

} // namespace torsion::core
