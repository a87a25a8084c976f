#pragma once
// Thin adapters from core results to the view-side data of torsion::widgets. They only map:
// units, labels, the layout of arrays; every number comes from a core result.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/DesignSearch.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/widgets/ViewData.h>

#include <QString>
#include <QStringList>

#include <memory>
#include <string>
#include <vector>

namespace torsion::app {

/// What the per-run views draw for one run: a mapping of its core::RunResult (the waveform and
/// the grids share the result's vectors, no copy).
struct RunViews
{
    QString path;
    std::shared_ptr<const core::RunResult> result; ///< what the views map
    std::string casingChannel;                     ///< the channels the views show
    std::string ringChannel;
    widgets::WaveformData waveform;
    widgets::OrderSpectrumData spectrum; ///< the tracks at result->peakBlock
    widgets::OrderTrackData tracks;
    widgets::OrderMapData orderMap; ///< casing, y = order
    widgets::OrderMapData campbell; ///< casing, y = frequency, with the model's lines
    QStringList warnings;
};

/// Model lines of the Campbell diagram (natural frequencies, crossings as resonance markers).
struct CampbellOverlay
{
    std::vector<double> orders;
    std::vector<double> naturalFrequencies_Hz;
    std::vector<widgets::ResonanceMarker> resonances;
};

/// Natural frequencies and order x mode crossings of `model` over `speeds_rpm` (core
/// campbellData). Throws what core throws.
[[nodiscard]] CampbellOverlay campbellOverlay(const core::CrankshaftModel &model,
                                              const std::vector<double> &orders,
                                              double speedMin_rpm, double speedMax_rpm);

/// The outputs of core::analyseRun the per-run views draw (the campaign analysis keeps them
/// per run as CampaignRunResult::detail, a run analysed for the views alone gets the same).
[[nodiscard]] core::RunOutputs viewOutputs();

/// Maps an analysed run onto the per-run views (named `name`): waveform (crank angle in
/// degrees), spectrum = the tracks of channels `casingChannel` / `ringChannel` at
/// result->peakBlock, the tracks, the order-map and Campbell grids plus `overlay`. Only maps.
[[nodiscard]] RunViews runViews(std::shared_ptr<const core::RunResult> result, const QString &name,
                                const std::string &casingChannel, const std::string &ringChannel,
                                const CampbellOverlay &overlay);

/// The order spectrum of both channels at analysis block `block`: the tracks of every tracked
/// order there (nothing when the casing was not tracked). runName is left empty.
[[nodiscard]] widgets::OrderSpectrumData spectrumAtBlock(const core::RunResult &result,
                                                         const std::string &casingChannel,
                                                         const std::string &ringChannel,
                                                         size_t block);
/// The spectrum of `views`' run at the block whose speed is nearest `speed_rpm` (core
/// nearestBlock over the casing's blocks). Throws InputError when the run has no blocks.
[[nodiscard]] widgets::OrderSpectrumData spectrumAtSpeed(const RunViews &views, double speed_rpm);
/// One track: amplitude and phase of the order-map bin nearest `order` against speed, casing
/// and (when its map is there) ring, from core cutOrder. Throws what core throws.
[[nodiscard]] widgets::OrderTrackData orderCut(const RunViews &views, double order);
/// The run's speed [r/min] at `time_s` and the instants [s] it passes `speed_rpm` (core
/// speedAtTime / timesAtSpeed on the casing's speed trace); NaN / none without blocks.
[[nodiscard]] double speedAtTime(const RunViews &views, double time_s);
[[nodiscard]] std::vector<double> timesAtSpeed(const RunViews &views, double speed_rpm);

/// "value ± sigma" with sigma to two significant digits and the value to the same decimal
/// place (e.g. "53.2 ± 0.41", "10761 ± 19").
[[nodiscard]] QString formatWithUncertainty(double value, double sigma);

/// "P", "L" or "S".
[[nodiscard]] QString seriesLetter(core::RingSeries series);

/// The curves of `figure` at `order` (its FigureData::curves of that order), in core's order.
[[nodiscard]] widgets::AmplitudeCurveData amplitudeCurves(const core::FigureData &figure,
                                                          double order);
/// The orders of the figure's curves, ascending.
[[nodiscard]] std::vector<double> figureOrders(const core::FigureData &figure);

/// The points of a k/c figure: value and standard error go to k or c, x to frequency or
/// viscosity, both by the figure's quantity; the reason shown is the point's conditioning note.
[[nodiscard]] widgets::DynamicCharacteristicsData figurePoints(const core::FigureData &figure);
/// The normalised residuals of every fitted fluid (ok fits only), in the fit's fluid order.
[[nodiscard]] widgets::FitResidualData fitResiduals(const core::FluidFitResult &fit);

/// The shaft line of `model` (its editable values) with what core summariseModel computes: the
/// modes (ring on its spring), the damper's k, c at the first natural frequency and the
/// receptance at the damper casing from 10 to 1000 Hz. Throws what core throws.
[[nodiscard]] widgets::ShaftModelData shaftModelData(const core::CrankshaftModel &model);

/// Engine speeds and orders of the shaft-load view (those of `torsionbench-cli predict`):
/// 1000-3000 r/min in 10 r/min steps, orders 0.5 to 12 in half orders, the damper casing.
[[nodiscard]] core::PredictionRequest shaftLoadRequest();

/// Vibratory torque [N m] and nominal shear stress [MPa] of every shaft of `prediction`, per
/// speed (a mapping: names, Pa -> MPa).
[[nodiscard]] widgets::ShaftLoadData shaftLoadData(const core::Prediction &prediction);

/// shaftLoadData of core predictResponse of `model` with its own excitation over
/// shaftLoadRequest(); without engine data no shafts and a note saying why. Throws what core
/// throws.
[[nodiscard]] widgets::ShaftLoadData shaftLoadData(const core::CrankshaftModel &model);

/// The "Measured vs computed" tab's data: core measuredVsComputed of the run of `views` with
/// `model` (its excitation files relative to `modelDir`) and the damper core runDamperModel gives
/// `run` (its campaign analysis result; null when it has none) in `campaign`, mapped (Pa -> MPa).
/// When it cannot be made, only runName and a note saying why (and what to do). Never throws.
[[nodiscard]] widgets::MeasuredComputedData
measuredComputedData(const core::Campaign &campaign, const core::CrankshaftModel &model,
                     const QString &modelDir, const core::CampaignRunResult *run,
                     const RunViews *views, const core::MeasuredVsComputedRequest &request);

/// The design search's result for the Design tab: objective in display units (MPa, mrad, W/m^2,
/// rad/(N m)), ring mass (or inertia without ring geometry), feasibility and the Pareto front.
[[nodiscard]] widgets::DesignPlotData designPlotData(const core::DesignResult &result);

} // namespace torsion::app
