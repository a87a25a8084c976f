// Signal chain benchmark: a deterministic synthetic 60 s two-channel run-up 1000 -> 3000 r/min,
// 360 stripes per revolution (about 720 000 edges per channel), through
//   pulses -> angle (stripe geometry, joint) -> common-reference angle-domain resampling
//   -> order tracks of all half orders 0.5 .. 12 (8-revolution Hann blocks, 50 % overlap)
//   -> order maps, casing and ring.
// BM_AnalyseRun: the one run analysis (analyseRun) of a demo-sized run (12 s run-up 1000 -> 3000
// r/min, 120 stripes per revolution, casing + ring), with what the CLI `track --identify` asks
// (Arg 0) and with everything the GUI's run views ask (Arg 1: waveform, order map, Campbell).
// Run (release build):
//   ./build/release/bench/bench_signal --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
// Counters: edges_per_second (both channels), peak_rss_MB (process peak resident set), and a
// sanity check of the result: joints found, order-4.5 lag error, order-6 lag error in stated sd.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <time.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

using namespace torsion::core;

namespace {

constexpr double kDuration_s = 60.0;
constexpr int kStripes = 360;

// Run-up theta0(t) = w0 t + a t^2 / 2 with order-locked vibration: a 200 Hz mode excited by
// orders 3, 4.5, 6, 7.5, 9 and 1.5; the ring follows with a complex ratio of the damper kind.
struct Synthetic
{
    double w0 = 1000.0 * std::numbers::pi / 30.0;
    double alpha = (3000.0 - 1000.0) * std::numbers::pi / 30.0 / kDuration_s;
    std::vector<double> orders{1.5, 3.0, 4.5, 6.0, 7.5, 9.0};
    std::vector<double> gains{2e-5, 2e-4, 1e-4, 1.5e-4, 5e-5, 8e-5};

    [[nodiscard]] std::complex<double> amplitude(std::size_t k, double omega) const
    {
        const double x = orders[k] * omega / (2.0 * std::numbers::pi * 200.0);
        return gains[k] / std::complex<double>(1.0 - x * x, 0.3 * x);
    }
    [[nodiscard]] double angle(double t, std::complex<double> ratio) const
    {
        const double th = w0 * t + 0.5 * alpha * t * t, om = w0 + alpha * t;
        double phi = 0.0;
        for (std::size_t k = 0; k < orders.size(); ++k)
            phi += std::real(ratio * amplitude(k, om) * std::polar(1.0, orders[k] * th));
        return th + phi;
    }
};

struct Fixture
{
    std::vector<double> casing;
    std::vector<double> ring;

    static const Fixture &instance()
    {
        static const Fixture f = [] {
            Fixture x;
            const Synthetic s;
            const std::complex<double> ratio = std::polar(1.2, -0.3);
            RotationFunction fc, fr;
            fc.angle_rad = [s](double t) { return s.angle(t, 1.0); };
            fc.speed_rad_s = [s](double t) { return s.w0 + s.alpha * t; }; // approximate slope
            fr.angle_rad = [s, ratio](double t) { return s.angle(t, ratio) + 0.7; };
            fr.speed_rad_s = fc.speed_rad_s;
            SyntheticTapeOptions oc;
            oc.stripesPerRevolution = kStripes;
            oc.buttJointError = 0.3;
            oc.stripeWidthStd = 0.002;
            oc.timingJitter_s = 10e-9;
            oc.seed = 11;
            SyntheticTapeOptions orr = oc;
            orr.buttJointError = -0.2;
            orr.seed = 12;
            x.casing = synthesizePulses(fc, 0.0, kDuration_s, oc).edges_s;
            x.ring = synthesizePulses(fr, 0.0, kDuration_s, orr).edges_s;
            return x;
        }();
        return f;
    }
};

TrackOptions trackOptions()
{
    TrackOptions to;
    to.orders = halfOrders(12.0);
    to.blockRevolutions = 8.0;
    to.overlap = 0.5;
    to.window = SpectralWindow::Hann;
    to.computeMap = true;
    return to;
}

void setCounters(benchmark::State &state, double edges)
{
    state.counters["edges_per_second"] =
        benchmark::Counter(edges, benchmark::Counter::kIsIterationInvariantRate);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_FullChain(benchmark::State &state)
{
    const Fixture &f = Fixture::instance();
    PulseDecoderOptions po;
    po.stripesPerRevolution = kStripes;
    ResampleOptions ro;
    ro.maxOrder = 12.0;
    const TrackOptions to = trackOptions();
    std::size_t blocks = 0;
    double joints = 0.0, warnings = 0.0, lagError = 0.0, lagZ = 0.0;
    for (auto _ : state) {
        const PulseDecodeResult c = decodePulses(f.casing, po);
        const PulseDecodeResult r = decodePulses(f.ring, po);
        const TwoChannelAngleSignal s = resampleTwoChannel(c.track, r.track, ro);
        const TwoChannelOrderTracks tracks = trackOrdersTwoChannel(s, to);
        blocks = tracks.blocks.size();
        joints = (c.jointFound ? 1.0 : 0.0) + (r.jointFound ? 1.0 : 0.0);
        warnings = static_cast<double>(tracks.warnings.size());
        // Sanity of the result: the synthetic ring lags the casing by 0.3 rad at every order.
        // Half order 4.5 is immune to the tape's stripe errors; integer order 6 carries the
        // tape-geometry uncertainty, so its error is reported relative to the stated one.
        lagError = 0.0;
        lagZ = 0.0;
        for (std::size_t b = 0; b < blocks; ++b) {
            const OrderEstimate &c45 = tracks.casingAt(b, 8), &r45 = tracks.ringAt(b, 8);
            lagError =
                std::max(lagError, std::abs(std::arg(r45.phasor_rad / c45.phasor_rad) + 0.3));
            const OrderEstimate &c6 = tracks.casingAt(b, 11), &r6 = tracks.ringAt(b, 11);
            const double sd = std::hypot(c6.phaseStdErr_rad(), r6.phaseStdErr_rad());
            lagZ = std::max(lagZ, std::abs(std::arg(r6.phasor_rad / c6.phasor_rad) + 0.3) / sd);
        }
        benchmark::DoNotOptimize(tracks.casing.data());
        benchmark::DoNotOptimize(tracks.ringMap.amplitude_rad.data());
    }
    state.counters["joints_found"] = joints;
    state.counters["warnings"] = warnings;
    state.counters["order4.5_max_lag_error_rad"] = lagError;
    state.counters["order6_max_lag_error_in_sd"] = lagZ;
    setCounters(state, static_cast<double>(f.casing.size() + f.ring.size()));
    state.counters["blocks"] = static_cast<double>(blocks);
    state.counters["edges_per_channel"] = static_cast<double>(f.casing.size());
}
BENCHMARK(BM_FullChain)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same chain with the thread CPU time of each stage as counters (ms per iteration): shows
// where the time goes on a machine shared with other work.
double threadCpu_ms()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

void BM_FullChainStages(benchmark::State &state)
{
    const Fixture &f = Fixture::instance();
    PulseDecoderOptions po;
    po.stripesPerRevolution = kStripes;
    ResampleOptions ro;
    ro.maxOrder = 12.0;
    const TrackOptions to = trackOptions();
    double decode = 0.0, resample = 0.0, track = 0.0;
    for (auto _ : state) {
        const double t0 = threadCpu_ms();
        const PulseDecodeResult c = decodePulses(f.casing, po);
        const PulseDecodeResult r = decodePulses(f.ring, po);
        const double t1 = threadCpu_ms();
        const TwoChannelAngleSignal s = resampleTwoChannel(c.track, r.track, ro);
        const double t2 = threadCpu_ms();
        const TwoChannelOrderTracks tracks = trackOrdersTwoChannel(s, to);
        const double t3 = threadCpu_ms();
        decode += t1 - t0;
        resample += t2 - t1;
        track += t3 - t2;
        benchmark::DoNotOptimize(tracks.casing.data());
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["decode_cpu_ms"] = decode / n;
    state.counters["resample_cpu_ms"] = resample / n;
    state.counters["track_cpu_ms"] = track / n;
    setCounters(state, static_cast<double>(f.casing.size() + f.ring.size()));
}
BENCHMARK(BM_FullChainStages)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DecodePulses(benchmark::State &state)
{
    const Fixture &f = Fixture::instance();
    PulseDecoderOptions po;
    po.stripesPerRevolution = kStripes;
    const std::vector<double> &edges = state.range(0) == 0 ? f.casing : f.ring;
    for (auto _ : state) {
        const PulseDecodeResult c = decodePulses(edges, po);
        benchmark::DoNotOptimize(c.track.angle_rad.data());
    }
    setCounters(state, static_cast<double>(f.casing.size()));
}
BENCHMARK(BM_DecodePulses)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ResampleTwoChannel(benchmark::State &state)
{
    const Fixture &f = Fixture::instance();
    PulseDecoderOptions po;
    po.stripesPerRevolution = kStripes;
    const PulseDecodeResult c = decodePulses(f.casing, po);
    const PulseDecodeResult r = decodePulses(f.ring, po);
    ResampleOptions ro;
    ro.maxOrder = 12.0;
    for (auto _ : state) {
        const TwoChannelAngleSignal s = resampleTwoChannel(c.track, r.track, ro);
        benchmark::DoNotOptimize(s.ring.displacement_rad.data());
    }
    setCounters(state, static_cast<double>(f.casing.size() + f.ring.size()));
}
BENCHMARK(BM_ResampleTwoChannel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TrackOrdersTwoChannel(benchmark::State &state)
{
    const Fixture &f = Fixture::instance();
    PulseDecoderOptions po;
    po.stripesPerRevolution = kStripes;
    ResampleOptions ro;
    ro.maxOrder = 12.0;
    const TwoChannelAngleSignal s =
        resampleTwoChannel(decodePulses(f.casing, po).track, decodePulses(f.ring, po).track, ro);
    const TrackOptions to = trackOptions();
    for (auto _ : state) {
        const TwoChannelOrderTracks tracks = trackOrdersTwoChannel(s, to);
        benchmark::DoNotOptimize(tracks.casing.data());
    }
    setCounters(state, static_cast<double>(f.casing.size() + f.ring.size()));
}
BENCHMARK(BM_TrackOrdersTwoChannel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SynthesizePulses(benchmark::State &state)
{
    const Synthetic s;
    RotationFunction fc;
    fc.angle_rad = [s](double t) { return s.angle(t, 1.0); };
    SyntheticTapeOptions oc;
    oc.stripesPerRevolution = kStripes;
    oc.buttJointError = 0.3;
    std::size_t n = 0;
    for (auto _ : state) {
        const SyntheticPulseTrain p = synthesizePulses(fc, 0.0, kDuration_s, oc);
        n = p.edges_s.size();
        benchmark::DoNotOptimize(p.edges_s.data());
    }
    setCounters(state, static_cast<double>(n));
}
BENCHMARK(BM_SynthesizePulses)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// A demo-sized run: the same kind of run-up over 12 s on 120-stripe tapes, as a Run.
const Run &demoRun()
{
    static const Run run = [] {
        constexpr double duration_s = 12.0;
        constexpr int stripes = 120;
        Synthetic s;
        s.alpha = (3000.0 - 1000.0) * std::numbers::pi / 30.0 / duration_s;
        const std::complex<double> ratio = std::polar(1.2, -0.3);
        RotationFunction fc, fr;
        fc.angle_rad = [s](double t) { return s.angle(t, 1.0); };
        fr.angle_rad = [s, ratio](double t) { return s.angle(t, ratio) + 0.7; };
        SyntheticTapeOptions oc;
        oc.stripesPerRevolution = stripes;
        oc.buttJointError = 0.3;
        oc.stripeWidthStd = 0.002;
        oc.timingJitter_s = 10e-9;
        oc.seed = 21;
        SyntheticTapeOptions orr = oc;
        orr.buttJointError = -0.2;
        orr.seed = 22;
        Run r;
        r.metadata.setSourceFile("demo-sized.csv");
        r.metadata.setNumber("pulses_per_rev_casing", stripes);
        r.metadata.setNumber("pulses_per_rev_ring", stripes);
        r.metadata.setNumber("ring_inertia_kg_m2", 3.029e-2);
        r.pulses.push_back({"casing", synthesizePulses(fc, 0.0, duration_s, oc).edges_s});
        r.pulses.push_back({"ring", synthesizePulses(fr, 0.0, duration_s, orr).edges_s});
        r.validate();
        return r;
    }();
    return run;
}

void BM_AnalyseRun(benchmark::State &state)
{
    const Run &run = demoRun();
    RunAnalysisSettings settings;
    RunOutputs outputs;
    const bool views = state.range(0) == 1;
    settings.computeOrderMap = views;
    outputs.waveform = outputs.orderMap = outputs.campbell = views;
    std::size_t points = 0;
    for (auto _ : state) {
        const RunResult r = analyseRun(run, settings, outputs);
        points = 0;
        for (const IdentifiedTrack &t : r.identified)
            points += t.points.size();
        benchmark::DoNotOptimize(r.tracks.channels.data());
    }
    state.counters["identified_points"] = static_cast<double>(points);
    setCounters(state,
                static_cast<double>(run.pulses[0].edges_s.size() + run.pulses[1].edges_s.size()));
}
BENCHMARK(BM_AnalyseRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
