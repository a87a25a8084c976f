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
    double tolerance = 1e-12;               ///< relative change of chi-square / step to stop
    std::vector<MaxwellMode> initialGuess; ///< optional start (size == modes), else automatic
};

struct MaxwellFitResult
{
    MaxwellFluid fluid{std::vector<MaxwellMode>{{1.0, 0.0}}}; ///< fitted fluid
    std::vector<double> viscosityStdErr_Pa_s;                ///< per mode, first order
    std::vector<double> relaxationTimeStdErr_s;             ///< per mode, first order
    double chiSquare = 0.0;                                  ///< sum of squared weighted residuals
    int degreesOfFreedom = 0;                               ///< 2 * points - 2 * modes
    double reducedChiSquare = 0.0;                          ///< chiSquare / dof (0 when dof = 0)
    double rmsRelativeResidual = 0.0; ///< RMS over k and c of (model - observed) / |observed|
    std::vector<DamperCoefficients> residuals; ///< model - observed per observation
    int iterations = 0;
    bool converged = false;
    FitWeighting weightingUsed = FitWeighting::FromStandardErrors;
};

/// The observation of one identified point: omega, k, c and their propagated standard errors.
/// Ill-conditioned points keep their (large) error bars, so a FromStandardErrors fit weights them
/// down by itself; callers who prefer to drop them test DamperIdentification::illConditioned.
[[nodiscard]] DamperObservation toObservation(const DamperIdentification &identified) noexcept;

/// Fits `options.modes` Maxwell elements to `observations` in a damper of constant K_g [m^3]
/// (pass K_g = 1 to fit "damper" viscosities K_g mu_i directly).
/// Throws InputError for invalid observations (field "/observations/<i>/<name>"), and
/// ComputationError when the problem is under-determined (fewer distinct frequencies than modes,
/// fewer equations than parameters, Uniform/Relative weighting with zero degrees of freedom), when
/// the normal matrix is singular, or when the fit does not produce finite parameters.
[[nodiscard]] MaxwellFitResult fitMaxwell(std::span<const DamperObservation> observations,
                                          double damperConstant_m3,
                                          const MaxwellFitOptions &options = {});

} // namespace torsion::core
