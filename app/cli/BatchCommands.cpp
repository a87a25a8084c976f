// batch / merge: a campaign as resumable units of work (core/campaign/CampaignBatch.h), locally
// on N threads or as a Slurm job array with the merge as a dependent job.
#include "CliCommon.h"

#include <torsion/core/campaign/CampaignBatch.h>
#include <torsion/core/Error.h>
#include <torsion/core/project/SafeSave.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QProcess>
#include <QRegularExpression>

#include <chrono>
#include <cstdio>

namespace torsion::cli {

namespace {

/// `text` as one single-quoted shell word.
QString shellWord(const QString &text)
{
    QString quoted = text;
    quoted.replace(QLatin1Char('\''), QLatin1String("'\\''"));
    return QLatin1Char('\'') + quoted + QLatin1Char('\'');
}

QString defaultBatchDir(const QString &campaignPath)
{
    const QFileInfo info(campaignPath);
    return info.absoluteDir().filePath(info.completeBaseName() + QStringLiteral(".batch"));
}

void writeScript(const QString &path, const QString &text)
{
    core::writeFileAtomically(path, text.toUtf8(), "Slurm script");
    QFile::setPermissions(path, QFile::permissions(path) | QFileDevice::ExeOwner |
                                    QFileDevice::ExeUser | QFileDevice::ExeGroup);
}

struct SlurmPlan
{
    QString campaign, dir, cli;
    std::size_t runs = 0, runsPerTask = 1;
    int throttle = 0, cpusPerTask = 1, maxRequeue = 2;
    QString partition, timeLimit, jobName;
};

/// Writes DIR/slurm/{array.sbatch, merge.sbatch, submit.sh}; returns the submit script.
QString writeSlurmScripts(const SlurmPlan &p)
{
    const QDir slurm(QDir(p.dir).filePath(QStringLiteral("slurm")));
    if (!QDir().mkpath(slurm.filePath(QStringLiteral("logs"))))
        throw core::InputError(core::InputLocation{slurm.path().toStdString(), 0, 0, {}},
                               "cannot create the folder of the Slurm scripts");
    const std::size_t tasks = (p.runs + p.runsPerTask - 1) / p.runsPerTask;
    QString options;
    if (!p.partition.isEmpty())
        options += QStringLiteral("#SBATCH --partition=%1\n").arg(p.partition);
    if (!p.timeLimit.isEmpty())
        options += QStringLiteral("#SBATCH --time=%1\n").arg(p.timeLimit);
    const QString logs = slurm.filePath(QStringLiteral("logs"));
    // Concatenated, not chained .arg(): an inserted "%3" (the throttle) would be replaced again.
    const QString throttle =
        p.throttle > 0 ? QStringLiteral("%") + QString::number(p.throttle) : QString();
    QString array =
        QStringLiteral("#!/bin/bash\n"
                       "# torsionbench-cli batch --slurm: one array task per ") +
        QString::number(p.runsPerTask) +
        QStringLiteral(
            " run(s) of the campaign.\n"
            "# Each task writes one unit per run into the batch folder (atomically) and skips\n"
            "# the units already there, so a requeued or resubmitted task redoes only what is\n"
            "# missing. The merge (merge.sbatch) runs when every task has succeeded.\n") +
        QStringLiteral("#SBATCH --job-name=") + p.jobName + QStringLiteral("\n#SBATCH --array=0-") +
        QString::number(tasks == 0 ? 0 : tasks - 1) + throttle +
        QStringLiteral("\n#SBATCH --cpus-per-task=") + QString::number(p.cpusPerTask) +
        QStringLiteral("\n#SBATCH --output=") + logs +
        QStringLiteral("/task-%A_%a.out\n"
                       // A requeued task opens its log again; appending keeps the failed
                       // attempt's lines (Slurm truncates by default, JobFileAppend=0).
                       "#SBATCH --open-mode=append\n"
                       "#SBATCH --requeue\n");
    array += options;
    array += QStringLiteral(
                 "\n"
                 "# The log is appended to (--open-mode above): say which attempt this is.\n"
                 "echo \"task $SLURM_ARRAY_TASK_ID of job $SLURM_ARRAY_JOB_ID, attempt "
                 "$((${SLURM_RESTART_COUNT:-0} + 1)) on $(hostname)\" >&2\n"
                 "%1 batch %2 --out %3 --task \"$SLURM_ARRAY_TASK_ID\" --runs-per-task %4 "
                 "--jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n"
                 "rc=$?\n"
                 "# A task that failed (not a run whose analysis failed: that is a result) is\n"
                 "# requeued up to %5 times. `scontrol requeue` returns once the controller has\n"
                 "# put the task back to pending (it starts again after AuthInfo's cred_expire,\n"
                 "# 120 s by default) and kills this attempt, so the exit below may not run and\n"
                 "# its code is not recorded: the merge's afterok waits for the next attempt. A\n"
                 "# task that fails once more ends failed, and the merge is cancelled\n"
                 "# (--kill-on-invalid-dep=yes in submit.sh).\n"
                 "if [ \"$rc\" -ne 0 ] && [ \"${SLURM_RESTART_COUNT:-0}\" -lt %5 ]; then\n"
                 "    echo \"task failed (exit $rc), requeued (restart "
                 "$((${SLURM_RESTART_COUNT:-0} + 1)) of at most %5)\" >&2\n"
                 "    scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
                 "elif [ \"$rc\" -ne 0 ]; then\n"
                 "    echo \"task failed (exit $rc), not requeued: restarted "
                 "${SLURM_RESTART_COUNT:-0} time(s) already (--max-requeue %5)\" >&2\n"
                 "fi\n"
                 "exit \"$rc\"\n")
                 .arg(shellWord(p.cli), shellWord(p.campaign), shellWord(p.dir),
                      QString::number(p.runsPerTask), QString::number(p.maxRequeue));
    const QString result = QDir(p.dir).filePath(QStringLiteral("campaign-result.json"));
    QString merge = QStringLiteral("#!/bin/bash\n"
                                   "# torsionbench-cli batch --slurm: the campaign result from "
                                   "the units, after the array.\n"
                                   "#SBATCH --job-name=%1-merge\n"
                                   "#SBATCH --output=%2/merge-%j.out\n")
                        .arg(p.jobName, logs);
    merge += options;
    merge += QStringLiteral("\n%1 merge %2 --out %3\n")
                 .arg(shellWord(p.cli), shellWord(p.dir), shellWord(result));
    const QString submit =
        QStringLiteral("#!/bin/sh\n"
                       "# Submits the array and the merge that depends on it; prints both job "
                       "ids.\n"
                       "set -e\n"
                       "cd %1\n"
                       "array=$(sbatch --parsable array.sbatch)\n"
                       "array=${array%%;*}\n"
                       "merge=$(sbatch --parsable --dependency=afterok:\"$array\" "
                       "--kill-on-invalid-dep=yes merge.sbatch)\n"
                       "merge=${merge%%;*}\n"
                       "echo \"array job $array (%2 tasks), merge job $merge: result in %3\"\n")
            .arg(shellWord(slurm.path()), QString::number(tasks), shellWord(result));
    writeScript(slurm.filePath(QStringLiteral("array.sbatch")), array);
    writeScript(slurm.filePath(QStringLiteral("merge.sbatch")), merge);
    const QString submitPath = slurm.filePath(QStringLiteral("submit.sh"));
    writeScript(submitPath, submit);
    return submitPath;
}

int runSlurm(const Arguments &a, const core::Campaign &campaign, const QString &campaignPath,
             const QString &dir)
{
    SlurmPlan p;
    p.campaign = QFileInfo(campaignPath).absoluteFilePath();
    p.dir = QFileInfo(dir).absoluteFilePath();
    p.cli = QCoreApplication::applicationFilePath();
    if (a.has(QStringLiteral("--cli"))) {
        // Another program in place of this binary (a wrapper that loads modules or enters a
        // container; ci-slurm's one that makes a task fail): it takes this CLI's arguments.
        const QFileInfo cli(a.value(QStringLiteral("--cli")));
        if (!cli.isFile() || !cli.isExecutable())
            throw UsageError("--cli: " + cli.filePath().toStdString() +
                             " is not an executable file");
        p.cli = cli.absoluteFilePath();
    }
    p.runs = core::includedRunIndices(campaign).size();
    p.runsPerTask =
        static_cast<std::size_t>(positiveInteger(a, QStringLiteral("--runs-per-task"), 1));
    p.throttle = a.has(QStringLiteral("--array-throttle"))
                     ? positiveInteger(a, QStringLiteral("--array-throttle"), 1)
                     : 0;
    p.cpusPerTask = positiveInteger(a, QStringLiteral("--jobs"), 1);
    p.maxRequeue = a.has(QStringLiteral("--max-requeue"))
                       ? positiveInteger(a, QStringLiteral("--max-requeue"), 2)
                       : 2;
    p.partition = a.value(QStringLiteral("--partition"));
    p.timeLimit = a.value(QStringLiteral("--time"));
    QString name = QString::fromStdString(campaign.name).simplified();
    name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]+")), QStringLiteral("-"));
    p.jobName = QStringLiteral("tb-") + (name.isEmpty() ? QStringLiteral("campaign") : name);
    if (!QDir().mkpath(p.dir))
        throw core::InputError(core::InputLocation{p.dir.toStdString(), 0, 0, {}},
                               "cannot create the batch folder");
    const QString submit = writeSlurmScripts(p);
    const std::size_t tasks = (p.runs + p.runsPerTask - 1) / p.runsPerTask;
    std::printf("Slurm job array for %zu runs in %zu task(s)%s, written to %s\n", p.runs, tasks,
                p.throttle > 0 ? qPrintable(QStringLiteral(", at most %1 at once").arg(p.throttle))
                               : "",
                qPrintable(QFileInfo(submit).absolutePath()));
    if (!a.flag(QStringLiteral("--submit"))) {
        std::printf("submit with: sh %s\n", qPrintable(submit));
        return 0;
    }
    QProcess sh;
    sh.setProcessChannelMode(QProcess::ForwardedChannels);
    sh.start(QStringLiteral("sh"), {submit});
    if (!sh.waitForFinished(-1) || sh.exitStatus() != QProcess::NormalExit || sh.exitCode() != 0)
        throw core::ComputationError("submitting the Slurm jobs failed (sh " +
                                     submit.toStdString() + ")");
    return 0;
}

int runBatchCommand(const QStringList &args)
{
    const Arguments a(
        args,
        {QStringLiteral("--out"), QStringLiteral("--jobs"), QStringLiteral("--task"),
         QStringLiteral("--runs-per-task"), QStringLiteral("--array-throttle"),
         QStringLiteral("--partition"), QStringLiteral("--time"), QStringLiteral("--max-requeue"),
         QStringLiteral("--cli")},
        {QStringLiteral("--slurm"), QStringLiteral("--submit"), QStringLiteral("--quiet")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "CAMPAIGN");
    const QString dir = a.value(QStringLiteral("--out"), defaultBatchDir(path));
    const core::Campaign campaign = core::loadCampaign(path);
    const bool slurm = a.flag(QStringLiteral("--slurm"));
    for (const char *option :
         {"--array-throttle", "--partition", "--time", "--max-requeue", "--cli"})
        if (!slurm && a.has(QLatin1String(option)))
            throw UsageError(std::string(option) + " is an option of --slurm");
    if (!slurm && a.flag(QStringLiteral("--submit")))
        throw UsageError("--submit is an option of --slurm");
    if (slurm && a.has(QStringLiteral("--task")))
        throw UsageError("--task is what each array task of --slurm runs: give one or the other");
    if (slurm)
        return runSlurm(a, campaign, path, dir);

    core::BatchOptions options;
    options.jobs = positiveInteger(a, QStringLiteral("--jobs"), 0);
    if (a.has(QStringLiteral("--task"))) {
        bool ok = false;
        const qlonglong task = a.value(QStringLiteral("--task")).toLongLong(&ok);
        if (!ok || task < 0)
            throw UsageError("--task: expected an integer >= 0");
        const auto perTask =
            static_cast<std::size_t>(positiveInteger(a, QStringLiteral("--runs-per-task"), 1));
        options.firstRun = static_cast<std::size_t>(task) * perTask;
        options.runCount = perTask;
    } else if (a.has(QStringLiteral("--runs-per-task"))) {
        throw UsageError("--runs-per-task needs --task (or --slurm)");
    }
    const bool quiet = a.flag(QStringLiteral("--quiet"));
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    options.progress = [&](const core::BatchProgress &p) {
        const auto now = std::chrono::steady_clock::now();
        if (quiet || (p.done < p.total && now - last < std::chrono::milliseconds(500)))
            return;
        last = now;
        const std::size_t analysed = p.done - p.reused, left = p.total - p.done;
        const QString eta = analysed > 0 && left > 0
                                ? QStringLiteral(", ETA %1 s")
                                      .arg(p.elapsed_s / double(analysed) * double(left), 0, 'f', 0)
                                : QString();
        std::fprintf(stderr, "[batch] %zu/%zu runs (%zu reused), %.1f s%s: %s\n", p.done, p.total,
                     p.reused, p.elapsed_s, qPrintable(eta), p.item.c_str());
    };
    const core::BatchSummary s = core::runBatch(campaign, path, dir, options);
    std::fprintf(stderr,
                 "[batch] %zu runs: %zu analysed, %zu reused, %zu failed, in %.2f s; units in %s\n",
                 s.total, s.analysed, s.reused, s.failed, s.elapsed_s,
                 qPrintable(QDir(dir).filePath(QStringLiteral("units"))));
    return s.cancelled ? 1 : 0;
}

int runMerge(const QStringList &args)
{
    const Arguments a(args, {QStringLiteral("--out")}, {});
    a.expectPositionals(1);
    const QString dir = a.positional(0, "DIR");
    const core::CampaignResult result = core::mergeBatch(dir);
    const QByteArray bytes =
        QJsonDocument(core::campaignResultToJson(result)).toJson(QJsonDocument::Indented);
    if (a.has(QStringLiteral("--out")))
        core::writeFileAtomically(a.value(QStringLiteral("--out")), bytes, "campaign result");
    else
        std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    int failed = 0;
    for (const core::CampaignRunResult &r : result.runs) {
        if (!r.ok) {
            std::fprintf(stderr, "%s %s: %s\n", r.run.ring.c_str(), r.run.fluid.c_str(),
                         r.error.c_str());
            ++failed;
        }
    }
    return failed == 0 ? 0 : 1;
}

} // namespace

TORSION_CLI_COMMAND("batch",
                    "batch CAMPAIGN [--out DIR] [--jobs N] [--task I --runs-per-task M] "
                    "[--quiet] | batch CAMPAIGN --slurm [--out DIR] [--runs-per-task M] "
                    "[--array-throttle N] [--jobs N] [--partition P] [--time T] "
                    "[--max-requeue R] [--cli PATH] [--submit]",
                    &runBatchCommand, NeedsApplication::Yes);
TORSION_CLI_COMMAND("merge", "merge DIR [--out FILE]", &runMerge);

} // namespace torsion::cli
