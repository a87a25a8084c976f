#include "CoreAdapters.h"

#include <torsion/core/analysis/RunCuts.h>
#include <torsion/core/crankshaft/Campbell.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelSummary.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace torsion::app {

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

const core::ChannelTracks *channel(const core::RunTracks &tracks, const std::string &name)
{
    for (const core::ChannelTracks &c : tracks.channels)
        if (c.channel == name)
            return &c;
    return nullptr;
}

/// A view grid sharing the core grid's values.
widgets::OrderMapData gridOf(const std::shared_ptr<const core::RunResult> &result,
                             const core::AmplitudeGrid &grid, widgets::OrderMapData::YKind kind,
                             const QString &name, const CampbellOverlay &overlay)
{
    widgets::OrderMapData d;
    d.runName = name;
    d.yKind = kind;
    d.orders = overlay.orders;
    d.naturalFrequencies_Hz = overlay.naturalFrequencies_Hz;
    d.resonances = overlay.resonances;
    d.speed_rpm = grid.speed_rpm;
    if (grid.empty())
        return d;
    d.yMin = grid.yMin;
    d.yMax = grid.yMax;
    d.rows = grid.rows;
    // The same layout ([row * columns + column]); shared with the result, not copied.
    d.amplitude = widgets::SharedVector(result, &grid.amplitude_rad);
    return d;
}

widgets::WaveformData waveformOf(const std::shared_ptr<const core::RunResult> &result,
                                 const QString &name)
{
    const core::RunWaveform &w = result->waveform;
    widgets::WaveformData d;
    d.runName = name;
    d.time_s = widgets::SharedVector(result, &w.time_s);
    d.casing_rad = widgets::SharedVector(result, &w.casing_rad);
    d.ring_rad = widgets::SharedVector(result, &w.ring_rad);
    // Evenly spaced (RunWaveform::crankAngle_rad): an hour-long run's axis is not stored.
    constexpr double degPerRad = 180.0 / std::numbers::pi;
    d.crankAngle_deg =
        widgets::EvenlySpaced{w.startAngle_rad * degPerRad, w.angleStep_rad * degPerRad};
    d.cycleMeanRemoved = w.cycleMeanRemoved;
    return d;
}

} // namespace

QString formatWithUncertainty(double value, double sigma)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    if (!(sigma > 0.0) || !std::isfinite(sigma))
        return QString::number(value, 'g', 5);
    // Decimals so that sigma shows two significant digits.
    const int decimals = std::max(0, 1 - int(std::floor(std::log10(sigma))));
    return QStringLiteral("%1 ± %2").arg(value, 0, 'f', decimals).arg(sigma, 0, 'f', decimals);
}

QString seriesLetter(core::RingSeries series)
{
    switch (series) {
    case core::RingSeries::LateralGap:
        return QStringLiteral("L");
    case core::RingSeries::PeripheralGap:
        return QStringLiteral("P");
    case core::RingSeries::Standard:
        break;
    }
    return QStringLiteral("S");
}

CampbellOverlay campbellOverlay(const core::CrankshaftModel &model,
                                const std::vector<double> &orders, double speedMin_rpm,
                                double speedMax_rpm)
{
    CampbellOverlay o;
    o.orders = orders;
    std::vector<double> speeds;
    for (int i = 0; i <= 200; ++i)
        speeds.push_back(speedMin_rpm + (speedMax_rpm - speedMin_rpm) * i / 200.0);
    const core::EngineExcitation excitation(model);
    const core::CampbellData c = core::campbellData(model, excitation, orders, speeds);
    o.naturalFrequencies_Hz = c.naturalFrequencies_Hz;
    // Resonances where the model's forced response of each order peaks (not where an order line
    // crosses an undamped natural frequency: a viscous damper's heavily damped ring mode moves
    // the peak well away from every undamped frequency). A maximum at the end of the speed range
    // is no resonance.
    for (const core::OrderPeak &p : c.peaks) {
        if (!(p.speed_rpm > speeds.front() && p.speed_rpm < speeds.back()))
            continue;
        o.resonances.push_back(
            {p.speed_rpm, p.order * p.speed_rpm / 60.0, p.order,
             QCoreApplication::translate("torsion::app::CoreAdapters", "order %1 peak (model)")
                 .arg(p.order)});
    }
    return o;
}

core::RunOutputs viewOutputs()
{
    core::RunOutputs o;
    o.harmonics = false; // the views draw tracks, also of a steady run
    o.waveform = true;
    o.orderMap = true;
    o.campbell = true;
    return o;
}

widgets::OrderSpectrumData spectrumAtBlock(const core::RunResult &result,
                                           const std::string &casingChannel,
                                           const std::string &ringChannel, size_t block)
{
    widgets::OrderSpectrumData d;
    const core::ChannelTracks *casing = channel(result.tracks, casingChannel);
    const core::ChannelTracks *ring = channel(result.tracks, ringChannel);
    if (!casing)
        return d;
    for (size_t k = 0; k < casing->tracks.size(); ++k) {
        const core::OrderTrack &c = casing->tracks[k];
        const core::OrderTrack *r = ring && k < ring->tracks.size() ? &ring->tracks[k] : nullptr;
        if (block >= c.amplitude_rad.size())
            continue;
        d.meanSpeed_rpm = c.speed_rpm[block];
        d.order.push_back(c.order);
        d.casingAmplitude_rad.push_back(c.amplitude_rad[block]);
        d.casingPhase_rad.push_back(c.phase_rad[block]);
        if (r && block < r->amplitude_rad.size()) {
            d.ringAmplitude_rad.push_back(r->amplitude_rad[block]);
            d.ringPhase_rad.push_back(r->phase_rad[block]);
        }
    }
    return d;
}

RunViews runViews(std::shared_ptr<const core::RunResult> result, const QString &name,
                  const std::string &casingChannel, const std::string &ringChannel,
                  const CampbellOverlay &overlay)
{
    RunViews v;
    v.path = qs(result->file);
    v.result = result;
    v.casingChannel = casingChannel;
    v.ringChannel = ringChannel;
    for (const std::string &w : result->warnings)
        v.warnings.push_back(qs(w));
    v.waveform = waveformOf(result, name);
    v.orderMap =
        gridOf(result, result->orderMap, widgets::OrderMapData::YKind::Order, name, overlay);
    v.campbell =
        gridOf(result, result->campbell, widgets::OrderMapData::YKind::Frequency_Hz, name, overlay);
    v.spectrum = spectrumAtBlock(*result, casingChannel, ringChannel, result->peakBlock);
    v.spectrum.runName = name;
    v.tracks.runName = name;
    const core::ChannelTracks *casing = channel(result->tracks, casingChannel);
    const core::ChannelTracks *ring = channel(result->tracks, ringChannel);
    if (!casing)
        return v;
    for (size_t k = 0; k < casing->tracks.size(); ++k) {
        const core::OrderTrack &c = casing->tracks[k];
        const core::OrderTrack *r = ring && k < ring->tracks.size() ? &ring->tracks[k] : nullptr;
        v.tracks.tracks.push_back({c.order, c.speed_rpm, c.amplitude_rad,
                                   r ? r->amplitude_rad : std::vector<double>(), c.phase_rad,
                                   r ? r->phase_rad : std::vector<double>()});
    }
    return v;
}

namespace {

/// The casing's order map (blocks, speeds, bins) of the run, or InputError.
const core::OrderMap &casingMapOf(const RunViews &views)
{
    const core::OrderMap *map = core::channelMap(*views.result, views.casingChannel);
    if (!map)
        throw core::InputError({views.result->file, 0, 0, views.casingChannel},
                               "the run has no order map (no analysis blocks) to cut from");
    return *map;
}

} // namespace

widgets::OrderSpectrumData spectrumAtSpeed(const RunViews &views, double speed_rpm)
{
    widgets::OrderSpectrumData d =
        spectrumAtBlock(*views.result, views.casingChannel, views.ringChannel,
                        core::nearestBlock(casingMapOf(views).speed_rpm, speed_rpm));
    d.runName = views.spectrum.runName;
    return d;
}

widgets::OrderTrackData orderCut(const RunViews &views, double order)
{
    const core::OrderTrack c = core::cutOrder(casingMapOf(views), order);
    widgets::OrderTrackData d;
    d.runName = views.tracks.runName;
    widgets::OrderTrackData::Track t{c.order, c.speed_rpm, c.amplitude_rad, {}, c.phase_rad, {}};
    if (const core::OrderMap *ring = core::channelMap(*views.result, views.ringChannel)) {
        const core::OrderTrack r = core::cutOrder(*ring, order);
        t.ringAmplitude_rad = r.amplitude_rad;
        t.ringPhase_rad = r.phase_rad;
    }
    d.tracks.push_back(std::move(t));
    return d;
}

double speedAtTime(const RunViews &views, double time_s)
{
    const core::OrderMap *map = core::channelMap(*views.result, views.casingChannel);
    return map ? core::speedAtTime(*map, time_s) : std::nan("");
}

std::vector<double> timesAtSpeed(const RunViews &views, double speed_rpm)
{
    const core::OrderMap *map = core::channelMap(*views.result, views.casingChannel);
    return map ? core::timesAtSpeed(*map, speed_rpm) : std::vector<double>();
}

std::vector<double> figureOrders(const core::FigureData &figure)
{
    std::vector<double> out;
    for (const core::AmplitudeCurve &c : figure.curves)
        if (std::find(out.begin(), out.end(), c.order) == out.end())
            out.push_back(c.order);
    std::sort(out.begin(), out.end());
    return out;
}

widgets::AmplitudeCurveData amplitudeCurves(const core::FigureData &figure, double order)
{
    widgets::AmplitudeCurveData d;
    d.order = order;
    for (const core::AmplitudeCurve &c : figure.curves) {
        if (c.order != order)
            continue;
        widgets::AmplitudeCurve v;
        v.ring = qs(c.ring);
        v.series = seriesLetter(c.series);
        v.viscosity_m2_per_s = c.kinematicViscosity_m2_s;
        v.measuredSpeed_rpm = c.speed_rpm;
        v.measuredAmplitude_rad = c.measured_rad;
        // The prediction where the model gave one (NaN where it could not).
        for (size_t i = 0; i < c.speed_rpm.size() && i < c.computed_rad.size(); ++i)
            if (std::isfinite(c.computed_rad[i])) {
                v.computedSpeed_rpm.push_back(c.speed_rpm[i]);
                v.computedAmplitude_rad.push_back(c.computed_rad[i]);
                v.computedStdErr_rad.push_back(
                    i < c.computedStdErr_rad.size() ? c.computedStdErr_rad[i] : std::nan(""));
            }
        d.curves.push_back(std::move(v));
    }
    return d;
}

widgets::DynamicCharacteristicsData figurePoints(const core::FigureData &figure)
{
    const bool stiffness = figure.spec.quantity != core::FigureQuantity::DampingVsViscosity;
    const bool xIsFrequency = figure.spec.quantity == core::FigureQuantity::StiffnessVsFrequency;
    widgets::DynamicCharacteristicsData d;
    for (const core::FigurePoint &f : figure.points) {
        widgets::DynamicPoint p;
        // k vs frequency has one colour per run (ring / fluid), the others one per ring.
        p.ring = xIsFrequency ? QStringLiteral("%1 / %2").arg(qs(f.ring), qs(f.fluid)) : qs(f.ring);
        p.series = seriesLetter(f.series);
        p.order = f.order;
        p.viscosity_m2_per_s = f.kinematicViscosity_m2_s;
        if (xIsFrequency)
            p.frequency_Hz = f.x;
        (stiffness ? p.k_Nm_per_rad : p.c_Nms_per_rad) = f.value;
        (stiffness ? p.kStdErr_Nm_per_rad : p.cStdErr_Nms_per_rad) = f.stdErr;
        p.illConditioned = f.illConditioned;
        p.tapeLimited = f.tapeLimited;
        p.reason = qs(f.conditioningNote);
        d.points.push_back(std::move(p));
    }
    for (const core::LawCurve &c : figure.lawCurves) {
        widgets::LawLine l;
        l.ring = xIsFrequency ? QStringLiteral("%1 / %2").arg(qs(c.ring), qs(c.fluid)) : qs(c.ring);
        l.series = seriesLetter(c.series);
        l.stiffness = stiffness;
        l.overFrequency = xIsFrequency;
        l.newtonian = c.newtonian;
        l.x = c.x;
        l.y = c.value;
        d.lines.push_back(std::move(l));
    }
    return d;
}

widgets::FitResidualData fitResiduals(const core::FluidFitResult &fit)
{
    widgets::FitResidualData d;
    for (const core::FluidLawFit &f : fit.fluids) {
        if (!f.ok)
            continue;
        d.fluids << qs(f.fluid);
        for (const core::FluidFitPoint &p : f.points)
            d.points.push_back({qs(f.fluid), qs(p.ring), p.order, p.frequency_Hz, p.stiffnessPull(),
                                p.dampingPull()});
    }
    return d;
}

widgets::ShaftModelData shaftModelData(const core::CrankshaftModel &model)
{
    const core::ModelSummary summary = core::summariseModel(model);
    widgets::ShaftModelData d;
    for (const core::Station &s : model.stations)
        d.stations.push_back({qs(s.name), s.inertia_kg_m2, s.damping_Nms_per_rad});
    for (const core::Shaft &s : model.shafts)
        d.shafts.push_back({s.stiffness_Nm_per_rad, s.damping_Nms_per_rad});
    d.damperStation = summary.damperStation;
    if (model.damper) {
        d.ringInertia_kg_m2 = model.damper->ringInertia_kg_m2;
        d.damperStiffness_Nm_per_rad = summary.damperStiffness_Nm_per_rad;
        d.damperDamping_Nms_per_rad = summary.damperDamping_Nms_per_rad;
        d.damperFrequency_Hz = summary.damperFrequency_Hz;
        d.damperFromFluidLaw = summary.damperFromFluidLaw;
    }
    for (const core::ModelMode &m : summary.modes)
        d.modes.push_back({m.frequency_Hz, m.shape, m.ringAmplitude});
    d.frfFrequency_Hz = summary.frfFrequency_Hz;
    d.frfAmplitude_rad_per_Nm = summary.frfReceptance_rad_per_Nm;
    return d;
}

core::PredictionRequest shaftLoadRequest()
{
    core::PredictionRequest request;
    for (int k = 1; k <= 24; ++k)
        request.orders.push_back(0.5 * k);
    for (int speed = 1000; speed <= 3000; speed += 10)
        request.speeds_rpm.push_back(speed);
    return request;
}

widgets::ShaftLoadData shaftLoadData(const core::Prediction &prediction)
{
    widgets::ShaftLoadData d;
    d.speed_rpm = prediction.sweep.speeds_rpm;
    for (const core::ShaftPrediction &s : prediction.shafts) {
        widgets::ShaftLoadData::Shaft shaft{qs(s.name), s.vibratoryTorque_Nm, {}};
        for (double stress_Pa : s.shearStress_Pa)
            shaft.shearStress_MPa.push_back(stress_Pa * 1e-6);
        d.shafts.push_back(std::move(shaft));
    }
    d.note = QCoreApplication::translate("torsion::app::CoreAdapters",
                                         "synthesised over orders %1 to %2")
                 .arg(prediction.sweep.orders.empty() ? 0.0 : prediction.sweep.orders.front())
                 .arg(prediction.sweep.orders.empty() ? 0.0 : prediction.sweep.orders.back());
    return d;
}

widgets::ShaftLoadData shaftLoadData(const core::CrankshaftModel &model)
{
    if (!model.engine) {
        widgets::ShaftLoadData d;
        d.note = QCoreApplication::translate("torsion::app::CoreAdapters",
                                             "The model has no engine data: no excitation.");
        return d;
    }
    const core::EngineExcitation excitation(model);
    return shaftLoadData(core::predictResponse(model, excitation, shaftLoadRequest()));
}

widgets::MeasuredComputedData
measuredComputedData(const core::Campaign &campaign, const core::CrankshaftModel &model,
                     const QString &modelDir, const core::CampaignRunResult *run,
                     const RunViews *views, const core::MeasuredVsComputedRequest &request)
{
    const auto tr = [](const char *text) {
        return QCoreApplication::translate("torsion::app::CoreAdapters", text);
    };
    widgets::MeasuredComputedData d;
    d.order = request.order;
    if (!views || !views->result) {
        d.note = tr("Choose a run in the browser.");
        return d;
    }
    d.runName = views->tracks.runName;
    if (!run || !run->ok) {
        d.note = tr("Analyse the campaign (Analysis > Analyse campaign) first: the computed "
                    "curve uses this run's identified k, c.");
        return d;
    }
    const std::optional<core::RunDamperModel> damper = core::runDamperModel(campaign, *run);
    if (!damper) {
        d.note = tr("This run has no well-conditioned k, c near a natural frequency and its fluid "
                    "has no law: there is no damper to compute with.");
        return d;
    }
    if (!model.engine || !model.damper) {
        d.note = tr("The shaft-line model has no engine data or no damper: nothing to compute.");
        return d;
    }
    core::MeasuredVsComputed c;
    try {
        const core::EngineExcitation excitation(model, modelDir);
        c = core::measuredVsComputed(model, excitation, *damper, *views->result,
                                     views->casingChannel, views->ringChannel, request);
    } catch (const std::exception &e) {
        d.note = QString::fromUtf8(e.what());
        return d;
    }
    d.place = c.ring ? tr("inertia ring") : qs(c.place);
    d.measuredChannel = qs(c.measuredChannel);
    d.computedFrom = c.fromFluidLaw
                         ? tr("the fluid law of %1").arg(qs(run->run.fluid))
                         : tr("k = %1 N m/rad, c = %2 N m s/rad")
                               .arg(formatWithUncertainty(run->stiffness_Nm_per_rad,
                                                          run->stiffnessStdErr_Nm_per_rad),
                                    formatWithUncertainty(run->damping_Nms_per_rad,
                                                          run->dampingStdErr_Nms_per_rad));
    d.speed_rpm = c.speed_rpm;
    d.measured_rad = c.measured_rad;
    d.measuredStdErr_rad = c.measuredStdErr_rad;
    d.computed_rad = c.computed_rad;
    d.computedStdErr_rad = c.computedStdErr_rad;
    d.residual_rad = c.residual_rad;
    d.residualStdErr_rad = c.residualStdErr_rad;
    d.residualRms_rad = c.residualRms_rad;
    d.residualRmsRelative = c.residualRmsRelative;
    d.curveSpeed_rpm = c.curveSpeed_rpm;
    d.curve_rad = c.curve_rad;
    d.curveStdErr_rad = c.curveStdErr_rad;
    d.loads.speed_rpm = c.curveSpeed_rpm;
    for (const core::ShaftOrderLoad &s : c.shafts) {
        widgets::ShaftLoadData::Shaft shaft{qs(s.name), s.torque_Nm, {}};
        for (double stress_Pa : s.shearStress_Pa)
            shaft.shearStress_MPa.push_back(stress_Pa * 1e-6);
        d.loads.shafts.push_back(std::move(shaft));
    }
    d.loads.note = tr("order %1 alone, with this run's damper").arg(c.order);
    return d;
}

widgets::DesignPlotData designPlotData(const core::DesignResult &result)
{
    widgets::DesignPlotData d;
    double scale = 1.0;
    switch (result.objective) {
    case core::DesignObjective::PeakStress:
        d.objectiveTitle =
            QCoreApplication::translate("torsion::app::CoreAdapters", "Peak shear stress [MPa]");
        scale = 1e-6;
        break;
    case core::DesignObjective::PeakAmplitude:
        d.objectiveTitle = QCoreApplication::translate("torsion::app::CoreAdapters",
                                                       "Peak casing amplitude [mrad]");
        scale = 1e3;
        break;
    case core::DesignObjective::HeatLoad:
        d.objectiveTitle =
            QCoreApplication::translate("torsion::app::CoreAdapters", "Peak heat load [W/m^2]");
        break;
    case core::DesignObjective::PeakFrf:
        d.objectiveTitle = QCoreApplication::translate("torsion::app::CoreAdapters",
                                                       "Peak receptance [rad/(N m)]");
        break;
    }
    const bool byMass = std::isfinite(result.reference.ringMass_kg);
    d.sizeTitle =
        byMass ? QCoreApplication::translate("torsion::app::CoreAdapters", "Ring mass [kg]")
               : QCoreApplication::translate("torsion::app::CoreAdapters", "Ring inertia [kg m^2]");
    for (const std::string &v : result.variables)
        d.variables << QString::fromStdString(v);
    auto point = [&](const core::DesignPoint &p) {
        widgets::DesignPlotData::Point q;
        q.size = byMass ? p.ringMass_kg : p.ringInertia_kg_m2;
        q.objective = p.objective * scale;
        q.heatLoad_W_per_m2 = p.peakHeatLoad_W_per_m2;
        q.feasible = p.feasible;
        q.values = p.values;
        q.fluid = QString::fromStdString(p.fluid);
        q.status = p.feasible
                       ? QCoreApplication::translate("torsion::app::CoreAdapters", "feasible")
                       : QString::fromStdString(p.violation);
        return q;
    };
    for (const core::DesignPoint &p : result.designs)
        d.points.push_back(point(p));
    for (std::size_t i : result.pareto)
        d.points[i].pareto = true;
    d.reference = point(result.reference);
    d.best = result.best;
    std::size_t feasible = 0;
    for (const core::DesignPoint &p : result.designs)
        feasible += p.feasible ? 1 : 0;
    d.note = QCoreApplication::translate(
                 "torsion::app::CoreAdapters",
                 "%1 designs, %2 feasible, %3 on the Pareto front; heat-load limit %4 W/m^2")
                 .arg(result.designs.size())
                 .arg(feasible)
                 .arg(result.pareto.size())
                 .arg(result.heatLoadLimit_W_per_m2, 0, 'f', 0);
    return d;
}

} // namespace torsion::app
