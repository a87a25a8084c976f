// Read throughput of the audio (libsndfile) and HDF5 (libhdf5) readers through the registry, on
// large files generated once into a temporary folder: file MB (10^6 bytes) per second, whole
// file read into double channels (what an import does). Target: >= 300 MB/s.
//   WAV: 4 channels x 8 M frames, 16-bit PCM (64 MB) and 32-bit float (128 MB), written by hand;
//   HDF5 (written with libhdf5): two contiguous float64 datasets of 8 M values (128 MB), one
//   contiguous [8 M, 4] float32 table (128 MB), and a gzip(1)+shuffle chunked float64 dataset of
//   8 M values (MB/s counted on the 64 MB of decompressed data: inflate dominates).
// Run: ./build/release/bench/bench_audiohdf5 --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true

#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace torsion::core;

namespace {

constexpr std::int64_t kFrames = 8 * 1024 * 1024;
constexpr int kChannels = 4;

double signal(std::int64_t i, int c)
{
    return 0.9 * std::sin(1e-3 * static_cast<double>(i) * (c + 1) + c);
}

void put32(QByteArray &b, std::uint32_t v)
{
    for (int k = 0; k < 4; ++k)
        b.append(static_cast<char>((v >> (8 * k)) & 0xFF));
}

void put16(QByteArray &b, std::uint16_t v)
{
    b.append(static_cast<char>(v & 0xFF));
    b.append(static_cast<char>(v >> 8));
}

/// A canonical 44-byte-header WAV (format tag 1 = PCM 16, 3 = IEEE float 32), little-endian.
void writeWav(const QString &path, bool asFloat)
{
    const int bytes = asFloat ? 4 : 2;
    const std::uint32_t dataSize = static_cast<std::uint32_t>(kFrames * kChannels * bytes);
    QByteArray h;
    h.append("RIFF");
    put32(h, 36 + dataSize);
    h.append("WAVEfmt ");
    put32(h, 16);
    put16(h, asFloat ? 3 : 1);
    put16(h, kChannels);
    put32(h, 51200);
    put32(h, 51200u * kChannels * bytes);
    put16(h, static_cast<std::uint16_t>(kChannels * bytes));
    put16(h, static_cast<std::uint16_t>(8 * bytes));
    h.append("data");
    put32(h, dataSize);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    f.write(h);
    std::vector<char> block;
    constexpr std::int64_t kBlock = 65536;
    for (std::int64_t start = 0; start < kFrames; start += kBlock) {
        block.clear();
        for (std::int64_t i = start; i < start + kBlock && i < kFrames; ++i)
            for (int c = 0; c < kChannels; ++c) {
                char s[4];
                if (asFloat) {
                    const float v = static_cast<float>(signal(i, c));
                    std::memcpy(s, &v, 4);
                } else {
                    const auto v = static_cast<std::int16_t>(std::lround(signal(i, c) * 32767.0));
                    std::memcpy(s, &v, 2);
                }
                block.insert(block.end(), s, s + bytes);
            }
        f.write(block.data(), static_cast<qint64>(block.size()));
    }
}

void writeDataset(hid_t file, const char *name, hid_t type, int rank, const hsize_t *dims,
                  hid_t dcpl, const void *data)
{
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dwrite(ds, type == H5T_IEEE_F32LE ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
             H5P_DEFAULT, data);
    H5Dclose(ds);
    H5Sclose(space);
}

void writeHdf5(const QString &contiguous, const QString &table, const QString &gzip)
{
    std::vector<double> a(static_cast<std::size_t>(kFrames));
    std::vector<double> b(a.size());
    for (std::int64_t i = 0; i < kFrames; ++i) {
        a[static_cast<std::size_t>(i)] = signal(i, 0);
        b[static_cast<std::size_t>(i)] = signal(i, 1);
    }
    const hsize_t n[1] = {static_cast<hsize_t>(kFrames)};
    hid_t f = H5Fcreate(QFile::encodeName(contiguous).constData(), H5F_ACC_TRUNC, H5P_DEFAULT,
                        H5P_DEFAULT);
    const hid_t g = H5Gcreate2(f, "/run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
    writeDataset(f, "/run/casing", H5T_IEEE_F64LE, 1, n, H5P_DEFAULT, a.data());
    writeDataset(f, "/run/ring", H5T_IEEE_F64LE, 1, n, H5P_DEFAULT, b.data());
    H5Fclose(f);

    std::vector<float> t(static_cast<std::size_t>(kFrames) * kChannels);
    for (std::int64_t i = 0; i < kFrames; ++i)
        for (int c = 0; c < kChannels; ++c)
            t[static_cast<std::size_t>(i * kChannels + c)] = static_cast<float>(signal(i, c));
    const hsize_t dims[2] = {static_cast<hsize_t>(kFrames), kChannels};
    f = H5Fcreate(QFile::encodeName(table).constData(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeDataset(f, "/table", H5T_IEEE_F32LE, 2, dims, H5P_DEFAULT, t.data());
    H5Fclose(f);

    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    const hsize_t chunk[1] = {65536};
    H5Pset_chunk(dcpl, 1, chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
    f = H5Fcreate(QFile::encodeName(gzip).constData(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeDataset(f, "/casing", H5T_IEEE_F64LE, 1, n, dcpl, a.data());
    H5Fclose(f);
    H5Pclose(dcpl);
}

struct Files
{
    QTemporaryDir dir;
    QString wav16 = dir.filePath("pcm16.wav");
    QString wavFloat = dir.filePath("float32.wav");
    QString h5 = dir.filePath("contiguous.h5");
    QString h5Table = dir.filePath("table.h5");
    QString h5Gzip = dir.filePath("gzip.h5");
    Files()
    {
        writeWav(wav16, false);
        writeWav(wavFloat, true);
        writeHdf5(h5, h5Table, h5Gzip);
    }
};

Files &files()
{
    static Files f;
    return f;
}

void readAll(benchmark::State &state, const char *reader, const QString &path, double bytes)
{
    const RunReader *r = ReaderRegistry::instance().find(reader);
    std::size_t values = 0;
    for (auto _ : state) {
        const std::vector<ChannelData> data = r->read(path, {}, {});
        values = 0;
        for (const ChannelData &d : data)
            values += d.values.size();
        benchmark::DoNotOptimize(data.data());
    }
    state.counters["MB"] = bytes / 1e6;
    state.counters["values"] = static_cast<double>(values);
    state.counters["MB_per_s"] = benchmark::Counter(
        bytes / 1e6 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ReadWavPcm16(benchmark::State &state)
{
    readAll(state, "audio", files().wav16, static_cast<double>(QFileInfo(files().wav16).size()));
}
BENCHMARK(BM_ReadWavPcm16)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadWavFloat32(benchmark::State &state)
{
    readAll(state, "audio", files().wavFloat,
            static_cast<double>(QFileInfo(files().wavFloat).size()));
}
BENCHMARK(BM_ReadWavFloat32)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadHdf5Contiguous(benchmark::State &state)
{
    readAll(state, "hdf5", files().h5, static_cast<double>(QFileInfo(files().h5).size()));
}
BENCHMARK(BM_ReadHdf5Contiguous)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadHdf5Table(benchmark::State &state)
{
    readAll(state, "hdf5", files().h5Table, static_cast<double>(QFileInfo(files().h5Table).size()));
}
BENCHMARK(BM_ReadHdf5Table)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadHdf5Gzip(benchmark::State &state)
{
    // Counted on the decompressed bytes (8 M doubles).
    readAll(state, "hdf5", files().h5Gzip, static_cast<double>(kFrames) * 8.0);
}
BENCHMARK(BM_ReadHdf5Gzip)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The machine's ceiling for any reader: filling the same 33.5 M doubles (4 x 8 M, the PCM16
/// WAV's output) into fresh vectors, no file involved. MB_per_s counted on the 64 MB WAV.
void BM_FillDoublesBaseline(benchmark::State &state)
{
    for (auto _ : state) {
        std::vector<std::vector<double>> channels(kChannels);
        for (int c = 0; c < kChannels; ++c) {
            channels[static_cast<std::size_t>(c)].reserve(static_cast<std::size_t>(kFrames));
            for (std::int64_t i = 0; i < kFrames; ++i)
                channels[static_cast<std::size_t>(c)].push_back(static_cast<double>(i) * 0.5);
        }
        benchmark::DoNotOptimize(channels.data());
    }
    const double bytes = static_cast<double>(kFrames) * kChannels * 2.0;
    state.counters["MB_per_s"] = benchmark::Counter(
        bytes / 1e6 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FillDoublesBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
