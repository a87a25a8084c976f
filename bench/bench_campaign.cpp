// The built-in demo campaign: generation (first GUI start), the whole campaign analysis
// (target < 5 s on the 2-core machine), the fluid-law fit of its result (target < 1 s) and one
// measured-vs-computed comparison (what the GUI's tab computes at each change). Run:
// ./build/release/bench/bench_campaign
//   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

// ForcedResponse.h first: it defines Complex, which EngineExcitation.h uses without including it.
#include <torsion/core/crankshaft/ForcedResponse.h>

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/ModelFile.h>

#include <benchmark/benchmark.h>

#include <QTemporaryDir>

#include <memory>

namespace {

using namespace torsion::core;

/// One demo campaign on disk for the analysis benchmarks (generated once).
struct DemoOnDisk
{
    QTemporaryDir dir;
    QString path;
    Campaign campaign;
    DemoOnDisk()
    {
        path = writeDemoCampaign(dir.path());
        campaign = loadCampaign(path);
    }
};

DemoOnDisk &demo()
{
    static DemoOnDisk d;
    return d;
}

void BM_GenerateDemoCampaign(benchmark::State &state)
{
    for (auto _ : state) {
        QTemporaryDir dir;
        benchmark::DoNotOptimize(writeDemoCampaign(dir.path()));
    }
    state.counters["runs"] = 33;
}
BENCHMARK(BM_GenerateDemoCampaign)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_GenerateOneRun(benchmark::State &state)
{
    const Campaign c = makeDemoCampaign();
    for (auto _ : state)
        benchmark::DoNotOptimize(generateSyntheticRun(c, c.runs[7]));
}
BENCHMARK(BM_GenerateOneRun)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_AnalyseDemoCampaign(benchmark::State &state)
{
    DemoOnDisk &d = demo();
    CampaignAnalysisControl control;
    control.threads = int(state.range(0));
    for (auto _ : state) {
        const CampaignResult r = analyseCampaign(d.campaign, d.path, control);
        benchmark::DoNotOptimize(r.runs.data());
        if (r.runs.size() != 33)
            state.SkipWithError("not every run was analysed");
    }
}
BENCHMARK(BM_AnalyseDemoCampaign)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

/// fit-fluid's own work on the analysed demo: one law per fluid (33 runs, 3 fluids).
void BM_FitFluidDemo(benchmark::State &state)
{
    DemoOnDisk &d = demo();
    static const CampaignResult analysed = analyseCampaign(d.campaign, d.path);
    FluidFitSettings settings;
    settings.modes = int(state.range(0));
    std::size_t points = 0;
    for (auto _ : state) {
        const FluidFitResult fit = fitFluidLaws(d.campaign, analysed, settings);
        points = 0;
        for (const FluidLawFit &f : fit.fluids) {
            if (!f.ok)
                state.SkipWithError(f.error.c_str());
            points += f.points.size();
        }
        benchmark::DoNotOptimize(fit.fluids.data());
    }
    state.counters["points"] = double(points);
}
BENCHMARK(BM_FitFluidDemo)->Arg(1)->Unit(benchmark::kMillisecond); // the truth has one mode

/// What the GUI's Measured vs computed tab does on the GUI thread at each change of order, place
/// or run: the excitation of the model, then measuredVsComputed of one analysed demo run at
/// order 4.5 (its blocks, the 201-point curve with its sigma, every shaft's load). Arg: 1 = the
/// inertia ring, 0 = the damper casing.
void BM_MeasuredVsComputed(benchmark::State &state)
{
    DemoOnDisk &d = demo();
    static const CampaignRunAnalyser analyser(d.campaign, d.path);
    CampaignAnalysisControl control;
    control.viewOutputs = RunOutputs{.harmonics = true, .tracks = true};
    static const CampaignRunResult run = analyser.analyse(d.campaign.runs.front(), control);
    const std::optional<RunDamperModel> damper = runDamperModel(d.campaign, run);
    if (!damper || !run.detail) {
        state.SkipWithError("the run has no damper or no detail");
        return;
    }
    const CrankshaftModel model = defaultCrankshaftModel();
    MeasuredVsComputedRequest request;
    request.order = 4.5;
    request.ring = state.range(0) == 1;
    for (auto _ : state) {
        const EngineExcitation excitation(model);
        const MeasuredVsComputed c =
            measuredVsComputed(model, excitation, *damper, *run.detail, "casing", "ring", request);
        benchmark::DoNotOptimize(c.curve_rad.data());
    }
}
BENCHMARK(BM_MeasuredVsComputed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
