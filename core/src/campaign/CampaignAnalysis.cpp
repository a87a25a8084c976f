// ForcedResponse.h first: it defines Complex, which EngineExcitation.h uses without including it.
#include <torsion/core/crankshaft/ForcedResponse.h>

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/ResponseUncertainty.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/core/signal/AngleResampler.h>

#include "CampaignFigures.h"
#include "CampaignJsonReader.h"
#include "ParallelFor.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>

namespace torsion::core {

namespace {

/// A point counts as "near the natural frequency" when its casing amplitude is at least this
/// fraction of the peak casing amplitude of its order in the run (half-power points).
constexpr double kHalfPower = 0.70710678118654752;

bool sameOrder(double a, double b)
{
    return std::abs(a - b) < 1e-9;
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

/// What analyseRun() computes for one campaign run: tracks and their identification always;
/// harmonics, waveform and grids only when the views asked for them.
RunOutputs campaignOutputs(const RunOutputs &view)
{
    RunOutputs o;
    o.harmonics = view.harmonics;
    o.requireSteady = false;
    o.tracks = true;
    o.identification = true;
    o.requireIdentification = true; // a run without k, c has no place in the campaign
    o.waveform = view.waveform;
    o.orderMap = view.orderMap;
    o.campbell = view.campbell;
    return o;
}

bool wantsDetail(const RunOutputs &view)
{
    return view.harmonics || view.waveform || view.orderMap || view.campbell;
}

/// Without view outputs the views' extra orders are not analysed (they would cost an
/// identification each and give no campaign point). The angle-domain rate is pinned to the one
/// the whole order set gives, so the campaign's points are the same with or without views.
void keepCampaignOrders(RunAnalysisSettings &s, const std::vector<double> &orders)
{
    if (s.samplesPerRevolution == 0) {
        const double highest = *std::max_element(s.orders.begin(), s.orders.end());
        const int perCycle =
            chooseSamplesPerCycle(highest, 2.0 * std::numbers::pi * s.cycleRevolutions);
        s.samplesPerRevolution = static_cast<int>(std::lround(perCycle / s.cycleRevolutions));
    }
    s.orders = orders;
}

/// Loads the run (the control's loader or loadCampaignRun, keeping its import warnings),
/// analyses it once and keeps the campaign's orders as points.
void analyseRunOnce(const Campaign &campaign, const QString &campaignPath, const QString &path,
                    const CampaignAnalysisControl &control, CampaignRunResult &r)
{
    AnalysisControl runControl;
    runControl.stop = control.stop;
    RunAnalysisSettings settings = runAnalysisSettings(campaign.analysis, &r.run);
    if (!wantsDetail(control.viewOutputs))
        keepCampaignOrders(settings, campaign.analysis.orders);
    const RunOutputs outputs = campaignOutputs(control.viewOutputs);
    // A long pulse recording is analysed from its file, in bounded memory (nullopt: another
    // layout, or outputs the stream does not give).
    std::optional<RunResult> result;
    if (!control.loadRun && !r.run.profile && r.run.profilePath.empty() &&
        QFileInfo(path).size() >= control.streamFrom_bytes)
        result = analyseRunFile(path, settings, outputs, runControl);
    if (!result && control.loadRun) {
        // A loader's run may be shared (the GUI's cache).
        const std::shared_ptr<const Run> shared = control.loadRun(r.run, path);
        if (!shared)
            throw InputError(InputLocation{r.resolvedPath, 0, 0, {}}, "the run could not be read");
        result = analyseRun(*shared, settings, outputs, runControl);
    } else if (!result) {
        // Read here: handed to the analysis, which then holds its edges once.
        ImportedRun imported = loadCampaignRun(campaignPath, r.run);
        r.warnings = std::move(imported.warnings);
        result = analyseRun(std::move(imported.run), settings, outputs, runControl);
    }
    r.warnings.insert(r.warnings.end(), result->warnings.begin(), result->warnings.end());
    r.kinematicViscosity_m2_s = result->fluid.kinematicViscosity_m2_s;
    r.density_kg_m3 = result->fluid.density_kg_m3;
    r.temperature_K = result->fluid.temperature_K;
    if (!result->ringInertia)
        throw ComputationError("run " + r.resolvedPath + ": no identification");
    r.ringInertia_kg_m2 = result->ringInertia->inertia_kg_m2;

    for (double order : campaign.analysis.orders) {
        const auto track =
            std::find_if(result->identified.begin(), result->identified.end(),
                         [order](const IdentifiedTrack &t) { return sameOrder(t.order, order); });
        if (track == result->identified.end())
            throw ComputationError("run " + r.resolvedPath + ": order " + std::to_string(order) +
                                   " was not identified");
        for (const DamperPoint &d : track->points) {
            CampaignOrderPoint p;
            static_cast<DamperPoint &>(p) = d;
            if (campaign.truth) {
                const double omega = 2.0 * std::numbers::pi * p.frequency_Hz;
                const std::complex<double> z =
                    campaign.truth->damperImpedance(r.run.ring, r.run.fluid, omega);
                p.truthStiffness_Nm_per_rad = z.real();
                p.truthDamping_Nms_per_rad = z.imag() / omega;
            }
            r.orders.push_back(std::move(p));
        }
    }
    if (wantsDetail(control.viewOutputs))
        r.detail = std::make_shared<const RunResult>(std::move(*result));
}

/// Marks the points near each order's natural frequency and forms the representative k, c.
void representativeValues(const CampaignAnalysisSettings &settings, CampaignRunResult &r)
{
    std::map<double, double> peak, peakFrequency;
    for (const CampaignOrderPoint &p : r.orders)
        if (p.casingAmplitude_rad > peak[p.order]) {
            peak[p.order] = p.casingAmplitude_rad;
            peakFrequency[p.order] = p.frequency_Hz;
        }
    const double band = settings.nearNaturalBand_Hz;
    for (CampaignOrderPoint &p : r.orders)
        p.nearNaturalFrequency =
            band > 0.0 ? std::abs(p.frequency_Hz - peakFrequency[p.order]) <= 0.5 * band
                       : p.casingAmplitude_rad >= kHalfPower * peak[p.order];

    std::vector<std::pair<double, double>> ks, cs;
    std::vector<double> fs;
    for (const bool allowTapeLimited : {false, true}) {
        for (const CampaignOrderPoint &p : r.orders) {
            if (p.illConditioned || (p.tapeLimited && !allowTapeLimited) || !p.nearNaturalFrequency)
                continue;
            ks.emplace_back(p.stiffness_Nm_per_rad, p.stiffnessStdErr_Nm_per_rad);
            cs.emplace_back(p.damping_Nms_per_rad, p.dampingStdErr_Nms_per_rad);
            fs.push_back(p.frequency_Hz);
        }
        if (!ks.empty())
            break;
    }
    r.wellConditionedPoints = int(ks.size());
    r.representativeFrequency_Hz =
        fs.empty() ? 0.0 : std::accumulate(fs.begin(), fs.end(), 0.0) / double(fs.size());
    std::tie(r.stiffness_Nm_per_rad, r.stiffnessStdErr_Nm_per_rad) = weightedMean(ks);
    std::tie(r.damping_Nms_per_rad, r.dampingStdErr_Nms_per_rad) = weightedMean(cs);
}

/// Computed casing amplitude and its first-order 1-sigma: the prediction model with this run's
/// ring inertia and either the campaign's fluid law for its fluid, k(omega) and c(omega)
/// (Campaign::fluidLaws, sigma from the law's covariance), or its representative (constant)
/// k, c with their standard errors, as the paper does for Figs. 3-4.
void computedAmplitudes(const Campaign &campaign, const Predictor &predictor, CampaignRunResult &r)
{
    const std::optional<RunDamperModel> damper = runDamperModel(campaign, r);
    if (!predictor.excitation || !damper)
        return;
    r.computedFromFluidLaw = damper->fromFluidLaw;
    CrankshaftModel model = predictor.model;
    model.damper->ringInertia_kg_m2 = r.ringInertia_kg_m2;
    model.damper->law = {};
    model.damper->constant = {r.stiffness_Nm_per_rad, r.damping_Nms_per_rad};
    const TransferMatrixSolver solver(model);
    std::vector<Complex> torques(model.stations.size());
    double sumSq = 0.0, sumMeasSq = 0.0;
    int n = 0;
    for (CampaignOrderPoint &p : r.orders) {
        predictor.excitation->stationTorques(p.order, p.speed_rpm, torques);
        const double omega = 2.0 * std::numbers::pi * p.frequency_Hz;
        ResponseSensitivity s;
        if (!responseSensitivity(solver, omega, damper->damper.coefficients(omega), torques,
                                 predictor.station, s))
            continue;
        p.computedCasingAmplitude_rad = s.amplitude_rad;
        p.computedCasingAmplitudeStdErr_rad = computedAmplitudeStdErr(s, *damper, omega);
        const double d = p.casingAmplitude_rad - p.computedCasingAmplitude_rad;
        sumSq += d * d;
        sumMeasSq += p.casingAmplitude_rad * p.casingAmplitude_rad;
        ++n;
    }
    if (n > 0) {
        r.fitRms_rad = std::sqrt(sumSq / n);
        r.fitRmsRelative = sumMeasSq > 0.0 ? std::sqrt(sumSq / sumMeasSq) : 0.0;
    }
}

/// Recovery check against the generator truth.
void recovery(CampaignRunResult &r)
{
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
        if (dk <= 2.0 * p.stiffnessStdErr_Nm_per_rad && dc <= 2.0 * p.dampingStdErr_Nms_per_rad)
            ++within;
    }
    r.recoveryStiffnessMedianRelError = median(ek);
    r.recoveryDampingMedianRelError = median(ec);
    r.recoveryWithin2Sigma = counted > 0 ? double(within) / counted : CampaignOrderPoint::nan;
    r.recoveryTapeLimitedStiffnessMedianRelError = median(tk);
    r.recoveryTapeLimitedDampingMedianRelError = median(tc);
}

CampaignRunResult analyseOne(const Campaign &campaign, const QString &campaignPath,
                             const CampaignRun &run, const Predictor &predictor,
                             const CampaignAnalysisControl &control)
{
    CampaignRunResult r;
    r.run = run;
    const QString path = resolveRunPath(campaignPath, run);
    r.resolvedPath = path.toStdString();
    analyseRunOnce(campaign, campaignPath, path, control, r);
    representativeValues(campaign.analysis, r);
    r.ok = true; // analysed: runDamperModel takes its k, c (a throw below fails the run)
    computedAmplitudes(campaign, predictor, r);
    if (campaign.truth)
        recovery(r);
    return r;
}

Predictor makePredictor(const Campaign &campaign, const QString &campaignPath)
{
    Predictor predictor;
    const QString model = resolveModelPath(campaignPath, campaign);
    predictor.model = loadModel(model);
    if (predictor.model.damper && predictor.model.engine) {
        predictor.excitation =
            std::make_unique<EngineExcitation>(predictor.model, QFileInfo(model).absolutePath());
        predictor.station = predictor.model.damperStation();
    }
    return predictor;
}

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QJsonObject pointToJson(const CampaignOrderPoint &p)
{
    QJsonObject o = damperPointToJson(p);
    o.insert("computed_casing_amplitude_rad", jsonNumber(p.computedCasingAmplitude_rad));
    o.insert("computed_casing_amplitude_uncertainty_rad",
             jsonNumber(p.computedCasingAmplitudeStdErr_rad));
    o.insert("near_natural_frequency", p.nearNaturalFrequency);
    if (std::isfinite(p.truthStiffness_Nm_per_rad)) {
        o.insert("truth_stiffness_Nm_per_rad", p.truthStiffness_Nm_per_rad);
        o.insert("truth_damping_Nms_per_rad", p.truthDamping_Nms_per_rad);
    }
    return o;
}

QJsonObject runToJson(const CampaignRunResult &r)
{
    QJsonArray orders;
    for (const CampaignOrderPoint &p : r.orders)
        orders.append(pointToJson(p));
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
                  {"representative_frequency_hz", r.representativeFrequency_Hz},
                  {"fit_rms_rad", r.fitRms_rad},
                  {"fit_rms_relative", r.fitRmsRelative},
                  {"computed_from", r.computedFromFluidLaw ? "fluid_law" : "representative_k_c"},
                  {"warnings", jsonStrings(r.warnings)},
                  {"orders", orders}};
    if (!r.ok)
        o.insert("error", qs(r.error));
    if (std::isfinite(r.recoveryStiffnessMedianRelError) ||
        std::isfinite(r.recoveryDampingMedianRelError))
        o.insert(
            "recovery",
            QJsonObject{
                {"stiffness_median_relative_error", jsonNumber(r.recoveryStiffnessMedianRelError)},
                {"damping_median_relative_error", jsonNumber(r.recoveryDampingMedianRelError)},
                {"fraction_within_2_sigma", jsonNumber(r.recoveryWithin2Sigma)},
                {"tape_limited_stiffness_median_relative_error",
                 jsonNumber(r.recoveryTapeLimitedStiffnessMedianRelError)},
                {"tape_limited_damping_median_relative_error",
                 jsonNumber(r.recoveryTapeLimitedDampingMedianRelError)}});
    return o;
}

} // namespace

RunAnalysisSettings runAnalysisSettings(const CampaignAnalysisSettings &analysis,
                                        const CampaignRun *run)
{
    RunAnalysisSettings s;
    std::vector<double> orders = analysis.orders;
    for (double n : defaultOrders())
        if (std::none_of(orders.begin(), orders.end(), [n](double o) { return sameOrder(o, n); }))
            orders.push_back(n);
    std::sort(orders.begin(), orders.end());
    s.orders = std::move(orders);
    s.blockRevolutions = analysis.blockRevolutions;
    s.overlap = analysis.overlap;
    s.computeOrderMap = false; // an output: RunOutputs::orderMap / campbell ask for it
    if (analysis.window == "hann")
        s.window = AnalysisWindow::Hann;
    else if (analysis.window == "rectangular")
        s.window = AnalysisWindow::Rectangular;
    else
        throw InputError(InputLocation{{}, 0, 0, "window"},
                         "expected \"hann\" or \"rectangular\", found \"" + analysis.window + "\"");
    if (run) {
        s.overrides.ringInertia_kg_m2 = run->ringInertia_kg_m2;
        s.overrides.kinematicViscosity_m2_s = run->kinematicViscosity_m2_s;
        s.overrides.temperature_K = run->temperature_K;
    }
    return s;
}

struct CampaignRunAnalyser::Impl
{
    Campaign campaign;
    QString campaignPath;
    Predictor predictor;
};

CampaignRunAnalyser::CampaignRunAnalyser(const Campaign &campaign, const QString &campaignPath)
    : m_impl(std::make_unique<Impl>(
          Impl{campaign, campaignPath, makePredictor(campaign, campaignPath)}))
{}

CampaignRunAnalyser::~CampaignRunAnalyser() = default;

CampaignRunResult CampaignRunAnalyser::analyse(const CampaignRun &run,
                                               const CampaignAnalysisControl &control) const
{
    try {
        return analyseOne(m_impl->campaign, m_impl->campaignPath, run, m_impl->predictor, control);
    } catch (const AnalysisCancelled &) {
        throw;
    } catch (const std::exception &e) {
        CampaignRunResult failed;
        failed.run = run;
        failed.resolvedPath = resolveRunPath(m_impl->campaignPath, run).toStdString();
        failed.error = e.what();
        return failed;
    }
}

MeasuredVsComputed CampaignRunAnalyser::compare(const CampaignRunResult &run,
                                                const MeasuredVsComputedRequest &request) const
{
    const InputLocation where{run.resolvedPath, 0, 0, {}};
    if (!run.ok)
        throw InputError(where, "the run could not be analysed: " + run.error);
    if (!run.detail)
        throw InputError(where, "the run was analysed without its order tracks (view outputs)");
    const std::optional<RunDamperModel> damper = runDamperModel(m_impl->campaign, run);
    if (!damper)
        throw InputError(where, "the run has no well-conditioned k, c near a natural frequency "
                                "and its fluid has no law: there is no damper to compute with");
    const Predictor &p = m_impl->predictor;
    if (!p.excitation)
        throw InputError(InputLocation{m_impl->campaign.model, 0, 0, "/engine"},
                         "the shaft-line model has no engine data or no damper: nothing to "
                         "compute the run with");
    const RunAnalysisSettings settings = runAnalysisSettings(m_impl->campaign.analysis, &run.run);
    return measuredVsComputed(p.model, *p.excitation, *damper, *run.detail, settings.casingChannel,
                              settings.ringChannel, request);
}

CampaignResult assembleCampaignResult(const Campaign &campaign, std::vector<CampaignRunResult> runs)
{
    CampaignResult result;
    result.campaignName = campaign.name;
    result.synthetic = campaign.synthetic;
    result.syntheticLabel = campaign.syntheticLabel;
    result.runs = std::move(runs);
    result.figures = buildFigures(result.runs, campaign.figures);
    return result;
}

CampaignResult analyseCampaign(const Campaign &campaign, const QString &campaignPath,
                               const CampaignAnalysisControl &control)
{
    const auto start = std::chrono::steady_clock::now();
    const CampaignRunAnalyser analyser(campaign, campaignPath);

    std::vector<const CampaignRun *> included;
    for (const CampaignRun &r : campaign.runs)
        if (r.included)
            included.push_back(&r);
    std::vector<CampaignRunResult> runs(included.size());
    std::vector<char> finished(included.size(), 0);
    std::atomic<int> done{0};
    const int total = int(included.size());

    detail::parallelFor(
        included.size(), control.threads,
        [&](std::size_t i) {
            const CampaignRun &run = *included[i];
            try {
                runs[i] = analyser.analyse(run, control);
                finished[i] = 1;
            } catch (const AnalysisCancelled &) {
                return;
            }
            const int d = ++done;
            if (control.progress)
                control.progress(d, total, run.ring + " " + run.fluid);
        },
        control.stop);

    const bool cancelled = control.stop.stop_requested();
    if (cancelled) {
        std::vector<CampaignRunResult> kept;
        for (std::size_t i = 0; i < runs.size(); ++i)
            if (finished[i])
                kept.push_back(std::move(runs[i]));
        runs = std::move(kept);
    }
    CampaignResult result = assembleCampaignResult(campaign, std::move(runs));
    result.cancelled = cancelled;
    if (control.fitFluidLaws) {
        auto fit = std::make_shared<FluidFitResult>(fitFluidLaws(campaign, result));
        addFluidLawCurves(result.figures, campaign, result.runs, *fit);
        result.fluidFit = std::move(fit);
    }
    result.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

std::vector<OrderSummary> orderSummaries(const CampaignRunResult &run)
{
    std::vector<double> orders;
    for (const CampaignOrderPoint &p : run.orders)
        if (std::none_of(orders.begin(), orders.end(),
                         [&](double o) { return sameOrder(o, p.order); }))
            orders.push_back(p.order);
    std::sort(orders.begin(), orders.end());
    std::vector<OrderSummary> out;
    for (const double order : orders) {
        OrderSummary s;
        s.order = order;
        std::vector<std::pair<double, double>> ks, cs;
        double fSum = 0.0;
        for (const bool allowTapeLimited : {false, true}) {
            for (const CampaignOrderPoint &p : run.orders) {
                if (!sameOrder(p.order, order) || !p.nearNaturalFrequency)
                    continue;
                if (p.illConditioned) {
                    s.illConditionedPoints += allowTapeLimited ? 0 : 1;
                    continue;
                }
                if (p.tapeLimited && !allowTapeLimited)
                    continue;
                ks.emplace_back(p.stiffness_Nm_per_rad, p.stiffnessStdErr_Nm_per_rad);
                cs.emplace_back(p.damping_Nms_per_rad, p.dampingStdErr_Nms_per_rad);
                fSum += p.frequency_Hz;
            }
            if (!ks.empty()) {
                s.tapeLimited = allowTapeLimited;
                break;
            }
        }
        s.points = int(ks.size());
        if (s.points > 0) {
            s.frequency_Hz = fSum / s.points;
            std::tie(s.stiffness_Nm_per_rad, s.stiffnessStdErr_Nm_per_rad) = weightedMean(ks);
            std::tie(s.damping_Nms_per_rad, s.dampingStdErr_Nms_per_rad) = weightedMean(cs);
        }
        out.push_back(s);
    }
    return out;
}

QJsonObject campaignRunResultToJson(const CampaignRunResult &result)
{
    return runToJson(result);
}

CampaignRunResult campaignRunResultFromJson(const QJsonObject &object, const CampaignRun &run,
                                            const std::string &pointer, const std::string &file)
{
    const campaign_json::Reader o(object, pointer, file);
    // A number, or null for what the writer made of NaN.
    const auto number = [](const campaign_json::Reader &r, const char *key) {
        const QJsonValue v = r.has(key) ? r.value(key) : QJsonValue();
        if (v.isNull() || v.isUndefined())
            return CampaignOrderPoint::nan;
        if (!v.isDouble())
            r.fail(r.at(key), "expected a number or null");
        return v.toDouble();
    };
    CampaignRunResult r;
    r.run = run;
    r.resolvedPath = o.string("path");
    if (o.string("ring") != run.ring || o.string("fluid") != run.fluid)
        o.fail(o.at("ring"), "the result is of " + o.string("ring") + " " + o.string("fluid") +
                                 ", the campaign's run is " + run.ring + " " + run.fluid);
    r.ok = o.boolean("ok", false);
    r.error = o.string("error", "");
    r.kinematicViscosity_m2_s = number(o, "kinematic_viscosity_m2_s");
    r.density_kg_m3 = number(o, "density_kg_m3");
    r.ringInertia_kg_m2 = number(o, "ring_inertia_kg_m2");
    r.temperature_K = number(o, "temperature_K");
    r.stiffness_Nm_per_rad = number(o, "stiffness_Nm_per_rad");
    r.stiffnessStdErr_Nm_per_rad = number(o, "stiffness_uncertainty_Nm_per_rad");
    r.damping_Nms_per_rad = number(o, "damping_Nms_per_rad");
    r.dampingStdErr_Nms_per_rad = number(o, "damping_uncertainty_Nms_per_rad");
    r.wellConditionedPoints = o.integer("well_conditioned_points", 0);
    r.representativeFrequency_Hz = number(o, "representative_frequency_hz");
    r.fitRms_rad = number(o, "fit_rms_rad");
    r.fitRmsRelative = number(o, "fit_rms_relative");
    const std::string from = o.string("computed_from");
    if (from != "fluid_law" && from != "representative_k_c")
        o.fail(o.at("computed_from"), "expected \"fluid_law\" or \"representative_k_c\"");
    r.computedFromFluidLaw = from == "fluid_law";
    const QJsonArray warnings = o.array("warnings");
    for (qsizetype i = 0; i < warnings.size(); ++i) {
        if (!warnings.at(i).isString())
            o.fail(o.at("warnings") + "/" + std::to_string(i), "expected a string");
        r.warnings.push_back(warnings.at(i).toString().toStdString());
    }
    const QJsonArray orders = o.array("orders");
    for (qsizetype i = 0; i < orders.size(); ++i) {
        const campaign_json::Reader e = o.element(orders, "orders", i);
        CampaignOrderPoint p;
        static_cast<DamperPoint &>(p) = damperPointFromJson(
            orders.at(i).toObject(), o.at("orders") + "/" + std::to_string(i), file);
        p.computedCasingAmplitude_rad = number(e, "computed_casing_amplitude_rad");
        p.computedCasingAmplitudeStdErr_rad =
            number(e, "computed_casing_amplitude_uncertainty_rad");
        p.truthStiffness_Nm_per_rad = number(e, "truth_stiffness_Nm_per_rad");
        p.truthDamping_Nms_per_rad = number(e, "truth_damping_Nms_per_rad");
        p.nearNaturalFrequency = e.boolean("near_natural_frequency", false);
        r.orders.push_back(std::move(p));
    }
    if (o.has("recovery")) {
        const campaign_json::Reader v = o.object("recovery");
        r.recoveryStiffnessMedianRelError = number(v, "stiffness_median_relative_error");
        r.recoveryDampingMedianRelError = number(v, "damping_median_relative_error");
        r.recoveryWithin2Sigma = number(v, "fraction_within_2_sigma");
        r.recoveryTapeLimitedStiffnessMedianRelError =
            number(v, "tape_limited_stiffness_median_relative_error");
        r.recoveryTapeLimitedDampingMedianRelError =
            number(v, "tape_limited_damping_median_relative_error");
    }
    return r;
}

QJsonObject campaignResultToJson(const CampaignResult &result)
{
    QJsonArray runs;
    for (const CampaignRunResult &r : result.runs)
        runs.append(runToJson(r));
    return QJsonObject{{"campaign", qs(result.campaignName)},
                       {"synthetic", result.synthetic},
                       {"synthetic_label", qs(result.syntheticLabel)},
                       {"cancelled", result.cancelled},
                       {"elapsed_s", result.elapsed_s},
                       {"runs", runs},
                       {"figures", detail::figuresToJson(result.figures)}};
}

} // namespace torsion::core
