// NI TDMS reader: listing a ~1 GB file of 4096 segments (lead-ins and metadata only, seeking from
// segment to segment; target < 0.2 s) and read throughput (file MB/s) of a 512 MB contiguous file
// and a 512 MB interleaved file (4 f64 channels each, 64 segments). The files are generated into
// /tmp at start-up (never committed) with the test writer and deleted at exit.
// Run: ./build/release/bench/bench_tdms --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <TdmsTestWriter.h>

#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QFileInfo>

#include <benchmark/benchmark.h>

#include <cstdio>

using namespace torsion::core;
namespace tw = torsion::test::tdms;

namespace {

const RunReader &tdms()
{
    return *ReaderRegistry::instance().find("tdms");
}

/// Writes `segments` segments of 4 f64 channels x `perChannel` values (index in segment 1,
/// index reuse in the following ones: what LabVIEW's TDMS Write loop produces).
void writeFile(const QString &path, int segments, std::uint64_t perChannel, bool interleaved)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        std::abort();
    std::vector<double> block(4 * perChannel);
    for (int s = 0; s < segments; ++s) {
        tw::Segment seg;
        seg.toc = tw::MetaData | tw::RawData | (s == 0 ? tw::NewObjList : 0u) |
                  (interleaved ? tw::Interleaved : 0u);
        for (int c = 0; c < 4; ++c) {
            const std::string p = tw::path({"Measured Data", "ch" + std::to_string(c)});
            if (s == 0)
                seg.objects.push_back(tw::plain(p, tw::F64, perChannel,
                                                {tw::Property::f64("wf_increment", 1e-5),
                                                 tw::Property::str("unit_string", "V")}));
            else
                seg.objects.push_back(tw::reuse(p));
        }
        for (std::size_t i = 0; i < block.size(); ++i)
            block[i] = 1e-3 * static_cast<double>(i) + s;
        const std::vector<std::uint8_t> meta = tw::segmentBytes(seg); // lead-in + metadata
        // Patch the lead-in's offsets for the raw data appended below.
        std::vector<std::uint8_t> head = meta;
        const std::uint64_t rawBytes = block.size() * sizeof(double);
        const std::uint64_t metaBytes = head.size() - 28;
        const std::uint64_t next = metaBytes + rawBytes;
        std::memcpy(head.data() + 12, &next, 8);
        f.write(reinterpret_cast<const char *>(head.data()), static_cast<qint64>(head.size()));
        f.write(reinterpret_cast<const char *>(block.data()), static_cast<qint64>(rawBytes));
    }
}

struct Files
{
    QString many = QStringLiteral("/tmp/torsionbench-bench-tdms-1gb.tdms");
    QString contiguous = QStringLiteral("/tmp/torsionbench-bench-tdms-contiguous.tdms");
    QString interleaved = QStringLiteral("/tmp/torsionbench-bench-tdms-interleaved.tdms");
    Files()
    {
        writeFile(many, 4096, 8192, false);       // 4096 x 256 KiB = 1 GiB
        writeFile(contiguous, 64, 262144, false); // 64 x 8 MiB = 512 MiB
        writeFile(interleaved, 64, 262144, true);
    }
    ~Files()
    {
        QFile::remove(many);
        QFile::remove(contiguous);
        QFile::remove(interleaved);
    }
};

Files &files()
{
    static Files f;
    return f;
}

void BM_TdmsListChannels_1GiB_4096Segments(benchmark::State &state)
{
    const QString p = files().many;
    for (auto _ : state) {
        const ChannelCatalogue cat = tdms().listChannels(p, {});
        if (cat.channels.size() != 4 || cat.channels[0].samples != 4096 * 8192)
            state.SkipWithError("wrong catalogue");
        benchmark::DoNotOptimize(cat);
    }
    state.counters["file_MB"] = static_cast<double>(QFileInfo(p).size()) / 1e6;
}

void readAll(benchmark::State &state, const QString &p)
{
    const auto bytes = QFileInfo(p).size();
    for (auto _ : state) {
        const std::vector<ChannelData> data = tdms().read(p, {}, {});
        if (data.size() != 4 || data[3].values.size() != 64u * 262144u)
            state.SkipWithError("wrong data");
        benchmark::DoNotOptimize(data);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes);
}

void BM_TdmsRead_Contiguous_512MiB(benchmark::State &state)
{
    readAll(state, files().contiguous);
}

void BM_TdmsRead_Interleaved_512MiB(benchmark::State &state)
{
    readAll(state, files().interleaved);
}

} // namespace

BENCHMARK(BM_TdmsListChannels_1GiB_4096Segments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TdmsRead_Contiguous_512MiB)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TdmsRead_Interleaved_512MiB)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    files(); // generate before timing
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0; // the static Files deletes the /tmp files at exit
}
