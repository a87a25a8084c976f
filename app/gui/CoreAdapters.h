#pragma once
// Thin adapters from core results to the view-side data of torsion::widgets. They rearrange and
// relabel numbers (units, series letters, grids); every number comes from a core call.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>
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

/// Computes the waveform (both channels resampled on the casing's mean rotation), order
/// tracks, order map and Campbell grid of `run` (named `name` in the views) with core calls.
/// Pure and thread-safe; cancellable through `control` (throws core::AnalysisCancelled).
[[nodiscard]] RunViews analyseRunForViews(const core::Run &run, const QString &name,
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

/// The shaft line of `model` with its modes (core computeModes, ring on its spring) and the
/// receptance at the damper casing (core TransferMatrixSolver) from 10 to 1000 Hz.
[[nodiscard]] widgets::ShaftModelData shaftModelData(const core::CrankshaftModel &model);

/// Writes the editable values of `data` (inertias, damping, stiffness, damper k, c, ring
/// inertia) back into `model`. Station count must match.
void applyShaftModelData(core::CrankshaftModel &model, const widgets::ShaftModelData &data);

} // namespace torsion::app
