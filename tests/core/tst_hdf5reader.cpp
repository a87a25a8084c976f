// The HDF5 reader against files written by h5py (tests/data/tools/make_audio_hdf5_fixtures.py,
// outputs committed in tests/data/import/): the catalogue (ids, units, dt, time channels,
// attributes), every value against the generating formula, 1-D / 2-D / gzip-chunked / big-endian
// datasets, non-numeric datasets refused, and a MATLAB v7.3 file left to the MAT reader.

#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QTest>

#include <algorithm>
#include <functional>

using namespace torsion::core;

namespace {

QString importFile(const char *name)
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/import/") + QString::fromLatin1(name);
}

QString runFile()
{
    return importFile("hdf5_run.h5");
}

const RunReader &hdf5()
{
    const RunReader *r = ReaderRegistry::instance().find("hdf5");
    if (!r)
        qFatal("no reader 'hdf5' registered");
    return *r;
}

int sniffBytes(const RunReader &r, const QByteArray &bytes, const char *name)
{
    return r.sniff({reinterpret_cast<const std::byte *>(bytes.constData()),
                    static_cast<std::size_t>(bytes.size())},
                   name);
}

QByteArray head(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.read(static_cast<qint64>(kSniffBytes));
}

std::string prop(const std::vector<SourceProperty> &props, const std::string &key)
{
    for (const SourceProperty &p : props)
        if (p.key == key)
            return p.value;
    return "<absent>";
}

const SourceChannel &channel(const ChannelCatalogue &cat, const std::string &id)
{
    for (const SourceChannel &c : cat.channels)
        if (c.id == id)
            return c;
    qFatal("no channel %s", id.c_str());
}

bool hasWarning(const ChannelCatalogue &cat, const QString &a, const QString &b)
{
    return std::any_of(cat.warnings.begin(), cat.warnings.end(), [&](const std::string &w) {
        const QString s = QString::fromStdString(w);
        return s.contains(a) && s.contains(b);
    });
}

/// The generating formula of each channel of hdf5_run.h5 (the fixture script's numpy code).
std::function<double(int)> formulaOf(const std::string &id)
{
    if (id == "/run/casing")
        return [](int i) { return i / 256.0 - 2.0; };
    if (id == "/run/ring")
        return [](int i) { return static_cast<double>((i * 31) % 2001 - 1000); };
    if (id == "/run/speed")
        return [](int i) { return i * 0.5; };
    if (id == "/run/be_int64")
        return [](int i) { return static_cast<double>(static_cast<long long>(i) * 1000003 - 7); };
    if (id == "/sampled/time")
        return [](int j) { return j / 1024.0; };
    if (id == "/sampled/pos")
        return [](int j) { return static_cast<double>(j % 7); };
    if (id.rfind("/sampled/matrix[:,", 0) == 0) {
        const int c = id[18] - '0';
        return [c](int r) { return c * 1000.0 + r; };
    }
    if (id == "/sampled/wide[0,:]")
        return [](int j) { return 2.0 * j; };
    if (id == "/sampled/wide[1,:]")
        return [](int j) { return -1.0 * j; };
    if (id == "/sampled/short")
        return [](int j) { return static_cast<double>(j); };
    return {};
}

} // namespace

class TestHdf5Reader : public QObject
{
    Q_OBJECT

private slots:
    void registered();
    void catalogueIds();
    void unitsAndTiming();
    void timeChannel();
    void attributes();
    void skippedDatasetsAreWarned();
    void readsEveryValue();
    void readsOneColumnByHyperslab();
    void matrixOrientationOption();
    void readsWideTableColumnsInRowBlocks();
    void nonNumericDatasetRefusedWhenRequested_data();
    void nonNumericDatasetRefusedWhenRequested();
    void sniff_data();
    void sniff();
    void matlab73IsLeftToTheMatReader();
};

void TestHdf5Reader::registered()
{
    QCOMPARE(hdf5().displayName(), std::string("HDF5"));
    QCOMPARE(hdf5().extensions(), (std::vector<std::string>{"h5", "hdf5", "hdf"}));
    QCOMPARE(ReaderRegistry::instance().detect(runFile()).name(), std::string("hdf5"));
}

void TestHdf5Reader::catalogueIds()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    QCOMPARE(cat.reader, std::string("hdf5"));
    std::vector<std::string> ids;
    for (const SourceChannel &c : cat.channels)
        ids.push_back(c.id);
    const std::vector<std::string> expected{
        "/run/be_int64",        "/run/casing",          "/run/ring",
        "/run/speed",           "/sampled/matrix[:,0]", "/sampled/matrix[:,1]",
        "/sampled/matrix[:,2]", "/sampled/pos",         "/sampled/short",
        "/sampled/time",        "/sampled/wide[0,:]",   "/sampled/wide[1,:]"};
    QCOMPARE(ids, expected);
    const SourceChannel &m1 = channel(cat, "/sampled/matrix[:,1]");
    QCOMPARE(m1.group, std::string("/sampled"));
    QCOMPARE(m1.name, std::string("matrix[:,1]"));
    QCOMPARE(m1.samples, std::int64_t(500));
    QCOMPARE(channel(cat, "/sampled/wide[1,:]").samples, std::int64_t(500));
    QCOMPARE(channel(cat, "/run/casing").name, std::string("casing"));
    QCOMPARE(channel(cat, "/run/casing").samples, std::int64_t(1000));
}

void TestHdf5Reader::unitsAndTiming()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    QCOMPARE(channel(cat, "/run/casing").unit, std::string("deg"));
    QCOMPARE(channel(cat, "/run/ring").unit, std::string("mrad"));
    QCOMPARE(channel(cat, "/run/speed").unit, std::string("rpm"));
    QCOMPARE(channel(cat, "/run/be_int64").unit, std::string("V"));
    QCOMPARE(channel(cat, "/sampled/matrix[:,0]").unit, std::string("rad"));
    QCOMPARE(channel(cat, "/sampled/matrix[:,1]").unit, std::string("rad/s"));
    QCOMPARE(channel(cat, "/sampled/matrix[:,2]").unit, std::string("V"));
    QCOMPARE(channel(cat, "/sampled/time").unit, std::string("s"));
    QVERIFY(channel(cat, "/sampled/pos").unit.empty());
    QVERIFY(channel(cat, "/run/casing").guess == QuantityGuess::AngularDisplacement);
    QVERIFY(channel(cat, "/run/speed").guess == QuantityGuess::AngularSpeed);

    // dt from the group attribute dt (casing, speed), from the dataset's own sampling_rate
    // (ring: 1/5000 Hz); t0 of the group for all of /run.
    for (const char *id : {"/run/casing", "/run/speed", "/run/be_int64", "/run/ring"}) {
        const SourceChannel &c = channel(cat, id);
        QVERIFY2(c.dt_s.has_value(), id);
        TORSION_COMPARE_NEAR(*c.dt_s, 2e-4, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(c.start_s, 0.5, 0.0, 0.0);
        QVERIFY(c.timeChannel.empty());
    }
}

void TestHdf5Reader::timeChannel()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    const SourceChannel &t = channel(cat, "/sampled/time");
    QVERIFY(t.guess == QuantityGuess::Time);
    QVERIFY(!t.dt_s);
    for (const char *id : {"/sampled/pos", "/sampled/matrix[:,0]", "/sampled/matrix[:,2]",
                           "/sampled/wide[0,:]", "/sampled/wide[1,:]"}) {
        QCOMPARE(channel(cat, id).timeChannel, std::string("/sampled/time"));
        QVERIFY(!channel(cat, id).dt_s);
    }
    // 10 samples against a 500-sample time: no time base, and a warning says so.
    QVERIFY(channel(cat, "/sampled/short").timeChannel.empty());
    QVERIFY(hasWarning(cat, "/sampled/short", "not sampled against it"));
}

void TestHdf5Reader::attributes()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    QCOMPARE(cat.property("title").value_or(""), std::string("bench run 7"));
    QCOMPARE(cat.property("test_id").value_or(""), std::string("7"));
    QCOMPARE(cat.property("ring_inertia_kg_m2").value_or(""), std::string("0.031"));
    QCOMPARE(cat.property("gains").value_or(""), std::string("[1, 2.5, -3]"));
    QCOMPARE(cat.property("long_array").value_or(""),
             std::string("[0, 1, 2, ..., 99] (100 values)"));
    QCOMPARE(cat.property("operator").value_or(""), std::string("A. Tester"));
    QCOMPARE(cat.property("/meta/speed_rpm").value_or(""), std::string("1500"));

    const SourceChannel &casing = channel(cat, "/run/casing");
    QCOMPARE(prop(casing.properties, "sensor"), std::string("encoder 1"));
    QCOMPARE(prop(casing.properties, "units"), std::string("deg"));
    QCOMPARE(prop(casing.properties, "/run@dt"), std::string("2e-04"));
    QCOMPARE(prop(casing.properties, "/run@operator"), std::string("B"));
    QCOMPARE(prop(casing.properties, "hdf5_datatype"), std::string("float64"));
    QCOMPARE(prop(casing.properties, "hdf5_layout"), std::string("contiguous"));
    QCOMPARE(prop(channel(cat, "/run/ring").properties, "hdf5_datatype"), std::string("int16"));
    QCOMPARE(prop(channel(cat, "/run/be_int64").properties, "hdf5_datatype"),
             std::string("int64 big-endian"));
    QCOMPARE(prop(channel(cat, "/sampled/pos").properties, "hdf5_datatype"), std::string("uint32"));
    const SourceChannel &speed = channel(cat, "/run/speed");
    QCOMPARE(prop(speed.properties, "hdf5_layout"), std::string("chunked"));
    const QString filters = QString::fromStdString(prop(speed.properties, "hdf5_filters"));
    QVERIFY2(filters.contains("shuffle") && filters.contains("deflate"), qPrintable(filters));
    QCOMPARE(prop(channel(cat, "/sampled/matrix[:,0]").properties, "units"),
             std::string("[rad, rad/s, V]"));
    QCOMPARE(prop(channel(cat, "/sampled/matrix[:,0]").properties, "hdf5_shape"),
             std::string("[500, 3]"));
}

void TestHdf5Reader::skippedDatasetsAreWarned()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    QVERIFY(hasWarning(cat, "/meta/notes", "string data are not numbers"));
    QVERIFY(hasWarning(cat, "/meta/records", "compound data are not numbers"));
    QVERIFY(hasWarning(cat, "/meta/flags", "enum"));
    QVERIFY(hasWarning(cat, "/meta/cube", "3 dimensions"));
    // The scalar is metadata, not a skipped dataset.
    QVERIFY(!hasWarning(cat, "/meta/speed_rpm", ""));
}

void TestHdf5Reader::readsEveryValue()
{
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), {});
    const std::vector<ChannelData> data = hdf5().read(runFile(), {}, {});
    QCOMPARE(data.size(), cat.channels.size());
    for (std::size_t k = 0; k < data.size(); ++k) {
        const ChannelData &d = data[k];
        QCOMPARE(d.id, cat.channels[k].id);
        QCOMPARE(static_cast<std::int64_t>(d.values.size()), cat.channels[k].samples);
        QCOMPARE(d.dt_s.has_value(), cat.channels[k].dt_s.has_value());
        const auto f = formulaOf(d.id);
        QVERIFY2(f, d.id.c_str());
        for (std::size_t i = 0; i < d.values.size(); ++i)
            TORSION_COMPARE_NEAR(d.values[i], f(static_cast<int>(i)), 0.0, 0.0);
    }
}

void TestHdf5Reader::readsOneColumnByHyperslab()
{
    // One of three columns: read by a hyperslab of the gzip-chunked table, in the asked order.
    const std::vector<std::string> ids{"/sampled/matrix[:,1]", "/run/speed"};
    const std::vector<ChannelData> data = hdf5().read(runFile(), ids, {});
    QCOMPARE(data.size(), std::size_t(2));
    QCOMPARE(data[0].id, ids[0]);
    QCOMPARE(data[1].id, ids[1]);
    QCOMPARE(data[0].values.size(), std::size_t(500));
    for (int r = 0; r < 500; ++r)
        TORSION_COMPARE_NEAR(data[0].values[static_cast<std::size_t>(r)], 1000.0 + r, 0.0, 0.0);
    QCOMPARE(data[1].values.size(), std::size_t(1000));
    QCOMPARE(data[1].values[999], 499.5);
    QVERIFY(data[1].dt_s.has_value());
    QCOMPARE(data[1].start_s, 0.5);
}

void TestHdf5Reader::matrixOrientationOption()
{
    const ReaderOptions rows{{"matrix_channels", "rows"}};
    const ChannelCatalogue cat = hdf5().listChannels(runFile(), rows);
    QCOMPARE(channel(cat, "/sampled/matrix[499,:]").samples, std::int64_t(3));
    const std::vector<std::string> ids{"/sampled/matrix[2,:]"};
    const std::vector<ChannelData> d = hdf5().read(runFile(), ids, rows);
    QCOMPARE(d[0].values, (std::vector<double>{2.0, 1002.0, 2002.0}));

    const ReaderOptions columns{{"matrix_channels", "columns"}};
    const ChannelCatalogue c2 = hdf5().listChannels(runFile(), columns);
    QCOMPARE(channel(c2, "/sampled/wide[:,499]").samples, std::int64_t(2));

    try {
        (void)hdf5().listChannels(runFile(), {{"matrix_channels", "diagonal"}});
        QFAIL("accepted matrix_channels = diagonal");
    } catch (const InputError &e) {
        QCOMPARE(e.location().field, std::string("matrix_channels"));
        QVERIFY2(QString(e.what()).contains("auto, columns or rows"), e.what());
    }
}

void TestHdf5Reader::readsWideTableColumnsInRowBlocks()
{
    // [300, 2000] int16, gzip chunks of [50, 500]: auto orientation gives 300 row channels;
    // as columns, 2000 channels of 300 samples, read in several blocks of chunk-aligned rows.
    const QString file = importFile("hdf5_blocks.h5");
    const ChannelCatalogue rows = hdf5().listChannels(file, {});
    QCOMPARE(rows.channels.size(), std::size_t(300));
    const std::vector<std::string> rowIds{"/table[299,:]"};
    const std::vector<ChannelData> row = hdf5().read(file, rowIds, {});
    QCOMPARE(row[0].values.size(), std::size_t(2000));
    for (int c = 0; c < 2000; ++c)
        TORSION_COMPARE_NEAR(row[0].values[static_cast<std::size_t>(c)], (299 * 7 + c) % 1000, 0.0,
                             0.0);

    const ReaderOptions columns{{"matrix_channels", "columns"}};
    const std::vector<ChannelData> all = hdf5().read(file, {}, columns);
    QCOMPARE(all.size(), std::size_t(2000));
    for (int c = 0; c < 2000; ++c) {
        const ChannelData &d = all[static_cast<std::size_t>(c)];
        QCOMPARE(d.id, "/table[:," + std::to_string(c) + "]");
        QCOMPARE(d.values.size(), std::size_t(300));
        for (int r = 0; r < 300; ++r)
            TORSION_COMPARE_NEAR(d.values[static_cast<std::size_t>(r)], (r * 7 + c) % 1000, 0.0,
                                 0.0);
    }
    const std::vector<std::string> some{"/table[:,1999]", "/table[:,0]"};
    const std::vector<ChannelData> two = hdf5().read(file, some, columns);
    QCOMPARE(two[0].values[299], static_cast<double>((299 * 7 + 1999) % 1000));
    QCOMPARE(two[1].values[299], static_cast<double>((299 * 7) % 1000));
}

void TestHdf5Reader::nonNumericDatasetRefusedWhenRequested_data()
{
    QTest::addColumn<QString>("id");
    QTest::addColumn<QString>("fragment");
    QTest::newRow("strings") << "/meta/notes"
                             << "string data are not numbers";
    QTest::newRow("compound") << "/meta/records"
                              << "compound data are not numbers";
    QTest::newRow("enum") << "/meta/flags"
                          << "enum";
    QTest::newRow("3-D") << "/meta/cube"
                         << "3 dimensions";
    QTest::newRow("scalar") << "/meta/speed_rpm"
                            << "single value";
    QTest::newRow("column out of range") << "/sampled/matrix[:,3]"
                                         << "no channel";
    QTest::newRow("unknown") << "/run/nope"
                             << "no channel '/run/nope'";
}

void TestHdf5Reader::nonNumericDatasetRefusedWhenRequested()
{
    QFETCH(QString, id);
    QFETCH(QString, fragment);
    const std::vector<std::string> ids{id.toStdString()};
    try {
        (void)hdf5().read(runFile(), ids, {});
        QFAIL("accepted");
    } catch (const InputError &e) {
        QCOMPARE(QString::fromStdString(e.location().file), runFile());
        QCOMPARE(QString::fromStdString(e.location().field), id);
        QVERIFY2(QString(e.what()).contains(fragment), e.what());
    }
}

void TestHdf5Reader::sniff_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("score");
    const QByteArray sig("\x89HDF\r\n\x1a\n", 8);
    QTest::newRow("h5py file") << head(runFile()) << "x.bin" << 100;
    QTest::newRow("signature at 0") << sig + QByteArray(100, '\0') << "x" << 100;
    for (int offset : {512, 1024, 2048}) {
        const QByteArray user = QByteArray(offset, ' ') + sig + QByteArray(64, '\0');
        QTest::newRow(qPrintable(QString("user block %1").arg(offset))) << user << "x" << 100;
    }
    QTest::newRow("signature at 100: no") << QByteArray(100, ' ') + sig << "x" << 0;
    QTest::newRow("MATLAB 7.3") << head(importFile("hdf5_matlab73.mat")) << "v73.mat" << 15;
    QTest::newRow("extension only") << QByteArray("junk") << "big.H5" << 20;
    QTest::newRow("wav") << head(importFile("audio_pcm16_2ch.wav")) << "a.wav" << 0;
    QTest::newRow("empty") << QByteArray() << "x" << 0;
}

void TestHdf5Reader::sniff()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, name);
    QFETCH(int, score);
    QCOMPARE(sniffBytes(hdf5(), bytes, name.toUtf8().constData()), score);
}

void TestHdf5Reader::matlab73IsLeftToTheMatReader()
{
    const QString mat = importFile("hdf5_matlab73.mat");
    const QByteArray h = head(mat);
    const int hdf5Score = sniffBytes(hdf5(), h, "hdf5_matlab73.mat");
    QVERIFY(hdf5Score > 0 && hdf5Score < 50);
    // Still an HDF5 file: read through this reader on request, the 1x5 MATLAB row (stored
    // transposed, shape [1, 5]) is one row channel.
    const std::vector<std::string> ids{"/casing_rad[0,:]"};
    const std::vector<ChannelData> d = hdf5().read(mat, ids, {});
    QCOMPARE(d[0].values, (std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0}));

    const RunReader *matReader = ReaderRegistry::instance().find("mat");
    if (!matReader)
        QSKIP("no 'mat' reader registered in this build: the detect() half needs it");
    QVERIFY(sniffBytes(*matReader, h, "hdf5_matlab73.mat") > hdf5Score);
    QCOMPARE(ReaderRegistry::instance().detect(mat).name(), std::string("mat"));
}

QTEST_GUILESS_MAIN(TestHdf5Reader)
#include "tst_hdf5reader.moc"
