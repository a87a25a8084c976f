// End to end: one synthetic two-point run (tests/data/tools/make_e2e_fixtures.py) in every format,
// imported through the registry and a profile, identifies to the same k and c per order as its
// run CSV v1 twin: within 1e-9 relative where the format stores doubles, within float32 precision
// where it stores float32 (WAV). Files from independent writers (soundfile, sox, h5py, scipy) are
// committed; TDMS and UFF58 files are built here byte by byte from the published descriptions
// (tests/common/TdmsTestWriter.h, Uff58TestWriter.h).

#include <TdmsTestWriter.h>
#include <TestCompare.h>
#include <Uff58TestWriter.h>

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunCsv.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;
namespace tdms = torsion::test::tdms;
namespace uff = torsion::test::uff;

namespace {

constexpr double kClock_Hz = 80e6;
constexpr double kRingInertia_kg_m2 = 0.1;

QString e2e(const char *name)
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/e2e/") + QLatin1String(name);
}

RunAnalysisSettings settings()
{
    RunAnalysisSettings s;
    s.orders = {4.5, 6.0, 7.5, 9.0};
    s.overrides.ringInertia_kg_m2 = kRingInertia_kg_m2;
    return s;
}

ChannelMapping map(ChannelRole role, std::string source, SourceQuantity q, std::string unit,
                   double scale = 1.0)
{
    ChannelMapping m;
    m.role = role;
    m.source = std::move(source);
    m.quantity = q;
    m.unit = std::move(unit);
    m.scale = scale;
    if (q == SourceQuantity::PulseCounterTicks) {
        m.counterClock_Hz = kClock_Hz;
        m.pulsesPerRev = 360;
    }
    return m;
}

/// k and c per order of `run` equal those of `twin` within `rtol`.
void compareIdentification(const Run &run, const Run &twin, double rtol)
{
    const RunIdentification a = identifyRun(run, settings());
    const RunIdentification b = identifyRun(twin, settings());
    QCOMPARE(a.orders.size(), b.orders.size());
    for (std::size_t i = 0; i < a.orders.size(); ++i) {
        TORSION_COMPARE_NEAR(a.orders[i].stiffness_Nm_per_rad, b.orders[i].stiffness_Nm_per_rad,
                             0.0, rtol);
        TORSION_COMPARE_NEAR(a.orders[i].damping_Nms_per_rad, b.orders[i].damping_Nms_per_rad, 0.0,
                             rtol);
    }
    // The twin itself identifies the generator's damper (k = 2e5, c = 200), so the comparison
    // is between meaningful numbers.
    for (const DamperPoint &o : b.orders) {
        TORSION_COMPARE_NEAR(o.stiffness_Nm_per_rad, 2e5, 0.0, 2e-3);
        TORSION_COMPARE_NEAR(o.damping_Nms_per_rad, 200.0, 0.0, 2e-3);
    }
}

std::vector<std::uint64_t> ticksOf(const PulseChannel &p)
{
    std::vector<std::uint64_t> t;
    for (double e : p.edges_s)
        t.push_back(static_cast<std::uint64_t>(std::llround(e * kClock_Hz)));
    return t;
}

} // namespace

class TestImportEndToEnd : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void dewesoftCsvWithTheSuggestedProfile();
    void wavFloat32_data();
    void wavFloat32();
    void hdf5Sampled();
    void hdf5CounterTicks();
    void matV5StructChannels();
    void tdmsCounterTicks();
    void uff58bDouble();

private:
    Run m_sampledTwin;
    Run m_pulseTwin;
    QTemporaryDir m_dir;
};

void TestImportEndToEnd::initTestCase()
{
    m_sampledTwin = readRunCsv(e2e("twin_sampled.csv"));
    m_pulseTwin = readRunCsv(e2e("twin_pulses.csv"));
    QVERIFY(m_dir.isValid());
}

void TestImportEndToEnd::dewesoftCsvWithTheSuggestedProfile()
{
    // No profile at all: the suggestion from `Time [s];TV casing [deg];TV ring [deg];Engine
    // speed [rpm]` must be usable as it is (speed_rpm from the speed channel).
    const ImportedRun run = loadRunFile(e2e("dewesoft.csv"));
    QCOMPARE(run.reader, std::string("delimited"));
    QVERIFY(run.run.sampledChannel("speed"));
    TORSION_COMPARE_NEAR(*run.run.metadata.speed_rpm(), 1500.0, 0.0, 1e-12);
    compareIdentification(run.run, m_sampledTwin, 1e-9);
}

void TestImportEndToEnd::wavFloat32_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("python3-soundfile") << e2e("recorder.wav");
    QTest::newRow("sox") << e2e("recorder_sox.wav");
}

void TestImportEndToEnd::wavFloat32()
{
    QFETCH(QString, file);
    // Full scale is 10 deg for the angles and 2000 r/min for the speed (the calibration).
    ImportProfile p;
    p.reader = "audio";
    p.channels = {map(ChannelRole::Casing, "ch1", SourceQuantity::AngularDisplacement, "deg", 10.0),
                  map(ChannelRole::Ring, "ch2", SourceQuantity::AngularDisplacement, "deg", 10.0),
                  map(ChannelRole::Speed, "ch3", SourceQuantity::AngularSpeed, "rpm", 2000.0)};
    const ImportedRun run = importRun(file, p);
    QCOMPARE(run.run.time_s.size(), m_sampledTwin.time_s.size());
    TORSION_COMPARE_NEAR(run.run.time_s[1234], m_sampledTwin.time_s[1234], 0.0, 1e-15);
    // float32 samples: each value carries a relative rounding of 2^-24 (6e-8); k and c, which
    // depend on the ring/casing ratio and the lag, move by a few 1e-7 here.
    compareIdentification(run.run, m_sampledTwin, 5e-6);
}

void TestImportEndToEnd::hdf5Sampled()
{
    ImportProfile p;
    p.channels = {
        map(ChannelRole::Casing, "/sampled/casing", SourceQuantity::AngularDisplacement, "deg"),
        map(ChannelRole::Ring, "/sampled/ring", SourceQuantity::AngularDisplacement, "deg"),
        map(ChannelRole::Speed, "/sampled/speed", SourceQuantity::AngularSpeed, "rpm")};
    const ImportedRun run = importRun(e2e("rig.h5"), p);
    QCOMPARE(run.reader, std::string("hdf5"));
    compareIdentification(run.run, m_sampledTwin, 1e-9);
}

void TestImportEndToEnd::hdf5CounterTicks()
{
    // uint64 counter ticks with counter_clock_Hz and pulses_per_rev as attributes: the
    // suggestion finds the clock and the stripes itself.
    const ChannelCatalogue cat =
        ReaderRegistry::instance().find("hdf5")->listChannels(e2e("rig.h5"), {});
    ChannelCatalogue counters = cat;
    std::erase_if(counters.channels,
                  [](const SourceChannel &c) { return c.id.rfind("/counters/", 0) != 0; });
    const SuggestedProfile s = suggestProfile(counters);
    QVERIFY2(s.complete, s.notes.empty() ? "" : s.notes.front().c_str());
    const ChannelMapping *casing = s.profile.mapping(ChannelRole::Casing);
    QVERIFY(casing);
    QCOMPARE(int(casing->quantity), int(SourceQuantity::PulseCounterTicks));
    QCOMPARE(*casing->counterClock_Hz, kClock_Hz);
    QCOMPARE(*casing->pulsesPerRev, 360);
    const ImportedRun run = importRun(e2e("rig.h5"), s.profile);
    const PulseChannel *c = run.run.pulseChannel("casing");
    QVERIFY(c);
    QCOMPARE(c->edges_s, m_pulseTwin.pulseChannel("casing")->edges_s); // bit for bit
    compareIdentification(run.run, m_pulseTwin, 1e-9);
}

void TestImportEndToEnd::matV5StructChannels()
{
    const RunReader *mat = ReaderRegistry::instance().find("mat");
    QVERIFY(mat);
    const ChannelCatalogue cat = mat->listChannels(e2e("rig_v5.mat"), {});
    const SuggestedProfile s = suggestProfile(cat);
    QVERIFY2(s.complete, s.notes.empty() ? "" : s.notes.back().c_str());
    const ImportedRun run = importRun(e2e("rig_v5.mat"), s.profile);
    compareIdentification(run.run, m_sampledTwin, 1e-9);
}

void TestImportEndToEnd::tdmsCounterTicks()
{
    // NI counter channels as uint64 ticks, two segments: the second reuses the first's metadata
    // (no kTocMetaData), as DAQmx logging writes one segment per buffer.
    const std::vector<std::uint64_t> c = ticksOf(*m_pulseTwin.pulseChannel("casing"));
    const std::vector<std::uint64_t> r = ticksOf(*m_pulseTwin.pulseChannel("ring"));
    QCOMPARE(c.size(), r.size());
    const std::size_t half = c.size() / 2;
    const auto raw = [&](std::size_t from, std::size_t to) {
        tdms::Bytes b;
        for (std::size_t i = from; i < to; ++i)
            b.put(c[i]);
        for (std::size_t i = from; i < to; ++i)
            b.put(r[i]);
        return b.data();
    };
    tdms::Segment first;
    first.objects = {tdms::noData(tdms::path({}), {tdms::Property::str("name", "rig 3")}),
                     tdms::noData(tdms::path({"Counters"})),
                     tdms::plain(tdms::path({"Counters", "Casing edges"}), tdms::U64, half,
                                 {tdms::Property::str("unit_string", "ticks")}),
                     tdms::plain(tdms::path({"Counters", "Ring edges"}), tdms::U64, half,
                                 {tdms::Property::str("unit_string", "ticks")})};
    first.raw = raw(0, half);
    tdms::Segment second;
    second.toc = tdms::RawData;
    second.raw = raw(half, 2 * half);
    const QString file = m_dir.filePath("counters.tdms");
    QVERIFY(tdms::writeFile(file, tdms::fileBytes({first, second})));

    ImportProfile p;
    p.channels = {
        map(ChannelRole::Casing, "Casing edges", SourceQuantity::PulseCounterTicks, "ticks"),
        map(ChannelRole::Ring, "Ring edges", SourceQuantity::PulseCounterTicks, "ticks")};
    const ImportedRun run = importRun(file, p);
    QCOMPARE(run.reader, std::string("tdms"));
    QCOMPARE(run.run.pulseChannel("ring")->edges_s.size(), 2 * half);
    Run twin = m_pulseTwin;
    for (PulseChannel &pc : twin.pulses)
        pc.edges_s.resize(2 * half);
    compareIdentification(run.run, twin, 1e-9);
}

void TestImportEndToEnd::uff58bDouble()
{
    // Two 58b records, 8-byte big-endian values in degrees, even abscissa in s.
    std::string bytes;
    for (const char *name : {"casing", "ring"}) {
        uff::Function58 f;
        f.encoding = uff::Encoding::Binary;
        f.precision = uff::Precision::Double;
        f.byteOrder = uff::ByteOrder::Big;
        f.idLines[0] = std::string("TV ") + name;
        f.abscissaMin = m_sampledTwin.time_s.front();
        f.abscissaIncrement = 1e-4;
        for (double v : m_sampledTwin.sampledChannel(name)->values)
            f.values.push_back(v * 180.0 / std::numbers::pi);
        bytes += uff::dataset58(f);
    }
    const QString file = m_dir.filePath("tv.uff");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(bytes.data(), static_cast<qint64>(bytes.size()));
    out.close();

    const ChannelCatalogue cat = ReaderRegistry::instance().detect(file).listChannels(file, {});
    QCOMPARE(cat.reader, std::string("uff58"));
    SuggestedProfile s = suggestProfile(cat);
    QVERIFY2(s.complete, s.notes.empty() ? "" : s.notes.back().c_str());
    s.profile.metadata.push_back({"speed_rpm", std::string("1500"), {}, {}, {}});
    const ImportedRun run = importRun(file, s.profile);
    compareIdentification(run.run, m_sampledTwin, 1e-9);
}

QTEST_GUILESS_MAIN(TestImportEndToEnd)
#include "tst_importendtoend.moc"
