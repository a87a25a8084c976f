// ForcedResponse.h first: it defines Complex, which EngineExcitation.h uses without including it.
#include <torsion/core/crankshaft/ForcedResponse.h>

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/RunFile.h>

#include "ParallelFor.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>

namespace torsion::core {

namespace {

/// A point counts as "near the natural frequency" when its casing amplitude is at least this
/// fraction of the peak casing amplitude of its order in the run (half-power points).
constexpr double kHalfPower = 0.70710678118654752;

RunAnalysisSettings runSettings(const CampaignAnalysisSettings &a)
{
    RunAnalysisSettings s;
    s.orders = a.orders;
    s.blockRevolutions = a.blockRevolutions;
    s.overlap = a.overlap;
    s.window = a.window == "rectangular" ? AnalysisWindow::Rectangular : AnalysisWindow::Hann;
    return s;
}

const OrderTrack *findTrack(const RunTracks &tracks, const std::string &channel, double order)
{
    for (const ChannelTracks &c : tracks.channels)
        if (c.channel == channel)
            for (const OrderTrack &t : c.tracks)
                if (std::abs(t.order - order) < 1e-9)
                    return &t;
    return nullptr;
}

/// Inverse-variance weighted mean and its standard error.
std::pair<double, double> weightedMean(const std::vector<std::pair<double, double>> &values)
{
    double sw = 0.0, swx = 0.0;
    for (const auto &[x, sigma] : values) {
        if (!(sigma > 0.0))
            continue;
        const double w = 1.0 / (sigma * sigma);
        sw += w;
        swx += w * x;
    }
    if (sw <= 0.0)
        return {0.0, 0.0};
    return {swx / sw, 1.0 / std::sqrt(sw)};
}

double median(std::vector<double> v)
{
    if (v.empty())
        return CampaignOrderPoint::nan;
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    if (v.size() % 2 == 1)
        return *mid;
    const double upper = *mid;
    return 0.5 * (upper + *std::max_element(v.begin(), mid));
}

/// Shaft-line prediction shared by all runs (the model and excitation are built once).
struct Predictor
{
    CrankshaftModel model;
    std::unique_ptr<EngineExcitation> excitation;
    int station = -1;
};

CampaignRunResult analyseOne(const Campaign &campaign, const QString &campaignPath,
                             const CampaignRun &run, const Predictor &predictor,
                             const std::atomic<bool> *cancel)
{
    CampaignRunResult r;
    r.run = run;
    const QString path = resolveRunPath(campaignPath, run);
    r.resolvedPath = path.toStdString();

    ImportedRun imported = loadCampaignRun(campaignPath, run);
    Run data = std::move(imported.run);
    if (run.ringInertia_kg_m2)
        data.metadata.setNumber("ring_inertia_kg_m2", *run.ringInertia_kg_m2);
    if (run.kinematicViscosity_m2_s)
        data.metadata.setNumber("kinematic_viscosity_m2_s", *run.kinematicViscosity_m2_s);
    if (run.temperature_K)
        data.metadata.setNumber("temperature_K", *run.temperature_K);
    r.kinematicViscosity_m2_s = data.metadata.kinematicViscosity_m2_s().value_or(0.0);
    r.density_kg_m3 = data.metadata.density_kg_m3().value_or(0.0);
    r.temperature_K = data.metadata.temperature_K().value_or(0.0);
    const ResolvedRingInertia inertia = resolveRingInertia(data, std::nullopt);
    r.ringInertia_kg_m2 = inertia.inertia_kg_m2;

    AnalysisControl control;
    std::stop_source stopSource;
    control.stop = stopSource.get_token();
    if (cancel && cancel->load())
        stopSource.request_stop();
    // The run analysis polls its stop token between blocks; forward the campaign's flag to it.
    control.progress = [cancel, &stopSource](double) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            stopSource.request_stop();
    };
    const RunTracks tracks = trackRun(data, runSettings(campaign.analysis), control);

    // Integer orders of tape (pulse) channels carry the uncorrectable low-order stripe error.
    const bool tapes = data.pulseChannel("casing") || data.pulseChannel("ring");

    // Per order and block: Eqs. 5-6 with first-order uncertainty (damper area).
    for (double order : campaign.analysis.orders) {
        const OrderTrack *c = findTrack(tracks, "casing", order);
        const OrderTrack *g = findTrack(tracks, "ring", order);
        if (!c || !g || c->speed_rpm.size() != g->speed_rpm.size())
            throw ComputationError("run " + r.resolvedPath + ": casing and ring tracks of order " +
                                   std::to_string(order) + " are missing or do not share blocks");
        for (std::size_t b = 0; b < c->speed_rpm.size(); ++b) {
            CampaignOrderPoint p;
            p.order = order;
            p.speed_rpm = c->speed_rpm[b];
            const double omega = 2.0 * std::numbers::pi * order * p.speed_rpm / 60.0;
            p.frequency_Hz = omega / (2.0 * std::numbers::pi);
            const PhasorEstimate casing = PhasorEstimate::fromComponentStdErr(
                std::polar(c->amplitude_rad[b], c->phase_rad[b]), c->amplitudeStdErr_rad[b]);
            const PhasorEstimate ring = PhasorEstimate::fromComponentStdErr(
                std::polar(g->amplitude_rad[b], g->phase_rad[b]), g->amplitudeStdErr_rad[b]);
            p.casingAmplitude_rad = c->amplitude_rad[b];
            p.tapeLimited = tapes && std::abs(order - std::round(order)) < 1e-9;
            p.ringAmplitude_rad = g->amplitude_rad[b];
            try {
                const DamperIdentification id =
                    identifyDamper(casing, ring, omega, inertia.inertia_kg_m2);
                p.amplitudeRatio = id.ratio.amplitudeRatio;
                p.phaseLag_rad = id.ratio.phaseLag_rad;
                p.stiffness_Nm_per_rad = id.stiffness_Nm_per_rad;
                p.damping_Nms_per_rad = id.damping_Nms_per_rad;
                p.stiffnessStdErr_Nm_per_rad = id.stiffnessStdErr_Nm_per_rad;
                p.dampingStdErr_Nms_per_rad = id.dampingStdErr_Nms_per_rad;
                p.illConditioned = id.illConditioned;
            } catch (const ComputationError &) {
                // exactly locked or zero phasor: no k, c at all
                p.illConditioned = true;
            }
            if (campaign.truth) {
                const std::complex<double> z =
                    campaign.truth->damperImpedance(run.ring, run.fluid, omega);
                p.truthStiffness_Nm_per_rad = z.real();
                p.truthDamping_Nms_per_rad = z.imag() / omega;
            }
            r.orders.push_back(p);
        }
    }

    // Representative k, c: well-conditioned points near each order's resonance (half-power).
    std::map<double, double> peak, peakFrequency;
    for (const CampaignOrderPoint &p : r.orders)
        if (p.casingAmplitude_rad > peak[p.order]) {
            peak[p.order] = p.casingAmplitude_rad;
            peakFrequency[p.order] = p.frequency_Hz;
        }
    std::vector<std::pair<double, double>> ks, cs;
    const double band = campaign.analysis.nearNaturalBand_Hz;
    for (const bool allowTapeLimited : {false, true}) {
        for (const CampaignOrderPoint &p : r.orders) {
            if (p.illConditioned || (p.tapeLimited && !allowTapeLimited))
                continue;
            const bool near = band > 0.0
                                  ? std::abs(p.frequency_Hz - peakFrequency[p.order]) <= 0.5 * band
                                  : p.casingAmplitude_rad >= kHalfPower * peak[p.order];
            if (near) {
                ks.emplace_back(p.stiffness_Nm_per_rad, p.stiffnessStdErr_Nm_per_rad);
                cs.emplace_back(p.damping_Nms_per_rad, p.dampingStdErr_Nms_per_rad);
            }
        }
        if (!ks.empty())
            break;
    }
    r.wellConditionedPoints = int(ks.size());
    std::tie(r.stiffness_Nm_per_rad, r.stiffnessStdErr_Nm_per_rad) = weightedMean(ks);
    std::tie(r.damping_Nms_per_rad, r.dampingStdErr_Nms_per_rad) = weightedMean(cs);

    // Computed casing amplitude: the prediction model with this run's ring inertia and its
    // representative (constant) k, c, as the paper does for Figs. 3-4.
    if (predictor.excitation && r.wellConditionedPoints > 0) {
        CrankshaftModel model = predictor.model;
        model.damper->ringInertia_kg_m2 = inertia.inertia_kg_m2;
        model.damper->law = {};
        model.damper->constant = {r.stiffness_Nm_per_rad, r.damping_Nms_per_rad};
        const TransferMatrixSolver solver(model);
        std::vector<Complex> torques(model.stations.size());
        double sumSq = 0.0, sumMeasSq = 0.0;
        int n = 0;
        for (CampaignOrderPoint &p : r.orders) {
            predictor.excitation->stationTorques(p.order, p.speed_rpm, torques);
            Complex angle;
            const double omega = 2.0 * std::numbers::pi * p.frequency_Hz;
            if (solver.solveAt(omega, model.damper->constant, torques, predictor.station, angle,
                               nullptr)) {
                p.computedCasingAmplitude_rad = std::abs(angle);
                const double d = p.casingAmplitude_rad - p.computedCasingAmplitude_rad;
                sumSq += d * d;
                sumMeasSq += p.casingAmplitude_rad * p.casingAmplitude_rad;
                ++n;
            }
        }
        if (n > 0) {
            r.fitRms_rad = std::sqrt(sumSq / n);
            r.fitRmsRelative = sumMeasSq > 0.0 ? std::sqrt(sumSq / sumMeasSq) : 0.0;
        }
    }

    // Recovery check against the generator truth.
    if (campaign.truth) {
        std::vector<double> ek, ec, tk, tc;
        int within = 0, counted = 0;
        for (const CampaignOrderPoint &p : r.orders) {
            if (p.illConditioned)
                continue;
            const double dk = std::abs(p.stiffness_Nm_per_rad - p.truthStiffness_Nm_per_rad);
            const double dc = std::abs(p.damping_Nms_per_rad - p.truthDamping_Nms_per_rad);
            if (p.tapeLimited) {
                tk.push_back(dk / std::abs(p.truthStiffness_Nm_per_rad));
                tc.push_back(dc / std::abs(p.truthDamping_Nms_per_rad));
                continue;
            }
            ek.push_back(dk / std::abs(p.truthStiffness_Nm_per_rad));
            ec.push_back(dc / std::abs(p.truthDamping_Nms_per_rad));
            ++counted;
            if (dk <= 2.0 * p.stiffnessStdErr_Nm_per_rad &&
                dc <= 2.0 * p.dampingStdErr_Nms_per_rad)
                ++within;
        }
        r.recoveryStiffnessMedianRelError = median(ek);
        r.recoveryDampingMedianRelError = median(ec);
        r.recoveryWithin2Sigma = counted > 0 ? double(within) / counted : CampaignOrderPoint::nan;
        r.recoveryTapeLimitedStiffnessMedianRelError = median(tk);
        r.recoveryTapeLimitedDampingMedianRelError = median(tc);
    }
    r.ok = true;
    return r;
}

CampaignFigures buildFigures(const std::vector<CampaignRunResult> &runs)
{
    CampaignFigures f;
    constexpr const char *kStandardFluid = "No.02"; // 0.10 m^2/s, Figs. 3-4
    constexpr const char *kFig5Ring = "No.03-L";
    for (const CampaignRunResult &r : runs) {
        if (!r.ok)
            continue;
        const RingSeries s = r.run.series;
        if (r.run.fluid == kStandardFluid) {
            std::map<double, AmplitudeCurve> curves;
            for (const CampaignOrderPoint &p : r.orders) {
                AmplitudeCurve &c = curves[p.order];
                c.ring = r.run.ring;
                c.fluid = r.run.fluid;
                c.order = p.order;
                c.speed_rpm.push_back(p.speed_rpm);
                c.measured_rad.push_back(p.casingAmplitude_rad);
                c.computed_rad.push_back(p.computedCasingAmplitude_rad);
            }
            for (auto &[order, curve] : curves) {
                if (s == RingSeries::PeripheralGap || s == RingSeries::Standard)
                    f.fig3PeripheralSeries.push_back(curve);
                if (s == RingSeries::LateralGap || s == RingSeries::Standard)
                    f.fig4LateralSeries.push_back(curve);
            }
        }
        if (r.run.ring == kFig5Ring) {
            std::map<double, double> peak;
            for (const CampaignOrderPoint &p : r.orders)
                peak[p.order] = std::max(peak[p.order], p.casingAmplitude_rad);
            for (const CampaignOrderPoint &p : r.orders)
                if (p.casingAmplitude_rad >= kHalfPower * peak[p.order])
                    f.fig5StiffnessVsFrequency.push_back(
                        {r.run.ring, r.run.fluid, p.frequency_Hz, p.stiffness_Nm_per_rad,
                         p.stiffnessStdErr_Nm_per_rad, p.order, p.illConditioned,
                         p.tapeLimited});
        }
        const bool noValue = r.wellConditionedPoints == 0;
        const FigurePoint k{r.run.ring,
                            r.run.fluid,
                            r.kinematicViscosity_m2_s,
                            r.stiffness_Nm_per_rad,
                            r.stiffnessStdErr_Nm_per_rad,
                            0.0,
                            noValue};
        const FigurePoint c{r.run.ring,
                            r.run.fluid,
                            r.kinematicViscosity_m2_s,
                            r.damping_Nms_per_rad,
                            r.dampingStdErr_Nms_per_rad,
                            0.0,
                            noValue};
        f.fig7StiffnessVsViscosity.push_back(k);
        f.fig8DampingVsViscosity.push_back(c);
        if (s == RingSeries::PeripheralGap || s == RingSeries::Standard)
            f.fig6DampingVsViscosityP.push_back(c);
    }
    return f;
}

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonArray numbers(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(number(x));
    return a;
}

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QJsonArray pointsToJson(const std::vector<FigurePoint> &points, const char *xKey,
                        const char *valueKey, const char *uncertaintyKey, bool withOrder)
{
    QJsonArray a;
    for (const FigurePoint &p : points) {
        QJsonObject o{{"ring", qs(p.ring)},
                      {"fluid", qs(p.fluid)},
                      {QLatin1String(xKey), number(p.x)},
                      {QLatin1String(valueKey), number(p.value)},
                      {QLatin1String(uncertaintyKey), number(p.uncertainty)},
                      {"ill_conditioned", p.illConditioned}};
        if (withOrder) {
            o.insert("order", p.order);
            o.insert("tape_limited", p.tapeLimited);
        }
        a.append(o);
    }
    return a;
}

QJsonArray curvesToJson(const std::vector<AmplitudeCurve> &curves)
{
    QJsonArray a;
    for (const AmplitudeCurve &c : curves)
        a.append(QJsonObject{{"ring", qs(c.ring)},
                             {"fluid", qs(c.fluid)},
                             {"order", c.order},
                             {"speed_rpm", numbers(c.speed_rpm)},
                             {"measured_amplitude_rad", numbers(c.measured_rad)},
                             {"computed_amplitude_rad", numbers(c.computed_rad)}});
    return a;
}

} // namespace

CampaignResult analyseCampaign(const Campaign &campaign, const QString &campaignPath,
                               const CampaignAnalysisControl &control)
{
    const auto start = std::chrono::steady_clock::now();
    CampaignResult result;
    result.campaignName = campaign.name;
    result.synthetic = campaign.synthetic;
    result.syntheticLabel = campaign.syntheticLabel;

    Predictor predictor;
    {
        QString model = QString::fromStdString(campaign.model);
        if (model != QLatin1String("default") && QFileInfo(model).isRelative())
            model = QFileInfo(campaignPath).absoluteDir().filePath(model);
        predictor.model = loadModel(model);
        if (predictor.model.damper && predictor.model.engine) {
            predictor.excitation = std::make_unique<EngineExcitation>(
                predictor.model, QFileInfo(model).absolutePath());
            predictor.station = predictor.model.damperStation();
        }
    }

    std::vector<const CampaignRun *> included;
    for (const CampaignRun &r : campaign.runs)
        if (r.included)
            included.push_back(&r);
    result.runs.resize(included.size());
    std::vector<char> finished(included.size(), 0);
    std::atomic<int> done{0};
    const int total = int(included.size());

    detail::parallelFor(
        included.size(), control.threads,
        [&](std::size_t i) {
            const CampaignRun &run = *included[i];
            try {
                result.runs[i] = analyseOne(campaign, campaignPath, run, predictor, control.cancel);
                finished[i] = 1;
            } catch (const AnalysisCancelled &) {
                return;
            } catch (const std::exception &e) {
                CampaignRunResult failed;
                failed.run = run;
                failed.resolvedPath = resolveRunPath(campaignPath, run).toStdString();
                failed.error = e.what();
                result.runs[i] = std::move(failed);
                finished[i] = 1;
            }
            const int d = ++done;
            if (control.progress)
                control.progress(d, total, run.ring + " " + run.fluid);
        },
        control.cancel);

    result.cancelled = control.cancel && control.cancel->load();
    if (result.cancelled) {
        std::vector<CampaignRunResult> kept;
        for (std::size_t i = 0; i < result.runs.size(); ++i)
            if (finished[i])
                kept.push_back(std::move(result.runs[i]));
        result.runs = std::move(kept);
    }
    result.figures = buildFigures(result.runs);
    result.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

QJsonObject campaignResultToJson(const CampaignResult &result)
{
    QJsonArray runs;
    for (const CampaignRunResult &r : result.runs) {
        QJsonArray orders;
        for (const CampaignOrderPoint &p : r.orders) {
            QJsonObject o{{"order", p.order},
                          {"speed_rpm", p.speed_rpm},
                          {"frequency_hz", p.frequency_Hz},
                          {"casing_amplitude_rad", p.casingAmplitude_rad},
                          {"ring_amplitude_rad", p.ringAmplitude_rad},
                          {"amplitude_ratio", p.amplitudeRatio},
                          {"phase_lag_rad", p.phaseLag_rad},
                          {"stiffness_Nm_per_rad", p.stiffness_Nm_per_rad},
                          {"damping_Nms_per_rad", p.damping_Nms_per_rad},
                          {"stiffness_uncertainty_Nm_per_rad", p.stiffnessStdErr_Nm_per_rad},
                          {"damping_uncertainty_Nms_per_rad", p.dampingStdErr_Nms_per_rad},
                          {"ill_conditioned", p.illConditioned},
                          {"tape_limited", p.tapeLimited},
                          {"computed_casing_amplitude_rad", number(p.computedCasingAmplitude_rad)}};
            if (std::isfinite(p.truthStiffness_Nm_per_rad)) {
                o.insert("truth_stiffness_Nm_per_rad", p.truthStiffness_Nm_per_rad);
                o.insert("truth_damping_Nms_per_rad", p.truthDamping_Nms_per_rad);
            }
            orders.append(o);
        }
        QJsonObject o{{"path", qs(r.resolvedPath)},
                      {"ring", qs(r.run.ring)},
                      {"fluid", qs(r.run.fluid)},
                      {"series", qs(std::string(seriesCode(r.run.series)))},
                      {"ok", r.ok},
                      {"kinematic_viscosity_m2_s", r.kinematicViscosity_m2_s},
                      {"density_kg_m3", r.density_kg_m3},
                      {"ring_inertia_kg_m2", r.ringInertia_kg_m2},
                      {"temperature_K", r.temperature_K},
                      {"stiffness_Nm_per_rad", r.stiffness_Nm_per_rad},
                      {"stiffness_uncertainty_Nm_per_rad", r.stiffnessStdErr_Nm_per_rad},
                      {"damping_Nms_per_rad", r.damping_Nms_per_rad},
                      {"damping_uncertainty_Nms_per_rad", r.dampingStdErr_Nms_per_rad},
                      {"well_conditioned_points", r.wellConditionedPoints},
                      {"fit_rms_rad", r.fitRms_rad},
                      {"fit_rms_relative", r.fitRmsRelative},
                      {"orders", orders}};
        if (!r.ok)
            o.insert("error", qs(r.error));
        if (std::isfinite(r.recoveryStiffnessMedianRelError) ||
            std::isfinite(r.recoveryDampingMedianRelError))
            o.insert(
                "recovery",
                QJsonObject{
                    {"stiffness_median_relative_error", number(r.recoveryStiffnessMedianRelError)},
                    {"damping_median_relative_error", number(r.recoveryDampingMedianRelError)},
                    {"fraction_within_2_sigma", number(r.recoveryWithin2Sigma)},
                    {"tape_limited_stiffness_median_relative_error",
                     number(r.recoveryTapeLimitedStiffnessMedianRelError)},
                    {"tape_limited_damping_median_relative_error",
                     number(r.recoveryTapeLimitedDampingMedianRelError)}});
        runs.append(o);
    }
    const CampaignFigures &f = result.figures;
    QJsonObject figures{
        {"fig3_casing_amplitude_peripheral_series", curvesToJson(f.fig3PeripheralSeries)},
        {"fig4_casing_amplitude_lateral_series", curvesToJson(f.fig4LateralSeries)},
        {"fig5_stiffness_vs_frequency_No03L",
         pointsToJson(f.fig5StiffnessVsFrequency, "frequency_hz", "stiffness_Nm_per_rad",
                      "stiffness_uncertainty_Nm_per_rad", true)},
        {"fig6_damping_vs_viscosity_peripheral_series",
         pointsToJson(f.fig6DampingVsViscosityP, "kinematic_viscosity_m2_s", "damping_Nms_per_rad",
                      "damping_uncertainty_Nms_per_rad", false)},
        {"fig7_stiffness_vs_viscosity",
         pointsToJson(f.fig7StiffnessVsViscosity, "kinematic_viscosity_m2_s",
                      "stiffness_Nm_per_rad", "stiffness_uncertainty_Nm_per_rad", false)},
        {"fig8_damping_vs_viscosity",
         pointsToJson(f.fig8DampingVsViscosity, "kinematic_viscosity_m2_s", "damping_Nms_per_rad",
                      "damping_uncertainty_Nms_per_rad", false)}};
    return QJsonObject{{"campaign", qs(result.campaignName)},
                       {"synthetic", result.synthetic},
                       {"synthetic_label", qs(result.syntheticLabel)},
                       {"cancelled", result.cancelled},
                       {"elapsed_s", result.elapsed_s},
                       {"runs", runs},
                       {"figures", figures}};
}

} // namespace torsion::core
