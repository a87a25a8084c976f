// Forced-response sweep of the default engine: 2001 speeds x 24 orders (48 k frequencies)
// by the transfer-matrix method, single-threaded. Target (issue 4): under 20 ms.
// predictResponse: what `torsionbench-cli predict default` computes (24 orders, 1000..3000
// r/min step 10), with the synthesis of every shaft's torque.
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/OrderSweep.h>
#include <torsion/core/crankshaft/Prediction.h>

#include <benchmark/benchmark.h>

namespace {

using namespace torsion::core;

SweepRequest request()
{
    SweepRequest r;
    for (int k = 1; k <= 24; ++k)
        r.orders.push_back(0.5 * k);
    for (int i = 0; i <= 2000; ++i)
        r.speeds_rpm.push_back(1000.0 + i);
    return r;
}

void BM_SweepDefaultCasingAndRing(benchmark::State &state)
{
    const CrankshaftModel &model = defaultCrankshaftModel();
    const EngineExcitation excitation(model);
    const SweepRequest r = request();
    for (auto _ : state) {
        SweepResult result = sweepForcedResponse(model, excitation, r);
        benchmark::DoNotOptimize(result.stationAngle_rad.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<int64_t>(r.orders.size() * r.speeds_rpm.size()));
}
BENCHMARK(BM_SweepDefaultCasingAndRing)->Unit(benchmark::kMillisecond);

void BM_SweepDefaultAllShaftTorques(benchmark::State &state)
{
    const CrankshaftModel &model = defaultCrankshaftModel();
    const EngineExcitation excitation(model);
    SweepRequest r = request();
    r.shaftTorques = true;
    for (auto _ : state) {
        SweepResult result = sweepForcedResponse(model, excitation, r);
        benchmark::DoNotOptimize(result.shaftTorque_Nm.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_SweepDefaultAllShaftTorques)->Unit(benchmark::kMillisecond);

void BM_PredictDefault(benchmark::State &state)
{
    const CrankshaftModel &model = defaultCrankshaftModel();
    const EngineExcitation excitation(model);
    PredictionRequest r;
    for (int k = 1; k <= 24; ++k)
        r.orders.push_back(0.5 * k);
    for (int i = 0; i <= 200; ++i)
        r.speeds_rpm.push_back(1000.0 + 10.0 * i);
    for (auto _ : state) {
        Prediction p = predictResponse(model, excitation, r);
        benchmark::DoNotOptimize(p.shafts.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_PredictDefault)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
