#pragma once
// Measured against computed for one analysed run, one engine order and one place of the shaft
// line: the run's measured order track where the place is measured (the casing channel at the
// damper's casing station, the ring channel at the inertia ring), the transfer-matrix prediction
// with the run's own damper (the campaign's fluid law of its fluid when there is one, else its
// representative constant k, c: as for Figs. 3-4), the residual, and every shaft's vibratory
// torque and nominal shear stress at that order, each computed value with its first-order 1-sigma
// from the damper's uncertainty (PredictionUncertainty.h). The GUI's "Measured vs computed" tab
// and `torsionbench-cli compare` both call it.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/PredictionUncertainty.h>
#include <torsion/core/crankshaft/ResponseUncertainty.h>

#include <QJsonObject>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core {

/// The damper a run's predictions are made with, as the campaign analysis makes them
/// (CampaignRunResult::computedFromFluidLaw).
struct RunDamperModel
{
    /// The damper (law()) and its parameter uncertainty: constant k, c with the run's standard
    /// errors, or the fluid law shifted to the run's temperature in its ring's K_g.
    DamperUncertainty damper;
    bool fromFluidLaw = false;
    /// False for a fluid law stored without its covariance: computed values then have no
    /// stated uncertainty (NaN), never a zero one.
    bool uncertaintyKnown = true;
    double ringInertia_kg_m2 = 0.0; ///< the inertia the run's identification used
};

/// The damper of run `run` of `campaign`: the campaign's law of the run's fluid when it has one
/// and the run's ring has a K_g (a law at another temperature is shifted with the Arrhenius
/// factor of the default activation energy, *assumption*), else the run's representative k, c;
/// nullopt when the run is not ok or has neither (no well-conditioned point).
[[nodiscard]] std::optional<RunDamperModel> runDamperModel(const Campaign &campaign,
                                                           const CampaignRunResult &run);

/// First-order 1-sigma of a computed amplitude whose sensitivity is `s` at omega [rad/s], from
/// the damper's uncertainty: the run's standard errors of k and c, or the law's parameter
/// covariance; NaN when the uncertainty is not known.
[[nodiscard]] double computedAmplitudeStdErr(const ResponseSensitivity &s,
                                             const RunDamperModel &damper, double omega_rad_s);

/// What to compare.
struct MeasuredVsComputedRequest
{
    double order = 0.0; ///< engine order (> 0) the run was tracked at
    /// Station index in the model; -1 = the damper casing (the station the casing is measured
    /// at). Ignored when `ring` is set.
    int station = -1;
    bool ring = false; ///< the damper's inertia ring instead of a station
    /// Points of the computed curve, evenly over the run's speed range of this order (>= 2).
    int curvePoints = 201;
};

/// One shaft's load at the order, per curve speed.
struct ShaftOrderLoad
{
    std::string name;                    ///< ShaftPrediction::name
    double diameter_m{0};                ///< 0 = not given (then no shear stress)
    std::vector<double> torque_Nm;       ///< |T_n|
    std::vector<double> torqueStdErr_Nm; ///< 1-sigma (NaN = unknown)
    std::vector<double> shearStress_Pa;  ///< 16 |T_n| / (pi d^3); empty without diameter
    std::vector<double> shearStressStdErr_Pa;
};

struct MeasuredVsComputed
{
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();

    double order = 0.0;
    int station = -1;  ///< model station index; -1 for the ring
    bool ring = false; ///< the place is the inertia ring
    std::string place; ///< the station's name, or "inertia ring"
    /// The channel measured at the place ("" = the place is not measured: computed only, no
    /// residual).
    std::string measuredChannel;
    bool fromFluidLaw = false;
    double ringInertia_kg_m2 = 0.0;

    /// The run's blocks of this order with a measured amplitude, in ascending speed.
    std::vector<double> speed_rpm;
    std::vector<double> measured_rad;       ///< empty when the place is not measured
    std::vector<double> measuredStdErr_rad; ///< 1-sigma of each block (NaN = unknown)
    std::vector<double> computed_rad;       ///< the prediction at each block's speed
    std::vector<double> computedStdErr_rad; ///< its 1-sigma (NaN = unknown)
    std::vector<double> residual_rad;       ///< measured - computed (empty: not measured)
    std::vector<double> residualStdErr_rad; ///< hypot of the two 1-sigmas (NaN = unknown)
    double residualRms_rad = nan;           ///< over the blocks
    double residualRmsRelative = nan;       ///< residualRms_rad / RMS measured

    /// The computed curve over the blocks' speed range (request.curvePoints speeds).
    std::vector<double> curveSpeed_rpm;
    std::vector<double> curve_rad;
    std::vector<double> curveStdErr_rad;
    /// Every shaft at the order over curveSpeed_rpm.
    std::vector<ShaftOrderLoad> shafts;
};

/// Compares run `result` (its order tracks) with `model` (its damper's ring inertia replaced by
/// damper.ringInertia_kg_m2, its k, c by damper.damper) excited by `excitation` (built from the
/// same model). Throws InputError (field "order") when the order was not tracked in the run or
/// has no block, (field "station") for a station outside the model or the ring of a model
/// without damper, (field "/engine") when the model has no excitation; ComputationError at an
/// exactly singular frequency. Pure and thread-safe.
[[nodiscard]] MeasuredVsComputed
measuredVsComputed(const CrankshaftModel &model, const EngineExcitation &excitation,
                   const RunDamperModel &damper, const RunResult &result,
                   const std::string &casingChannel, const std::string &ringChannel,
                   const MeasuredVsComputedRequest &request);

/// The `compare --json` document of `comparison`: order, station, place, measured_channel,
/// computed_from ("fluid_law" / "representative_k_c"), the residual RMS, "blocks" (speed_rpm,
/// measured/computed/residual amplitude and their uncertainty), "curve" and "shafts".
[[nodiscard]] QJsonObject measuredVsComputedToJson(const MeasuredVsComputed &comparison);

} // namespace torsion::core
