#pragma once
// Campaign analysis: every included run analysed by the one run analysis (analyseRun, in
// parallel), then the campaign's figures (FigureSpec.h; the paper's Figs. 3-8 by default), fit
// quality and, for synthetic campaigns, the recovery check against the generator truth.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/campaign/FigureSpec.h>

#include <QJsonObject>
#include <QString>

#include <functional>
#include <limits>
#include <memory>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// One identified point: one order in one speed block of one run. The k/c result is the
/// project's one DamperPoint (RunAnalysis.h); the campaign adds its comparisons.
struct CampaignOrderPoint : DamperPoint
{
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double truthStiffness_Nm_per_rad = nan; ///< generator truth; NaN when the campaign has none
    double truthDamping_Nms_per_rad = nan;
    double computedCasingAmplitude_rad = nan; ///< model with the run's fluid law or constant k, c
    /// Its 1-sigma, first order (ResponseUncertainty.h) from the run's representative k, c
    /// errors, or from the fluid law's parameter covariance; NaN when unknown.
    double computedCasingAmplitudeStdErr_rad = nan;
    /// Near the natural frequency of its order in the run (CampaignAnalysisSettings::
    /// nearNaturalBand_Hz): the points behind the run's representative k, c and the
    /// StiffnessVsFrequency figures.
    bool nearNaturalFrequency = false;
};

/// Result of one run.
struct CampaignRunResult
{
    CampaignRun run;
    std::string resolvedPath;
    bool ok = false;
    std::string error; ///< why the run could not be analysed (ok == false)
    /// Import warnings (default loader) and the run analysis' warnings, in that order.
    std::vector<std::string> warnings;
    double kinematicViscosity_m2_s = 0.0; ///< RunOverrides precedence (resolveFluid); 0 = unknown
    double density_kg_m3 = 0.0;
    double ringInertia_kg_m2 = 0.0; ///< the inertia the identification used
    double temperature_K = 0.0;
    std::vector<CampaignOrderPoint> orders; ///< campaign orders (in their order) x speed blocks

    /// Representative k, c of the run: inverse-variance weighted mean over the well-conditioned,
    /// not tape-limited points near the natural frequency (CampaignAnalysisSettings::
    /// nearNaturalBand_Hz), with its 1-sigma uncertainty; tape-limited points are used only
    /// when no other point qualifies.
    double stiffness_Nm_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double dampingStdErr_Nms_per_rad = 0.0;
    int wellConditionedPoints = 0;
    /// Mean frequency of the points behind the representative k, c [Hz] (0 = none).
    double representativeFrequency_Hz = 0.0;
    /// The computed casing amplitudes come from the campaign's fluid law of this run's fluid
    /// (Campaign::fluidLaws) rather than from the representative constant k, c.
    bool computedFromFluidLaw = false;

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

    /// The whole run analysis (every tracked order, waveform, grids) when
    /// CampaignAnalysisControl::viewOutputs asked for view outputs; null otherwise.
    std::shared_ptr<const RunResult> detail;
};

/// k and c of one run and order, as the report tables give them: the inverse-variance weighted
/// mean over the order's points near its natural frequency (CampaignOrderPoint::
/// nearNaturalFrequency) that are not ill-conditioned, tape-limited points only when no other
/// point qualifies (as the run's representative k, c).
struct OrderSummary
{
    double order = 0.0;
    int points = 0;               ///< points behind the mean (0 = none qualified)
    bool tapeLimited = false;     ///< the mean rests on tape-limited points
    int illConditionedPoints = 0; ///< near-natural points left out as ill-conditioned
    double frequency_Hz = 0.0;    ///< mean frequency of the points
    double stiffness_Nm_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double dampingStdErr_Nms_per_rad = 0.0;
};

/// One OrderSummary per order of the run's points, in ascending order.
[[nodiscard]] std::vector<OrderSummary> orderSummaries(const CampaignRunResult &run);

/// One curve of a CasingAmplitudeVsSpeed figure: casing amplitude vs. speed of one run and order.
struct AmplitudeCurve
{
    std::string ring, fluid;
    RingSeries series = RingSeries::Standard;
    double kinematicViscosity_m2_s = 0.0;
    double order = 0.0;
    std::vector<double> speed_rpm;
    std::vector<double> measured_rad;
    std::vector<double> computed_rad;       ///< same speeds, model with the run's k, c (NaN = none)
    std::vector<double> computedStdErr_rad; ///< 1-sigma of computed_rad (NaN = unknown)
};

/// One point of a k or c figure. StiffnessVsFrequency: one identified block, x = frequency
/// [Hz]. StiffnessVsViscosity / DampingVsViscosity: the run's representative value, x =
/// kinematic viscosity [m^2/s], order 0.
struct FigurePoint
{
    std::string ring, fluid;
    RingSeries series = RingSeries::Standard;
    double kinematicViscosity_m2_s = 0.0;
    double ringInertia_kg_m2 = 0.0;
    double x = 0.0;
    double value = 0.0;  ///< k [N m/rad] or c [N m s/rad]
    double stdErr = 0.0; ///< 1 sigma, same unit
    double order = 0.0;
    /// The block's flag, or (representative values) the run had no well-conditioned point.
    bool illConditioned = false;
    /// An integer order of striped tapes (CampaignOrderPoint), or (representative values) the
    /// value rests on tape-limited points only.
    bool tapeLimited = false;
    std::string conditioningNote; ///< why it is ill-conditioned ("" otherwise)
};

/// A line of a fitted fluid law in a k or c figure (FluidFit.h, addFluidLawCurves), or the
/// Newtonian reference c = K_g rho nu. StiffnessVsFrequency: k of one ring and fluid over
/// frequency; the viscosity figures: one ring's k or c at each fluid's representative frequency,
/// over the fluids' nominal kinematic viscosity (the x of the points).
struct LawCurve
{
    std::string ring;
    std::string fluid; ///< StiffnessVsFrequency only ("" across fluids)
    RingSeries series = RingSeries::Standard;
    bool newtonian = false; ///< c = K_g rho nu with the nominal viscosity (Damping figures only)
    std::vector<double> x;
    std::vector<double> value; ///< k [N m/rad] or c [N m s/rad]
};

/// The data of one figure: curves (CasingAmplitudeVsSpeed) or points (the others), and the
/// fitted fluid laws' lines over the points (when the analysis fitted them).
struct FigureData
{
    FigureSpec spec;
    std::vector<AmplitudeCurve> curves;
    std::vector<FigurePoint> points;
    std::vector<LawCurve> lawCurves;
};

struct FluidFitResult;
struct MeasuredVsComputed;        // MeasuredVsComputed.h
struct MeasuredVsComputedRequest; // MeasuredVsComputed.h

/// Whole result.
struct CampaignResult
{
    std::string campaignName;
    bool synthetic = false;
    std::string syntheticLabel;
    std::vector<CampaignRunResult> runs; ///< included runs, in campaign order
    std::vector<FigureData> figures;     ///< one per Campaign::figures entry, in its order
    /// The fluid-law fit of the runs (default FluidFitSettings) when CampaignAnalysisControl::
    /// fitFluidLaws asked for it; its lines are then in the k, c figures' lawCurves.
    std::shared_ptr<const FluidFitResult> fluidFit;
    bool cancelled = false;
    double elapsed_s = 0.0;

    /// The figure with this spec id, or null.
    [[nodiscard]] const FigureData *figure(std::string_view id) const;
};

/// Controls of a campaign analysis.
struct CampaignAnalysisControl
{
    /// Called from worker threads after each run (must be thread-safe).
    ProgressCallback progress;
    /// Requested stop: no new run starts, running ones stop at their next block; the result
    /// then has cancelled = true and only the finished runs.
    std::stop_token stop;
    int threads = 0; ///< 0 = std::thread::hardware_concurrency()
    /// For the views: harmonics (steady runs), waveform, orderMap, campbell. When any is set,
    /// CampaignRunResult::detail holds the whole RunResult over every order; default none (then
    /// only the campaign's orders are analysed, at the same angle-domain rate: same points).
    RunOutputs viewOutputs{.harmonics = false};
    /// Reads a run (the GUI passes its document's cache, so a run is read once); called from
    /// worker threads. Empty = loadCampaignRun (whose import warnings reach the result; a
    /// custom loader reports its own).
    std::function<std::shared_ptr<const Run>(const CampaignRun &entry, const QString &resolvedPath)>
        loadRun;
    /// Also fit one fluid law per fluid (fitFluidLaws, default settings; a few ms) into
    /// CampaignResult::fluidFit and draw it in the k, c figures.
    bool fitFluidLaws = false;
    /// A run CSV pulse file of this size or more, read without `loadRun` or an import profile,
    /// is analysed straight from the file in bounded memory (analyseRunFile: the same numbers)
    /// when the outputs allow it (no harmonics); 0: every such file.
    long long streamFrom_bytes = kStreamFrom_bytes;
};

/// The one mapping of campaign settings to run settings: block, overlap and window of
/// `analysis`; orders = the sorted union of analysis.orders and defaultOrders() (the views show
/// every half order up to 12; the campaign keeps points at its own orders only); the typed
/// overrides of the run entry (ring inertia, viscosity, temperature) when `run` is given.
/// Throws InputError (field "window") for a window other than "hann" / "rectangular".
[[nodiscard]] RunAnalysisSettings runAnalysisSettings(const CampaignAnalysisSettings &analysis,
                                                      const CampaignRun *run = nullptr);

/// The figures of `specs` from analysed runs: a run enters a figure when it is ok and matches
/// the spec's series, rings and fluids filters. CasingAmplitudeVsSpeed: one curve per matching
/// run and order (ascending); StiffnessVsFrequency: every point near the natural frequency
/// (spec.order set: of that order only); the viscosity figures: one point per matching run.
[[nodiscard]] std::vector<FigureData> buildFigures(const std::vector<CampaignRunResult> &runs,
                                                   const std::vector<FigureSpec> &specs);

/// Analyses single runs of one campaign exactly as analyseCampaign does: the shaft-line model and
/// its excitation are built once, at construction (InputError for a bad model file). The batch
/// (CampaignBatch.h) analyses each run as its own unit of work with it. analyse() is
/// thread-safe.
class CampaignRunAnalyser
{
public:
    CampaignRunAnalyser(const Campaign &campaign, const QString &campaignPath);
    ~CampaignRunAnalyser();
    CampaignRunAnalyser(const CampaignRunAnalyser &) = delete;
    CampaignRunAnalyser &operator=(const CampaignRunAnalyser &) = delete;

    /// The run's result; a run that cannot be analysed gives ok = false and the error. Throws
    /// AnalysisCancelled when control.stop is requested during the run.
    [[nodiscard]] CampaignRunResult analyse(const CampaignRun &run,
                                            const CampaignAnalysisControl &control = {}) const;
    /// measuredVsComputed (MeasuredVsComputed.h) of `run`, analysed with view outputs (its
    /// detail tracks every order), with the campaign's shaft-line model and the run's damper
    /// (runDamperModel). Throws InputError when the run was not analysed (its error), has no
    /// detail or no k, c, or the model has no engine data or damper; what measuredVsComputed
    /// throws.
    [[nodiscard]] MeasuredVsComputed compare(const CampaignRunResult &run,
                                             const MeasuredVsComputedRequest &request) const;

private:
    struct Impl;
    std::unique_ptr<const Impl> m_impl;
};

/// The campaign result of runs already analysed (in campaign order): name, synthetic label and
/// the figures, as analyseCampaign gives them (cancelled = false, elapsed_s = 0, no fluid fit).
[[nodiscard]] CampaignResult assembleCampaignResult(const Campaign &campaign,
                                                    std::vector<CampaignRunResult> runs);

/// Analyses every included run of the campaign at `campaignPath` (already loaded as
/// `campaign`), in parallel (std::thread pool). A run that fails is reported in its result
/// (ok = false, error) and does not stop the others. Thread-safe; re-entrant.
[[nodiscard]] CampaignResult analyseCampaign(const Campaign &campaign, const QString &campaignPath,
                                             const CampaignAnalysisControl &control = {});

/// The `campaign --json` document: {"campaign", "synthetic", "synthetic_label", "runs": [...],
/// "figures": {<spec id>: [...]}}; each run holds its metadata keys, "warnings" and "orders"
/// (damperPointToJson() plus "computed_casing_amplitude_rad", "truth_stiffness_Nm_per_rad",
/// "truth_damping_Nms_per_rad" when the truth is known). Curves of a figure: ring, fluid,
/// order, speed_rpm, measured/computed_amplitude_rad; points: ring, fluid, x ("frequency_hz" or
/// "kinematic_viscosity_m2_s"), value and its uncertainty, ill_conditioned, and for
/// StiffnessVsFrequency order and tape_limited.
[[nodiscard]] QJsonObject campaignResultToJson(const CampaignResult &result);

/// One run's entry of `campaignResultToJson`'s "runs".
[[nodiscard]] QJsonObject campaignRunResultToJson(const CampaignRunResult &result);
/// The inverse: the result of the campaign's run `run` from its entry (every value the entry
/// holds, exactly: doubles round-trip through JSON). `detail` stays empty. Throws InputError
/// naming `file` and the JSON pointer below `pointer` of a bad field, or when the entry is of
/// another ring or fluid than `run`.
[[nodiscard]] CampaignRunResult campaignRunResultFromJson(const QJsonObject &object,
                                                          const CampaignRun &run,
                                                          const std::string &pointer,
                                                          const std::string &file);

} // namespace torsion::core
