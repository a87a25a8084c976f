// Import profiles and the conversion of mapped channels to a run, through an in-memory reader
// whose channels are known exactly: every converted value is checked against the definition of
// its unit, counter ticks against t = ticks / clock, the tacho threshold against the closed-form
// crossing times of a triangle wave (where linear interpolation is exact).

#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Units.h>

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;

namespace {

constexpr double kPi = std::numbers::pi;

/// A reader that serves channels from memory (the path is only used in messages).
class MemoryReader final : public RunReader
{
public:
    std::string name() const override { return "memory"; }
    std::string displayName() const override { return "in-memory test data"; }
    std::vector<std::string> extensions() const override { return {}; }
    int sniff(std::span<const std::byte>, std::string_view) const override { return 0; }
    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        ChannelCatalogue c = catalogue;
        c.file = path.toStdString();
        return c;
    }
    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        std::vector<ChannelData> out;
        for (const std::string &id : ids) {
            bool found = false;
            for (std::size_t i = 0; i < catalogue.channels.size(); ++i)
                if (catalogue.channels[i].id == id) {
                    ChannelData d;
                    d.id = id;
                    d.values = values[i];
                    d.dt_s = catalogue.channels[i].dt_s;
                    d.start_s = catalogue.channels[i].start_s;
                    out.push_back(std::move(d));
                    found = true;
                }
            if (!found)
                throw InputError({path.toStdString(), 0, 0, id}, "no channel " + id);
        }
        return out;
    }

    void add(SourceChannel c, std::vector<double> v)
    {
        c.samples = static_cast<std::int64_t>(v.size());
        if (c.name.empty())
            c.name = c.id;
        catalogue.channels.push_back(std::move(c));
        values.push_back(std::move(v));
    }

    ChannelCatalogue catalogue;
    std::vector<std::vector<double>> values;
};

SourceChannel channel(std::string id, std::string unit, std::optional<double> dt_s = 1e-3)
{
    SourceChannel c;
    c.id = std::move(id);
    c.unit = std::move(unit);
    c.dt_s = dt_s;
    return c;
}

std::vector<double> ramp(std::size_t n, double a, double b)
{
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = a + b * std::sin(0.01 * static_cast<double>(i));
    return v;
}

ChannelMapping map(ChannelRole role, std::string source, SourceQuantity q, std::string unit)
{
    ChannelMapping m;
    m.role = role;
    m.source = std::move(source);
    m.quantity = q;
    m.unit = std::move(unit);
    return m;
}

ImportProfile twoAngles(const std::string &unit)
{
    ImportProfile p;
    p.channels.push_back(
        map(ChannelRole::Casing, "casing", SourceQuantity::AngularDisplacement, unit));
    p.channels.push_back(map(ChannelRole::Ring, "ring", SourceQuantity::AngularDisplacement, unit));
    return p;
}

QString errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const InputError &e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

bool hasWarning(const ImportedRun &r, const char *fragment)
{
    for (const std::string &w : r.warnings)
        if (w.find(fragment) != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestRunImport : public QObject
{
    Q_OBJECT

private slots:
    void anglesInDegreesWithScaleAndOffset();
    void speedReferenceGivesSteadySpeed();
    void counterTicksTimestampsAndPeriods();
    void tachoSquareWaveThreshold();
    void timeChannelInMilliseconds();
    void speedOnItsOwnTimeBaseIsInterpolated();
    void ringOnAnotherTimeBaseIsRefused();
    void metadataLiteralsFieldsAndUnits();
    void missingChannelIsNamed();
    void plausibilityWarnings();
    void suggestionFromExportNames();
    void suggestionIncomplete();
    void profileRoundTrip();
    void profileErrors_data();
    void profileErrors();
};

void TestRunImport::anglesInDegreesWithScaleAndOffset()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(500, 0.0, 0.2));
    r.add(channel("ring", "deg"), ramp(500, 1.0, 0.3));
    ImportProfile p = twoAngles("deg");
    p.channels[1].scale = 2.0;
    p.channels[1].offset = -0.5;
    const ImportedRun out = importRun("mem.bin", p, r);
    const SampledChannel *c = out.run.sampledChannel("casing");
    const SampledChannel *g = out.run.sampledChannel("ring");
    QVERIFY(c && g);
    QCOMPARE(int(c->quantity), int(SampledQuantity::Displacement_rad));
    QCOMPARE(out.run.time_s.size(), std::size_t(500));
    for (std::size_t i = 0; i < 500; ++i) {
        TORSION_COMPARE_NEAR(out.run.time_s[i], 1e-3 * double(i), 1e-15, 1e-12);
        TORSION_COMPARE_NEAR(c->values[i], r.values[0][i] * kPi / 180.0, 1e-18, 1e-14);
        TORSION_COMPARE_NEAR(g->values[i], (2.0 * r.values[1][i] - 0.5) * kPi / 180.0, 1e-18,
                             1e-14);
    }
    QCOMPARE(out.reader, std::string("memory"));
}

void TestRunImport::speedReferenceGivesSteadySpeed()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(400, 0.0, 0.2));
    r.add(channel("ring", "deg"), ramp(400, 0.0, 0.3));
    r.add(channel("n", "rpm"), std::vector<double>(400, 1500.0));
    ImportProfile p = twoAngles("deg");
    p.channels.push_back(map(ChannelRole::Speed, "n", SourceQuantity::AngularSpeed, "rpm"));
    const ImportedRun out = importRun("mem.bin", p, r);
    const SampledChannel *s = out.run.sampledChannel("speed");
    QVERIFY(s);
    QCOMPARE(int(s->quantity), int(SampledQuantity::Speed_rad_s));
    TORSION_COMPARE_NEAR(s->values[17], 1500.0 * 2.0 * kPi / 60.0, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(*out.run.metadata.speed_rpm(), 1500.0, 0.0, 1e-12);
    QVERIFY(hasWarning(out, "speed_rpm = 1500"));
}

void TestRunImport::counterTicksTimestampsAndPeriods()
{
    // Edges of a 360-stripe tape at 1800 r/min (1/10800 s apart) on an 80 MHz counter.
    constexpr double clock = 80e6;
    std::vector<double> stamps, periods;
    for (int i = 0; i < 2000; ++i)
        stamps.push_back(std::round((1000.0 + i) / 10800.0 * clock));
    for (int i = 1; i < 2000; ++i)
        periods.push_back(stamps[i] - stamps[i - 1]);
    MemoryReader r;
    r.add(channel("ctr0", "ticks", std::nullopt), stamps);
    r.add(channel("ctr1", "", std::nullopt), periods);
    ImportProfile p;
    ChannelMapping c = map(ChannelRole::Casing, "ctr0", SourceQuantity::PulseCounterTicks, "ticks");
    c.counterClock_Hz = clock;
    c.pulsesPerRev = 360;
    ChannelMapping g = map(ChannelRole::Ring, "ctr1", SourceQuantity::PulseCounterTicks, "ticks");
    g.counterClock_Hz = clock;
    g.pulsesPerRev = 360;
    g.counterMode = CounterMode::Periods;
    p.channels = {c, g};
    const ImportedRun out = importRun("mem.bin", p, r);
    const PulseChannel *pc = out.run.pulseChannel("casing");
    const PulseChannel *pg = out.run.pulseChannel("ring");
    QVERIFY(pc && pg);
    QCOMPARE(pc->edges_s.size(), std::size_t(2000));
    QCOMPARE(pg->edges_s.size(), std::size_t(2000)); // 1999 periods = 2000 edges from t = 0
    for (std::size_t i = 0; i < 2000; ++i) {
        TORSION_COMPARE_NEAR(pc->edges_s[i], stamps[i] / clock, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(pg->edges_s[i], (stamps[i] - stamps[0]) / clock, 1e-15, 1e-13);
    }
    QCOMPARE(*out.run.metadata.pulsesPerRev("casing"), 360);
    QCOMPARE(*out.run.metadata.pulsesPerRev("ring"), 360);
}

void TestRunImport::tachoSquareWaveThreshold()
{
    // A triangle wave 0..5 V, period 0.02 s, sampled at 1 kHz with a phase that puts no sample on
    // the crossings: it rises through 2.5 V at t = 0.02 k + 0.005 - phase exactly.
    constexpr double period = 0.02, phase = 0.0013;
    std::vector<double> tri(1000);
    for (std::size_t i = 0; i < tri.size(); ++i) {
        const double x = std::fmod(1e-3 * double(i) + phase, period) / period; // 0..1
        tri[i] = x < 0.5 ? 10.0 * x : 10.0 * (1.0 - x);
    }
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(1000, 0.0, 0.1));
    r.add(channel("ring", "deg"), ramp(1000, 0.0, 0.2));
    r.add(channel("trig", "V"), tri);
    ImportProfile p = twoAngles("deg");
    p.channels.push_back(map(ChannelRole::Tacho, "trig", SourceQuantity::TachoSquareWave, "V"));
    p.channels.back().pulsesPerRev = 1;
    p.channels.back().threshold = 2.5;
    const ImportedRun out = importRun("mem.bin", p, r);
    const PulseChannel *t = out.run.pulseChannel("tacho");
    QVERIFY(t);
    QVERIFY(t->edges_s.size() >= 48);
    for (std::size_t k = 0; k < t->edges_s.size(); ++k) {
        // the first rising crossing after t = 0
        const double first = std::fmod(0.25 * period - phase + period, period);
        TORSION_COMPARE_NEAR(t->edges_s[k], first + period * double(k), 1e-12, 0.0);
    }
}

void TestRunImport::timeChannelInMilliseconds()
{
    MemoryReader r;
    std::vector<double> ms(300);
    for (std::size_t i = 0; i < ms.size(); ++i)
        ms[i] = 10.0 + 0.5 * double(i);
    SourceChannel t = channel("Zeit", "ms", std::nullopt);
    r.add(t, ms);
    SourceChannel c = channel("casing", "mrad", std::nullopt);
    c.timeChannel = "Zeit";
    r.add(c, ramp(300, 0.0, 1.0));
    SourceChannel g = c;
    g.id = g.name = "ring";
    r.add(g, ramp(300, 0.0, 2.0));
    const ImportedRun out = importRun("mem.bin", twoAngles("mrad"), r);
    for (std::size_t i = 0; i < ms.size(); ++i)
        TORSION_COMPARE_NEAR(out.run.time_s[i], ms[i] * 1e-3, 0.0, 1e-15);
    TORSION_COMPARE_NEAR(out.run.sampledChannel("ring")->values[9], r.values[2][9] * 1e-3, 0.0,
                         1e-15);

    // Without a unit on the time channel the profile must say it.
    r.catalogue.channels[0].unit.clear();
    QVERIFY(
        errorOf([&] { (void)importRun("mem.bin", twoAngles("mrad"), r); }).contains("has no unit"));
    ImportProfile p = twoAngles("mrad");
    p.timeBase.kind = TimeBase::Kind::Channel;
    p.timeBase.channel = "Zeit";
    p.timeBase.unit = "ms";
    TORSION_COMPARE_NEAR(importRun("mem.bin", p, r).run.time_s.back(), ms.back() * 1e-3, 0.0,
                         1e-15);
}

void TestRunImport::speedOnItsOwnTimeBaseIsInterpolated()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(1000, 0.0, 0.2));
    r.add(channel("ring", "deg"), ramp(1000, 0.0, 0.3));
    std::vector<double> n(100);
    for (std::size_t i = 0; i < n.size(); ++i)
        n[i] = 1000.0 + 10.0 * double(i); // linear in time: interpolation is exact
    r.add(channel("n", "rpm", 1e-2), n);
    ImportProfile p = twoAngles("deg");
    p.channels.push_back(map(ChannelRole::Speed, "n", SourceQuantity::AngularSpeed, "rpm"));
    const ImportedRun out = importRun("mem.bin", p, r);
    QVERIFY(hasWarning(out, "interpolated"));
    const SampledChannel *s = out.run.sampledChannel("speed");
    for (std::size_t i = 0; i < 990; i += 37) {
        const double rpm = 1000.0 + 10.0 * (1e-3 * double(i) / 1e-2);
        TORSION_COMPARE_NEAR(s->values[i], rpm * 2.0 * kPi / 60.0, 0.0, 1e-12);
    }
}

void TestRunImport::ringOnAnotherTimeBaseIsRefused()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(1000, 0.0, 0.2));
    r.add(channel("ring", "deg", 2e-3), ramp(500, 0.0, 0.3));
    const QString m = errorOf([&] { (void)importRun("mem.bin", twoAngles("deg"), r); });
    QVERIFY2(m.contains("another time base") && m.contains("ring"), qPrintable(m));
}

void TestRunImport::metadataLiteralsFieldsAndUnits()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(200, 0.0, 0.2));
    SourceChannel g = channel("ring", "deg");
    g.properties.push_back({"Sensor", "optical 2"});
    r.add(g, ramp(200, 0.0, 0.3));
    r.catalogue.metadata.push_back({"Oil temperature", "60,5"});
    r.catalogue.metadata.push_back({"Fluid", "No.02"});
    ImportProfile p = twoAngles("deg");
    p.metadata.push_back({"ring", std::string("No.03-L"), {}, {}, {}});
    p.metadata.push_back({"fluid", std::nullopt, "Fluid", {}, {}});
    p.metadata.push_back({"temperature_K", std::nullopt, "Oil temperature", {}, "degC"});
    p.metadata.push_back({"kinematic_viscosity_m2_s", std::string("100000"), {}, {}, "cSt"});
    p.metadata.push_back({"notes", std::nullopt, "Sensor", "ring", {}});
    const ImportedRun out = importRun("mem.bin", p, r);
    QCOMPARE(*out.run.metadata.ring(), std::string("No.03-L"));
    QCOMPARE(*out.run.metadata.fluid(), std::string("No.02"));
    TORSION_COMPARE_NEAR(*out.run.metadata.temperature_K(), 333.65, 0.0, 1e-14);
    TORSION_COMPARE_NEAR(*out.run.metadata.kinematicViscosity_m2_s(), 0.1, 0.0, 1e-14);
    QCOMPARE(*out.run.metadata.notes(), std::string("optical 2"));

    p.metadata.push_back({"load", std::nullopt, "Load level", {}, {}});
    const QString m = errorOf([&] { (void)importRun("mem.bin", p, r); });
    QVERIFY2(m.contains("'Load level'") && m.contains("/metadata/load"), qPrintable(m));
}

void TestRunImport::missingChannelIsNamed()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), ramp(200, 0.0, 0.2));
    r.add(channel("Ring 2", "deg"), ramp(200, 0.0, 0.3));
    const QString m = errorOf([&] { (void)importRun("mem.bin", twoAngles("deg"), r); });
    QVERIFY2(m.contains("channel 'ring' is not in mem.bin") && m.contains("'Ring 2'") &&
                 m.contains("/channels/ring/source"),
             qPrintable(m));
}

void TestRunImport::plausibilityWarnings()
{
    MemoryReader r;
    r.add(channel("casing", "deg"), std::vector<double>(200, 1800.0));
    r.add(channel("ring", "deg"), ramp(200, 0.0, 0.3));
    r.add(channel("n", "rpm"), std::vector<double>(200, -1500.0));
    ImportProfile p = twoAngles("deg");
    p.channels.push_back(map(ChannelRole::Speed, "n", SourceQuantity::AngularSpeed, "rpm"));
    const ImportedRun out = importRun("mem.bin", p, r);
    QVERIFY(hasWarning(out, "the angle is constant (1800 deg)"));
    QVERIFY(hasWarning(out, "the speed is negative (mean -1500 rpm)"));
}

void TestRunImport::suggestionFromExportNames()
{
    // The header of the issue: Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm].
    ChannelCatalogue cat;
    cat.reader = "delimited";
    cat.file = "dewesoft.csv";
    const auto col = [&](std::string id, std::string unit, QuantityGuess g) {
        SourceChannel c;
        c.id = id;
        c.name = labelWithoutUnit(id);
        c.unit = std::move(unit);
        c.guess = g;
        if (g != QuantityGuess::Time)
            c.timeChannel = "Time [s]";
        cat.channels.push_back(c);
    };
    col("Time [s]", "s", QuantityGuess::Time);
    col("TV casing [deg]", "deg", QuantityGuess::AngularDisplacement);
    col("TV ring [deg]", "deg", QuantityGuess::AngularDisplacement);
    col("Engine speed [rpm]", "rpm", QuantityGuess::AngularSpeed);
    const SuggestedProfile s = suggestProfile(cat);
    QVERIFY(s.complete);
    QCOMPARE(s.profile.reader, std::string("delimited"));
    QCOMPARE(s.profile.mapping(ChannelRole::Casing)->source, std::string("TV casing [deg]"));
    QCOMPARE(s.profile.mapping(ChannelRole::Ring)->source, std::string("TV ring [deg]"));
    QCOMPARE(s.profile.mapping(ChannelRole::Ring)->unit, std::string("deg"));
    QCOMPARE(int(s.profile.mapping(ChannelRole::Speed)->quantity),
             int(SourceQuantity::AngularSpeed));
    QCOMPARE(int(s.profile.timeBase.kind), int(TimeBase::Kind::Channel));
    QCOMPARE(s.profile.timeBase.channel, std::string("Time [s]"));
    QVERIFY(!s.profile.mapping(ChannelRole::Tacho));
}

void TestRunImport::suggestionIncomplete()
{
    ChannelCatalogue cat;
    SourceChannel a;
    a.id = a.name = "ch1";
    a.dt_s = 1e-4;
    cat.channels.push_back(a);
    SourceChannel b = a;
    b.id = b.name = "Damper ring";
    cat.channels.push_back(b);
    const SuggestedProfile s = suggestProfile(cat);
    QVERIFY(!s.complete);
    bool saysCasing = false, saysUnit = false;
    for (const std::string &n : s.notes) {
        saysCasing = saysCasing || n.find("looks like the casing") != std::string::npos;
        saysUnit = saysUnit || n.find("unit unknown") != std::string::npos;
    }
    QVERIFY(saysCasing && saysUnit);
}

void TestRunImport::profileRoundTrip()
{
    ImportProfile p;
    p.name = "rig 3, NI counters";
    p.reader = "tdms";
    p.readerOptions = {{"decimal", ","}};
    ChannelMapping c =
        map(ChannelRole::Casing, "Counters/ctr0", SourceQuantity::PulseCounterTicks, "ticks");
    c.counterClock_Hz = 80e6;
    c.pulsesPerRev = 360;
    c.counterMode = CounterMode::Periods;
    ChannelMapping g =
        map(ChannelRole::Ring, "Analog/ring", SourceQuantity::AngularDisplacement, "deg");
    g.scale = 36.0;
    g.offset = -0.25;
    ChannelMapping t = map(ChannelRole::Tacho, "Analog/tdc", SourceQuantity::TachoSquareWave, "V");
    t.pulsesPerRev = 1;
    t.threshold = 2.5;
    p.channels = {c, g, t};
    p.timeBase.kind = TimeBase::Kind::Explicit;
    p.timeBase.start_s = 0.5;
    p.timeBase.dt_s = 1.0 / 51200.0;
    // JSON objects are unordered: roles and metadata keys come back in key order.
    p.metadata.push_back({"ring", std::string("No.03-L"), {}, {}, {}});
    p.metadata.push_back({"ring_inertia_kg_m2", std::string("0.105"), {}, {}, {}});
    p.metadata.push_back({"temperature_K", std::nullopt, "Oil T", "", "degC"});

    QTemporaryDir dir;
    const QString path = dir.filePath("p.json");
    saveImportProfile(p, path);
    ImportProfile back = loadImportProfile(path);
    QCOMPARE(back.sourceFile, path.toStdString());
    back.sourceFile.clear();
    QVERIFY(back == p);
    QCOMPARE(formatImportProfile(back), formatImportProfile(p));
}

void TestRunImport::profileErrors_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("fragment");
    const QByteArray head = R"({"format": "torsionbench-import", "version": 1, )";
    const QByteArray ring =
        R"("ring": {"source": "r", "quantity": "angular_displacement", "unit": "deg"})";
    QTest::newRow("later version")
        << QByteArray(R"({"format": "torsionbench-import", "version": 2, "channels": {}})")
        << "/version"
        << "later TorsionBench";
    QTest::newRow("wrong format") << QByteArray(R"({"format": "x", "version": 1})") << "/format"
                                  << "torsionbench-import";
    QTest::newRow("unknown unit")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "angular_displacement", "unit": "grad"}, )" +
               ring + "}}"
        << "/channels/casing/unit"
        << "unknown unit 'grad'";
    QTest::newRow("unit of another quantity")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "angular_displacement", "unit": "rpm"}, )" +
               ring + "}}"
        << "/channels/casing/unit"
        << "unit of angular_speed";
    QTest::newRow("pulses without count")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "pulse_edge_times", "unit": "s"}, )" +
               ring + "}}"
        << "/channels/casing/pulses_per_rev"
        << "stripes";
    QTest::newRow("ticks without clock")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "pulse_counter_ticks", "pulses_per_rev": 60}, )" +
               ring + "}}"
        << "/channels/casing/counter_clock_Hz"
        << "clock";
    QTest::newRow("unknown role")
        << head +
               R"("channels": {"crank": {"source": "c", "quantity": "angular_displacement", "unit": "deg"}, )" +
               ring + "}}"
        << "/channels/crank"
        << "unknown role";
    QTest::newRow("typo key")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "angular_displacement", "unti": "deg"}, )" +
               ring + "}}"
        << "/channels/casing/unit"
        << "no unit given";
    QTest::newRow("unknown top key")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "angular_displacement", "unit": "deg"}, )" +
               ring + R"(}, "colour": 1})"
        << "/colour"
        << "unknown key 'colour'";
    QTest::newRow("no ring")
        << head +
               R"("channels": {"casing": {"source": "c", "quantity": "angular_displacement", "unit": "deg"}}})"
        << "/channels"
        << "both";
}

void TestRunImport::profileErrors()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, field);
    QFETCH(QString, fragment);
    try {
        (void)parseImportProfile(json, "p.json");
        QFAIL("accepted a bad profile");
    } catch (const InputError &e) {
        const QString m = QString::fromStdString(e.what());
        QVERIFY2(m.contains(fragment) && m.startsWith("p.json"), qPrintable(m));
        QCOMPARE(QString::fromStdString(e.location().field), field);
    }
}

QTEST_GUILESS_MAIN(TestRunImport)
#include "tst_runimport.moc"
