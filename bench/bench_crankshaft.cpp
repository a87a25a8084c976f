// Forced-response sweep of the default engine: 2001 speeds x 24 orders (48 k frequencies)
// by the transfer-matrix method, single-threaded. Target (issue 4): under 20 ms.
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/OrderSweep.h>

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

} // namespace

BENCHMARK_MAIN();
