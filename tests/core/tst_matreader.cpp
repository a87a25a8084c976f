// The registry's MATLAB reader ("mat") on foreign files written by independent tools
// (scipy.io.savemat for v5, uncompressed and zlib-compressed; h5py laid out as MATLAB v7.3:
// tests/data/tools/make_mat_fixtures.py). The catalogue (ids, groups, names, units, sampling,
// time channels, metadata) is compared entry by entry with what the script wrote, and every
// value with the script's formulas evaluated here. Native detection, sniffing and the refusals
// (complex, cell, sparse, N-D, unknown ids) are checked too.
#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>

#include "TestCompare.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace torsion::core;

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

QString importDir()
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/import");
}

/// The fixture script's formulas.
double wave(int c, int i)
{
    return std::sin(0.05 * (i + 1) + 0.7 * c) * (1 + 0.1 * c) + 0.01 * i;
}

double raw16(int i)
{
    return static_cast<double>((37 * i) % 2001 - 1000);
}

/// Expected value `i` of a channel: kind "wave" (c), "wavef" (c, single precision), "scaled"
/// (raw16 * a + b), "ramp" (a + b * i), "mod2" (i % 2).
double expected(const QString &kind, double a, double b, int i)
{
    if (kind == QLatin1String("wave"))
        return wave(static_cast<int>(a), i);
    if (kind == QLatin1String("wavef"))
        return static_cast<double>(static_cast<float>(wave(static_cast<int>(a), i)));
    if (kind == QLatin1String("scaled"))
        return raw16(i) * a + b;
    if (kind == QLatin1String("ramp"))
        return a + b * i;
    if (kind == QLatin1String("mod2"))
        return i % 2;
    return kNone;
}

const RunReader &matReader()
{
    const RunReader *r = ReaderRegistry::instance().find("mat");
    if (!r)
        qFatal("no reader 'mat' in the registry");
    return *r;
}

QByteArray head(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.read(static_cast<qint64>(kSniffBytes));
}

std::span<const std::byte> bytesOf(const QByteArray &a)
{
    return {reinterpret_cast<const std::byte *>(a.constData()), static_cast<std::size_t>(a.size())};
}

QString quantity(QuantityGuess g)
{
    return QString::fromLatin1(quantityGuessName(g));
}

} // namespace

class TestMatReader : public QObject
{
    Q_OBJECT

private slots:
    void registered();
    void catalogue_data();
    void catalogue();
    void values_data();
    void values();
    void metadata_data();
    void metadata();
    void notChannels_data();
    void notChannels();
    void spectrumHasNoTimeBase();
    void unknownId();
    void readsOnlyRequested();
    void topLevelSampleRate();
    void unusableSampling();
    void nativeDetection_data();
    void nativeDetection();
    void sniff_data();
    void sniff();
    void detectPicksMat();
    void truncatedForeignFile_data();
    void truncatedForeignFile();
    void mutatedFilesNeverCrash_data();
    void mutatedFilesNeverCrash();

private:
    QTemporaryDir m_dir;
};

void TestMatReader::registered()
{
    const RunReader &r = matReader();
    QCOMPARE(QString::fromStdString(r.displayName()), QStringLiteral("MATLAB .mat (v5, v7.3)"));
    QCOMPARE(r.extensions(), std::vector<std::string>{"mat"});
    QVERIFY(r.isNative());
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("run.MAT"));
}

namespace {

/// The files that hold the common layouts (the v7.3 one without cells, sparse, N-D, logical,
// Testlab vectors and timeseries-like structs).
const char *const kV5Files[] = {"mat_v5_layouts.mat", "mat_v5_layouts_z.mat"};
constexpr const char *kV73File = "mat_v73_layouts.mat";

struct ChannelRow
{
    const char *id;
    const char *group;
    const char *name;
    const char *unit;
    int samples;
    double dt;
    double start;
    const char *timeChannel;
    QuantityGuess guess;
    bool inV73;
};

const ChannelRow kChannels[] = {
    {"t", "", "t", "", 50, kNone, 0.0, "", QuantityGuess::Time, true},
    {"casing", "", "casing", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"ring", "", "ring", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"counts", "", "counts", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"M(:,1)", "", "M(:,1)", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"M(:,2)", "", "M(:,2)", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"M(:,3)", "", "M(:,3)", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, true},
    {"flag", "", "flag", "", 50, kNone, 0.0, "t", QuantityGuess::Unknown, false},
    {"tacho", "", "Tacho 1", "V", 60, 0.0005, 0.25, "", QuantityGuess::Unknown, true},
    {"sig.ring", "sig", "ring", "rad", 40, 0.002, 0.0, "", QuantityGuess::AngularDisplacement,
     true},
    {"sig.casing", "sig", "casing", "rad", 40, 0.002, 0.0, "", QuantityGuess::AngularDisplacement,
     true},
    {"rig.front", "rig", "front", "deg", 30, 0.001, 0.0, "", QuantityGuess::AngularDisplacement,
     false},
    {"rig.rear", "rig", "Rear flange", "", 30, 0.002, 0.0, "", QuantityGuess::Unknown, false},
    {"data(1)", "data", "ch1", "rpm", 20, 0.01, 0.0, "", QuantityGuess::AngularSpeed, true},
    {"data(2)", "data", "ch2", "rpm", 21, 0.02, 0.0, "", QuantityGuess::AngularSpeed, true},
    {"data(3)", "data", "ch3", "rpm", 22, 0.03, 0.0, "", QuantityGuess::AngularSpeed, true},
    {"Signal_0(:,1)", "", "Point1(:,1)", "g", 64, 1.0 / 1024, 0.1, "", QuantityGuess::Unknown,
     true},
    {"Signal_0(:,2)", "", "Point1(:,2)", "g", 64, 1.0 / 1024, 0.1, "", QuantityGuess::Unknown,
     true},
    {"Signal_1", "", "Mic", "Pa", 64, 0.5e-3, 0.0, "", QuantityGuess::Unknown, false},
    {"Signal_2.x_values.values", "", "x_values", "", 16, kNone, 0.0, "", QuantityGuess::Time,
     false},
    {"Signal_2", "", "Signal_2", "N", 16, kNone, 0.0, "Signal_2.x_values.values",
     QuantityGuess::Unknown, false},
    {"Spectrum", "", "Spectrum", "g", 32, kNone, 0.0, "", QuantityGuess::Unknown, false},
    {"yout.time", "yout", "time", "", 20, kNone, 0.0, "", QuantityGuess::Time, true},
    {"yout.signals(1)", "yout.signals", "a", "", 20, kNone, 0.0, "yout.time",
     QuantityGuess::Unknown, true},
    {"yout.signals(2)", "yout.signals", "b", "", 20, kNone, 0.0, "yout.time",
     QuantityGuess::Unknown, true},
    {"ts.Time", "", "Time", "", 30, kNone, 0.0, "", QuantityGuess::Time, false},
    {"ts", "", "speed", "rpm", 30, kNone, 0.0, "ts.Time", QuantityGuess::AngularSpeed, false},
};

} // namespace

void TestMatReader::catalogue_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("row");
    for (const char *file : kV5Files)
        for (int k = 0; k < int(std::size(kChannels)); ++k)
            QTest::addRow("%s %s", file, kChannels[k].id) << QString::fromLatin1(file) << k;
    for (int k = 0; k < int(std::size(kChannels)); ++k)
        if (kChannels[k].inV73)
            QTest::addRow("%s %s", kV73File, kChannels[k].id) << QString::fromLatin1(kV73File) << k;
}

void TestMatReader::catalogue()
{
    QFETCH(QString, file);
    QFETCH(int, row);
    const ChannelRow &e = kChannels[row];
    const ChannelCatalogue cat = matReader().listChannels(importDir() + "/" + file, {});
    QCOMPARE(QString::fromStdString(cat.reader), QStringLiteral("mat"));
    const SourceChannel *c = nullptr;
    for (const SourceChannel &x : cat.channels)
        if (x.id == e.id)
            c = &x;
    QVERIFY2(c, qPrintable(QStringLiteral("no channel ") + e.id));
    QCOMPARE(QString::fromStdString(c->group), QString::fromLatin1(e.group));
    QCOMPARE(QString::fromStdString(c->name), QString::fromLatin1(e.name));
    QCOMPARE(QString::fromStdString(c->unit), QString::fromLatin1(e.unit));
    QCOMPARE(c->samples, std::int64_t(e.samples));
    QCOMPARE(c->dt_s.has_value(), !std::isnan(e.dt));
    if (c->dt_s) {
        TORSION_COMPARE_NEAR(*c->dt_s, e.dt, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(c->start_s, e.start, 0.0, 1e-15);
    }
    QCOMPARE(QString::fromStdString(c->timeChannel), QString::fromLatin1(e.timeChannel));
    QCOMPARE(quantity(c->guess), quantity(e.guess));
}

void TestMatReader::values_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("id");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<double>("a");
    QTest::addColumn<double>("b");
    QTest::addColumn<int>("count");
    QTest::addColumn<bool>("v73");
    struct V
    {
        const char *id, *kind;
        double a, b;
        int count;
        bool v73;
    };
    const V rows[] = {
        {"t", "ramp", 0.0, 0.001, 50, true},
        {"casing", "wave", 0, 0, 50, true},
        {"ring", "wavef", 1, 0, 50, true},
        {"counts", "ramp", -7, 3, 50, true},
        {"M(:,1)", "wave", 2, 0, 50, true},
        {"M(:,2)", "wave", 3, 0, 50, true},
        {"M(:,3)", "wave", 4, 0, 50, true},
        {"flag", "mod2", 0, 0, 50, false},
        {"tacho", "scaled", 0.001, -0.5, 60, true},
        {"sig.ring", "wave", 5, 0, 40, true},
        {"sig.casing", "wave", 6, 0, 40, true},
        {"rig.front", "wave", 7, 0, 30, false},
        {"rig.rear", "wave", 8, 0, 30, false},
        {"data(1)", "wave", 10, 0, 20, true},
        {"data(2)", "wave", 11, 0, 21, true},
        {"data(3)", "wave", 12, 0, 22, true},
        {"Signal_0(:,1)", "wave", 20, 0, 64, true},
        {"Signal_0(:,2)", "wave", 21, 0, 64, true},
        {"Signal_1", "wave", 22, 0, 64, false},
        {"Signal_2", "wave", 23, 0, 16, false},
        {"Spectrum", "wave", 24, 0, 32, false},
        {"yout.time", "ramp", 0, 0.05, 20, true},
        {"yout.signals(1)", "wave", 30, 0, 20, true},
        {"yout.signals(2)", "wave", 31, 0, 20, true},
        {"ts.Time", "ramp", 0.2, 0.01, 30, false},
        {"ts", "wave", 40, 0, 30, false},
    };
    for (const char *file : kV5Files)
        for (const V &v : rows)
            QTest::addRow("%s %s", file, v.id)
                << QString::fromLatin1(file) << QString::fromLatin1(v.id)
                << QString::fromLatin1(v.kind) << v.a << v.b << v.count << v.v73;
    for (const V &v : rows)
        if (v.v73)
            QTest::addRow("%s %s", kV73File, v.id)
                << QString::fromLatin1(kV73File) << QString::fromLatin1(v.id)
                << QString::fromLatin1(v.kind) << v.a << v.b << v.count << v.v73;
}

void TestMatReader::values()
{
    QFETCH(QString, file);
    QFETCH(QString, id);
    QFETCH(QString, kind);
    QFETCH(double, a);
    QFETCH(double, b);
    QFETCH(int, count);
    const std::vector<std::string> ids{id.toStdString()};
    const std::vector<ChannelData> data = matReader().read(importDir() + "/" + file, ids, {});
    QCOMPARE(data.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(data[0].id), id);
    QCOMPARE(data[0].values.size(), std::size_t(count));
    for (int i = 0; i < count; ++i)
        TORSION_COMPARE_NEAR(data[0].values[std::size_t(i)], expected(kind, a, b, i), 1e-15, 1e-14);
}

void TestMatReader::metadata_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    const char *const files[] = {"mat_v5_layouts.mat", "mat_v5_layouts_z.mat", kV73File};
    for (const char *file : files) {
        QTest::addRow("%s gain", file) << file << "gain"
                                       << "2.5";
        QTest::addRow("%s operator", file) << file << "operator"
                                           << "J. Smith";
        QTest::addRow("%s engine", file) << file << "engine"
                                         << "MAN 6L32/44";
        QTest::addRow("%s speed_rpm", file) << file << "speed_rpm"
                                            << "750";
        QTest::addRow("%s sig.dt", file) << file << "sig.dt"
                                         << "0.002";
        QTest::addRow("%s sig.unit", file) << file << "sig.unit"
                                           << "rad";
    }
    QTest::addRow("yout.blockName") << "mat_v5_layouts.mat"
                                    << "yout.blockName"
                                    << "model/Out";
}

void TestMatReader::metadata()
{
    QFETCH(QString, file);
    QFETCH(QString, key);
    QFETCH(QString, value);
    const ChannelCatalogue cat = matReader().listChannels(importDir() + "/" + file, {});
    const auto v = cat.property(key.toStdString());
    QVERIFY2(v, qPrintable("no metadata key " + key));
    QCOMPARE(QString::fromStdString(*v), value);
}

void TestMatReader::notChannels_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("id");
    QTest::addColumn<QString>("fragment");
    for (const char *file : kV5Files) {
        QTest::addRow("%s complex", file) << file << "z"
                                          << "complex double 50x1";
        QTest::addRow("%s cell", file) << file << "notes"
                                       << "cell 1x2";
        QTest::addRow("%s sparse", file) << file << "sp"
                                         << "sparse 5x5";
        QTest::addRow("%s 3-D", file) << file << "cube"
                                      << "2x2x2";
        QTest::addRow("%s char", file) << file << "operator"
                                       << "char";
    }
    QTest::addRow("v7.3 complex") << kV73File << "z"
                                  << "complex double 50x1";
}

void TestMatReader::notChannels()
{
    QFETCH(QString, file);
    QFETCH(QString, id);
    QFETCH(QString, fragment);
    const QString path = importDir() + "/" + file;
    const ChannelCatalogue cat = matReader().listChannels(path, {});
    for (const SourceChannel &c : cat.channels)
        QVERIFY2(c.id != id.toStdString(), qPrintable(id + " listed as a channel"));
    if (id != QLatin1String("operator")) {
        bool warned = false;
        for (const std::string &w : cat.warnings)
            warned = warned || QString::fromStdString(w).contains("'" + id + "'");
        QVERIFY2(warned, qPrintable("no warning about " + id));
    }
    const std::vector<std::string> ids{id.toStdString()};
    try {
        (void)matReader().read(path, ids, {});
        QFAIL("a non-channel variable was read");
    } catch (const InputError &e) {
        const QString message = QString::fromStdString(e.what());
        QVERIFY2(message.contains(fragment), qPrintable(message));
        QVERIFY2(message.contains(file), qPrintable(message));
        QVERIFY2(message.contains("'" + id + "'"), qPrintable(message));
        QCOMPARE(QString::fromStdString(e.location().field), id);
    }
}

void TestMatReader::spectrumHasNoTimeBase()
{
    const ChannelCatalogue cat = matReader().listChannels(importDir() + "/mat_v5_layouts.mat", {});
    bool warned = false;
    for (const std::string &w : cat.warnings)
        warned = warned || QString::fromStdString(w).contains("'Spectrum' has a 'Hz' abscissa");
    QVERIFY(warned);
    const SourceChannel *c = cat.find("Spectrum");
    QVERIFY(c);
    bool xUnit = false;
    for (const SourceProperty &p : c->properties)
        xUnit = xUnit || (p.key == "x_unit" && p.value == "Hz");
    QVERIFY(xUnit);
    // The uneven Testlab abscissa: x_values.values read as written.
    const std::vector<std::string> ids{"Signal_2.x_values.values"};
    const std::vector<ChannelData> x =
        matReader().read(importDir() + "/mat_v5_layouts.mat", ids, {});
    QCOMPARE(x[0].values.size(), std::size_t(16));
    for (int i = 0; i < 16; ++i)
        TORSION_COMPARE_NEAR(x[0].values[std::size_t(i)], 0.5 + 0.001 * i * i, 1e-15, 1e-14);
}

void TestMatReader::unknownId()
{
    const std::vector<std::string> ids{"nosuch"};
    try {
        (void)matReader().read(importDir() + "/mat_v5_layouts.mat", ids, {});
        QFAIL("an unknown id was read");
    } catch (const InputError &e) {
        QVERIFY2(QString::fromStdString(e.what()).contains("no channel 'nosuch'"), e.what());
    }
}

void TestMatReader::readsOnlyRequested()
{
    // All channels in catalogue order, each with its sampling.
    const QString path = importDir() + "/mat_v5_layouts.mat";
    const ChannelCatalogue cat = matReader().listChannels(path, {});
    const std::vector<ChannelData> all = matReader().read(path, {}, {});
    QCOMPARE(all.size(), cat.channels.size());
    for (std::size_t k = 0; k < all.size(); ++k) {
        QCOMPARE(all[k].id, cat.channels[k].id);
        QCOMPARE(all[k].values.size(), std::size_t(cat.channels[k].samples));
        QCOMPARE(all[k].dt_s.has_value(), cat.channels[k].dt_s.has_value());
    }
    const std::vector<std::string> two{"sig.casing", "M(:,2)"};
    const std::vector<ChannelData> some = matReader().read(path, two, {});
    QCOMPARE(some.size(), std::size_t(2));
    QCOMPARE(some[0].id, std::string("sig.casing"));
    QVERIFY(some[0].dt_s.has_value());
    TORSION_COMPARE_NEAR(*some[0].dt_s, 0.002, 0.0, 0.0);
    TORSION_COMPARE_NEAR(some[1].values[7], wave(3, 7), 1e-15, 1e-14);
}

void TestMatReader::topLevelSampleRate()
{
    const QString path = importDir() + "/mat_v5_plain_fs.mat";
    const ChannelCatalogue cat = matReader().listChannels(path, {});
    QCOMPARE(cat.channels.size(), std::size_t(2));
    for (const SourceChannel &c : cat.channels) {
        QVERIFY(c.dt_s.has_value());
        TORSION_COMPARE_NEAR(*c.dt_s, 1e-3, 0.0, 1e-15);
        QVERIFY(c.timeChannel.empty());
    }
    QCOMPARE(QString::fromStdString(cat.property("title").value_or("?")),
             QStringLiteral("plain vectors"));
    QCOMPARE(QString::fromStdString(cat.property("fs").value_or("?")), QStringLiteral("1000"));
    const std::vector<ChannelData> d = matReader().read(path, {}, {});
    for (int i = 0; i < 25; ++i)
        TORSION_COMPARE_NEAR(d[1].values[std::size_t(i)], wave(61, i), 1e-15, 1e-14);
}

void TestMatReader::unusableSampling()
{
    // Sampling fields that state no usable interval leave the channel without a time base, with
    // a warning naming the field's owner; a usable rate beside an unusable interval is taken.
    const QString path = importDir() + "/mat_v5_unusable_sampling.mat";
    const ChannelCatalogue cat = matReader().listChannels(path, {});
    struct Expect
    {
        const char *id;
        int c;
        int n;
        double dt;
    };
    for (const Expect &e : {Expect{"x1", 62, 12, kNone}, Expect{"s1", 63, 10, kNone},
                            Expect{"s2", 64, 11, kNone}, Expect{"s3", 65, 13, 1.0 / 250.0}}) {
        const SourceChannel *c = cat.find(e.id);
        QVERIFY2(c, e.id);
        QCOMPARE(c->samples, std::int64_t(e.n));
        QCOMPARE(c->dt_s.has_value(), !std::isnan(e.dt));
        if (c->dt_s)
            TORSION_COMPARE_NEAR(*c->dt_s, e.dt, 0.0, 1e-15);
        const std::vector<std::string> ids{e.id};
        const std::vector<ChannelData> d = matReader().read(path, ids, {});
        QCOMPARE(d.at(0).dt_s.has_value(), !std::isnan(e.dt));
        QCOMPARE(d.at(0).values.size(), std::size_t(e.n));
        for (int i = 0; i < e.n; ++i)
            TORSION_COMPARE_NEAR(d[0].values[std::size_t(i)], wave(e.c, i), 1e-15, 1e-14);
    }
    const auto warned = [&cat](const QString &text) {
        for (const std::string &w : cat.warnings)
            if (QString::fromStdString(w).contains(text))
                return true;
        return false;
    };
    QVERIFY(warned("'fs': sample rate 5e-324 Hz gives no positive, finite sample interval"));
    QVERIFY(warned("'s1': sample rate 5e-324 Hz"));
    QVERIFY(warned("'s2': sample interval 0 s is not positive and finite"));
    QVERIFY(!warned("'s3'"));
}

void TestMatReader::nativeDetection_data()
{
    QTest::addColumn<int>("version");
    QTest::newRow("v5") << int(MatVersion::V5);
    QTest::newRow("v7.3") << int(MatVersion::V73);
}

void TestMatReader::nativeDetection()
{
    QFETCH(int, version);
    if (version == int(MatVersion::V73) && !matV73Supported())
        QSKIP("this libmatio was built without HDF5: no MAT v7.3 support");
    Run run;
    run.metadata.set("ring", "No.03-L");
    for (int i = 0; i < 20; ++i) {
        run.time_s.push_back(i * 1e-3);
        run.sampled.resize(1, {"casing", SampledQuantity::Displacement_rad, {}});
        run.sampled[0].values.push_back(wave(0, i));
    }
    const QString path = m_dir.filePath(QStringLiteral("native%1.mat").arg(version));
    writeRunMat(run, path, MatVersion(version));
    const RunReader &r = matReader();
    QVERIFY(r.nativeApplies(path));
    const Run back = r.readNative(path);
    QVERIFY(back.sampledChannel("casing"));
    for (int i = 0; i < 20; ++i)
        TORSION_COMPARE_NEAR(back.sampledChannel("casing")->values[std::size_t(i)], wave(0, i), 0.0,
                             0.0);
    // The same file through the generic listing: TorsionBench's ids and suffix units.
    const ChannelCatalogue cat = r.listChannels(path, {});
    const SourceChannel *c = cat.find("casing_rad");
    QVERIFY(c);
    QCOMPARE(QString::fromStdString(c->unit), QStringLiteral("rad"));
    QCOMPARE(QString::fromStdString(c->timeChannel), QStringLiteral("time_s"));
    QCOMPARE(QString::fromStdString(cat.property("ring").value_or("?")), QStringLiteral("No.03-L"));
    // Foreign files are not native.
    QVERIFY(!r.nativeApplies(importDir() + "/mat_v5_layouts.mat"));
    QVERIFY(!r.nativeApplies(importDir() + "/" + kV73File));
    QVERIFY(!r.nativeApplies(m_dir.filePath(QStringLiteral("missing.mat"))));
}

void TestMatReader::sniff_data()
{
    QTest::addColumn<QByteArray>("head");
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<int>("minimum");
    QTest::addColumn<int>("maximum");
    QTest::newRow("v5 fixture") << head(importDir() + "/mat_v5_layouts.mat") << "x.bin" << 100
                                << 100;
    QTest::newRow("v5 zlib fixture")
        << head(importDir() + "/mat_v5_layouts_z.mat") << "x.bin" << 100 << 100;
    QTest::newRow("v7.3 fixture") << head(importDir() + "/" + kV73File) << "x.bin" << 100 << 100;
    QByteArray shortHeader("MATLAB 5.0 MAT-file, Platform: GLNXA64");
    QTest::newRow("cut MAT header") << shortHeader << "x.mat" << 50 << 90;
    QByteArray v73(128, ' ');
    v73.replace(0, 19, "MATLAB 7.3 MAT-file");
    v73[124] = 0x00;
    v73[125] = 0x02;
    v73[126] = 'I';
    v73[127] = 'M';
    QTest::newRow("v7.3 user block") << v73 << "x" << 100 << 100;
    QByteArray bigEndian(128, ' ');
    bigEndian.replace(0, 19, "MATLAB 5.0 MAT-file");
    bigEndian[124] = 0x01;
    bigEndian[125] = 0x00;
    bigEndian[126] = 'M';
    bigEndian[127] = 'I';
    QTest::newRow("v5 big-endian") << bigEndian << "x" << 100 << 100;
    QTest::newRow("csv named .mat")
        << QByteArray("time_s,casing_rad\n0,1\n") << "a.mat" << 10 << 40;
    QTest::newRow("csv") << QByteArray("time_s,casing_rad\n0,1\n") << "a.csv" << 0 << 0;
    QTest::newRow("empty") << QByteArray() << "a.txt" << 0 << 0;
}

void TestMatReader::sniff()
{
    QFETCH(QByteArray, head);
    QFETCH(QString, fileName);
    QFETCH(int, minimum);
    QFETCH(int, maximum);
    const int score = matReader().sniff(bytesOf(head), fileName.toStdString());
    QVERIFY2(score >= minimum && score <= maximum, qPrintable(QString::number(score)));
}

void TestMatReader::detectPicksMat()
{
    for (const char *file : {"mat_v5_layouts.mat", "mat_v5_layouts_z.mat", kV73File})
        QCOMPARE(QString::fromStdString(
                     ReaderRegistry::instance().detect(importDir() + "/" + file).name()),
                 QStringLiteral("mat"));
}

void TestMatReader::truncatedForeignFile_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("keep");
    for (const char *file : {"mat_v5_layouts.mat", "mat_v5_layouts_z.mat", kV73File})
        for (double keep : {0.1, 0.5, 0.9, 0.999})
            QTest::addRow("%s %g", file, keep) << QString::fromLatin1(file) << keep;
}

void TestMatReader::truncatedForeignFile()
{
    QFETCH(QString, file);
    QFETCH(double, keep);
    QFile in(importDir() + "/" + file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray all = in.readAll();
    const QString path = m_dir.filePath(QStringLiteral("cut_") + file);
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
    out.write(all.left(static_cast<qsizetype>(all.size() * keep)));
    out.close();
    try {
        const ChannelCatalogue cat = matReader().listChannels(path, {});
        const std::vector<ChannelData> data = matReader().read(path, {}, {});
        QFAIL(qPrintable(QStringLiteral("a truncated file was read: %1 channels")
                             .arg(data.size() + cat.channels.size())));
    } catch (const InputError &e) {
        QVERIFY2(QString::fromStdString(e.what()).contains(path), e.what());
    }
}

void TestMatReader::mutatedFilesNeverCrash_data()
{
    // v5 only: libhdf5 itself is not robust against corrupted v7.3 internals (RunMat.h).
    QTest::addColumn<QString>("file");
    for (const char *file : {"mat_v5_layouts.mat", "mat_v5_layouts_z.mat", "mat_v5_plain_fs.mat"})
        QTest::newRow(file) << QString::fromLatin1(file);
}

void TestMatReader::mutatedFilesNeverCrash()
{
    // Seeded byte flips, insertions and deletions: each mutant is refused with InputError or
    // listed and read whole, with as many finite values per channel as listed (v5 without
    // compression has no checksum: a flipped data byte is a different, valid number there).
    QFETCH(QString, file);
    QFile in(importDir() + "/" + file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray original = in.readAll();
    const bool compressed = file.contains(QLatin1String("_z."));
    const std::vector<ChannelData> reference = matReader().read(importDir() + "/" + file, {}, {});
    std::mt19937_64 rng(20261217);
    const QString path = m_dir.filePath(QStringLiteral("mutant.mat"));
    int accepted = 0, refused = 0;
    for (int round = 0; round < 150; ++round) {
        QByteArray bytes = original;
        const int edits = 1 + int(rng() % 4);
        for (int k = 0; k < edits; ++k) {
            const auto at = static_cast<qsizetype>(rng() % std::uint64_t(bytes.size()));
            switch (rng() % 3) {
            case 0:
                bytes[at] = static_cast<char>(rng());
                break;
            case 1:
                bytes.insert(at, static_cast<char>(rng()));
                break;
            default:
                bytes.remove(at, 1 + qsizetype(rng() % 16));
                break;
            }
        }
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(bytes);
        out.close();
        try {
            const ChannelCatalogue cat = matReader().listChannels(path, {});
            const std::vector<ChannelData> data = matReader().read(path, {}, {});
            QCOMPARE(data.size(), cat.channels.size());
            for (std::size_t c = 0; c < data.size(); ++c) {
                QCOMPARE(std::int64_t(data[c].values.size()), cat.channels[c].samples);
                for (double x : data[c].values)
                    QVERIFY(std::isfinite(x));
            }
            // In a zlib-compressed file every byte of data is covered by a stream's Adler-32:
            // a mutant that is read must give exactly the original numbers.
            if (compressed)
                for (std::size_t c = 0; c < data.size(); ++c)
                    for (const ChannelData &r : reference)
                        if (r.id == data[c].id)
                            QVERIFY2(
                                r.values == data[c].values,
                                qPrintable(QString::fromStdString(r.id) + " silently changed"));
            ++accepted;
        } catch (const InputError &e) {
            QVERIFY2(QString::fromStdString(e.what()).contains(path), e.what());
            ++refused;
        }
    }
    QVERIFY(accepted + refused == 150);
    qInfo("%s: %d mutants read, %d refused", qPrintable(file), accepted, refused);
}

QTEST_GUILESS_MAIN(TestMatReader)
#include "tst_matreader.moc"
