// torsionbench-cli orders / identify / track, run as a process on generated runs: JSON keys and
// values against the known truth of the synthetic damper, the human-readable tables, and exit
// code 2 with a message on stderr for bad input.
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "TestCompare.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <complex>

using namespace torsion::core;

namespace {

constexpr double kStiffness = 2.5e4; // k [N m/rad]
constexpr double kDamping = 150.0;   // c [N m s/rad]
constexpr double kSpeed_rpm = 2000.0;
const std::complex<double> kOrder6 = std::polar(1.2e-3, -1.1); // casing, order 6
const std::complex<double> kOrder45 = std::polar(0.8e-3, 0.3); // casing, order 4.5

struct Result
{
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    [[nodiscard]] QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Result runCli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(TORSIONBENCH_CLI), args);
    Result r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        r.err = "timeout";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// Casing with orders 4.5 and 6 on a steady or accelerating mean rotation; the ring follows
/// through r = Z / (Z - I w^2) at the instantaneous order frequency (quasi-steady).
RotationFunction rotation(bool ring, double inertia, double w0, double accel)
{
    return {[=](double t) {
                const double m = w0 * t + 0.5 * accel * t * t;
                const double w = w0 + accel * t;
                double a = m + (ring ? 0.4 : 0.0);
                for (const auto &[n, z] : {std::pair{4.5, kOrder45}, std::pair{6.0, kOrder6}}) {
                    const std::complex<double> amp =
                        ring ? ringToCasingRatio(kStiffness, kDamping, n * w, inertia) * z : z;
                    a += std::real(amp * std::polar(1.0, n * m));
                }
                return a;
            },
            {}};
}

Run pulseRun(double inertia, double seconds, double accel)
{
    SyntheticTapeOptions tape;
    tape.stripesPerRevolution = 360;
    tape.buttJointError = 0.25;
    tape.timingJitter_s = 5e-8;
    Run run;
    run.metadata.set("ring", "No.03-L");
    run.metadata.set("pulses_per_rev_casing", "360");
    run.metadata.set("pulses_per_rev_ring", "360");
    const double w0 = rpmToRadPerSecond(kSpeed_rpm);
    run.pulses.push_back(
        {"casing",
         synthesizePulses(rotation(false, inertia, w0, accel), 0.0, seconds, tape).edges_s});
    tape.seed = 99;
    run.pulses.push_back(
        {"ring", synthesizePulses(rotation(true, inertia, w0, accel), 0.0, seconds, tape).edges_s});
    return run;
}

bool contains(const QByteArray &haystack, const char *needle)
{
    return haystack.contains(needle);
}

} // namespace

class TestCliRun : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void identifyJson();
    void identifyInertiaOverride();
    void ordersJson();
    void ordersMatFile();
    void trackJson();
    void tables();
    void badInput_data();
    void badInput();

private:
    QTemporaryDir m_dir;
    QString m_steady, m_noRing, m_runUp, m_mat;
    double m_inertia = 0.0;
};

void TestCliRun::initTestCase()
{
    QVERIFY(m_dir.isValid());
    if (qEnvironmentVariableIsSet("TORSION_KEEP_CLI_RUNS")) { // for looking at the files
        m_dir.setAutoRemove(false);
        qInfo("runs kept in %s", qPrintable(m_dir.path()));
    }
    QVERIFY2(QFile::exists(QStringLiteral(TORSIONBENCH_CLI)), TORSIONBENCH_CLI);
    m_inertia = DamperCatalogue::builtIn().ring("No.03-L").inertia_kg_m2;
    const Run steady = pulseRun(m_inertia, 2.2, 0.0);
    m_steady = m_dir.filePath(QStringLiteral("steady.csv"));
    writeRunCsv(steady, m_steady);
    Run noRing = steady;
    noRing.metadata.remove("ring");
    m_noRing = m_dir.filePath(QStringLiteral("no_ring.csv"));
    writeRunCsv(noRing, m_noRing);
    m_mat = m_dir.filePath(QStringLiteral("steady.mat"));
    writeRunMat(steady, m_mat);
    // Run-up 2000 -> 2600 r/min in 3 s.
    m_runUp = m_dir.filePath(QStringLiteral("runup.csv"));
    writeRunCsv(pulseRun(m_inertia, 3.0, rpmToRadPerSecond(200.0)), m_runUp);
}

void TestCliRun::identifyJson()
{
    const Result r = runCli({QStringLiteral("identify"), m_steady, QStringLiteral("--orders"),
                             QStringLiteral("4.5,6"), QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = r.json();
    TORSION_COMPARE_NEAR(o.value("speed_rpm").toDouble(), kSpeed_rpm, 0.0, 1e-6);
    TORSION_COMPARE_NEAR(o.value("ring_inertia_kg_m2").toDouble(), 3.029e-2, 0.0, 1e-12);
    QCOMPARE(o.value("ring_inertia_source").toString(), QStringLiteral("catalogue"));
    const QJsonArray orders = o.value("orders").toArray();
    QCOMPARE(orders.size(), 2);
    const QStringList keys{"order",
                           "frequency_hz",
                           "casing_amplitude_rad",
                           "ring_amplitude_rad",
                           "amplitude_ratio",
                           "phase_lag_rad",
                           "stiffness_Nm_per_rad",
                           "damping_Nms_per_rad",
                           "stiffness_uncertainty_Nm_per_rad",
                           "damping_uncertainty_Nms_per_rad",
                           "ill_conditioned"};
    for (const QJsonValue &v : orders)
        for (const QString &k : keys)
            QVERIFY2(v.toObject().contains(k), qPrintable(k));
    const QJsonObject o6 = orders.at(1).toObject();
    TORSION_COMPARE_NEAR(o6.value("order").toDouble(), 6.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(o6.value("frequency_hz").toDouble(), 200.0, 0.0, 1e-6);
    TORSION_COMPARE_NEAR(o6.value("casing_amplitude_rad").toDouble(), std::abs(kOrder6), 0.0, 0.01);
    const std::complex<double> r6 =
        ringToCasingRatio(kStiffness, kDamping, 6.0 * rpmToRadPerSecond(kSpeed_rpm), m_inertia);
    TORSION_COMPARE_NEAR(o6.value("amplitude_ratio").toDouble(), std::abs(r6), 0.0, 0.005);
    TORSION_COMPARE_NEAR(o6.value("phase_lag_rad").toDouble(), -std::arg(r6), 0.005, 0.0);
    for (const QJsonValue &v : orders) {
        const QJsonObject e = v.toObject();
        QVERIFY(!e.value("ill_conditioned").toBool());
        TORSION_COMPARE_NEAR(
            e.value("stiffness_Nm_per_rad").toDouble(), kStiffness,
            4.0 * e.value("stiffness_uncertainty_Nm_per_rad").toDouble() + 0.03 * kStiffness, 0.0);
        TORSION_COMPARE_NEAR(
            e.value("damping_Nms_per_rad").toDouble(), kDamping,
            4.0 * e.value("damping_uncertainty_Nms_per_rad").toDouble() + 0.03 * kDamping, 0.0);
    }
}

void TestCliRun::identifyInertiaOverride()
{
    // k and c are proportional to I (Eqs. 5-6): an override scales them exactly.
    const Result base = runCli({QStringLiteral("identify"), m_noRing, QStringLiteral("--orders"),
                                QStringLiteral("6"), QStringLiteral("--ring-inertia"),
                                QString::number(m_inertia, 'g', 17), QStringLiteral("--json")});
    QVERIFY2(base.exitCode == 0, base.err.constData());
    const Result twice = runCli(
        {QStringLiteral("identify"), m_noRing, QStringLiteral("--orders"), QStringLiteral("6"),
         QStringLiteral("--ring-inertia=") + QString::number(2.0 * m_inertia, 'g', 17),
         QStringLiteral("--json")});
    QVERIFY2(twice.exitCode == 0, twice.err.constData());
    QCOMPARE(twice.json().value("ring_inertia_source").toString(), QStringLiteral("override"));
    const QJsonObject a = base.json().value("orders").toArray().at(0).toObject();
    const QJsonObject b = twice.json().value("orders").toArray().at(0).toObject();
    TORSION_COMPARE_NEAR(b.value("stiffness_Nm_per_rad").toDouble(),
                         2.0 * a.value("stiffness_Nm_per_rad").toDouble(), 0.0, 1e-12);
    TORSION_COMPARE_NEAR(b.value("damping_Nms_per_rad").toDouble(),
                         2.0 * a.value("damping_Nms_per_rad").toDouble(), 0.0, 1e-12);
    // An override wins over the catalogue entry of the run's ring id.
    const Result meta = runCli({QStringLiteral("identify"), m_steady, QStringLiteral("--orders"),
                                QStringLiteral("6"), QStringLiteral("--ring-inertia"),
                                QStringLiteral("1.0"), QStringLiteral("--json")});
    QCOMPARE(meta.json().value("ring_inertia_source").toString(), QStringLiteral("override"));
}

void TestCliRun::ordersJson()
{
    const Result r = runCli({QStringLiteral("orders"), m_steady, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = r.json();
    TORSION_COMPARE_NEAR(o.value("speed_rpm").toDouble(), kSpeed_rpm, 0.0, 1e-6);
    const QJsonObject channels = o.value("channels").toObject();
    QVERIFY(channels.contains("casing") && channels.contains("ring"));
    const QJsonArray casing = channels.value("casing").toArray();
    QCOMPARE(casing.size(), 24); // half orders 0.5 .. 12 by default
    TORSION_COMPARE_NEAR(casing.first().toObject().value("order").toDouble(), 0.5, 0.0, 0.0);
    TORSION_COMPARE_NEAR(casing.last().toObject().value("order").toDouble(), 12.0, 0.0, 0.0);
    const QJsonObject o45 = casing.at(8).toObject();
    TORSION_COMPARE_NEAR(o45.value("order").toDouble(), 4.5, 0.0, 0.0);
    TORSION_COMPARE_NEAR(o45.value("amplitude_rad").toDouble(), std::abs(kOrder45), 0.0, 0.01);
    TORSION_COMPARE_NEAR(o45.value("phase_rad").toDouble(), std::arg(kOrder45), 0.01, 0.0);
    // An order without content is at the noise level.
    QVERIFY(casing.at(2).toObject().value("amplitude_rad").toDouble() < 0.01 * std::abs(kOrder45));
}

void TestCliRun::ordersMatFile()
{
    const Result csv = runCli({QStringLiteral("orders"), m_steady, QStringLiteral("--orders"),
                               QStringLiteral("6"), QStringLiteral("--json")});
    const Result mat = runCli({QStringLiteral("orders"), m_mat, QStringLiteral("--orders"),
                               QStringLiteral("6"), QStringLiteral("--json")});
    QVERIFY2(mat.exitCode == 0, mat.err.constData());
    const auto amp = [](const Result &r) {
        return r.json()
            .value(QStringLiteral("channels"))
            .toObject()
            .value(QStringLiteral("ring"))
            .toArray()
            .at(0)
            .toObject()
            .value(QStringLiteral("amplitude_rad"))
            .toDouble();
    };
    TORSION_COMPARE_NEAR(amp(mat), amp(csv), 0.0, 0.0); // both formats hold the same numbers
}

void TestCliRun::trackJson()
{
    const Result r = runCli({QStringLiteral("track"), m_runUp, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject channels = r.json().value("channels").toObject();
    QVERIFY(channels.contains("casing") && channels.contains("ring"));
    const QJsonArray casing = channels.value("casing").toArray();
    QCOMPARE(casing.size(), 24);
    const QJsonObject t6 = casing.at(11).toObject();
    TORSION_COMPARE_NEAR(t6.value("order").toDouble(), 6.0, 0.0, 0.0);
    const QJsonArray speed = t6.value("speed_rpm").toArray();
    const QJsonArray amplitude = t6.value("amplitude_rad").toArray();
    QVERIFY(speed.size() > 5);
    QCOMPARE(amplitude.size(), speed.size());
    QCOMPARE(t6.value("phase_rad").toArray().size(), speed.size());
    QVERIFY(speed.last().toDouble() > speed.first().toDouble() + 300.0); // it is a run-up
    for (const QJsonValue &a : amplitude)
        TORSION_COMPARE_NEAR(a.toDouble(), std::abs(kOrder6), 0.0, 0.03);
    // Read as a stream (what a file of 256 MB or more gets): the same text to the byte.
    const Result streamed = runCli(
        {QStringLiteral("track"), m_runUp, QStringLiteral("--json"), QStringLiteral("--stream")});
    QVERIFY2(streamed.exitCode == 0, streamed.err.constData());
    QCOMPARE(streamed.out, r.out);
}

void TestCliRun::tables()
{
    Result r = runCli(
        {QStringLiteral("identify"), m_steady, QStringLiteral("--orders"), QStringLiteral("6")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(contains(r.out, "k_Nm_per_rad") && contains(r.out, "catalogue") &&
                 contains(r.out, " ok"),
             r.out.constData());
    r = runCli(
        {QStringLiteral("orders"), m_steady, QStringLiteral("--orders"), QStringLiteral("3,6")});
    QVERIFY2(r.exitCode == 0 && contains(r.out, "amplitude_rad") && contains(r.out, "casing"),
             r.out.constData());
    r = runCli({QStringLiteral("track"), m_runUp, QStringLiteral("--orders"), QStringLiteral("6")});
    QVERIFY2(r.exitCode == 0 && contains(r.out, "peak_amplitude_rad"), r.out.constData());
}

void TestCliRun::badInput_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QByteArray>("file");      // content of bad.csv, written first (if any)
    QTest::addColumn<QStringList>("expected"); // fragments of stderr
    const QString bad = QStringLiteral("@BAD@");
    QTest::newRow("missing file") << QStringList{"orders", "@DIR@/nope.csv"} << QByteArray()
                                  << QStringList{"nope.csv", "cannot open"};
    QTest::newRow("text in number")
        << QStringList{"orders", bad} << QByteArray("time_s,casing_rad\n0,1\n0.1,abc\n")
        << QStringList{"bad.csv:3:2 (casing_rad)", "expected a number"};
    QTest::newRow("empty file") << QStringList{"identify", bad} << QByteArray("")
                                << QStringList{"bad.csv", "empty file"};
    QTest::newRow("unknown ring")
        << QStringList{"identify", bad}
        << QByteArray("# ring: No.42-Z\n# speed_rpm: 1500\ntime_s,casing_rad,ring_rad\n0,0,0\n"
                      "0.1,0,0\n")
        << QStringList{"bad.csv", "No.42-Z", "No.03-L"};
    QTest::newRow("no inertia")
        << QStringList{"identify", bad}
        << QByteArray("# speed_rpm: 1500\ntime_s,casing_rad,ring_rad\n0,0,0\n0.1,0,0\n")
        << QStringList{"bad.csv", "ring_inertia_kg_m2"};
    QTest::newRow("no speed") << QStringList{"orders", bad}
                              << QByteArray("time_s,casing_rad\n0,0\n0.1,0\n0.2,0\n")
                              << QStringList{"bad.csv", "missing metadata key 'speed_rpm'"};
    QTest::newRow("bad orders") << QStringList{"orders", "@STEADY@", "--orders", "3,x"}
                                << QByteArray() << QStringList{"--orders", "'x'"};
    QTest::newRow("negative inertia") << QStringList{"identify", "@STEADY@", "--ring-inertia", "-3"}
                                      << QByteArray() << QStringList{"--ring-inertia"};
    QTest::newRow("unknown option") << QStringList{"track", "@STEADY@", "--bogus"} << QByteArray()
                                    << QStringList{"unknown option '--bogus'"};
    QTest::newRow("no run") << QStringList{"identify"} << QByteArray()
                            << QStringList{"missing argument RUN"};
    QTest::newRow("run-up to identify")
        << QStringList{"identify", "@RUNUP@"} << QByteArray() << QStringList{"runup.csv", "run-up"};
}

void TestCliRun::badInput()
{
    QFETCH(QStringList, args);
    QFETCH(QByteArray, file);
    QFETCH(QStringList, expected);
    const QString badPath = m_dir.filePath(QStringLiteral("bad.csv"));
    if (args.contains(QStringLiteral("@BAD@"))) {
        QFile f(badPath);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(file);
    }
    for (QString &a : args) {
        a.replace(QStringLiteral("@BAD@"), badPath);
        a.replace(QStringLiteral("@DIR@"), m_dir.path());
        a.replace(QStringLiteral("@STEADY@"), m_steady);
        a.replace(QStringLiteral("@RUNUP@"), m_runUp);
    }
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), r.out.constData());
    for (const QString &e : expected)
        QVERIFY2(
            r.err.contains(e.toUtf8()),
            qPrintable(QStringLiteral("'%1' not in stderr: %2").arg(e, QString::fromUtf8(r.err))));
}

QTEST_GUILESS_MAIN(TestCliRun)
#include "tst_cli_run.moc"
