// MATLAB .mat runs through libmatio: v5 and v7.3 round trips, files written with matio itself in
// every class the reader converts, and the refusals (complex, 0x0, sparse, cell, matrix, NaN,
// truncated and corrupt files) as InputError, never a crash.
#include <torsion/core/Error.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/core/io/RunMat.h>

#include "TestCompare.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <matio.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace torsion::core;

namespace {

/// Writes a .mat file with matio directly (independent of the code under test).
class MatFile
{
public:
    MatFile(const QString &path, mat_ft version,
            matio_compression compression = MAT_COMPRESSION_NONE)
        : m_mat(Mat_CreateVer(QFile::encodeName(path).constData(), nullptr, version)),
          m_compression(compression)
    {}
    ~MatFile()
    {
        if (m_mat)
            Mat_Close(m_mat);
    }
    MatFile(const MatFile &) = delete;
    MatFile &operator=(const MatFile &) = delete;
    [[nodiscard]] bool ok() const { return m_mat != nullptr; }

    template <typename T>
    void numeric(const char *name, matio_classes cls, matio_types type, std::vector<T> data,
                 std::size_t rows, std::size_t cols)
    {
        std::size_t dims[2] = {rows, cols};
        write(Mat_VarCreate(name, cls, type, 2, dims, data.data(), 0));
    }
    void doubles(const char *name, const std::vector<double> &data, bool row = false)
    {
        numeric(name, MAT_C_DOUBLE, MAT_T_DOUBLE, data, row ? 1 : data.size(),
                row ? data.size() : 1);
    }
    void text(const char *name, const std::string &s)
    {
        std::size_t dims[2] = {1, s.size()};
        write(
            Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char *>(s.data()), 0));
    }
    void write(matvar_t *v)
    {
        QVERIFY(v != nullptr);
        QCOMPARE(Mat_VarWrite(m_mat, v, m_compression), 0);
        Mat_VarFree(v);
    }
    mat_t *get() { return m_mat; }

private:
    mat_t *m_mat;
    matio_compression m_compression;
};

std::vector<double> ramp(std::size_t n, double step, double offset = 0.0)
{
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = offset + step * static_cast<double>(i);
    return v;
}

std::string errorOf(const QString &path)
{
    try {
        (void)readRunMat(path);
    } catch (const InputError &e) {
        return e.what();
    } catch (const std::exception &e) {
        return std::string("unexpected exception type: ") + e.what();
    }
    return "no error";
}

bool v73Available()
{
    return matV73Supported();
}

} // namespace

class TestRunMat : public QObject
{
    Q_OBJECT

private slots:
    void roundTrip_data();
    void roundTrip();
    void matioWrittenFile_data();
    void matioWrittenFile();
    void badVariables_data();
    void badVariables();
    void truncated_data();
    void truncated();
    void corrupt();
    void mutatedFilesNeverCrash_data();
    void mutatedFilesNeverCrash();

private:
    QTemporaryDir m_dir;
};

void TestRunMat::roundTrip_data()
{
    QTest::addColumn<int>("version");
    QTest::newRow("v5") << int(MatVersion::V5);
    QTest::newRow("v7.3") << int(MatVersion::V73);
}

void TestRunMat::roundTrip()
{
    QFETCH(int, version);
    if (version == int(MatVersion::V73) && !v73Available())
        QSKIP("this libmatio was built without HDF5: no MAT v7.3 support");
    Run run;
    run.metadata.set("ring", "No.03-L");
    run.metadata.set("fluid", "No.02");
    run.metadata.setNumber("speed_rpm", 1500.0);
    run.metadata.setNumber("ring_inertia_kg_m2", 3.029e-2);
    run.metadata.set("notes", "motored, 333 K");
    run.time_s = ramp(1000, 1e-4);
    run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, ramp(1000, 1e-6, -1e-3)});
    run.sampled.push_back({"ring", SampledQuantity::Speed_rad_s, ramp(1000, 0.01, 157.0)});
    run.pulses.push_back({"tacho", ramp(5, 0.04, 0.001)});
    const QString path = m_dir.filePath(QStringLiteral("rt%1.mat").arg(version));
    writeRunMat(run, path, MatVersion(version));
    const Run back = loadRun(path);
    QCOMPARE(back.time_s.size(), std::size_t(1000));
    QCOMPARE(back.sampled.size(), std::size_t(2));
    const SampledChannel *ring = back.sampledChannel("ring");
    QVERIFY(ring && ring->quantity == SampledQuantity::Speed_rad_s);
    for (std::size_t i = 0; i < 1000; i += 37) {
        TORSION_COMPARE_NEAR(back.time_s[i], run.time_s[i], 0.0, 0.0);
        TORSION_COMPARE_NEAR(ring->values[i], run.sampled[1].values[i], 0.0, 0.0);
        TORSION_COMPARE_NEAR(back.sampledChannel("casing")->values[i], run.sampled[0].values[i],
                             0.0, 0.0);
    }
    QVERIFY(back.pulseChannel("tacho"));
    TORSION_COMPARE_NEAR(back.pulseChannel("tacho")->edges_s[4], 0.161, 0.0, 1e-15);
    QCOMPARE(back.metadata.ring().value_or(""), std::string("No.03-L"));
    QCOMPARE(back.metadata.notes().value_or(""), std::string("motored, 333 K"));
    TORSION_COMPARE_NEAR(back.metadata.ringInertia_kg_m2().value_or(0.0), 3.029e-2, 0.0, 0.0);
}

void TestRunMat::matioWrittenFile_data()
{
    QTest::addColumn<int>("version");
    QTest::addColumn<bool>("zlib");
    QTest::newRow("v5") << int(MAT_FT_MAT5) << false;
    QTest::newRow("v5 compressed") << int(MAT_FT_MAT5) << true;
    QTest::newRow("v7.3") << int(MAT_FT_MAT73) << false;
}

void TestRunMat::matioWrittenFile()
{
    QFETCH(int, version);
    QFETCH(bool, zlib);
    const QString path = m_dir.filePath(QStringLiteral("lab%1%2.mat").arg(version).arg(zlib));
    {
        MatFile f(path, mat_ft(version), zlib ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE);
        if (!f.ok()) {
            QVERIFY(version == MAT_FT_MAT73);
            QSKIP("Mat_CreateVer(MAT_FT_MAT73) failed: libmatio without HDF5 support");
        }
        // Pulse layout: edge times as a row vector (double) and a column vector (single).
        f.doubles("casing_edge_s", ramp(400, 1e-3, 1e-4), true);
        std::vector<float> ring(400);
        for (std::size_t i = 0; i < ring.size(); ++i)
            ring[i] = 0.5f + 0.001f * static_cast<float>(i);
        f.numeric("ring_edge_s", MAT_C_SINGLE, MAT_T_SINGLE, ring, ring.size(), 1);
        // Metadata: a struct with char and numeric fields, plus a top-level char variable.
        const char *fields[] = {"ring", "pulses_per_rev_casing", "pulses_per_rev_ring",
                                "temperature_K"};
        std::size_t one[2] = {1, 1};
        matvar_t *meta = Mat_VarCreateStruct("meta", 2, one, fields, 4);
        QVERIFY(meta);
        std::string ringId = "No.05-P";
        std::size_t cdims[2] = {1, ringId.size()};
        Mat_VarSetStructFieldByName(
            meta, "ring", 0,
            Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, cdims, ringId.data(), 0));
        double stripes = 60.0;
        Mat_VarSetStructFieldByName(
            meta, "pulses_per_rev_casing", 0,
            Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &stripes, 0));
        std::int32_t ringStripes = 120; // an integer class, converted
        Mat_VarSetStructFieldByName(
            meta, "pulses_per_rev_ring", 0,
            Mat_VarCreate(nullptr, MAT_C_INT32, MAT_T_INT32, 2, one, &ringStripes, 0));
        double kelvin = 333.0;
        Mat_VarSetStructFieldByName(
            meta, "temperature_K", 0,
            Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &kelvin, 0));
        f.write(meta);
        f.text("fluid", "No.02");
        f.text("ring", "overridden by meta");
        f.doubles("unrelated_matrix", {1, 2, 3, 4, 5, 6}); // ignored: not a run variable
    }
    const Run run = readRunMat(path);
    QCOMPARE(run.pulses.size(), std::size_t(2));
    QVERIFY(run.sampled.empty());
    const PulseChannel *casing = run.pulseChannel("casing");
    const PulseChannel *ring = run.pulseChannel("ring");
    QVERIFY(casing && ring);
    QCOMPARE(casing->edges_s.size(), std::size_t(400));
    TORSION_COMPARE_NEAR(casing->edges_s[399], 1e-4 + 0.399, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(ring->edges_s[10], double(0.5f + 0.001f * 10.0f), 0.0, 0.0);
    QCOMPARE(run.metadata.ring().value_or(""), std::string("No.05-P"));
    QCOMPARE(run.metadata.fluid().value_or(""), std::string("No.02"));
    QCOMPARE(run.metadata.pulsesPerRev("casing").value_or(0), 60);
    QCOMPARE(run.metadata.pulsesPerRev("ring").value_or(0), 120);
    TORSION_COMPARE_NEAR(run.metadata.temperature_K().value_or(0.0), 333.0, 0.0, 0.0);
}

void TestRunMat::badVariables_data()
{
    using Writer = std::function<void(MatFile &)>;
    QTest::addColumn<Writer>("writer");
    QTest::addColumn<QStringList>("fragments");
    const auto time = [](MatFile &f) { f.doubles("time_s", ramp(10, 0.1)); };
    QTest::newRow("complex") << Writer([time](MatFile &f) {
        time(f);
        std::vector<double> re(10, 1.0), im(10, 0.5);
        mat_complex_split_t z{re.data(), im.data()};
        std::size_t dims[2] = {10, 1};
        f.write(
            Mat_VarCreate("casing_rad", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX));
    }) << QStringList{"(casing_rad)", "complex"};
    QTest::newRow("0x0") << Writer([time](MatFile &f) {
        time(f);
        std::size_t dims[2] = {0, 0};
        f.write(Mat_VarCreate("casing_rad", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, nullptr, 0));
    }) << QStringList{"(casing_rad)", "empty (0x0)"};
    QTest::newRow("sparse") << Writer([time](MatFile &f) {
        time(f);
        mat_uint32_t ir[1] = {0};
        mat_uint32_t jc[2] = {0, 1};
        double value = 1.0;
        mat_sparse_t sp{};
        sp.nzmax = 1;
        sp.ir = ir;
        sp.nir = 1;
        sp.jc = jc;
        sp.njc = 2;
        sp.ndata = 1;
        sp.data = &value;
        std::size_t dims[2] = {10, 1};
        f.write(Mat_VarCreate("casing_rad", MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sp,
                              MAT_F_DONT_COPY_DATA));
    }) << QStringList{"(casing_rad)", "sparse"};
    QTest::newRow("cell") << Writer([time](MatFile &f) {
        time(f);
        std::size_t one[2] = {1, 1};
        double x = 1.0;
        matvar_t *cells[1] = {Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &x, 0)};
        f.write(Mat_VarCreate("casing_rad", MAT_C_CELL, MAT_T_CELL, 2, one, cells, 0));
    }) << QStringList{"(casing_rad)", "cell"};
    QTest::newRow("matrix") << Writer([time](MatFile &f) {
        time(f);
        f.numeric("casing_rad", MAT_C_DOUBLE, MAT_T_DOUBLE, ramp(20, 1.0), 10, 2);
    }) << QStringList{"(casing_rad)", "expected a vector", "10x2"};
    QTest::newRow("NaN") << Writer([time](MatFile &f) {
        time(f);
        std::vector<double> v(10, 0.0);
        v[3] = std::nan("");
        f.doubles("casing_rad", v);
    }) << QStringList{"(casing_rad)", "element 4", "NaN"};
    QTest::newRow("logical") << Writer([time](MatFile &f) {
        time(f);
        std::vector<std::uint8_t> v(10, 1);
        std::size_t dims[2] = {10, 1};
        f.write(Mat_VarCreate("casing_rad", MAT_C_UINT8, MAT_T_UINT8, 2, dims, v.data(),
                              MAT_F_LOGICAL));
    }) << QStringList{"(casing_rad)", "logical"};
    QTest::newRow("char data") << Writer([time](MatFile &f) {
        f.text("time_s", "abc");
        f.doubles("casing_rad", ramp(3, 1.0));
    }) << QStringList{"(time_s)", "char"};
    QTest::newRow("length mismatch") << Writer([time](MatFile &f) {
        time(f);
        f.doubles("casing_rad", ramp(9, 1.0));
    }) << QStringList{"(casing_rad)", "9 samples, time_s 10"};
    QTest::newRow("missing time_s")
        << Writer([time](MatFile &f) { f.doubles("casing_rad", ramp(9, 1.0)); })
        << QStringList{"(time_s)", "missing variable time_s"};
    QTest::newRow("time backwards") << Writer([time](MatFile &f) {
        f.doubles("time_s", {0.0, 0.2, 0.1});
        f.doubles("casing_rad", {0.0, 0.2, 0.1});
    }) << QStringList{"(time_s)", "strictly increasing"};
    QTest::newRow("no channels") << Writer([time](MatFile &f) { f.text("ring", "No.01-L"); })
                                 << QStringList{"no channel variables"};
    QTest::newRow("meta not struct") << Writer([time](MatFile &f) {
        f.doubles("casing_edge_s", ramp(10, 0.1));
        f.doubles("meta", {1.0, 2.0});
    }) << QStringList{"(meta)", "expected a struct"};
    QTest::newRow("meta bad field") << Writer([time](MatFile &f) {
        f.doubles("casing_edge_s", ramp(10, 0.1));
        const char *fields[] = {"speed_rpm"};
        std::size_t one[2] = {1, 1};
        std::size_t three[2] = {1, 3};
        double v[3] = {1, 2, 3};
        matvar_t *meta = Mat_VarCreateStruct("meta", 2, one, fields, 1);
        Mat_VarSetStructFieldByName(
            meta, "speed_rpm", 0,
            Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, three, v, 0));
        f.write(meta);
    }) << QStringList{"(meta.speed_rpm)", "scalar", "1x3"};
    QTest::newRow("meta bad number") << Writer([time](MatFile &f) {
        f.doubles("casing_edge_s", ramp(10, 0.1));
        f.text("ring_inertia_kg_m2", "heavy");
    }) << QStringList{"(ring_inertia_kg_m2)", "expected a number", "'heavy'"};
}

void TestRunMat::badVariables()
{
    using Writer = std::function<void(MatFile &)>;
    QFETCH(Writer, writer);
    QFETCH(QStringList, fragments);
    const QString path =
        m_dir.filePath(QStringLiteral("bad_%1.mat").arg(QTest::currentDataTag()).replace(' ', '_'));
    {
        MatFile f(path, MAT_FT_MAT5);
        QVERIFY(f.ok());
        writer(f);
    }
    const std::string message = errorOf(path);
    QVERIFY2(message.find(QFile::encodeName(path).toStdString()) != std::string::npos,
             message.c_str());
    for (const QString &frag : fragments)
        QVERIFY2(message.find(frag.toStdString()) != std::string::npos,
                 qPrintable(
                     QStringLiteral("'%1' not in: %2").arg(frag, QString::fromStdString(message))));
}

void TestRunMat::truncated_data()
{
    QTest::addColumn<int>("version");
    QTest::addColumn<double>("keep");
    for (double keep : {0.05, 0.2, 0.5, 0.8, 0.97, 0.999}) {
        QTest::addRow("v5 keep %.3f", keep) << int(MatVersion::V5) << keep;
        QTest::addRow("v7.3 keep %.3f", keep) << int(MatVersion::V73) << keep;
    }
    // A compressed v5 file written by matio itself (zlib stream cut short).
    for (double keep : {0.3, 0.9})
        QTest::addRow("v5 zlib keep %.3f", keep) << -1 << keep;
}

void TestRunMat::truncated()
{
    QFETCH(int, version);
    QFETCH(double, keep);
    if (version == int(MatVersion::V73) && !v73Available())
        QSKIP("this libmatio was built without HDF5: no MAT v7.3 support");
    Run run;
    run.metadata.set("ring", "No.03-L");
    run.time_s = ramp(2000, 1e-4);
    run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, ramp(2000, 1e-6)});
    run.sampled.push_back({"ring", SampledQuantity::Displacement_rad, ramp(2000, 2e-6)});
    const QString path = m_dir.filePath(QStringLiteral("cut.mat"));
    if (version < 0) {
        QFile::remove(path);
        MatFile f(path, MAT_FT_MAT5, MAT_COMPRESSION_ZLIB);
        QVERIFY(f.ok());
        f.doubles("time_s", run.time_s);
        std::vector<double> noisy(2000);
        for (std::size_t i = 0; i < noisy.size(); ++i)
            noisy[i] = std::sin(0.37 * static_cast<double>(i * i)); // not very compressible
        f.doubles("casing_rad", noisy);
    } else {
        writeRunMat(run, path, MatVersion(version));
    }
    QFile f(path);
    const qint64 size = f.size();
    QVERIFY(size > 1000);
    QVERIFY(f.resize(static_cast<qint64>(static_cast<double>(size) * keep)));
    const std::string message = errorOf(path);
    QVERIFY2(message.find("cut.mat") != std::string::npos, message.c_str());
    QVERIFY2(message.find("unexpected exception") == std::string::npos, message.c_str());
    QVERIFY2(message != "no error", "a truncated file was read without error");
}

void TestRunMat::corrupt()
{
    // A valid MATLAB header followed by garbage, and a file that is not MAT at all.
    const QString path = m_dir.filePath(QStringLiteral("garbage.mat"));
    {
        Run run;
        run.time_s = ramp(100, 1e-3);
        run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, ramp(100, 1.0)});
        writeRunMat(run, path, MatVersion::V5);
    }
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QByteArray bytes = f.readAll();
    for (qsizetype i = 128; i < bytes.size(); ++i)
        bytes[i] = static_cast<char>((i * 7919) % 251);
    f.seek(0);
    f.write(bytes);
    f.close();
    std::string message = errorOf(path);
    QVERIFY2(message.find("garbage.mat") != std::string::npos, message.c_str());
    QVERIFY2(message.find("unexpected exception") == std::string::npos, message.c_str());

    const QString text = m_dir.filePath(QStringLiteral("text.mat"));
    QFile t(text);
    QVERIFY(t.open(QIODevice::WriteOnly));
    t.write("time_s,casing_rad\n0,1\n");
    t.close();
    message = errorOf(text);
    QVERIFY2(message.find("not a readable MATLAB") != std::string::npos, message.c_str());
    QVERIFY2(errorOf(m_dir.filePath(QStringLiteral("none.mat"))).find("no such file") !=
                 std::string::npos,
             "missing file");
}

void TestRunMat::mutatedFilesNeverCrash_data()
{
    QTest::addColumn<int>("version");
    QTest::newRow("v5") << int(MatVersion::V5);
    QTest::newRow("v7.3") << int(MatVersion::V73);
}

void TestRunMat::mutatedFilesNeverCrash()
{
    // Deterministic byte flips in a valid file: a readable run or an InputError, nothing else.
    QFETCH(int, version);
    if (version == int(MatVersion::V73))
        QSKIP("byte flips inside HDF5 structures make libhdf5 1.10 (Debian 12) read freed memory "
              "in H5Aopen_by_name (AddressSanitizer, seen with this very loop): a corrupt v7.3 "
              "file is guarded only by libhdf5's own checks, which this project cannot fix; "
              "truncated v7.3 files are tested above and are clean");
    Run run;
    run.metadata.set("ring", "No.03-L");
    run.time_s = ramp(64, 1e-3);
    run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, ramp(64, 1e-6)});
    const QString clean = m_dir.filePath(QStringLiteral("clean.mat"));
    writeRunMat(run, clean, MatVersion(version));
    QFile f(clean);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray original = f.readAll();
    f.close();
    const QString path = m_dir.filePath(QStringLiteral("mutated.mat"));
    std::mt19937_64 rng(777);
    for (int i = 0; i < 150; ++i) {
        QByteArray bytes = original;
        for (int e = 0; e < 3; ++e) {
            // Mostly in the data elements / HDF5 structures after the 128-byte text header.
            const auto at = static_cast<qsizetype>(
                128 + rng() % static_cast<std::uint64_t>(bytes.size() - 128));
            bytes[at] = static_cast<char>(rng() & 0xFF);
        }
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(bytes);
        out.close();
        try {
            const Run r = readRunMat(path);
            r.validate();
        } catch (const InputError &) {
        }
    }
}

QTEST_GUILESS_MAIN(TestRunMat)
#include "tst_runmat.moc"
