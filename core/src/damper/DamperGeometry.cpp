#include <torsion/core/damper/DamperGeometry.h>

#include "damper/DamperValidation.h"

#include <cmath>
#include <numbers>

namespace torsion::core {

namespace {

void checkRing(const RingDimensions &ring)
{
    damper_detail::requirePositive(ring.width_m, "width_m");
    damper_detail::requirePositive(ring.outer_radius_m, "outer_radius_m");
    damper_detail::requireNonNegative(ring.inner_radius_m, "inner_radius_m");
    if (!(ring.inner_radius_m < ring.outer_radius_m))
        damper_detail::fail("inner_radius_m",
                            "expected an inner radius smaller than the outer radius (" +
                                damper_detail::number(ring.outer_radius_m) + " m), found " +
                                damper_detail::number(ring.inner_radius_m) + " m");
}

} // namespace

double ringInertia(const RingDimensions &ring, double density_kg_m3)
{
    checkRing(ring);
    damper_detail::requirePositive(density_kg_m3, "density_kg_m3");
    const double ro4 = std::pow(ring.outer_radius_m, 4);
    const double ri4 = std::pow(ring.inner_radius_m, 4);
    return density_kg_m3 * std::numbers::pi * ring.width_m * (ro4 - ri4) / 2.0;
}

DamperGaps gapsInCasing(const RingDimensions &ring, const CasingDimensions &casing)
{
    checkRing(ring);
    damper_detail::requirePositive(casing.internal_width_m, "internal_width_m");
    damper_detail::requirePositive(casing.internal_outer_radius_m, "internal_outer_radius_m");
    damper_detail::requirePositive(casing.inner_peripheral_gap_m, "inner_peripheral_gap_m");
    DamperGaps gaps;
    gaps.lateral_gap_m = (casing.internal_width_m - ring.width_m) / 2.0;
    gaps.outer_peripheral_gap_m = casing.internal_outer_radius_m - ring.outer_radius_m;
    gaps.inner_peripheral_gap_m = casing.inner_peripheral_gap_m;
    if (!(gaps.lateral_gap_m > 0.0))
        damper_detail::fail("width_m", "ring width " + damper_detail::number(ring.width_m) +
                                           " m does not fit the casing internal width " +
                                           damper_detail::number(casing.internal_width_m) + " m");
    if (!(gaps.outer_peripheral_gap_m > 0.0))
        damper_detail::fail("outer_radius_m",
                            "ring outer radius " + damper_detail::number(ring.outer_radius_m) +
                                " m does not fit the casing internal outer radius " +
                                damper_detail::number(casing.internal_outer_radius_m) + " m");
    if (!(ring.inner_radius_m - gaps.inner_peripheral_gap_m >= 0.0))
        damper_detail::fail("inner_peripheral_gap_m",
                            "inner peripheral gap larger than the ring inner radius");
    return gaps;
}

double damperConstant(const RingDimensions &ring, const DamperGaps &gaps)
{
    checkRing(ring);
    damper_detail::requirePositive(gaps.lateral_gap_m, "lateral_gap_m");
    damper_detail::requirePositive(gaps.outer_peripheral_gap_m, "outer_peripheral_gap_m");
    const double ro = ring.outer_radius_m;
    const double ri = ring.inner_radius_m;
    // Two annular faces: each contributes pi (Ro^4 - Ri^4) / (2 h_s), together / h_s.
    double kg = (std::pow(ro, 4) - std::pow(ri, 4)) / gaps.lateral_gap_m;
    double cylinders = std::pow(ro, 3) / gaps.outer_peripheral_gap_m;
    if (ri > 0.0) {
        // A solid disc has no inner cylindrical face, so the inner gap is only needed with a bore.
        damper_detail::requirePositive(gaps.inner_peripheral_gap_m, "inner_peripheral_gap_m");
        cylinders += std::pow(ri, 3) / gaps.inner_peripheral_gap_m;
    }
    kg += 2.0 * ring.width_m * cylinders;
    return std::numbers::pi * kg;
}

double newtonianDamping(double damper_constant_m3, double density_kg_m3,
                        double kinematic_viscosity_m2_s)
{
    damper_detail::requirePositive(damper_constant_m3, "damper_constant_m3");
    damper_detail::requirePositive(density_kg_m3, "density_kg_m3");
    damper_detail::requirePositive(kinematic_viscosity_m2_s, "kinematic_viscosity_m2_s");
    return damper_constant_m3 * density_kg_m3 * kinematic_viscosity_m2_s;
}

} // namespace torsion::core
