#pragma once
// Campaign analysis: every included run order-tracked and identified (in parallel), then the
// tables behind the paper's Figs. 3-8, fit quality and, for synthetic campaigns, the recovery
// check against the generator truth.

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/DemoCampaign.h>

#include <QJsonObject>
#include <QString>

#include <atomic>
#include <limits>
#include <string>
#include <vector>

namespace torsion::core {

/// One identified point: one order in one speed block of one run (keys of `identify --json`).
struct CampaignOrderPoint
{
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double order = 0.0;
    double speed_rpm = 0.0;
    double frequency_Hz = 0.0;
    double casingAmplitude_rad = 0.0;
    double ringAmplitude_rad = 0.0;
    double amplitudeRatio = 0.0; ///< M = |Phi_d| / |Phi_p|
    double phaseLag_rad = 0.0;   ///< theta, ring behind casing positive
    double stiffness_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0; ///< 1 sigma
    double dampingStdErr_Nms_per_rad = 0.0;  ///< 1 sigma
    bool illConditioned = false;
    /// An integer order measured with striped tapes: it carries the tapes' uncorrectable
    /// low-order stripe-width error (revolution-synchronous, see signal/PulseDecoder.h), which
    /// is NOT in the stated uncertainty. Half orders are immune. Such points are reported but
    /// left out of the run's representative k, c when half-order points exist.
    bool tapeLimited = false;
    double truthStiffness_Nm_per_rad = nan; ///< NaN when the campaign has no truth
    double truthDamping_Nms_per_rad = nan;
    double computedCasingAmplitude_rad = nan; ///< model with the run's representative k, c
};

/// Result of one run.
struct CampaignRunResult
{
    CampaignRun run;
    std::string resolvedPath;
    bool ok = false;
    std::string error; ///< why the run could not be analysed (ok == false)
    double kinematicViscosity_m2_s = 0.0;
    double density_kg_m3 = 0.0;
    double ringInertia_kg_m2 = 0.0;
    double temperature_K = 0.0;
    std::vector<CampaignOrderPoint> orders; ///< one per order and speed block

    /// Representative k, c of the run: inverse-variance weighted mean over the well-conditioned,
    /// not tape-limited points near the natural frequency (CampaignAnalysisSettings::
    /// nearNaturalBand_Hz), with its 1-sigma uncertainty; tape-limited points are used only
    /// when no other point qualifies.
    double stiffness_Nm_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double dampingStdErr_Nms_per_rad = 0.0;
    int wellConditionedPoints = 0;

    /// Fit quality: RMS over points of (measured - computed casing amplitude) [rad], and the same
    /// relative to the RMS measured amplitude.
    double fitRms_rad = 0.0;
    double fitRmsRelative = 0.0;

    /// Recovery check (synthetic campaigns): over well-conditioned, not tape-limited points, the
    /// median of |identified - truth| / truth for k and c, and the fraction of points whose
    /// truth lies within 2 stated sigma (both k and c); the same medians over the tape-limited
    /// (integer-order) points separately. NaN without truth or without such points.
    double recoveryStiffnessMedianRelError = CampaignOrderPoint::nan;
    double recoveryDampingMedianRelError = CampaignOrderPoint::nan;
    double recoveryWithin2Sigma = CampaignOrderPoint::nan;
    double recoveryTapeLimitedStiffnessMedianRelError = CampaignOrderPoint::nan;
    double recoveryTapeLimitedDampingMedianRelError = CampaignOrderPoint::nan;
};

/// One curve of Fig. 3 / 4: casing amplitude vs. speed for one run and order.
struct AmplitudeCurve
{
    std::string ring, fluid;
    double order = 0.0;
    std::vector<double> speed_rpm;
    std::vector<double> measured_rad;
    std::vector<double> computed_rad; ///< same speeds, model with the run's k, c
};

/// One point of Figs. 5-8 (x = frequency [Hz] for Fig. 5, kinematic viscosity [m^2/s] else).
struct FigurePoint
{
    std::string ring, fluid;
    double x = 0.0;
    double value = 0.0;
    double uncertainty = 0.0;
    double order = 0.0;          ///< Fig. 5 only
    bool illConditioned = false; ///< Figs. 6-8: the run had no well-conditioned point
    bool tapeLimited = false;    ///< Fig. 5 only: integer order (see CampaignOrderPoint)
};

/// The data behind the paper's figures.
struct CampaignFigures
{
    std::vector<AmplitudeCurve> fig3PeripheralSeries;  ///< P series + S at fluid No.02 (0.10 m^2/s)
    std::vector<AmplitudeCurve> fig4LateralSeries;     ///< L series + S at fluid No.02
    std::vector<FigurePoint> fig5StiffnessVsFrequency; ///< ring No.03-L, every fluid
    std::vector<FigurePoint> fig6DampingVsViscosityP;  ///< P series + S
    std::vector<FigurePoint> fig7StiffnessVsViscosity; ///< every ring
    std::vector<FigurePoint> fig8DampingVsViscosity;   ///< every ring
};

/// Whole result.
struct CampaignResult
{
    std::string campaignName;
    bool synthetic = false;
    std::string syntheticLabel;
    std::vector<CampaignRunResult> runs; ///< included runs, in campaign order
    CampaignFigures figures;
    bool cancelled = false;
    double elapsed_s = 0.0;
};

/// Controls of a campaign analysis. `progress` is called from worker threads after each run
/// (thread-safe callback required); `cancel` is polled between runs (and inside long runs).
struct CampaignAnalysisControl
{
    ProgressCallback progress;
    const std::atomic<bool> *cancel = nullptr;
    int threads = 0; ///< 0 = std::thread::hardware_concurrency()
};

/// Analyses every included run of the campaign at `campaignPath` (already loaded as
/// `campaign`), in parallel (std::thread pool). A run that fails is reported in its result
/// (ok = false, error) and does not stop the others. Thread-safe; re-entrant.
[[nodiscard]] CampaignResult analyseCampaign(const Campaign &campaign, const QString &campaignPath,
                                             const CampaignAnalysisControl &control = {});

/// The `campaign --json` document: {"campaign", "synthetic", "synthetic_label", "runs": [...],
/// "figures": {...}}; each run holds its metadata keys and "orders" with the keys of
/// `identify --json` plus "speed_rpm", "truth_stiffness_Nm_per_rad",
/// "truth_damping_Nms_per_rad" (when the truth is known).
[[nodiscard]] QJsonObject campaignResultToJson(const CampaignResult &result);

} // namespace torsion::core
