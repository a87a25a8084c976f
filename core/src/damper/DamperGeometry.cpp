#include <torsion/core/damper/DamperGeometry.h>

#include "damper/DamperValidation.h"

#include <cmath>
#include <numbers>

namespace torsion::core {

namespace {

void checkRing(const RingDimensions &ring)
{
    damper_detail::requirePositive(ring.width_m, "width_m");
    damper_detail::requirePositive(ring.outerRadius_m, "outer_radius_m");
    damper_detail::requireNonNegative(ring.innerRadius_m, "inner_radius_m");
    if (!(ring.innerRadius_m < ring.outerRadius_m))
        damper_detail::fail("inner_radius_m",
                            "expected an inner radius smaller than the outer radius (" +
                                damper_detail::number(ring.outerRadius_m) + " m), found " +
                                damper_detail::number(ring.innerRadius_m) + " m");
}

} // namespace

double ringInertia(const RingDimensions &ring, double density_kg_m3)
{
    checkRing(ring);
    damper_detail::requirePositive(density_kg_m3, "density_kg_m3");
    const double ro4 = std::pow(ring.outerRadius_m, 4);
    const double ri4 = std::pow(ring.innerRadius_m, 4);
    return density_kg_m3 * std::numbers::pi * ring.width_m * (ro4 - ri4) / 2.0;
}

DamperGaps gapsInCasing(const RingDimensions &ring, const CasingDimensions &casing)
{
    checkRing(ring);
    damper_detail::requirePositive(casing.internalWidth_m, "internal_width_m");
    damper_detail::requirePositive(casing.internalOuterRadius_m, "internal_outer_radius_m");
    damper_detail::requirePositive(casing.innerPeripheralGap_m, "inner_peripheral_gap_m");
    DamperGaps gaps;
    gaps.lateralGap_m = (casing.internalWidth_m - ring.width_m) / 2.0;
    gaps.outerPeripheralGap_m = casing.internalOuterRadius_m - ring.outerRadius_m;
    gaps.innerPeripheralGap_m = casing.innerPeripheralGap_m;
    if (!(gaps.lateralGap_m > 0.0))
        damper_detail::fail("width_m", "ring width " + damper_detail::number(ring.width_m) +
                                           " m does not fit the casing internal width " +
                                           damper_detail::number(casing.internalWidth_m) + " m");
    if (!(gaps.outerPeripheralGap_m > 0.0))
        damper_detail::fail("outer_radius_m",
                            "ring outer radius " + damper_detail::number(ring.outerRadius_m) +
                                " m does not fit the casing internal outer radius " +
                                damper_detail::number(casing.internalOuterRadius_m) + " m");
    if (!(ring.innerRadius_m - gaps.innerPeripheralGap_m >= 0.0))
        damper_detail::fail("inner_peripheral_gap_m",
                            "inner peripheral gap larger than the ring inner radius");
    return gaps;
}

double damperConstant(const RingDimensions &ring, const DamperGaps &gaps)
{
    checkRing(ring);
    damper_detail::requirePositive(gaps.lateralGap_m, "lateral_gap_m");
    damper_detail::requirePositive(gaps.outerPeripheralGap_m, "outer_peripheral_gap_m");
    const double ro = ring.outerRadius_m;
    const double ri = ring.innerRadius_m;
    // Two annular faces: each contributes pi (Ro^4 - Ri^4) / (2 h_s), together / h_s.
    double kg = (std::pow(ro, 4) - std::pow(ri, 4)) / gaps.lateralGap_m;
    double cylinders = std::pow(ro, 3) / gaps.outerPeripheralGap_m;
    if (ri > 0.0) {
        // A solid disc has no inner cylindrical face, so the inner gap is only needed with a bore.
        damper_detail::requirePositive(gaps.innerPeripheralGap_m, "inner_peripheral_gap_m");
        cylinders += std::pow(ri, 3) / gaps.innerPeripheralGap_m;
    }
    kg += 2.0 * ring.width_m * cylinders;
    return std::numbers::pi * kg;
}

double newtonianDamping(double damperConstant_m3, double density_kg_m3,
                        double kinematicViscosity_m2_s)
{
    damper_detail::requirePositive(damperConstant_m3, "damper_constant_m3");
    damper_detail::requirePositive(density_kg_m3, "density_kg_m3");
    damper_detail::requirePositive(kinematicViscosity_m2_s, "kinematic_viscosity_m2_s");
    return damperConstant_m3 * density_kg_m3 * kinematicViscosity_m2_s;
}

} // namespace torsion::core
