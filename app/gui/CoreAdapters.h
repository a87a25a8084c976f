#pragma once
// Thin adapters from core results to the view-side data of torsion::widgets. They rearrange and
// relabel numbers (units, series letters, grids); every number comes from a core call.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/widgets/ViewData.h>

#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace torsion::app {

/// What the per-run views draw for one run.
struct RunViews
{
    QString path;
    widgets::WaveformData waveform;
    widgets::OrderSpectrumData spectrum; ///< at the block of largest casing response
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

/// Where a run's data come from: its file and import profile (nullopt = a native file), or
/// the run itself when already read.
struct RunSource
{
    QString path;
    std::optional<core::ImportProfile> profile;
    std::shared_ptr<const core::Run> loaded; ///< used instead of reading `path` when set
};

/// Loads the run (`source.loaded`, else core::loadRunFile with the profile; its warnings join
/// RunViews::warnings) and computes its waveform (both channels resampled on the casing's
/// mean rotation), order tracks, order map and Campbell grid with core calls. Pure and
/// thread-safe; cancellable through `control` (throws core::AnalysisCancelled).
[[nodiscard]] RunViews analyseRunForViews(const RunSource &source,
                                          const core::RunAnalysisSettings &settings,
                                          const CampbellOverlay &overlay,
                                          const core::AnalysisControl &control = {});
/// analyseRunForViews of a native run file.
[[nodiscard]] RunViews analyseRunForViews(const QString &path,
                                          const core::RunAnalysisSettings &settings,
                                          const CampbellOverlay &overlay,
                                          const core::AnalysisControl &control = {});

/// "value ± sigma" with sigma to two significant digits and the value to the same decimal
/// place (e.g. "53.2 ± 0.41", "10761 ± 19").
[[nodiscard]] QString formatWithUncertainty(double value, double sigma);

/// "P", "L" or "S".
[[nodiscard]] QString seriesLetter(core::RingSeries series);

/// Casing amplitude curves of every analysed run for `order` (measured per block, computed
/// with the run's identified k, c): the data behind Figs. 3/4 with any series and viscosity.
[[nodiscard]] widgets::AmplitudeCurveData amplitudeCurves(const core::CampaignResult &result,
                                                          double order);
/// The orders present in the campaign result, ascending.
[[nodiscard]] std::vector<double> resultOrders(const core::CampaignResult &result);

/// Figure tables (Figs. 5-8) as points: value/uncertainty go to k or c per `stiffness`;
/// x to frequency or viscosity per `xIsFrequency`. Series and ring inertia from the runs.
[[nodiscard]] widgets::DynamicCharacteristicsData
figurePoints(const std::vector<core::FigurePoint> &points, const core::CampaignResult &result,
             bool stiffness, bool xIsFrequency);

/// Every identified point of every run (all orders and blocks), for the free k/c explorer.
[[nodiscard]] widgets::DynamicCharacteristicsData allPoints(const core::CampaignResult &result);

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

} // namespace torsion::app
