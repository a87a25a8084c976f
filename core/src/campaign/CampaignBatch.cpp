#include <torsion/core/campaign/CampaignBatch.h>

#include <torsion/core/BuildInfo.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>
#include <torsion/core/project/SafeSave.h>

#include "CampaignJsonReader.h"
#include "ParallelFor.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>

namespace torsion::core {

namespace {

constexpr const char *kBatchFormat = "torsionbench-batch";
constexpr const char *kUnitFormat = "torsionbench-batch-unit";
constexpr int kVersion = 1;

QString absolutePath(const QString &path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? info.absoluteFilePath() : canonical;
}

/// Adds the bytes of `path` to `hash`, in chunks (run files can be gigabytes).
void hashFile(QCryptographicHash &hash, const QString &path, const char *what)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         std::string("cannot read the ") + what + ": " +
                             f.errorString().toStdString());
    if (!hash.addData(&f))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         std::string("cannot read the ") + what);
}

QString modelPath(const Campaign &campaign, const QString &campaignPath)
{
    const QString model = resolveModelPath(campaignPath, campaign);
    return model == QLatin1String("default") ? QString() : model;
}

QString unitPath(const QString &dir, const std::string &key)
{
    return QDir(dir).filePath(QStringLiteral("units/%1.json").arg(QString::fromStdString(key)));
}

QJsonObject readObject(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot read: " + f.errorString().toStdString());
    return campaign_json::parseObject(f.readAll(), path.toStdString());
}

/// The unit at `path` when it is a readable unit of `key`; nullopt otherwise (missing, torn by
/// an older writer, another format or key).
std::optional<QJsonObject> readUnit(const QString &path, const std::string &key)
{
    if (!QFileInfo::exists(path))
        return std::nullopt;
    try {
        QJsonObject o = readObject(path);
        if (o.value(QLatin1String("format")).toString() != QLatin1String(kUnitFormat) ||
            o.value(QLatin1String("version")).toInt() != kVersion ||
            o.value(QLatin1String("key")).toString().toStdString() != key ||
            !o.value(QLatin1String("result")).isObject())
            return std::nullopt;
        return o;
    } catch (const InputError &) {
        return std::nullopt;
    }
}

/// Writes DIR/batch.json, or checks that the one there names the same campaign.
void claimFolder(const QString &dir, const QString &campaignPath)
{
    if (!QDir().mkpath(QDir(dir).filePath(QStringLiteral("units"))))
        throw InputError(InputLocation{dir.toStdString(), 0, 0, {}},
                         "cannot create the batch folder");
    const QString manifest = QDir(dir).filePath(QStringLiteral("batch.json"));
    const QString campaign = absolutePath(campaignPath);
    if (QFileInfo::exists(manifest)) {
        const QString other = batchCampaignPath(dir);
        if (other != campaign)
            throw InputError(InputLocation{manifest.toStdString(), 0, 0, "/campaign"},
                             "this folder holds the batch of " + other.toStdString() + ", not of " +
                                 campaign.toStdString() + ": give another --out folder");
        return;
    }
    const QJsonObject o{{QStringLiteral("format"), QLatin1String(kBatchFormat)},
                        {QStringLiteral("version"), kVersion},
                        {QStringLiteral("campaign"), campaign}};
    writeFileAtomically(manifest, QJsonDocument(o).toJson(), "batch manifest");
}

} // namespace

std::vector<std::size_t> includedRunIndices(const Campaign &campaign)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < campaign.runs.size(); ++i)
        if (campaign.runs[i].included)
            out.push_back(i);
    return out;
}

std::string batchRunKey(const Campaign &campaign, const QString &campaignPath,
                        const CampaignRun &run)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(QByteArrayLiteral("torsionbench-batch-unit 1\n"));
    hash.addData(QByteArray::fromStdString(buildInfo().application + "\n"));
    // The settings that reach one run's result, as the campaign file writes them: everything
    // but the other runs, the name and the figures (built at the merge).
    Campaign context = campaign;
    context.name.clear();
    context.figures = paperFigures();
    context.runs = {run};
    hash.addData(serializeCampaign(context));
    const QString model = modelPath(campaign, campaignPath);
    if (model.isEmpty())
        hash.addData(modelToJson(defaultCrankshaftModel()));
    else
        hashFile(hash, model, "model file");
    hashFile(hash, resolveRunPath(campaignPath, run), "run file");
    if (const QString profile = resolveProfilePath(campaignPath, run); !profile.isEmpty())
        hashFile(hash, profile, "import profile");
    return hash.result().toHex().toStdString();
}

BatchSummary runBatch(const Campaign &campaign, const QString &campaignPath, const QString &dir,
                      const BatchOptions &options)
{
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    claimFolder(dir, campaignPath);
    const std::vector<std::size_t> included = includedRunIndices(campaign);
    const std::size_t first = std::min(options.firstRun, included.size());
    const std::size_t count = std::min(options.runCount, included.size() - first);
    BatchSummary summary;
    summary.total = count;

    // The keys first (hashing reads every run file once): what is already done is not analysed.
    std::vector<std::string> keys(count);
    std::vector<std::size_t> todo;
    std::mutex mutex;
    BatchProgress progress{0, count, 0, 0.0, {}};
    const auto report = [&](const CampaignRun &run, bool reused, bool failed) {
        const std::lock_guard lock(mutex);
        ++progress.done;
        (reused ? summary.reused : summary.analysed) += 1;
        progress.reused = summary.reused;
        summary.failed += failed ? 1 : 0;
        progress.elapsed_s = seconds();
        progress.item = run.ring + " " + run.fluid;
        if (options.progress)
            options.progress(progress);
    };
    for (std::size_t i = 0; i < count; ++i) {
        const CampaignRun &run = campaign.runs[included[first + i]];
        keys[i] = batchRunKey(campaign, campaignPath, run);
        if (const auto unit = readUnit(unitPath(dir, keys[i]), keys[i]))
            report(run, true,
                   !unit->value(QLatin1String("result"))
                        .toObject()
                        .value(QLatin1String("ok"))
                        .toBool());
        else
            todo.push_back(i);
    }
    if (todo.empty()) {
        summary.elapsed_s = seconds();
        return summary;
    }

    const CampaignRunAnalyser analyser(campaign, campaignPath);
    CampaignAnalysisControl control;
    control.stop = options.stop;
    detail::parallelFor(
        todo.size(), options.jobs,
        [&](std::size_t t) {
            const std::size_t i = todo[t];
            const std::size_t runIndex = included[first + i];
            const CampaignRun &run = campaign.runs[runIndex];
            const auto unitStart = std::chrono::steady_clock::now();
            CampaignRunResult result;
            try {
                result = analyser.analyse(run, control);
            } catch (const AnalysisCancelled &) {
                return;
            }
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - unitStart).count();
            const QJsonObject unit{{QStringLiteral("format"), QLatin1String(kUnitFormat)},
                                   {QStringLiteral("version"), kVersion},
                                   {QStringLiteral("key"), QString::fromStdString(keys[i])},
                                   {QStringLiteral("run_index"), static_cast<qint64>(runIndex)},
                                   {QStringLiteral("ring"), QString::fromStdString(run.ring)},
                                   {QStringLiteral("fluid"), QString::fromStdString(run.fluid)},
                                   {QStringLiteral("elapsed_s"), elapsed},
                                   {QStringLiteral("result"), campaignRunResultToJson(result)}};
            writeFileAtomically(unitPath(dir, keys[i]), QJsonDocument(unit).toJson(), "batch unit");
            report(run, false, !result.ok);
        },
        options.stop);
    summary.cancelled = summary.analysed + summary.reused < summary.total;
    summary.elapsed_s = seconds();
    return summary;
}

QString batchCampaignPath(const QString &dir)
{
    const QString manifest = QDir(dir).filePath(QStringLiteral("batch.json"));
    if (!QFileInfo::exists(manifest))
        throw InputError(InputLocation{manifest.toStdString(), 0, 0, {}},
                         "not a batch folder (no batch.json): run torsionbench-cli batch "
                         "CAMPAIGN --out " +
                             dir.toStdString() + " first");
    const std::string file = manifest.toStdString();
    const campaign_json::Reader r(readObject(manifest), "", file);
    if (r.string("format") != kBatchFormat)
        r.fail("/format", std::string("expected \"") + kBatchFormat + "\"");
    if (r.integer("version", 1) != kVersion)
        r.fail("/version", "expected version 1");
    return QString::fromStdString(r.string("campaign"));
}

CampaignResult mergeBatch(const QString &dir)
{
    const QString campaignPath = batchCampaignPath(dir);
    const Campaign campaign = loadCampaign(campaignPath);
    // Keys (every run file hashed) and units read on every core: most of a merge's time.
    const std::vector<std::size_t> included = includedRunIndices(campaign);
    std::vector<std::optional<CampaignRunResult>> read(included.size());
    std::vector<double> seconds(included.size(), 0.0);
    detail::parallelFor(included.size(), 0, [&](std::size_t i) {
        const CampaignRun &run = campaign.runs[included[i]];
        const std::string key = batchRunKey(campaign, campaignPath, run);
        const QString path = unitPath(dir, key);
        if (const std::optional<QJsonObject> unit = readUnit(path, key)) {
            seconds[i] = unit->value(QLatin1String("elapsed_s")).toDouble();
            read[i] = campaignRunResultFromJson(unit->value(QLatin1String("result")).toObject(),
                                                run, "/result", path.toStdString());
        }
    });
    std::vector<CampaignRunResult> runs;
    std::vector<std::string> missing;
    double elapsed = 0.0;
    for (std::size_t i = 0; i < included.size(); ++i) {
        const CampaignRun &run = campaign.runs[included[i]];
        if (!read[i]) {
            missing.push_back(run.ring + " " + run.fluid + " (" + run.path + ")");
            continue;
        }
        elapsed += seconds[i];
        runs.push_back(std::move(*read[i]));
    }
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size() && i < 10; ++i)
            list += (i ? ", " : "") + missing[i];
        if (missing.size() > 10)
            list += ", ... (" + std::to_string(missing.size() - 10) + " more)";
        throw InputError(
            InputLocation{dir.toStdString(), 0, 0, {}},
            std::to_string(missing.size()) + " of " + std::to_string(missing.size() + runs.size()) +
                " runs have no up-to-date result: " + list + "; run torsionbench-cli batch " +
                campaignPath.toStdString() + " --out " + dir.toStdString() + " to make them");
    }
    CampaignResult result = assembleCampaignResult(campaign, std::move(runs));
    result.elapsed_s = elapsed;
    return result;
}

} // namespace torsion::core
