#pragma once
// Identification of the damper's dynamic stiffness k and damping c from the two-point measurement
// (DOMAIN.md section 3, Eqs. 1, 5 and 6), with first-order uncertainty and a conditioning verdict.
//
// Conventions used throughout this header (and by every caller):
//  * Harmonic displacement phi(t) = Re(Phi e^{j omega t}) = |Phi| cos(omega t + arg Phi), Phi in
//    rad, omega = n * Omega_mean in rad/s (n = engine order). Casing and ring phasors must share
//    one time/angle reference (same sample clock, same order analysis).
//  * Ring-to-casing ratio r = Phi_d / Phi_p = M e^{-j theta}: M = |Phi_d|/|Phi_p| (amplitude
//    ratio, "kinetic scale factor"), theta = arg Phi_p - arg Phi_d is the ring's phase LAG behind
//    the casing, wrapped to (-pi, pi]. A ring driven through a dissipative oil film lags, so a
//    physical point has theta > 0 and c > 0.
//  * Ring equation of motion I phi_d'' + C* (phi_d' - phi_p') = 0 with C* = c - j k / omega, i.e.
//    the oil acts as the complex spring Z = k + j omega c between casing and ring. Then
//        r = Z / (Z - I omega^2)                       (inverse relation, synthesis)
//        Z = I omega^2 r / (r - 1)                     (complex-ratio form)
//        D = |r - 1|^2 = 1 - 2 M cos(theta) + M^2
//        k = I omega^2 (M^2 - M cos theta) / D         (Eq. 5)
//        c = I omega M sin(theta) / D                  (Eq. 6)
//  * Near lock (M -> 1, theta -> 0) D -> 0 and k, c are amplified differences of nearly equal
//    measured quantities: the relative error of Z is about |delta r| / |r - 1|. The result then
//    carries illConditioned = true (see IdentificationOptions for the documented criteria).
//
// All functions are pure and thread-safe (no shared state).

#include <complex>
#include <span>
#include <string>

namespace torsion::core {

/// One harmonic estimate of an angular displacement with its standard errors.
/// Errors of magnitude and phase are taken as independent (first-order, small-error model).
struct PhasorEstimate
{
    std::complex<double> phasor_rad;   ///< Phi [rad], phi(t) = Re(Phi e^{j omega t})
    double magnitudeStdErr_rad = 0.0; ///< standard error of |Phi| [rad]; 0 = unknown
    double phaseStdErr_rad = 0.0;     ///< standard error of arg Phi [rad]; 0 = unknown

    /// A circular complex-Gaussian estimate: real and imaginary part each with standard error
    /// `componentStdErr_rad`, independent (what a DFT bin with white noise gives). Then
    /// magnitudeStdErr = sigma and phaseStdErr = sigma / |Phi| (to first order).
    /// Throws InputError if sigma is negative or not finite.
    [[nodiscard]] static PhasorEstimate fromComponentStdErr(std::complex<double> phasor_rad,
                                                            double componentStdErr_rad);
};

/// The ring-to-casing ratio r = M e^{-j theta} with its (co)variance.
struct RatioEstimate
{
    double amplitudeRatio = 0.0;          ///< M = |Phi_d| / |Phi_p| [-]
    double phaseLag_rad = 0.0;            ///< theta, ring lag behind casing, in (-pi, pi]
    double amplitudeRatioStdErr = 0.0;   ///< standard error of M; 0 = unknown
    double phaseLagStdErr_rad = 0.0;     ///< standard error of theta [rad]; 0 = unknown
    double ratioLagCovariance_rad = 0.0; ///< cov(M, theta) [rad]
};

/// Thresholds of the conditioning verdict. Defaults are documented engineering choices.
struct IdentificationOptions
{
    /// Relative standard uncertainty of the ring inertia. Default 0.01 = 1 %: an inertia from the
    /// ring's dimensions and the listed Table II values agree to about 1 % (DOMAIN.md section 6).
    /// 0 = inertia taken as exact. k and c are both proportional to I, so this adds k*u and c*u
    /// (fully correlated) in quadrature to their standard errors.
    double ringInertiaRelStdErr = 0.01;
    /// A point is ill-conditioned when sigma_k/|k| or sigma_c/|c| exceeds this (default 25 %).
    /// Beyond it the first-order propagation itself is no longer a reliable error bar.
    double maxRelativeUncertainty = 0.25;
    /// A point is ill-conditioned when the relative motion |r - 1| = |Phi_d - Phi_p| / |Phi_p|
    /// is below this floor, whatever the standard errors say (default 0.01). Rationale: the
    /// relative error of Z is about |delta r| / |r - 1|, and channel-to-channel calibration
    /// errors of the ratio (tape scale, sensor gain) of 0.1-1 % are not in the random standard
    /// errors; below 1 % relative motion those alone make k and c meaningless.
    double minRelativeMotion = 0.01;
    /// The relative motion r - 1 must differ from 0 by at least this many standard deviations
    /// (Mahalanobis distance in the complex plane, default 3); otherwise the ring is not shown
    /// to move relative to the casing at all and k, c are not identifiable.
    double significanceSigmas = 3.0;
    /// The ratio estimate is "not significant" when sigma_M / M or sigma_theta [rad] exceeds
    /// 1 / minSnr (default minSnr = 3): a channel is buried in noise.
    double minSnr = 3.0;
};

/// Which of the criteria of IdentificationOptions fired.
struct ConditioningFlags
{
    bool uncertaintyExceeded = false; ///< sigma_k/|k| or sigma_c/|c| too large
    /// Which of the two exceeded maxRelativeUncertainty. Near lock k typically goes first
    /// (it rests on the tiny excess of M over cos theta) while c may still be usable: a caller
    /// may show c with its error bar and k as undetermined. The overall illConditioned flag
    /// still applies to the point.
    bool stiffnessUncertaintyExceeded = false;
    bool dampingUncertaintyExceeded = false;
    bool relativeMotionTooSmall = false;       ///< |r - 1| < minRelativeMotion
    bool relativeMotionNotSignificant = false; ///< |r - 1| within significanceSigmas
    bool ratioNotSignificant = false;           ///< M or theta dominated by noise
};

/// The identified damper point of one order.
struct DamperIdentification
{
    double omega_rad_s = 0.0;        ///< angular frequency of the order [rad/s]
    double ringInertia_kg_m2 = 0.0; ///< I used [kg m^2]
    RatioEstimate ratio;             ///< M, theta and their errors

    double denominator = 0.0;     ///< D = 1 - 2 M cos(theta) + M^2 = |r - 1|^2 [-]
    double relativeMotion = 0.0; ///< |r - 1| = sqrt(D) [-]

    double stiffness_Nm_per_rad = 0.0; ///< k (Eq. 5) [N m/rad]
    double damping_Nms_per_rad = 0.0;  ///< c (Eq. 6) [N m s/rad]

    /// Partial derivatives of Eqs. 5-6 at (M, theta), with I and omega held fixed.
    double dk_dM = 0.0;     ///< [N m/rad]
    double dk_dtheta = 0.0; ///< [N m/rad per rad of theta]
    double dc_dM = 0.0;     ///< [N m s/rad]
    double dc_dtheta = 0.0; ///< [N m s/rad per rad of theta]

    /// First-order propagated standard errors (from M, theta and the ring inertia).
    double stiffnessStdErr_Nm_per_rad = 0.0;
    double dampingStdErr_Nms_per_rad = 0.0;
    double stiffnessDampingCovariance = 0.0; ///< cov(k, c) [N^2 m^2 s/rad^2]

    /// False when no standard error was given (all zero): the error bars above are then 0 and
    /// only the relative-motion floor guards the point.
    bool uncertaintySupplied = false;
    bool illConditioned = false; ///< any of `flags` set: do NOT present k, c as confident
    ConditioningFlags flags;
    std::string conditioningNote; ///< human-readable reasons ("" when well-conditioned)
};

/// M, theta and their first-order errors from two phasor estimates (casing Phi_p, ring Phi_d),
/// assumed statistically independent (separate sensors). When the errors are dominated by
/// common-mode cycle-to-cycle variation (both channels scale together), independence overstates
/// the ratio's error (conservative); ratioEstimateFromBlocks then gives the honest, smaller one.
///
///   sigma_M = M sqrt((s|Phi_d|/|Phi_d|)^2 + (s|Phi_p|/|Phi_p|)^2), sigma_theta^2 = s_arg_d^2 +
///   s_arg_p^2, cov = 0.
/// Throws InputError for non-finite input or negative errors, ComputationError when a phasor is
/// zero (the ratio is undefined).
[[nodiscard]] RatioEstimate ratioEstimate(const PhasorEstimate &casing, const PhasorEstimate &ring);

/// M, theta and their errors from per-block phasors of one order (block-to-block scatter, e.g.
/// consecutive engine cycles of a steady run). The ratio r_i = ring_i / casing_i is formed per
/// block, so common-mode speed fluctuations cancel; r = mean(r_i) and the covariance of the mean
/// is the sample covariance of (Re r_i, Im r_i) divided by n, mapped to (M, theta).
/// Throws InputError when the spans differ in length, hold fewer than 3 blocks or non-finite
/// values; ComputationError when a casing phasor or the mean ratio is zero.
[[nodiscard]] RatioEstimate ratioEstimateFromBlocks(std::span<const std::complex<double>> casing,
                                                    std::span<const std::complex<double>> ring);

/// Identification of one order (Eqs. 5-6) with first-order propagation of `ratio`'s errors and of
/// options.ringInertiaRelStdErr, and the conditioning verdict.
/// Throws InputError (field named) for omega <= 0, inertia <= 0, non-finite values, negative
/// standard errors or M <= 0; ComputationError when D underflows (ring exactly locked) so that k,
/// c cannot be formed. Never returns NaN or Inf.
[[nodiscard]] DamperIdentification identifyDamper(const RatioEstimate &ratio, double omega_rad_s,
                                                  double ringInertia_kg_m2,
                                                  const IdentificationOptions &options = {});

/// Convenience: ratioEstimate(casing, ring) followed by identifyDamper.
[[nodiscard]] DamperIdentification identifyDamper(const PhasorEstimate &casing,
                                                  const PhasorEstimate &ring, double omega_rad_s,
                                                  double ringInertia_kg_m2,
                                                  const IdentificationOptions &options = {});

/// The inverse relation (synthesis): r = Phi_d / Phi_p = Z / (Z - I omega^2), Z = k + j omega c.
/// Used by the demo generator and the tests. Throws InputError for omega <= 0, inertia <= 0 or
/// non-finite input, ComputationError when Z - I omega^2 = 0 (undamped ring resonance, c = 0).
[[nodiscard]] std::complex<double> ringToCasingRatio(double stiffness_Nm_per_rad,
                                                     double damping_Nms_per_rad, double omega_rad_s,
                                                     double ringInertia_kg_m2);

/// Second method: the complex stiffness Z = k + j omega c = I omega^2 r / (r - 1) directly from
/// the complex ratio r = M e^{-j theta}. Must agree with Eqs. 5-6. Throws like ringToCasingRatio;
/// ComputationError when r = 1.
[[nodiscard]] std::complex<double> complexStiffnessFromRatio(std::complex<double> ratio,
                                                             double omega_rad_s,
                                                             double ringInertia_kg_m2);

} // namespace torsion::core
