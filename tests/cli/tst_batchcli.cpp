// torsionbench-cli batch / merge, run as a user would: the merged units are campaign --json byte
// for byte (timing aside), a batch resumes without redoing a unit whose inputs did not change and
// redoes exactly those whose inputs did, array-task slices make the whole, and the generated
// Slurm scripts, run by hand as Slurm would run them, give the same result.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Result
{
    int exitCode = -1;
    QByteArray out, err;
};

Result run(const QString &program, const QStringList &args,
           const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

Result cli(const QStringList &args)
{
    return run(QStringLiteral(TORSION_CLI_PATH), args);
}

QByteArray withoutTiming(QByteArray json)
{
    static const QRegularExpression elapsed(QStringLiteral("\"elapsed_s\": [-0-9.e+]+"));
    return QString::fromUtf8(json).replace(elapsed, QStringLiteral("\"elapsed_s\": 0")).toUtf8();
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

/// Unit file name -> bytes.
QMap<QString, QByteArray> units(const QString &dir)
{
    QMap<QString, QByteArray> m;
    QDirIterator it(QDir(dir).filePath(QStringLiteral("units")), {QStringLiteral("*.json")},
                    QDir::Files);
    while (it.hasNext()) {
        const QString f = it.next();
        m.insert(QFileInfo(f).fileName(), readAll(f));
    }
    return m;
}

/// "[batch] 6 runs: 2 analysed, 4 reused, ..." -> {2, 4}.
QPair<int, int> counts(const QByteArray &stderrText)
{
    static const QRegularExpression summary(
        QStringLiteral("\\[batch\\] \\d+ runs: (\\d+) analysed, (\\d+) reused"));
    const QRegularExpressionMatch m = summary.match(QString::fromUtf8(stderrText));
    return m.hasMatch() ? qMakePair(m.captured(1).toInt(), m.captured(2).toInt())
                        : qMakePair(-1, -1);
}

} // namespace

class TestBatchCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;
    QByteArray m_reference; ///< campaign --json of m_campaign

    /// A fresh copy of the campaign file (same run files) for tests that edit it.
    QString copyCampaign(const QString &name)
    {
        const QString path = QFileInfo(m_campaign).dir().filePath(name);
        QFile::remove(path);
        return QFile::copy(m_campaign, path) ? path : QString();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const Result demo = cli({"demo", "--out", m_dir.filePath("c"), "--duration", "3", "--rings",
                                 "No.02-S,No.03-L,No.01-L", "--fluids", "No.01,No.02"});
        QVERIFY2(demo.exitCode == 0, demo.err.constData());
        m_campaign = m_dir.filePath("c/demo-campaign.json");
        const Result ref = cli({"campaign", m_campaign, "--json"});
        QVERIFY2(ref.exitCode == 0, ref.err.constData());
        m_reference = ref.out;
        QCOMPARE(QJsonDocument::fromJson(m_reference).object()["runs"].toArray().size(), 6);
    }

    void mergedUnitsAreTheCampaignResult()
    {
        const QString out = m_dir.filePath("whole");
        const Result batch = cli({"batch", m_campaign, "--jobs", "2", "--out", out});
        QVERIFY2(batch.exitCode == 0, batch.err.constData());
        QCOMPARE(counts(batch.err), qMakePair(6, 0));
        QCOMPARE(units(out).size(), 6);
        const Result merge = cli({"merge", out});
        QVERIFY2(merge.exitCode == 0, merge.err.constData());
        QCOMPARE(withoutTiming(merge.out), withoutTiming(m_reference));
        // --out writes the same bytes.
        const QString file = m_dir.filePath("whole-result.json");
        QCOMPARE(cli({"merge", out, "--out", file}).exitCode, 0);
        QCOMPARE(readAll(file), merge.out);
    }

    void resumeRedoesOnlyWhatIsMissing()
    {
        const QString out = m_dir.filePath("resume");
        QCOMPARE(cli({"batch", m_campaign, "--out", out, "--quiet"}).exitCode, 0);
        const QMap<QString, QByteArray> before = units(out);
        QCOMPARE(before.size(), 6);
        // One unit gone (killed before its write), one torn (a foreign writer): both redone.
        const QString gone = before.firstKey(), torn = before.lastKey();
        QVERIFY(QFile::remove(QDir(out).filePath("units/" + gone)));
        QVERIFY(writeAll(QDir(out).filePath("units/" + torn), before.value(torn).left(100)));
        const Result again = cli({"batch", m_campaign, "--out", out});
        QVERIFY2(again.exitCode == 0, again.err.constData());
        QCOMPARE(counts(again.err), qMakePair(2, 4));
        const QMap<QString, QByteArray> after = units(out);
        QCOMPARE(after.keys(), before.keys());
        for (const QString &k : before.keys())
            if (k != gone && k != torn)
                QCOMPARE(after.value(k), before.value(k)); // not rewritten
        QCOMPARE(withoutTiming(cli({"merge", out}).out), withoutTiming(m_reference));
        // Nothing left to do.
        QCOMPARE(counts(cli({"batch", m_campaign, "--out", out}).err), qMakePair(0, 6));
    }

    void keysFollowTheInputs()
    {
        const QString campaign = copyCampaign("edited.json");
        QVERIFY(!campaign.isEmpty());
        const QString out = m_dir.filePath("edited");
        QCOMPARE(cli({"batch", campaign, "--out", out, "--quiet"}).exitCode, 0);
        // A ring-inertia override on one run changes that run's key only.
        QJsonObject root = QJsonDocument::fromJson(readAll(campaign)).object();
        QJsonArray runs = root["runs"].toArray();
        QJsonObject second = runs[1].toObject();
        second["overrides"] = QJsonObject{{"ring_inertia_kg_m2", 0.0333}};
        runs[1] = second;
        root["runs"] = runs;
        QVERIFY(writeAll(campaign, QJsonDocument(root).toJson()));
        QCOMPARE(counts(cli({"batch", campaign, "--out", out}).err), qMakePair(1, 5));
        const QJsonObject merged = QJsonDocument::fromJson(cli({"merge", out}).out).object();
        QCOMPARE(merged["runs"].toArray()[1].toObject()["ring_inertia_kg_m2"].toDouble(), 0.0333);
        // Other analysis settings change every key.
        QJsonObject analysis = root["analysis"].toObject();
        analysis["orders"] = QJsonArray{4.5, 6.0};
        root["analysis"] = analysis;
        QVERIFY(writeAll(campaign, QJsonDocument(root).toJson()));
        QCOMPARE(counts(cli({"batch", campaign, "--out", out}).err), qMakePair(6, 0));
        const Result direct = cli({"campaign", campaign, "--json"});
        QCOMPARE(withoutTiming(cli({"merge", out}).out), withoutTiming(direct.out));
    }

    void slicesMakeTheWholeAndMergeNamesWhatIsMissing()
    {
        const QString out = m_dir.filePath("slices");
        QCOMPARE(cli({"batch", m_campaign, "--out", out, "--task", "0", "--runs-per-task", "4"})
                     .exitCode,
                 0);
        QCOMPARE(units(out).size(), 4);
        const Result partial = cli({"merge", out});
        QCOMPARE(partial.exitCode, 2);
        QVERIFY2(partial.err.contains("2 of 6 runs have no up-to-date result"),
                 partial.err.constData());
        QVERIFY(partial.err.contains("No.01-L No.01"));
        QVERIFY(partial.err.contains("torsionbench-cli batch"));
        QVERIFY(partial.out.isEmpty());
        const Result second =
            cli({"batch", m_campaign, "--out", out, "--task", "1", "--runs-per-task", "4"});
        QCOMPARE(counts(second.err), qMakePair(2, 0));
        const Result beyond =
            cli({"batch", m_campaign, "--out", out, "--task", "7", "--runs-per-task", "4"});
        QCOMPARE(beyond.exitCode, 0);
        QCOMPARE(counts(beyond.err), qMakePair(0, 0));
        QCOMPARE(withoutTiming(cli({"merge", out}).out), withoutTiming(m_reference));
    }

    void aFolderBelongsToOneCampaign()
    {
        const QString other = copyCampaign("other.json");
        const QString out = m_dir.filePath("owned");
        QCOMPARE(cli({"batch", m_campaign, "--out", out, "--task", "0", "--runs-per-task", "1"})
                     .exitCode,
                 0);
        const Result refused = cli({"batch", other, "--out", out});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.err.contains("holds the batch of"), refused.err.constData());
        const Result notBatch = cli({"merge", m_dir.filePath("c")});
        QCOMPARE(notBatch.exitCode, 2);
        QVERIFY(notBatch.err.contains("not a batch folder"));
        // A unit whose result is damaged but whose key matches: the merge names file and field.
        QCOMPARE(cli({"batch", m_campaign, "--out", out, "--quiet"}).exitCode, 0);
        const QString unit = QDir(out).filePath("units/" + units(out).firstKey());
        QJsonObject u = QJsonDocument::fromJson(readAll(unit)).object();
        QJsonObject result = u["result"].toObject();
        QJsonArray orders = result["orders"].toArray();
        QJsonObject point = orders[0].toObject();
        point["order"] = -1.0;
        orders[0] = point;
        result["orders"] = orders;
        u["result"] = result;
        QVERIFY(writeAll(unit, QJsonDocument(u).toJson()));
        const Result damaged = cli({"merge", out});
        QCOMPARE(damaged.exitCode, 2);
        QVERIFY2(damaged.err.contains("/result/orders/0/order"), damaged.err.constData());
        QVERIFY(damaged.err.contains(QFileInfo(unit).fileName().toUtf8()));
        QCOMPARE(cli({"batch", m_campaign, "--submit"}).exitCode, 2);
        QCOMPARE(cli({"batch", m_campaign, "--runs-per-task", "3"}).exitCode, 2);
        QCOMPARE(cli({"batch", m_campaign, "--task", "-1", "--runs-per-task", "3"}).exitCode, 2);
    }

    // The scripts Slurm would run: the array script once per task index with the variables
    // Slurm sets, then the merge script. (.ci/run runs them on a real single-node cluster.)
    void slurmScriptsRunAsSlurmRunsThem()
    {
        const QString out = m_dir.filePath("slurm");
        const Result written = cli({"batch", m_campaign, "--slurm", "--out", out, "--runs-per-task",
                                    "4", "--array-throttle", "3"});
        QVERIFY2(written.exitCode == 0, written.err.constData());
        QVERIFY(written.out.contains("6 runs in 2 task(s), at most 3 at once"));
        const QString dir = QDir(out).filePath("slurm");
        const QByteArray array = readAll(QDir(dir).filePath("array.sbatch"));
        QVERIFY(array.contains("#SBATCH --array=0-1%3\n"));
        QVERIFY(array.contains("#SBATCH --requeue\n"));
        QVERIFY(array.contains("#SBATCH --open-mode=append\n"));
        QVERIFY(array.contains("--task \"$SLURM_ARRAY_TASK_ID\" --runs-per-task 4"));
        QVERIFY(array.contains("scontrol requeue"));
        const QByteArray submit = readAll(QDir(dir).filePath("submit.sh"));
        QVERIFY(submit.contains("sbatch --parsable array.sbatch"));
        QVERIFY(submit.contains("--dependency=afterok:\"$array\""));
        for (const char *task : {"0", "1"}) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("SLURM_ARRAY_TASK_ID", task);
            env.insert("SLURM_CPUS_PER_TASK", "1");
            const Result t = run("bash", {QDir(dir).filePath("array.sbatch")}, env);
            QVERIFY2(t.exitCode == 0, t.err.constData());
        }
        const Result merge = run("bash", {QDir(dir).filePath("merge.sbatch")});
        QVERIFY2(merge.exitCode == 0, merge.err.constData());
        QCOMPARE(withoutTiming(readAll(QDir(out).filePath("campaign-result.json"))),
                 withoutTiming(m_reference));
    }

    // What the array script does after a failed batch command, for each SLURM_RESTART_COUNT
    // (empty: unset, as in a first attempt). The task's CLI is a --cli stand-in that exits with
    // `cliExit`; scontrol is a stand-in on PATH that records its arguments. (.ci/run makes a task
    // fail on a real cluster: scripts/ci-slurm.)
    void failedTaskRequeuesItselfAtMostMaxRequeueTimes_data()
    {
        QTest::addColumn<QString>("restartCount");
        QTest::addColumn<int>("cliExit");
        QTest::addColumn<QString>("scontrolArgs");
        QTest::addColumn<QString>("message");
        QTest::newRow("succeeded") << "" << 0 << ""
                                   << "";
        QTest::newRow("failed, first attempt")
            << "" << 5 << "requeue 77_1\n"
            << "task failed (exit 5), requeued (restart 1 of at most 2)";
        QTest::newRow("failed, first restart")
            << "1" << 137 << "requeue 77_1\n"
            << "task failed (exit 137), requeued (restart 2 of at most 2)";
        QTest::newRow("failed, last restart")
            << "2" << 5 << ""
            << "task failed (exit 5), not requeued: restarted 2 time(s) already (--max-requeue 2)";
    }

    void failedTaskRequeuesItselfAtMostMaxRequeueTimes()
    {
        QFETCH(QString, restartCount);
        QFETCH(int, cliExit);
        QFETCH(QString, scontrolArgs);
        QFETCH(QString, message);
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const auto script = [&](const QString &name, const QByteArray &text) {
            const QString path = tmp.filePath(name);
            QVERIFY(writeAll(path, text));
            QVERIFY(QFile::setPermissions(path, QFile::permissions(path) | QFileDevice::ExeOwner));
        };
        QDir().mkpath(tmp.filePath("bin"));
        const QString calls = tmp.filePath("scontrol-calls");
        script("bin/scontrol", "#!/bin/sh\necho \"$*\" >>'" + calls.toUtf8() + "'\n");
        script("cli", "#!/bin/sh\necho \"cli $*\" >&2\nexit " + QByteArray::number(cliExit) + "\n");
        const QString out = tmp.filePath("batch");
        const Result written = cli({"batch", m_campaign, "--slurm", "--out", out, "--runs-per-task",
                                    "3", "--max-requeue", "2", "--cli", tmp.filePath("cli")});
        QVERIFY2(written.exitCode == 0, written.err.constData());
        const QString dir = QDir(out).filePath("slurm");
        QVERIFY(readAll(QDir(dir).filePath("merge.sbatch"))
                    .contains("\n'" + tmp.filePath("cli").toUtf8() + "' merge "));

        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("PATH", tmp.filePath("bin") + ":" + env.value("PATH"));
        env.insert("SLURM_ARRAY_JOB_ID", "77");
        env.insert("SLURM_ARRAY_TASK_ID", "1");
        env.remove("SLURM_RESTART_COUNT");
        env.remove("SLURM_CPUS_PER_TASK");
        if (!restartCount.isEmpty())
            env.insert("SLURM_RESTART_COUNT", restartCount);
        const Result t = run("bash", {QDir(dir).filePath("array.sbatch")}, env);
        QCOMPARE(t.exitCode, cliExit);
        const int attempt = restartCount.toInt() + 1;
        QVERIFY2(t.err.startsWith(
                     QStringLiteral("task 1 of job 77, attempt %1 on ").arg(attempt).toUtf8()),
                 t.err.constData());
        QVERIFY2(t.err.contains("\ncli batch " + m_campaign.toUtf8() + " --out " + out.toUtf8() +
                                " --task 1 --runs-per-task 3 --jobs 1\n"),
                 t.err.constData());
        QCOMPARE(QString::fromUtf8(readAll(calls)), scontrolArgs);
        if (message.isEmpty())
            QVERIFY2(!t.err.contains("task failed"), t.err.constData());
        else
            QVERIFY2(t.err.contains(message.toUtf8() + "\n"), t.err.constData());
    }

    void cliOptionNamesAnExecutable()
    {
        const QString out = m_dir.filePath("cli-option");
        QCOMPARE(cli({"batch", m_campaign, "--out", out, "--cli", TORSION_CLI_PATH}).exitCode, 2);
        const Result missing = cli(
            {"batch", m_campaign, "--slurm", "--out", out, "--cli", m_dir.filePath("no-such-cli")});
        QCOMPARE(missing.exitCode, 2);
        QVERIFY2(missing.err.contains("is not an executable file"), missing.err.constData());
        QCOMPARE(cli({"batch", m_campaign, "--slurm", "--out", out, "--cli", m_campaign}).exitCode,
                 2);
    }
};

QTEST_MAIN(TestBatchCli)
#include "tst_batchcli.moc"
