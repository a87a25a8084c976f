// Run CSV v1 load time: the 60 s two-channel run-up at 360 stripes (1000 -> 3000 r/min, about
// 720 000 edges per channel, ~28 MB) and a 10-million-row file; file -> order tracks in this
// process, and the whole `torsionbench-cli track FILE --json` process (start to JSON written).
// Run: ./build/release/bench/bench_runcsv --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
// Write the run-up file for other measurements (e.g. /usr/bin/time -v of the CLI):
//      ./build/release/bench/bench_runcsv --write-run-up=FILE [--duration=SECONDS]
// (--duration stretches the same 1000 -> 3000 r/min ramp over SECONDS: 3600 gives the hour-long
// recording of 2 x 43 M edges, about 2.1 GB.) The 60 s / 10 min / 60 min figures of
// `torsionbench-cli track`, which streams such a file: scripts/bench-track-stream writes the
// three files, times the CLI (wall time, peak RSS) and deletes them.
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include <QFileInfo>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

using namespace torsion::core;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// theta(t) of a linear run-up 1000 -> 3000 r/min in `duration_s`, plus a small order-6
/// vibration.
RotationFunction runUpRotation(double amplitude_rad, double phase_rad, double duration_s)
{
    const double w0 = 1000.0 / 60.0 * kTwoPi;
    const double a = (3000.0 - 1000.0) / 60.0 / duration_s * kTwoPi;
    return {[=](double t) {
                const double mean = w0 * t + 0.5 * a * t * t;
                return mean + amplitude_rad * std::sin(6.0 * mean + phase_rad);
            },
            [=](double t) {
                const double mean = w0 * t + 0.5 * a * t * t;
                const double speed = w0 + a * t;
                return speed * (1.0 + 6.0 * amplitude_rad * std::cos(6.0 * mean + phase_rad));
            }};
}

/// The two-channel run-up at 360 stripes (tape errors, joint, timing jitter) as run CSV v1.
void writeRunUp(const QString &path, double duration_s)
{
    SyntheticTapeOptions tape;
    tape.stripesPerRevolution = 360;
    tape.buttJointError = 0.3;
    tape.stripeWidthStd = 0.002;
    tape.timingJitter_s = 2e-8;
    Run run;
    run.metadata.set("pulses_per_rev_casing", "360");
    run.metadata.set("pulses_per_rev_ring", "360");
    run.pulses.push_back(
        {"casing",
         synthesizePulses(runUpRotation(1e-3, 0.0, duration_s), 0.0, duration_s, tape).edges_s});
    tape.seed = 2;
    run.pulses.push_back(
        {"ring",
         synthesizePulses(runUpRotation(1.1e-3, -0.1, duration_s), 0.0, duration_s, tape).edges_s});
    writeRunCsv(run, path);
}

struct Files
{
    QTemporaryDir dir;
    QString runUp;
    QString tenMillion;
    Files()
    {
        runUp = dir.filePath(QStringLiteral("runup.csv"));
        writeRunUp(runUp, 60.0);

        Run big;
        constexpr std::size_t rows = 10'000'000;
        big.time_s.resize(rows);
        big.sampled.push_back({"casing", SampledQuantity::Displacement_rad, {}});
        big.sampled[0].values.resize(rows);
        for (std::size_t i = 0; i < rows; ++i) {
            big.time_s[i] = static_cast<double>(i) / 51200.0;
            big.sampled[0].values[i] = 1e-3 * std::sin(0.001 * static_cast<double>(i));
        }
        tenMillion = dir.filePath(QStringLiteral("10M.csv"));
        writeRunCsv(big, tenMillion);
    }
};

Files &files()
{
    static Files f;
    return f;
}

void BM_ReadRunUpCsv(benchmark::State &state)
{
    const QString path = files().runUp;
    std::size_t edges = 0;
    for (auto _ : state) {
        const Run run = readRunCsv(path);
        edges = run.pulses[0].edges_s.size() + run.pulses[1].edges_s.size();
        benchmark::DoNotOptimize(run.pulses.data());
    }
    const double bytes = static_cast<double>(QFileInfo(path).size());
    state.counters["MB"] = bytes / 1e6;
    state.counters["edges"] = static_cast<double>(edges);
    state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_ReadRunUpCsv)->Unit(benchmark::kMillisecond)->UseRealTime();

/// File to results, as `torsionbench-cli track RUN` does it: load the run-up, decode both tapes,
/// resample on the common reference and track all half orders 0.5-12 (no order map). Arg: the
/// analysis' threads (1: as in a campaign; 0: every core, as the CLI).
void BM_TrackRunUpFromFile(benchmark::State &state)
{
    const QString path = files().runUp;
    RunAnalysisSettings settings;
    settings.computeOrderMap = false;
    AnalysisControl control;
    control.threads = static_cast<int>(state.range(0));
    std::size_t blocks = 0;
    for (auto _ : state) {
        const RunTracks tracks = trackRun(readRunCsv(path), settings, control);
        blocks = tracks.channels.front().tracks.front().speed_rpm.size();
        benchmark::DoNotOptimize(tracks.channels.data());
    }
    state.counters["blocks"] = static_cast<double>(blocks);
}
BENCHMARK(BM_TrackRunUpFromFile)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The rows per channel of the run-up counted without parsing (PulseCsvReader::countRows, the
/// streamed analysis' look at the record's length). Arg: threads.
void BM_CountPulseRows(benchmark::State &state)
{
    const QString path = files().runUp;
    for (auto _ : state) {
        const std::vector<std::uint64_t> rows =
            PulseCsvReader::countRows(path, {"casing", "ring"}, static_cast<int>(state.range(0)));
        benchmark::DoNotOptimize(rows.data());
    }
    state.SetBytesProcessed(QFileInfo(path).size() * state.iterations());
}
BENCHMARK(BM_CountPulseRows)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The run-up's edges read block by block (PulseCsvReader, 4 MB blocks), parsed in turn (Arg 1)
/// or on two workers (Arg 2).
void BM_ReadPulseBlocks(benchmark::State &state)
{
    const QString path = files().runUp;
    std::size_t edges = 0;
    for (auto _ : state) {
        PulseCsvReader reader(path, std::size_t(4) << 20, static_cast<int>(state.range(0)));
        std::vector<std::vector<double>> block;
        edges = 0;
        while (reader.next(block))
            for (const std::vector<double> &c : block)
                edges += c.size();
        benchmark::DoNotOptimize(edges);
    }
    state.counters["edges"] = static_cast<double>(edges);
    state.SetBytesProcessed(QFileInfo(path).size() * state.iterations());
}
BENCHMARK(BM_ReadPulseBlocks)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The same results streamed from the file in bounded memory (analyseRunFile: a count of the
/// rows, then two passes over the file read in blocks), as `torsionbench-cli track` does for a
/// large pulse file. Arg: the analysis' threads (1: the calling thread; 0: every core, as the
/// CLI).
void BM_TrackRunUpStreamed(benchmark::State &state)
{
    const QString path = files().runUp;
    RunAnalysisSettings settings;
    settings.computeOrderMap = false;
    RunOutputs outputs;
    outputs.harmonics = false;
    outputs.identification = false;
    AnalysisControl control;
    control.threads = static_cast<int>(state.range(0));
    std::size_t blocks = 0;
    for (auto _ : state) {
        const std::optional<RunResult> r = analyseRunFile(path, settings, outputs, control);
        if (!r) {
            state.SkipWithError("the run-up file is not streamed");
            return;
        }
        blocks = r->tracks.channels.front().tracks.front().speed_rpm.size();
        benchmark::DoNotOptimize(r->tracks.channels.data());
    }
    state.counters["blocks"] = static_cast<double>(blocks);
}
BENCHMARK(BM_TrackRunUpStreamed)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The whole `torsionbench-cli track FILE --json` process, from its start to the JSON written
/// (to a file), as a user runs it: process start, Qt, reading, analysis on both cores, output.
void BM_TrackCliProcess(benchmark::State &state)
{
    const QString path = files().runUp;
    const std::string in = path.toStdString();
    const std::string out = files().dir.filePath(QStringLiteral("track.json")).toStdString();
    std::vector<std::string> args = {TORSION_CLI_PATH, "track", in, "--json"};
    std::vector<char *> argv;
    for (std::string &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto _ : state) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        pid_t pid = 0;
        const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        int status = 0;
        if (rc != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
            WEXITSTATUS(status) != 0) {
            state.SkipWithError("torsionbench-cli track failed");
            return;
        }
    }
    state.counters["json_MB"] =
        static_cast<double>(QFileInfo(QString::fromStdString(out)).size()) / 1e6;
}
BENCHMARK(BM_TrackCliProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadTenMillionRows(benchmark::State &state)
{
    const QString path = files().tenMillion;
    for (auto _ : state) {
        const Run run = readRunCsv(path);
        benchmark::DoNotOptimize(run.time_s.data());
    }
    const double bytes = static_cast<double>(QFileInfo(path).size());
    state.counters["MB"] = bytes / 1e6;
    state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_ReadTenMillionRows)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// Handles --write-run-up=FILE [--duration=SECONDS]; false when not asked.
bool writeRequested(int argc, char **argv, int &status)
{
    QString path;
    double duration_s = 60.0;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a(argv[i]);
        if (a.starts_with("--write-run-up="))
            path = QString::fromUtf8(a.substr(15));
        else if (a.starts_with("--duration="))
            duration_s = std::stod(std::string(a.substr(11)));
    }
    if (path.isEmpty())
        return false;
    try {
        writeRunUp(path, duration_s);
        status = 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bench_runcsv: %s\n", e.what());
        status = 2;
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    if (int status = 0; writeRequested(argc, argv, status))
        return status;
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
