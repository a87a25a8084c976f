#pragma once
// Weighted least-squares fit of a generalised Maxwell fluid to identified damper points (k, c)
// over frequency, for one fluid in one damper (one K_g). Levenberg-Marquardt on the logarithms of
// the parameters (keeps them positive, balances their scales); the start comes from the exact
// single-point inversions (one mode: median of their logarithms) or, for several modes, from a few
// log-spaced relaxation-time grids over the measured band with linear least squares for the
// viscosities (multi-start; the lowest chi-square wins).

#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/damper/MaxwellFluid.h>

#include <span>
#include <vector>

namespace torsion::core {

/// One identified point (typically a DamperIdentification of one order / speed).
struct DamperObservation
{
    double omega_rad_s = 0.0;
    double stiffness_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0; ///< > 0 for FromStandardErrors weighting
    double dampingStdErr_Nms_per_rad = 0.0;  ///< > 0 for FromStandardErrors weighting
    /// K_g [m^3] of the damper the point was measured in; 0 = the damperConstant_m3 passed to
    /// fitMaxwell. Points of several rings with one fluid share one fitted law this way.
    double damperConstant_m3 = 0.0;
    /// Time-temperature shift factor a_T of the point's temperature relative to the fit's
    /// reference temperature (> 0): the fitted modes hold at the reference, at the point every
    /// mu_i and lambda_i is multiplied by a_T (MaxwellFluid::shifted). 1 = at the reference.
    double shiftFactor = 1.0;
    /// Index into MaxwellFitOptions::groupScaleRelStdErr of the group whose common systematic
    /// factor multiplies this point's k and c (one ring: k and c are both proportional to its
    /// inertia); -1 = none. The stated stderrs above must then leave that factor out.
    int group = -1;
};

enum class FitWeighting {
    /// Residuals divided by the observations' standard errors (chi-square fit); parameter
    /// covariance (J^T W J)^-1 taken as is. Every stderr must be > 0.
    FromStandardErrors,
    /// All k residuals divided by the RMS of the observed k, all c residuals by the RMS of the
    /// observed c (scale-free, equal emphasis on every point in absolute terms); covariance
    /// scaled by the reduced chi-square, so at least one degree of freedom is needed.
    Uniform,
    /// Each residual divided by its own |observed value| (constant relative error, the natural
    /// choice over a wide frequency band); covariance scaled by the reduced chi-square, so at
    /// least one degree of freedom is needed. Observed values of 0 are floored at 1e-9 x RMS.
    Relative,
    /// FromStandardErrors when every observation carries positive stderrs, else Relative.
    Automatic,
};

struct MaxwellFitOptions
{
    int modes = 1; ///< number of Maxwell elements (1..6)
    FitWeighting weighting = FitWeighting::Automatic;
    int maxIterations = 200;
    double tolerance = 1e-12;              ///< relative change of chi-square / step to stop
    std::vector<MaxwellMode> initialGuess; ///< optional start (size == modes), else automatic
    /// FromStandardErrors only: when the reduced chi-square exceeds 1 (the stated errors
    /// understate the scatter about the fitted law), multiply the covariance by it, i.e. the
    /// standard errors by sqrt(chi^2 / dof) (Birge ratio). Never shrinks the errors.
    bool inflateByReducedChiSquare = false;
    /// Per group g, the relative standard uncertainty u_g > 0 of a factor beta_g that multiplies
    /// k and c of every observation of the group (fully correlated within it, e.g. a ring's
    /// inertia). Each group is a nuisance parameter with prior beta_g = 1 +- u_g (a residual
    /// ln(beta_g) / u_g); the law's standard errors include it, the degrees of freedom do not
    /// change.
    std::vector<double> groupScaleRelStdErr;
};

struct MaxwellFitResult
{
    MaxwellFluid fluid{std::vector<MaxwellMode>{{1.0, 0.0}}}; ///< fitted fluid
    std::vector<double> viscosityStdErr_Pa_s;                 ///< per mode, first order
    std::vector<double> relaxationTimeStdErr_s;               ///< per mode, first order
    /// Covariance of the parameters [mu_0, lambda_0, mu_1, lambda_1, ...] in SI units, in the
    /// order of fluid.modes() (longest relaxation time first), row-major, (2 modes)^2 entries;
    /// first order (linearised about the minimum), scaled as the stderrs are.
    std::vector<double> covariance;
    /// The fitted group factors beta_g and their standard errors (MaxwellFitOptions::
    /// groupScaleRelStdErr; empty without groups).
    std::vector<double> groupScale;
    std::vector<double> groupScaleStdErr;
    /// The factor the covariance was multiplied by (reduced chi-square for Uniform / Relative,
    /// max(1, reduced chi-square) with inflateByReducedChiSquare, else 1).
    double covarianceScale = 1.0;
    double chiSquare = 0.0;           ///< sum of squared weighted residuals
    int degreesOfFreedom = 0;         ///< 2 * points - 2 * modes
    double reducedChiSquare = 0.0;    ///< chiSquare / dof (0 when dof = 0)
    double rmsRelativeResidual = 0.0; ///< RMS over k and c of (model - observed) / |observed|
    std::vector<DamperCoefficients> residuals; ///< model (x group factor) - observed
    int iterations = 0;
    bool converged = false;
    FitWeighting weightingUsed = FitWeighting::FromStandardErrors;
};

/// First-order standard error sqrt(g' C g) of a function of the fitted parameters with gradient
/// `gradient` (d f / d [mu_0, lambda_0, ...]) and covariance `covariance` (row-major, as
/// MaxwellFitResult::covariance). Throws InputError (field "covariance") when the sizes differ.
[[nodiscard]] double propagatedStdErr(std::span<const double> covariance,
                                      std::span<const double> gradient);

/// The observation of one identified point: omega, k, c and their propagated standard errors.
/// Ill-conditioned points keep their (large) error bars, so a FromStandardErrors fit weights them
/// down by itself; callers who prefer to drop them test DamperIdentification::illConditioned.
[[nodiscard]] DamperObservation toObservation(const DamperIdentification &identified) noexcept;

/// Fits `options.modes` Maxwell elements to `observations` in a damper of constant K_g [m^3]
/// (pass K_g = 1 to fit "damper" viscosities K_g mu_i directly; an observation's own
/// damperConstant_m3 > 0 wins over it, so points of several rings fit one law).
/// Throws InputError for invalid observations (field "/observations/<i>/<name>"), and
/// ComputationError when the problem is under-determined (fewer distinct frequencies than modes,
/// fewer equations than parameters, Uniform/Relative weighting with zero degrees of freedom), when
/// the normal matrix is singular, or when the fit does not produce finite parameters.
[[nodiscard]] MaxwellFitResult fitMaxwell(std::span<const DamperObservation> observations,
                                          double damperConstant_m3,
                                          const MaxwellFitOptions &options = {});

} // namespace torsion::core
