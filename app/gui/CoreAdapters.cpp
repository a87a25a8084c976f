#include "CoreAdapters.h"

#include <torsion/core/crankshaft/Campbell.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/FreeVibration.h>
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
    auto deg = std::make_shared<std::vector<double>>(w.crankAngle_rad.size());
    std::transform(w.crankAngle_rad.begin(), w.crankAngle_rad.end(), deg->begin(),
                   [](double rad) { return rad * 180.0 / std::numbers::pi; });
    d.crankAngle_deg = std::move(deg);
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

RunViews runViews(std::shared_ptr<const core::RunResult> result, const QString &name,
                  const std::string &casingChannel, const std::string &ringChannel,
                  const CampbellOverlay &overlay)
{
    RunViews v;
    v.path = qs(result->file);
    v.result = result;
    for (const std::string &w : result->warnings)
        v.warnings.push_back(qs(w));
    v.waveform = waveformOf(result, name);
    v.orderMap =
        gridOf(result, result->orderMap, widgets::OrderMapData::YKind::Order, name, overlay);
    v.campbell =
        gridOf(result, result->campbell, widgets::OrderMapData::YKind::Frequency_Hz, name, overlay);
    const core::ChannelTracks *casing = channel(result->tracks, casingChannel);
    const core::ChannelTracks *ring = channel(result->tracks, ringChannel);
    v.tracks.runName = name;
    v.spectrum.runName = name;
    if (!casing)
        return v;
    const auto ringTrack = [ring](size_t k) -> const core::OrderTrack * {
        return ring && k < ring->tracks.size() ? &ring->tracks[k] : nullptr;
    };
    const size_t b = result->peakBlock;
    for (size_t k = 0; k < casing->tracks.size(); ++k) {
        const core::OrderTrack &c = casing->tracks[k];
        const core::OrderTrack *r = ringTrack(k);
        v.tracks.tracks.push_back(
            {c.order, c.speed_rpm, c.amplitude_rad, r ? r->amplitude_rad : std::vector<double>()});
        if (b >= c.amplitude_rad.size())
            continue;
        v.spectrum.meanSpeed_rpm = c.speed_rpm[b];
        v.spectrum.order.push_back(c.order);
        v.spectrum.casingAmplitude_rad.push_back(c.amplitude_rad[b]);
        v.spectrum.casingPhase_rad.push_back(c.phase_rad[b]);
        if (r && b < r->amplitude_rad.size()) {
            v.spectrum.ringAmplitude_rad.push_back(r->amplitude_rad[b]);
            v.spectrum.ringPhase_rad.push_back(r->phase_rad[b]);
        }
    }
    return v;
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
    return d;
}

widgets::ShaftModelData shaftModelData(const core::CrankshaftModel &model)
{
    widgets::ShaftModelData d;
    for (const core::Station &s : model.stations)
        d.stations.push_back({qs(s.name), s.inertia_kg_m2, s.damping_Nms_per_rad});
    for (const core::Shaft &s : model.shafts)
        d.shafts.push_back({s.stiffness_Nm_per_rad, s.damping_Nms_per_rad});
    const core::ModalResult locked = core::computeModes(model, core::RingCoupling::Locked);
    if (model.damper) {
        d.ringInertia_kg_m2 = model.damper->ringInertia_kg_m2;
        d.damperStation = model.damperStation();
        // k, c at the first elastic (ring-locked) natural frequency: where the damper works.
        const double f1 =
            locked.naturalFrequencies_Hz.size() > 1 ? locked.naturalFrequencies_Hz[1] : 200.0;
        const core::DamperCoefficients kc = model.damper->coefficients(2.0 * std::numbers::pi * f1);
        d.damperStiffness_Nm_per_rad = kc.stiffness_Nm_per_rad;
        d.damperDamping_Nms_per_rad = kc.damping_Nms_per_rad;
        d.damperFrequency_Hz = f1;
        d.damperFromFluidLaw = static_cast<bool>(model.damper->law);
    }
    // Mode shapes with the ring as its own degree of freedom on the fluid's spring, k taken at
    // each mode's own frequency (naturalFrequenciesIterated), so the ring's motion relative to
    // the casing shows. Without a damper the chain alone.
    const std::vector<double> frequencies = core::naturalFrequenciesIterated(model);
    const auto stations = Eigen::Index(model.stations.size());
    for (size_t m = 0; m < frequencies.size() && d.modes.size() < 4; ++m) {
        if (frequencies[m] <= 0.0)
            continue; // rigid-body mode
        const core::ModalResult at = core::computeModes(model, core::RingCoupling::Spring,
                                                        2.0 * std::numbers::pi * frequencies[m]);
        const auto column = Eigen::Index(m);
        widgets::ShaftModelData::Mode mode;
        mode.frequency_Hz = frequencies[m];
        for (Eigen::Index i = 0; i < stations; ++i)
            mode.shape.push_back(at.shapes(i, column));
        if (at.shapes.rows() > stations)
            mode.ringAmplitude = at.shapes(stations, column);
        d.modes.push_back(std::move(mode));
    }
    const core::TransferMatrixSolver solver(model);
    const int station = std::max(0, model.damperStation());
    for (double f = 10.0; f <= 1000.0; f += 2.0) {
        d.frfFrequency_Hz.push_back(f);
        try {
            d.frfAmplitude_rad_per_Nm.push_back(
                std::abs(solver.receptance(2.0 * std::numbers::pi * f, station, station)));
        } catch (const core::ComputationError &) {
            d.frfAmplitude_rad_per_Nm.push_back(std::numeric_limits<double>::quiet_NaN());
        }
    }
    return d;
}

void applyShaftModelData(core::CrankshaftModel &model, const widgets::ShaftModelData &data)
{
    for (size_t i = 0; i < std::min(model.stations.size(), data.stations.size()); ++i) {
        model.stations[i].inertia_kg_m2 = data.stations[i].inertia_kg_m2;
        model.stations[i].damping_Nms_per_rad = data.stations[i].absoluteDamping_Nms_per_rad;
    }
    for (size_t i = 0; i < std::min(model.shafts.size(), data.shafts.size()); ++i) {
        model.shafts[i].stiffness_Nm_per_rad = data.shafts[i].stiffness_Nm_per_rad;
        model.shafts[i].damping_Nms_per_rad = data.shafts[i].relativeDamping_Nms_per_rad;
    }
    if (model.damper) {
        model.damper->ringInertia_kg_m2 = data.ringInertia_kg_m2;
        const widgets::ShaftModelData current = shaftModelData(model);
        const bool kcEdited =
            current.damperStiffness_Nm_per_rad != data.damperStiffness_Nm_per_rad ||
            current.damperDamping_Nms_per_rad != data.damperDamping_Nms_per_rad;
        if (kcEdited) { // an edited k or c replaces the fluid law by constants
            model.damper->law = {};
            model.damper->fluidReference.reset();
            model.damper->constant = {data.damperStiffness_Nm_per_rad,
                                      data.damperDamping_Nms_per_rad};
        }
    }
}

} // namespace torsion::app
