// torsionbench-cli demo / campaign, run as a user would: same seed -> byte-identical files,
// campaign --json end to end, bad input -> exit code 2.

#include "TestCompare.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

struct Result
{
    int exitCode = -1;
    QByteArray out, err;
};

Result cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(TORSION_CLI_PATH), args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

QStringList demoArgs(const QString &dir, const QString &seed)
{
    return {"demo",    "--out",           dir,        "--seed", seed, "--duration", "6",
            "--rings", "No.02-S,No.05-P", "--fluids", "No.02"};
}

QMap<QString, QByteArray> filesUnder(const QString &dir)
{
    QMap<QString, QByteArray> m;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        QFile file(f);
        if (file.open(QIODevice::ReadOnly))
            m.insert(QDir(dir).relativeFilePath(f), file.readAll());
    }
    return m;
}

} // namespace

class TestCampaignCli : public QObject
{
    Q_OBJECT

private slots:
    void sameSeedSameBytes()
    {
        QTemporaryDir a, b, c;
        const Result ra = cli(demoArgs(a.path(), "1"));
        QVERIFY2(ra.exitCode == 0, ra.err.constData());
        const Result rb = cli(demoArgs(b.path(), "1"));
        QCOMPARE(rb.exitCode, 0);
        const auto fa = filesUnder(a.path()), fb = filesUnder(b.path());
        QCOMPARE(fa.size(), 3);
        QCOMPARE(fa.keys(), fb.keys());
        for (const QString &k : fa.keys())
            QVERIFY2(fa.value(k) == fb.value(k), qPrintable(k));
        QCOMPARE(cli(demoArgs(c.path(), "2")).exitCode, 0);
        QVERIFY(filesUnder(c.path()).value("runs/No.02-S_No.02.csv") !=
                fa.value("runs/No.02-S_No.02.csv"));
    }

    void campaignJsonEndToEnd()
    {
        QTemporaryDir dir;
        const Result demo = cli(demoArgs(dir.path(), "1"));
        QCOMPARE(demo.exitCode, 0);
        const QString campaign = QString::fromUtf8(demo.out).trimmed();
        QVERIFY(QFile::exists(campaign));
        const Result r = cli({"campaign", campaign, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        QVERIFY(j.value("synthetic").toBool());
        const QJsonArray runs = j.value("runs").toArray();
        QCOMPARE(runs.size(), 2);
        for (const QJsonValue &v : runs) {
            const QJsonObject run = v.toObject();
            QCOMPARE(run.value("fluid").toString(), QStringLiteral("No.02"));
            QVERIFY(run.value("orders").toArray().size() > 10);
            QVERIFY(run.value("orders").toArray().at(0).toObject().contains(
                "truth_damping_Nms_per_rad"));
        }
        // The table output names the data as synthetic.
        const Result table = cli({"campaign", campaign});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("SYNTHETIC"));
    }

    // fit-fluid as a user runs it: a demo of two rings with one fluid, the JSON's documented
    // keys, the generator's truth within two standard errors, and the text table.
    void fitFluidEndToEnd()
    {
        QTemporaryDir dir;
        const Result demo = cli(demoArgs(dir.path(), "1"));
        QCOMPARE(demo.exitCode, 0);
        const QString campaign = QString::fromUtf8(demo.out).trimmed();
        const Result r = cli({"fit-fluid", campaign, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j.value("format").toString(), QStringLiteral("torsionbench-fluid-fit"));
        const QJsonArray fluids = j.value("fluids").toArray();
        QCOMPARE(fluids.size(), 1);
        const QJsonObject f = fluids.at(0).toObject();
        QCOMPARE(f.value("fluid").toString(), QStringLiteral("No.02"));
        QVERIFY(f.value("temperature_K").toDouble() > 300.0);
        QVERIFY(f.value("reduced_chi2").isDouble());
        const QJsonObject mode = f.value("modes").toArray().at(0).toObject();
        const QJsonObject truth =
            f.value("truth").toObject().value("modes").toArray().at(0).toObject();
        for (const char *key : {"viscosity_Pa_s", "relaxation_time_s"}) {
            const QString err = QString::fromLatin1(key)
                                    .replace("_Pa_s", "_stderr_Pa_s")
                                    .replace("_time_s", "_time_stderr_s");
            const double pull = (mode.value(key).toDouble() - truth.value(key).toDouble()) /
                                mode.value(err).toDouble();
            QVERIFY2(std::abs(pull) < 2.0,
                     qPrintable(QStringLiteral("%1 pull %2").arg(key).arg(pull)));
        }
        QCOMPARE(f.value("rings").toArray().size(), 2);
        const Result table = cli({"fit-fluid", campaign, "--modes", "1", "--shift", "none"});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("SYNTHETIC"));
        QVERIFY(table.out.contains("plateau modulus G"));
        // --apply: the laws go into the campaign file and drive its predictions.
        QVERIFY(cli({"campaign", campaign, "--json"}).out.contains("\"representative_k_c\""));
        const Result apply = cli({"fit-fluid", campaign, "--apply"});
        QVERIFY2(apply.exitCode == 0, apply.err.constData());
        QFile file(campaign);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("\"fluid_laws\""));
        const Result after = cli({"campaign", campaign, "--json"});
        QCOMPARE(after.exitCode, 0);
        QVERIFY(after.out.contains("\"fluid_law\""));
        QVERIFY(!after.out.contains("\"representative_k_c\""));
    }

    // compare as a user runs it: its blocks are the campaign's points of the order (measured
    // casing and ring amplitudes, computed casing amplitude: the campaign analysis is the second
    // path to them), the residual is measured - computed, and bad choices exit with 2.
    void compareEndToEnd()
    {
        QTemporaryDir dir;
        const Result demo = cli(demoArgs(dir.path(), "1"));
        QCOMPARE(demo.exitCode, 0);
        const QString campaign = QString::fromUtf8(demo.out).trimmed();
        const Result whole = cli({"campaign", campaign, "--json"});
        QCOMPARE(whole.exitCode, 0);
        QJsonArray points;
        for (const QJsonValue &v : QJsonDocument::fromJson(whole.out)["runs"].toArray())
            if (v["ring"].toString() == QLatin1String("No.05-P"))
                for (const QJsonValue &p : v["orders"].toArray())
                    if (p["order"].toDouble() == 4.5)
                        points.append(p);
        QVERIFY(points.size() > 5);

        const Result r =
            cli({"compare", campaign, "--run", "No.05-P/No.02", "--order", "4.5", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j["place"].toString(), QStringLiteral("damper casing"));
        QCOMPARE(j["measured_channel"].toString(), QStringLiteral("casing"));
        QCOMPARE(j["computed_from"].toString(), QStringLiteral("representative_k_c"));
        const QJsonObject blocks = j["blocks"].toObject();
        const QJsonArray speeds = blocks["speed_rpm"].toArray();
        QCOMPARE(speeds.size(), points.size());
        for (const QJsonValue &p : points) {
            // The block of this point (compare sorts the blocks by speed).
            int b = 0;
            while (b < speeds.size() && speeds[b].toDouble() != p["speed_rpm"].toDouble())
                ++b;
            QVERIFY2(b < speeds.size(), "a campaign point's speed is not among the blocks");
            const double measured = blocks["measured_amplitude_rad"][b].toDouble();
            const double computed = blocks["computed_amplitude_rad"][b].toDouble();
            QCOMPARE(measured, p["casing_amplitude_rad"].toDouble());
            QVERIFY(std::abs(computed - p["computed_casing_amplitude_rad"].toDouble()) <=
                    1e-9 * computed);
            QCOMPARE(blocks["residual_rad"][b].toDouble(), measured - computed);
        }
        QVERIFY(j["residual_rms_relative"].toDouble() < 0.1);
        QVERIFY(j["shafts"].toArray().size() > 5);

        const Result ring = cli({"compare", campaign, "--run", "No.05-P/No.02", "--order", "4.5",
                                 "--station", "ring", "--json"});
        QVERIFY2(ring.exitCode == 0, ring.err.constData());
        const QJsonObject rj = QJsonDocument::fromJson(ring.out).object();
        QCOMPARE(rj["measured_channel"].toString(), QStringLiteral("ring"));
        const QJsonArray ringMeasured = rj["blocks"]["measured_amplitude_rad"].toArray();
        QCOMPARE(ringMeasured.size(), points.size());
        QVERIFY(std::any_of(points.begin(), points.end(), [&](const QJsonValue &p) {
            return p["ring_amplitude_rad"].toDouble() == ringMeasured[0].toDouble();
        }));

        const Result table =
            cli({"compare", campaign, "--run", "1", "--order", "4.5", "--station", "flywheel"});
        QVERIFY2(table.exitCode == 0, table.err.constData());
        QVERIFY(table.out.contains("SYNTHETIC"));
        QVERIFY(table.out.contains("not measured here: computed only"));

        const Result badOrder = cli({"compare", campaign, "--run", "1", "--order", "99"});
        QCOMPARE(badOrder.exitCode, 2);
        QVERIFY2(badOrder.err.contains("order 99 was not tracked"), badOrder.err.constData());
        const Result badStation =
            cli({"compare", campaign, "--run", "1", "--order", "4.5", "--station", "nowhere"});
        QCOMPARE(badStation.exitCode, 2);
        QVERIFY2(badStation.err.contains("damper casing"), badStation.err.constData());
        QCOMPARE(cli({"compare", campaign, "--run", "7", "--order", "4.5"}).exitCode, 2);
        QCOMPARE(cli({"compare", campaign, "--order", "4.5"}).exitCode, 2);
    }

    void badInputExitsWithTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("no out") << QStringList{"demo"};
        QTest::newRow("bad seed") << QStringList{"demo", "--out", "/tmp/x", "--seed", "abc"};
        QTest::newRow("unknown ring")
            << QStringList{"demo", "--out", "/tmp/tb-x", "--rings", "No.99"};
        QTest::newRow("missing campaign") << QStringList{"campaign", "/nonexistent.json"};
        QTest::newRow("no campaign") << QStringList{"campaign"};
        QTest::newRow("fit-fluid bad shift")
            << QStringList{"fit-fluid", "/nonexistent.json", "--shift", "vogel"};
        QTest::newRow("fit-fluid four modes")
            << QStringList{"fit-fluid", "/nonexistent.json", "--modes", "4"};
        QTest::newRow("fit-fluid missing campaign")
            << QStringList{"fit-fluid", "/nonexistent.json"};
    }

    void badInputExitsWithTwo()
    {
        QFETCH(QStringList, args);
        const Result r = cli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(!r.err.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCampaignCli)
#include "tst_campaigncli.moc"
