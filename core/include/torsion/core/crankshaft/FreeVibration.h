#pragma once
// Free vibration of the undamped chain: K x = omega^2 J x (DOMAIN.md section 4).

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace torsion::core {

/// How the damper ring enters the eigenproblem.
enum class RingCoupling {
    Spring,  ///< ring is its own degree of freedom (last), on spring k(omega) to the casing
    Removed, ///< ring taken away (casing alone)
    Locked,  ///< ring rigidly fixed to the casing (its inertia added to the casing station)
};

struct ModalResult
{
    /// Natural frequencies [Hz], ascending; the free-free rigid-body mode (0 Hz) is included
    /// (reported as exactly 0 when the numerical value is below 1e-6 of the highest).
    std::vector<double> naturalFrequencies_Hz;
    /// Mode shapes, one column per frequency, rows = degrees of freedom (stations in order,
    /// ring last for RingCoupling::Spring). Normalised to max |x_i| = 1 with the entry of
    /// largest magnitude positive (on ties within 1e-9 relative, the first such entry).
    Eigen::MatrixXd shapes;
    /// Names of the rows ("damper ring" for the ring DOF).
    std::vector<std::string> dofNames;
};

/// Undamped stiffness and inertia matrices of the chain (rows as ModalResult::dofNames).
/// `ringStiffness_Nm_per_rad` is used for RingCoupling::Spring.
void assembleUndamped(const CrankshaftModel &model, RingCoupling coupling,
                      double ringStiffness_Nm_per_rad, Eigen::MatrixXd &stiffness,
                      Eigen::VectorXd &inertia);

/// Natural frequencies and mode shapes with Eigen::GeneralizedSelfAdjointEigenSolver.
/// For RingCoupling::Spring the ring stiffness is k(omega) at `damperOmega_rad_s` (the constant
/// k when the damper has no law; for a law, use naturalFrequenciesIterated to make k consistent
/// with each mode's own frequency). Throws ComputationError when the solver fails.
[[nodiscard]] ModalResult computeModes(const CrankshaftModel &model,
                                       RingCoupling coupling = RingCoupling::Spring,
                                       double damperOmega_rad_s = 0.0);

/// Natural frequencies with the ring on a frequency-dependent spring: for each mode m solves
/// f_m = f_m(k(2 pi f_m)) by fixed-point iteration (tolerance 1e-9 relative, at most 100
/// steps; ComputationError when it does not converge). Equals computeModes for a constant k.
[[nodiscard]] std::vector<double> naturalFrequenciesIterated(const CrankshaftModel &model);

/// Modes with the ring as its own degree of freedom on k(omega) taken at each mode's own
/// frequency: naturalFrequenciesIterated, and as column m of the shapes the mode m of
/// computeModes(model, RingCoupling::Spring, 2 pi f_m). Equals computeModes(model) for a damper
/// without law and for a model without damper. Throws what those throw.
[[nodiscard]] ModalResult computeModesIterated(const CrankshaftModel &model);

/// One oscillatory mode of the damped chain, from an eigenvalue lambda = -zeta w_n + j w_d.
struct DampedMode
{
    double frequency_Hz = 0.0;         ///< damped natural frequency w_d / 2 pi
    double undampedFrequency_Hz = 0.0; ///< |lambda| / 2 pi
    double dampingRatio = 0.0;         ///< zeta = -Re(lambda) / |lambda|
};

struct DampedModalResult
{
    std::vector<DampedMode> modes; ///< oscillatory modes, ascending frequency_Hz
    /// Decay rates -lambda [1/s] of the real (over-damped) eigenvalues, e.g. an inertia ring
    /// on a very stiff fluid film; the rigid-body zero eigenvalues are left out.
    std::vector<double> overdampedRates_per_s;
    double damperOmega_rad_s = 0.0; ///< where k(omega), c(omega) and loss factors were taken
};

/// Damped (complex) modes: eigenvalues of the first-order system
/// [0 I; -J^-1 K, -J^-1 C] with the ring as its own DOF on k + c (both at `damperOmega_rad_s`),
/// absolute and relative viscous damping, and shaft loss factors eta as the equivalent viscous
/// damping eta k / omega at `damperOmega_rad_s` (> 0 required when any loss factor is set).
/// Unlike the undamped modes this shows whether the damper's ring moves (a damped ring mode)
/// or is practically locked. Eigen::EigenSolver; ComputationError when it fails.
[[nodiscard]] DampedModalResult computeDampedModes(const CrankshaftModel &model,
                                                   double damperOmega_rad_s);

} // namespace torsion::core
