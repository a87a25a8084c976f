#pragma once
// Damper geometry: ring inertia, gaps and the geometric damper constant K_g (DOMAIN.md
// sections 3 and 5). SI units throughout. All functions are pure and thread-safe.

namespace torsion::core {

/// Inertia-ring dimensions (Table II of the paper).
struct RingDimensions
{
    double width_m = 0.0;        ///< b, axial thickness [m]
    double outerRadius_m = 0.0; ///< R_o [m]
    double innerRadius_m = 0.0; ///< R_i [m]
};

/// Internal casing dimensions. The paper does not give them: the defaults are the project's
/// documented *assumption* (DOMAIN.md section 5), chosen so that the L and P ring series get
/// gaps stepping 0.3, 0.5, 1.0, 1.5, 2.0, 2.5 mm.
struct CasingDimensions
{
    double internalWidth_m = 0.020;        ///< axial clearance width [m] (assumed 20.0 mm)
    double internalOuterRadius_m = 0.121; ///< radius of the outer cylindrical wall [m] (121.0 mm)
    double innerPeripheralGap_m = 0.0005; ///< h_i [m] (assumed 0.5 mm, unknown in the paper)
};

/// Oil-film gaps between ring and casing.
struct DamperGaps
{
    double lateralGap_m = 0.0;          ///< h_s, axial gap on EACH side [m]
    double outerPeripheralGap_m = 0.0; ///< h_o, at the outer radius [m]
    double innerPeripheralGap_m = 0.0; ///< h_i, at the inner radius [m]
};

/// Polar moment of inertia of a plain annular ring, I = rho pi b (R_o^4 - R_i^4) / 2 [kg m^2].
/// Throws InputError (field named) unless 0 <= R_i < R_o, b > 0, rho > 0, all finite.
[[nodiscard]] double ringInertia(const RingDimensions &ring, double density_kg_m3);

/// Gaps of a ring in a casing: h_s = (casing width - b) / 2, h_o = casing outer radius - R_o,
/// h_i = casing.innerPeripheralGap_m. Throws InputError when the ring does not fit (a gap <= 0).
[[nodiscard]] DamperGaps gapsInCasing(const RingDimensions &ring, const CasingDimensions &casing);

/// Geometric damper constant (Eq. 3), from the Couette shear stress mu omega r / h on the two
/// annular faces and the two cylindrical faces:
///   K_g = pi [ (R_o^4 - R_i^4) / h_s + 2 b (R_o^3 / h_o + R_i^3 / h_i) ]   [m^3]
/// so that the damping torque is T = K_g mu (relative angular speed). An inner radius of 0 (solid
/// disc) drops the inner cylindrical face. Throws InputError for non-positive gaps or invalid
/// dimensions.
[[nodiscard]] double damperConstant(const RingDimensions &ring, const DamperGaps &gaps);

/// Newtonian damping coefficient c = K_g rho nu [N m s/rad] (DOMAIN.md section 3).
/// Throws InputError for non-positive or non-finite arguments.
[[nodiscard]] double newtonianDamping(double damperConstant_m3, double density_kg_m3,
                                      double kinematicViscosity_m2_s);

} // namespace torsion::core
