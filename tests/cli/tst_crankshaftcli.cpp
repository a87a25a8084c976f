// torsionbench-cli modes / frf / predict, run as a process on the built executable.
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelFile.h>

#include "TestCompare.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace torsion::core;

namespace {

struct Run
{
    int exitCode = -1;
    QByteArray out, err;
};

Run cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(TORSION_CLI_PATH), args);
    Run r;
    if (!p.waitForFinished(60000))
        return r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QJsonObject json(const Run &r)
{
    return QJsonDocument::fromJson(r.out).object();
}

} // namespace

class TestCrankshaftCli : public QObject
{
    Q_OBJECT

private slots:
    void modesJson()
    {
        const Run r = cli({"modes", "default", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        const QJsonArray f = o["natural_frequencies_hz"].toArray();
        const QJsonArray modes = o["modes"].toArray();
        const CrankshaftModel &m = defaultCrankshaftModel();
        QCOMPARE(f.size(), qsizetype(m.stations.size() + 1)); // ring is its own DOF
        QCOMPARE(modes.size(), f.size());
        QCOMPARE(f[0].toDouble(), 0.0); // free-free rigid-body mode
        for (qsizetype i = 1; i < f.size(); ++i)
            QVERIFY(f[i].toDouble() >= f[i - 1].toDouble());
        const ModalResult lib = computeModes(m);
        for (qsizetype i = 0; i < f.size(); ++i) {
            TORSION_COMPARE_NEAR(f[i].toDouble(), lib.naturalFrequencies_Hz[size_t(i)], 1e-9,
                                 1e-12);
            QCOMPARE(modes[i].toArray().size(), f.size());
        }
        QCOMPARE(o["dof_names"].toArray().last().toString(), QStringLiteral("damper ring"));
    }

    void modesTable()
    {
        const Run r = cli({"modes", "default"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("f_Hz"));
        QVERIFY(r.out.contains("damper_ring"));
    }

    void frfMatchesDirectSolve()
    {
        const Run r = cli({"frf", "default", "--input", "cylinder 1", "--output", "damper casing",
                           "--freqs", "100:300:50", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        const QJsonArray f = o["frequency_hz"].toArray(), mag = o["magnitude_rad_per_Nm"].toArray(),
                         ph = o["phase_rad"].toArray();
        QCOMPARE(f.size(), qsizetype(5));
        const CrankshaftModel &m = defaultCrankshaftModel();
        std::vector<Complex> t(m.stations.size());
        t[size_t(m.stationIndex("cylinder 1"))] = 1.0;
        for (qsizetype i = 0; i < f.size(); ++i) {
            const ForcedSolution d =
                solveDynamicStiffness(m, 2 * std::numbers::pi * f[i].toDouble(), t);
            TORSION_COMPARE_NEAR(mag[i].toDouble(), std::abs(d.stations_rad[0]), 0, 1e-10);
            TORSION_COMPARE_NEAR(ph[i].toDouble(), std::arg(d.stations_rad[0]), 1e-9, 0);
        }
        // The ring is a valid output.
        QCOMPARE(cli({"frf", "default", "--input", "cylinder 3", "--output", "damper ring",
                      "--freqs", "200:200:1"})
                     .exitCode,
                 0);
    }

    void predictJson()
    {
        const Run r = cli({"predict", "default", "--orders", "4.5,6,7.5,9", "--speeds",
                           "1000:3000:100", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        QCOMPARE(o["station"].toString(), QStringLiteral("damper casing"));
        const QJsonArray orders = o["orders"].toArray();
        QCOMPARE(orders.size(), qsizetype(4));
        const CrankshaftModel &m = defaultCrankshaftModel();
        const EngineExcitation ex(m);
        std::vector<Complex> t(m.stations.size());
        for (const QJsonValue &v : orders) {
            const QJsonObject oo = v.toObject();
            const double n = oo["order"].toDouble();
            const QJsonArray speed = oo["speed_rpm"].toArray(), amp = oo["amplitude_rad"].toArray(),
                             ph = oo["phase_rad"].toArray();
            QCOMPARE(speed.size(), qsizetype(21));
            QCOMPARE(amp.size(), speed.size());
            QCOMPARE(ph.size(), speed.size());
            for (qsizetype k = 0; k < speed.size(); k += 5) {
                const double rpm = speed[k].toDouble();
                ex.stationTorques(n, rpm, t);
                const ForcedSolution d =
                    solveDynamicStiffness(m, n * rpm * std::numbers::pi / 30, t);
                TORSION_COMPARE_NEAR(amp[k].toDouble(), std::abs(d.stations_rad[0]), 0, 1e-10);
                TORSION_COMPARE_NEAR(ph[k].toDouble(), std::arg(d.stations_rad[0]), 1e-9, 0);
            }
            // The peak is taken from these very amplitudes (one sweep): never below their
            // maximum, and no more than a parabola's refinement above it.
            double largest = 0.0;
            for (const QJsonValue &a : amp)
                largest = std::max(largest, a.toDouble());
            const double peak = oo["peak"].toObject()["amplitude_rad"].toDouble();
            QVERIFY2(peak >= largest, qPrintable(QStringLiteral("order %1").arg(n)));
            TORSION_COMPARE_NEAR(peak, largest, 0, 0.05);
        }
        const QJsonObject total = o["total"].toObject();
        QCOMPARE(total["speed_rpm"].toArray().size(), qsizetype(21));
        QCOMPARE(total["amplitude_sum_rad"].toArray().size(), qsizetype(21));
        QCOMPARE(total["synthesised_amplitude_rad"].toArray().size(), qsizetype(21));
        QVERIFY(o["damper"].toObject()["heat_load_W_per_m2"].toArray().size() == 21);
        QCOMPARE(o["shafts"].toArray().size(), qsizetype(m.shafts.size()));
    }

    void predictOtherStationAndTable()
    {
        const Run r = cli({"predict", "default", "--orders", "6", "--speeds", "1800:2000:100",
                           "--station", "flywheel"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("station: flywheel"));
    }

    void badInputExitsWithTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown station")
            << QStringList{"frf",      "default",  "--input", "nowhere",
                           "--output", "flywheel", "--freqs", "1:2:1"}
            << "nowhere";
        QTest::newRow("zero frequency")
            << QStringList{"frf",      "default",  "--input", "cylinder 1",
                           "--output", "flywheel", "--freqs", "0:10:5"}
            << "--freqs";
        QTest::newRow("missing model")
            << QStringList{"modes", "/nonexistent/model.json"} << "/nonexistent/model.json";
        QTest::newRow("bad orders")
            << QStringList{"predict", "default", "--orders", "six"} << "--orders";
        QTest::newRow("bad speeds")
            << QStringList{"predict", "default", "--speeds", "3000:1000:10"} << "--speeds";
        QTest::newRow("missing --freqs")
            << QStringList{"frf", "default", "--input", "cylinder 1", "--output", "flywheel"}
            << "--freqs";
    }

    void badInputExitsWithTwo()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    }

    void badModelFileNamesTheField()
    {
        QTemporaryDir dir;
        CrankshaftModel m = defaultCrankshaftModel();
        const QString path = dir.filePath("m.json");
        saveModelFile(m, path);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        text.replace("\"inertia_kg_m2\": 0.025", "\"inertia_kg_m2\": -0.025");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(text);
        f.close();
        const Run r = cli({"modes", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("/stations/0/inertia_kg_m2"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCrankshaftCli)
#include "tst_crankshaftcli.moc"
