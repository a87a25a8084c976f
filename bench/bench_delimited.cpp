// Delimited-text reader throughput against run CSV v1 on the same data, in one run:
//  - 10 million rows of time + casing (the 10 M-row file of bench_runcsv) as run CSV v1
//    (readRunCsv), as a comma CSV and as a semicolon / decimal-comma export (read());
//  - the same comma file reading one column only;
//  - listChannels() and preview() of a ~1 GB four-column export (generated into /tmp and
//    deleted at exit), which must stay below 0.2 s.
// Run: ./build/release/bench/bench_delimited --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <string>

using namespace torsion::core;

namespace {

constexpr std::size_t kRows = 10'000'000;

double timeOf(std::size_t i)
{
    return static_cast<double>(i) / 51200.0;
}
double casingOf(std::size_t i)
{
    return 1e-3 * std::sin(0.001 * static_cast<double>(i));
}

void appendNumber(std::string &out, double v, bool decimalComma)
{
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    for (char *p = buffer; p < ptr; ++p)
        out.push_back(decimalComma && *p == '.' ? ',' : *p);
}

/// Writes rows of `columns` numbers from `value(row, column)` with a header.
template <class Value>
void writeDelimited(const QString &path, const std::string &header, std::size_t rows,
                    std::size_t columns, char delimiter, bool decimalComma, Value value)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    std::string buffer = header + "\n";
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t c = 0; c < columns; ++c) {
            if (c)
                buffer.push_back(delimiter);
            appendNumber(buffer, value(i, c), decimalComma);
        }
        buffer.push_back('\n');
        if (buffer.size() > (1u << 22)) {
            f.write(buffer.data(), static_cast<qint64>(buffer.size()));
            buffer.clear();
        }
    }
    f.write(buffer.data(), static_cast<qint64>(buffer.size()));
}

struct Files
{
    QTemporaryDir dir{QStringLiteral("/tmp/bench_delimited-XXXXXX")};
    QString runCsv, comma, semicolon;
    Files()
    {
        Run run;
        run.time_s.resize(kRows);
        run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, {}});
        run.sampled[0].values.resize(kRows);
        for (std::size_t i = 0; i < kRows; ++i) {
            run.time_s[i] = timeOf(i);
            run.sampled[0].values[i] = casingOf(i);
        }
        runCsv = dir.filePath(QStringLiteral("10M_run.csv"));
        writeRunCsv(run, runCsv);
        const auto value = [](std::size_t i, std::size_t c) { return c ? casingOf(i) : timeOf(i); };
        comma = dir.filePath(QStringLiteral("10M_comma.csv"));
        writeDelimited(comma, "Time [s],TV casing [rad]", kRows, 2, ',', false, value);
        semicolon = dir.filePath(QStringLiteral("10M_semicolon.csv"));
        writeDelimited(semicolon, "Zeit [s];TV Gehaeuse [rad]", kRows, 2, ';', true, value);
    }
};

Files &files()
{
    static Files f;
    return f;
}

/// Generated on first use only, so that a filtered run of the read benchmarks skips it.
struct HugeFile
{
    QTemporaryDir dir{QStringLiteral("/tmp/bench_delimited-XXXXXX")};
    QString path;
    HugeFile()
    {
        // ~1 GB: time + 3 channels, about 68 bytes a row.
        path = dir.filePath(QStringLiteral("1GB.csv"));
        writeDelimited(
            path,
            "Dewesoft-style export\nSample rate;51200;Hz\n\nTime [s];TV casing [deg];TV ring "
            "[deg];Engine speed [rpm]",
            17'500'000, 4, ';', true, [](std::size_t i, std::size_t c) {
                return c == 0 ? timeOf(i) : c == 3 ? 1500.0 + 1e-4 * i : 57.0 * casingOf(i + c);
            });
    }
};

HugeFile &hugeFile()
{
    static HugeFile f;
    return f;
}

const RunReader &delimited()
{
    return *ReaderRegistry::instance().find("delimited");
}

void setBytes(benchmark::State &state, const QString &path)
{
    const double bytes = static_cast<double>(QFileInfo(path).size());
    state.counters["MB"] = bytes / 1e6;
    state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}

void BM_RunCsv10M(benchmark::State &state)
{
    const QString path = files().runCsv;
    for (auto _ : state) {
        const Run run = readRunCsv(path);
        benchmark::DoNotOptimize(run.time_s.data());
    }
    setBytes(state, path);
}
BENCHMARK(BM_RunCsv10M)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_DelimitedComma10M(benchmark::State &state)
{
    const QString path = files().comma;
    for (auto _ : state) {
        const auto data = delimited().read(path, {}, {});
        benchmark::DoNotOptimize(data.data());
    }
    setBytes(state, path);
}
BENCHMARK(BM_DelimitedComma10M)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_DelimitedSemicolonDecimalComma10M(benchmark::State &state)
{
    const QString path = files().semicolon;
    for (auto _ : state) {
        const auto data = delimited().read(path, {}, {});
        benchmark::DoNotOptimize(data.data());
    }
    setBytes(state, path);
}
BENCHMARK(BM_DelimitedSemicolonDecimalComma10M)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

void BM_DelimitedCommaOneColumn10M(benchmark::State &state)
{
    const QString path = files().comma;
    const std::vector<std::string> ids{"TV casing [rad]"};
    for (auto _ : state) {
        const auto data = delimited().read(path, ids, {});
        benchmark::DoNotOptimize(data.data());
    }
    setBytes(state, path);
}
BENCHMARK(BM_DelimitedCommaOneColumn10M)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

void BM_ListChannels1GB(benchmark::State &state)
{
    const QString path = hugeFile().path;
    std::int64_t samples = 0;
    for (auto _ : state) {
        const ChannelCatalogue cat = delimited().listChannels(path, {});
        samples = cat.channels.front().samples;
        benchmark::DoNotOptimize(cat.channels.data());
    }
    state.counters["MB"] = static_cast<double>(QFileInfo(path).size()) / 1e6;
    state.counters["rows"] = static_cast<double>(samples);
}
BENCHMARK(BM_ListChannels1GB)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Preview1GB(benchmark::State &state)
{
    const QString path = hugeFile().path;
    const ChannelCatalogue cat = delimited().listChannels(path, {});
    for (auto _ : state) {
        const auto p = delimited().preview(path, cat, {}, 10, 64 << 20);
        benchmark::DoNotOptimize(p.data());
    }
}
BENCHMARK(BM_Preview1GB)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
