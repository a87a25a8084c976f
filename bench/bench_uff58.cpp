// UFF dataset 58 / 58b read throughput through the registry's "uff58" reader, on files
// generated into a temporary folder (/tmp) by the test writer (tests/common/Uff58TestWriter.h,
// records 1-11) with the bulk data appended here:
//  - 58b binary: two records of 8 M doubles (128 MB), little endian (native) and big endian
//    (byte-swapped), and two of 8 M floats (64 MB); target >= 300 MB/s;
//  - ASCII 58: two records of 1 M doubles in 4E20.12 lines (about 42 MB), read, and listed only
//    (headers; record 12 skipped line by line).
// Throughput is file bytes per second of wall time (each iteration opens, maps, scans and
// decodes the whole file).
// Run: ./build/release/bench/bench_uff58 --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <Uff58TestWriter.h>

#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace torsion::core;
namespace uff = torsion::test::uff;

namespace {

constexpr std::size_t kBinarySamples = 8'000'000;
constexpr std::size_t kAsciiSamples = 1'000'000;

double sample(std::size_t i, int channel)
{
    return 0.01 * std::sin(1e-3 * static_cast<double>(i) + channel) + 1e-7 * static_cast<double>(i);
}

/// Records "    -1" ... record 11 of a dataset whose record 12 the caller appends.
std::string headerOf(uff::Function58 f, long long count)
{
    f.declaredCount = count;
    if (f.encoding == uff::Encoding::Binary)
        f.declaredBytes = count * (f.precision == uff::Precision::Double ? 8 : 4);
    f.terminator = false;
    return uff::dataset58(f); // no values: only the header records
}

QString writeBinary(QTemporaryDir &dir, const char *name, uff::Precision precision,
                    uff::ByteOrder order)
{
    const QString path = dir.filePath(QString::fromLatin1(name));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    for (int c = 0; c < 2; ++c) {
        uff::Function58 f;
        f.encoding = uff::Encoding::Binary;
        f.precision = precision;
        f.byteOrder = order;
        f.idLines[0] = c == 0 ? "casing" : "ring";
        f.abscissaIncrement = 1e-5;
        const std::string head = headerOf(f, static_cast<long long>(kBinarySamples));
        file.write(head.data(), static_cast<qint64>(head.size()));
        std::string data;
        data.reserve(kBinarySamples * 8);
        for (std::size_t i = 0; i < kBinarySamples; ++i)
            uff::appendFloat(data, sample(i, c), precision == uff::Precision::Double, order);
        file.write(data.data(), static_cast<qint64>(data.size()));
        file.write("    -1\n");
    }
    return path;
}

QString writeAscii(QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("ascii.uff"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    for (int c = 0; c < 2; ++c) {
        uff::Function58 f;
        f.idLines[0] = c == 0 ? "casing" : "ring";
        f.abscissaIncrement = 1e-5;
        const std::string head = headerOf(f, static_cast<long long>(kAsciiSamples));
        file.write(head.data(), static_cast<qint64>(head.size()));
        std::string data;
        data.reserve(kAsciiSamples * 21 + 16);
        char buf[32];
        for (std::size_t i = 0; i < kAsciiSamples; ++i) {
            const int n = std::snprintf(buf, sizeof buf, "%20.12E", sample(i, c));
            data.append(buf, static_cast<std::size_t>(n));
            if (i % 4 == 3 || i + 1 == kAsciiSamples)
                data += '\n';
        }
        file.write(data.data(), static_cast<qint64>(data.size()));
        file.write("    -1\n");
    }
    return path;
}

struct Files
{
    QTemporaryDir dir;
    QString binaryDouble, binaryDoubleBig, binarySingle, ascii;
    Files()
    {
        binaryDouble = writeBinary(dir, "b8.uff", uff::Precision::Double, uff::ByteOrder::Little);
        binaryDoubleBig = writeBinary(dir, "b8be.uff", uff::Precision::Double, uff::ByteOrder::Big);
        binarySingle = writeBinary(dir, "b4.uff", uff::Precision::Single, uff::ByteOrder::Little);
        ascii = writeAscii(dir);
    }
};

const Files &files()
{
    static const auto f = std::make_unique<Files>();
    return *f;
}

const RunReader &reader()
{
    return *ReaderRegistry::instance().find("uff58");
}

void readAll(benchmark::State &state, const QString &path, std::size_t expectedSamples)
{
    const qint64 bytes = QFileInfo(path).size();
    for (auto _ : state) {
        const std::vector<ChannelData> d = reader().read(path, {}, {});
        if (d.size() != 2 || d[0].values.size() != expectedSamples)
            state.SkipWithError("wrong channel size");
        benchmark::DoNotOptimize(d.data());
    }
    state.SetBytesProcessed(state.iterations() * bytes);
}

void BM_Read58bDoubleLittle(benchmark::State &state)
{
    readAll(state, files().binaryDouble, kBinarySamples);
}
void BM_Read58bDoubleBig(benchmark::State &state)
{
    readAll(state, files().binaryDoubleBig, kBinarySamples);
}
void BM_Read58bSingleLittle(benchmark::State &state)
{
    readAll(state, files().binarySingle, kBinarySamples);
}
void BM_ReadAscii58Double(benchmark::State &state)
{
    readAll(state, files().ascii, kAsciiSamples);
}
void listOnly(benchmark::State &state, const QString &path)
{
    const qint64 bytes = QFileInfo(path).size();
    for (auto _ : state) {
        const ChannelCatalogue cat = reader().listChannels(path, {});
        benchmark::DoNotOptimize(cat.channels.data());
    }
    state.SetBytesProcessed(state.iterations() * bytes);
}
void BM_List58bDouble(benchmark::State &state)
{
    listOnly(state, files().binaryDouble);
}
void BM_ListAscii58(benchmark::State &state)
{
    listOnly(state, files().ascii);
}
} // namespace

BENCHMARK(BM_Read58bDoubleLittle)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Read58bDoubleBig)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Read58bSingleLittle)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadAscii58Double)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_List58bDouble)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ListAscii58)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
