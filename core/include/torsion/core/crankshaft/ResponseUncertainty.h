#pragma once
// First-order uncertainty of a predicted response from the uncertainty of the damper's k and c
// (identified per run, or a fitted fluid law's parameters), with exact derivatives.
//
// The chain depends on the damper only through its complex stiffness D = k + j omega c, and
// holomorphically: the ring enters its casing station s as the point impedance
//     Z(D) = -omega^2 I D / (D - omega^2 I)          (ForcedResponse.h).
// With A theta = M and A = A0 + Z e_s e_s^T, differentiating gives (Sherman-Morrison on one entry)
//     d theta / dZ = -G(:, s) theta_s,     dZ/dD = omega^4 I^2 / (D - omega^2 I)^2,
// where G(:, s) is the response to a unit torque at s of the system with the damper. Hence
// d theta/dk = d theta/dD and d theta/dc = j omega d theta/dD, and for the amplitude
// d|theta|/dx = Re(conj(theta) d theta/dx) / |theta|. Checked against central differences and a
// Monte-Carlo spread in tst_responseuncertainty.

#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/damper/MaxwellFluid.h>

#include <span>
#include <vector>

namespace torsion::core {

/// A station's response at one frequency and its derivatives with respect to the damper's k, c.
struct ResponseSensitivity
{
    Complex angle_rad{0.0, 0.0};         ///< theta of the station
    Complex dAngle_dStiffness{0.0, 0.0}; ///< d theta / dk [rad per N m/rad]
    Complex dAngle_dDamping{0.0, 0.0};   ///< d theta / dc [rad per N m s/rad]
    double amplitude_rad = 0.0;          ///< |theta|
    double dAmplitude_dStiffness = 0.0;  ///< d|theta| / dk
    double dAmplitude_dDamping = 0.0;    ///< d|theta| / dc
};

/// The response of `station` at omega [rad/s] to `stationTorques_Nm` with damper coefficients
/// `damper`, and its exact derivatives with respect to k and c (see above). Returns false when the
/// system is singular at omega, or the model has no damper (no derivative to take).
bool responseSensitivity(const TransferMatrixSolver &solver, double omega_rad_s,
                         const DamperCoefficients &damper,
                         std::span<const Complex> stationTorques_Nm, int station,
                         ResponseSensitivity &out);

/// The same for the damper's inertia ring. The ring follows its casing s as
///     theta_r = D theta_s / (D - omega^2 I),   D = k + j omega c,
/// so d theta_r / dD = -omega^2 I theta_s / (D - omega^2 I)^2 + D / (D - omega^2 I) d theta_s / dD,
/// with d theta_s / dD from responseSensitivity at s. Returns false as responseSensitivity does.
bool ringResponseSensitivity(const TransferMatrixSolver &solver, double omega_rad_s,
                             const DamperCoefficients &damper,
                             std::span<const Complex> stationTorques_Nm, ResponseSensitivity &out);

/// 1-sigma of |theta| for independent standard errors of k and c (first order).
[[nodiscard]] double amplitudeStdErr(const ResponseSensitivity &s, double stiffnessStdErr,
                                     double dampingStdErr);

/// d k / d theta_p and d c / d theta_p of the law K_g mu*(omega) at omega for the parameters
/// [mu_0, lambda_0, mu_1, lambda_1, ...] of `fluid` (SI units, MaxwellFitResult::covariance's
/// order), as two vectors of 2 modes entries.
void lawParameterDerivatives(const MaxwellFluid &fluid, double damperConstant_m3,
                             double omega_rad_s, std::vector<double> &dStiffness,
                             std::vector<double> &dDamping);

/// 1-sigma of |theta| from a fitted law's parameter covariance (row-major, (2 modes)^2 entries,
/// MaxwellFitResult::covariance), first order through k(omega), c(omega) of the law in a damper
/// of constant K_g. Throws InputError when the covariance has the wrong size.
[[nodiscard]] double amplitudeStdErr(const ResponseSensitivity &s, const MaxwellFluid &fluid,
                                     double damperConstant_m3, double omega_rad_s,
                                     std::span<const double> covariance);

} // namespace torsion::core
