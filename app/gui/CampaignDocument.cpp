#include "CampaignDocument.h"

#include <torsion/core/campaign/FluidFit.h>

#include "RunFileTypes.h"

#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunFile.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>

#include <algorithm>
#include <optional>

namespace torsion::app {

CampaignDocument::CampaignDocument(QObject *parent) : QObject(parent)
{
    // Reads finish on worker threads; the entry is completed on the GUI thread (the pointer is
    // checked there, the cache may outlive the document in a background task).
    m_cache->setReadCallback([self = QPointer<CampaignDocument>(this)](const std::string &key) {
        QMetaObject::invokeMethod(
            QCoreApplication::instance(),
            [self, key] {
                if (self)
                    self->onRunRead(key);
            },
            Qt::QueuedConnection);
    });
}

CampaignDocument::~CampaignDocument()
{
    m_cache->setReadCallback({});
}

namespace {

/// Key of the edited model inside an autosave snapshot (not part of the campaign format).
const QString kAutosaveModelKey = QStringLiteral("autosave_model");

QString modelPathOf(const core::Campaign &campaign, const QString &campaignPath)
{
    const QString model = QString::fromStdString(campaign.model);
    if (model.isEmpty() || model == QLatin1String("default"))
        return {};
    return QFileInfo(campaignPath).dir().absoluteFilePath(model);
}

core::CrankshaftModel modelOf(const core::Campaign &campaign, const QString &campaignPath)
{
    const QString model = modelPathOf(campaign, campaignPath);
    return model.isEmpty() ? core::defaultCrankshaftModel() : core::loadModel(model);
}

} // namespace

void CampaignDocument::guard(const QStringList &files) const
{
    if (m_loadGuard && !files.isEmpty() && !m_loadGuard(files))
        throw LoadCancelled("loading " + files.join(QStringLiteral(", ")).toStdString() +
                            " was cancelled");
}

void CampaignDocument::openCampaign(const QString &path)
{
    adopt(path, core::loadCampaign(path));
}

void CampaignDocument::openCampaign(const QString &path, const QByteArray &contents)
{
    core::Campaign campaign = core::parseCampaign(contents, path, true);
    // An autosave of an edited model carries it (autosaveSnapshot()); parseCampaign ignores
    // the extra key.
    std::optional<core::CrankshaftModel> model;
    const QJsonValue edited = QJsonDocument::fromJson(contents).object().value(kAutosaveModelKey);
    if (edited.isObject())
        model = core::parseModelJson(QJsonDocument(edited.toObject()).toJson(), path);
    adopt(path, std::move(campaign), std::move(model));
}

void CampaignDocument::adopt(const QString &path, core::Campaign campaign,
                             std::optional<core::CrankshaftModel> editedModel)
{
    QStringList referenced;
    if (const QString model = modelPathOf(campaign, path); !model.isEmpty())
        referenced.push_back(model);
    for (const core::CampaignRun &run : campaign.runs)
        referenced.push_back(core::resolveRunPath(path, run));
    guard(referenced);
    core::CrankshaftModel model = modelOf(campaign, path);
    m_campaign = std::move(campaign);
    m_savedModel = core::modelToJson(model); // the file's model, whatever the window shows
    m_model = editedModel ? std::move(*editedModel) : std::move(model);
    m_path = QFileInfo(path).absoluteFilePath();
    m_result.reset();
    m_cache->clear();
    m_describeKey.clear();
    m_undo.clear();
    emit campaignOpened();
    emit modelChanged();
    emit resultChanged();
}

namespace {

/// A run entry for `path` (absolute or relative, as given) with the run's metadata.
core::CampaignRun entryOf(const std::string &path, const core::RunMetadata &metadata)
{
    core::CampaignRun r;
    r.path = path;
    r.ring = metadata.ring().value_or(std::string());
    r.fluid = metadata.fluid().value_or(std::string());
    if (const core::RingSpec *spec = core::DamperCatalogue::builtIn().findRing(r.ring))
        r.series = spec->series;
    return r;
}

} // namespace

void CampaignDocument::openRun(const QString &path)
{
    const QFileInfo file(path);
    if (!file.isFile())
        throw core::InputError({path.toStdString(), 0, 0, {}},
                               "no such run file (expected a readable file)");
    core::CampaignRun r;
    r.path = file.absoluteFilePath().toStdString();
    adoptSingleRun(path, r);
    m_describeKey = RunCache::keyOf(sourceOf(r));
}

void CampaignDocument::onRunRead(const std::string &key)
{
    if (key != m_describeKey || runCount() != 1)
        return;
    // Read whole, or only its metadata when the views streamed it from its file.
    std::shared_ptr<const core::RunMetadata> metadata;
    try {
        metadata = m_cache->metadata(runSource(0));
    } catch (const std::exception &) {
        return; // an unreadable profile file: nothing was read with it
    }
    if (!metadata)
        return;
    m_describeKey.clear();
    const core::CampaignRun described = entryOf(m_campaign.runs.front().path, *metadata);
    core::CampaignRun &entry = m_campaign.runs.front();
    entry.ring = described.ring;
    entry.fluid = described.fluid;
    entry.series = described.series;
    emit runChanged(0);
}

void CampaignDocument::openImportedRun(const QString &path, const core::ImportProfile &profile,
                                       std::shared_ptr<const core::Run> run)
{
    core::CampaignRun r = entryOf(QFileInfo(path).absoluteFilePath().toStdString(), run->metadata);
    r.profile = profile;
    adoptSingleRun(path, r);
    keepLoadedRun(r, std::move(run));
}

void CampaignDocument::adoptSingleRun(const QString &path, core::CampaignRun entry)
{
    core::Campaign c;
    c.name = QFileInfo(path).fileName().toStdString();
    c.runs.push_back(std::move(entry));
    m_campaign = std::move(c);
    m_model = core::defaultCrankshaftModel();
    m_savedModel = core::modelToJson(m_model);
    m_path = QFileInfo(path).absoluteFilePath();
    m_result.reset();
    m_cache->clear();
    m_describeKey.clear();
    m_undo.clear();
    emit campaignOpened();
    emit modelChanged();
    emit resultChanged();
}

namespace {

/// `absolute` as seen from `dir`: relative when it lies below it, else absolute.
std::string pathFrom(const QDir &dir, const QString &absolute)
{
    const QString relative = dir.relativeFilePath(absolute);
    return (relative.startsWith(QLatin1String("..")) ? absolute : relative).toStdString();
}

} // namespace

core::CampaignRun CampaignDocument::importedRunEntry(const QString &path,
                                                     const core::ImportProfile &profile,
                                                     const core::Run &run) const
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    core::CampaignRun r =
        entryOf(m_path.isEmpty() ? absolute.toStdString()
                                 : pathFrom(QFileInfo(m_path).absoluteDir(), absolute),
                run.metadata);
    r.profile = profile;
    r.profile->sourceFile.clear(); // inline in the campaign now
    return r;
}

void CampaignDocument::insertRun(int row, const core::CampaignRun &run)
{
    row = std::clamp(row, 0, runCount());
    m_campaign.runs.insert(m_campaign.runs.begin() + row, run);
    emit runsChanged();
}

void CampaignDocument::removeRun(int row)
{
    if (row < 0 || row >= runCount())
        return;
    m_campaign.runs.erase(m_campaign.runs.begin() + row);
    emit runsChanged();
}

RunSource CampaignDocument::sourceOf(const core::CampaignRun &entry) const
{
    return RunCache::sourceOf(m_path, entry);
}

RunSource CampaignDocument::runSource(int row) const
{
    return sourceOf(run(row));
}

void CampaignDocument::keepLoadedRun(const core::CampaignRun &entry,
                                     std::shared_ptr<const core::Run> run)
{
    try {
        m_cache->insert(sourceOf(entry), std::move(run));
    } catch (const std::exception &) {
        // The entry's profile file is unreadable: nothing to key the data by; the views report
        // the profile error when they read the run.
    }
}

std::shared_ptr<const core::Run> CampaignDocument::loadedRun(int row) const
{
    if (row < 0 || row >= runCount())
        return nullptr;
    try {
        return m_cache->find(runSource(row));
    } catch (const std::exception &) {
        return nullptr; // an unreadable profile file: nothing was read with it
    }
}

std::optional<core::ImportProfile> CampaignDocument::runProfile(int row) const
{
    return runSource(row).profile;
}

void CampaignDocument::save(const QString &path)
{
    const QString target = QFileInfo(path).absoluteFilePath();
    core::Campaign saved = m_campaign;
    const QDir newDir = QFileInfo(target).absoluteDir();
    const bool moved = !m_path.isEmpty() && newDir != QFileInfo(m_path).absoluteDir();
    if (moved) {
        for (core::CampaignRun &run : saved.runs) {
            if (!QDir::isAbsolutePath(QString::fromStdString(run.path)))
                run.path = pathFrom(newDir, core::resolveRunPath(m_path, run));
            const QString profile = QString::fromStdString(run.profilePath);
            if (!profile.isEmpty() && !QDir::isAbsolutePath(profile))
                run.profilePath = pathFrom(newDir, core::resolveProfilePath(m_path, run));
        }
    }
    const QString oldModel = modelPathOf(m_campaign, m_path);
    if (isModelEdited()) {
        // The edited shaft line is part of the work: it goes to the campaign's own model file
        // (the one it refers to when saved in place, else "<campaign>.model.json" beside it),
        // written before the campaign that names it.
        const QString modelFile = !oldModel.isEmpty() && !moved
                                      ? oldModel
                                      : newDir.filePath(QFileInfo(target).completeBaseName() +
                                                        QStringLiteral(".model.json"));
        core::saveModelFile(m_model, modelFile);
        saved.model = pathFrom(newDir, modelFile);
    } else if (!oldModel.isEmpty() && moved) {
        saved.model = pathFrom(newDir, oldModel);
    }
    core::saveCampaign(saved, target);
    m_campaign = std::move(saved);
    m_path = target;
    m_savedModel = core::modelToJson(m_model);
    m_undo.setClean();
}

bool CampaignDocument::isModelEdited() const
{
    return core::modelToJson(m_model) != m_savedModel;
}

QByteArray CampaignDocument::serialized() const
{
    return core::serializeCampaign(m_campaign);
}

QByteArray CampaignDocument::autosaveSnapshot() const
{
    if (!isModelEdited())
        return serialized();
    QJsonObject root = QJsonDocument::fromJson(serialized()).object();
    root.insert(kAutosaveModelKey, QJsonDocument::fromJson(core::modelToJson(m_model)).object());
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool CampaignDocument::isCampaignFile() const
{
    return isCampaignFileName(m_path);
}

void CampaignDocument::setReadOnly(bool readOnly)
{
    if (readOnly == m_readOnly)
        return;
    m_readOnly = readOnly;
    emit readOnlyChanged(readOnly);
}

bool CampaignDocument::push(std::unique_ptr<QUndoCommand> command)
{
    if (m_readOnly)
        return false;
    m_undo.push(command.release()); // the stack owns its commands
    return true;
}

const core::CampaignRun &CampaignDocument::run(int row) const
{
    return m_campaign.runs.at(static_cast<size_t>(row));
}

QString CampaignDocument::runPath(int row) const
{
    return core::resolveRunPath(m_path, run(row));
}

QString CampaignDocument::runTitle(int row) const
{
    const core::CampaignRun &r = run(row);
    if (r.ring.empty())
        return QFileInfo(QString::fromStdString(r.path)).completeBaseName();
    return QStringLiteral("%1 / %2").arg(QString::fromStdString(r.ring),
                                         QString::fromStdString(r.fluid));
}

double CampaignDocument::runViscosity_m2_s(int row) const
{
    const core::CampaignRun &r = run(row);
    if (r.kinematicViscosity_m2_s)
        return *r.kinematicViscosity_m2_s;
    if (const core::FluidSpec *f = core::DamperCatalogue::builtIn().findFluid(r.fluid))
        return f->kinematicViscosity_m2_s;
    return 0.0;
}

QVariant CampaignDocument::runField(int row, RunField field) const
{
    const core::CampaignRun &r = run(row);
    switch (field) {
    case RunField::Included:
        return r.included;
    case RunField::Notes:
        return QString::fromStdString(r.notes);
    case RunField::ViscosityOverride:
        return r.kinematicViscosity_m2_s ? QVariant(*r.kinematicViscosity_m2_s) : QVariant();
    case RunField::InertiaOverride:
        return r.ringInertia_kg_m2 ? QVariant(*r.ringInertia_kg_m2) : QVariant();
    }
    return {};
}

void CampaignDocument::setRunField(int row, RunField field, const QVariant &value)
{
    core::CampaignRun &r = m_campaign.runs.at(static_cast<size_t>(row));
    const auto optionalNumber = [&value]() -> std::optional<double> {
        if (!value.isValid() || value.isNull())
            return std::nullopt;
        return value.toDouble();
    };
    switch (field) {
    case RunField::Included:
        r.included = value.toBool();
        break;
    case RunField::Notes:
        r.notes = value.toString().toStdString();
        break;
    case RunField::ViscosityOverride:
        r.kinematicViscosity_m2_s = optionalNumber();
        break;
    case RunField::InertiaOverride:
        r.ringInertia_kg_m2 = optionalNumber();
        break;
    }
    if (field == RunField::ViscosityOverride || field == RunField::InertiaOverride)
        m_cache->dropResults(); // the views' own analyses used the old overrides
    emit runChanged(row);
}

void CampaignDocument::setAnalysisSettings(const core::CampaignAnalysisSettings &settings)
{
    const core::CampaignAnalysisSettings &old = m_campaign.analysis;
    if (settings.orders != old.orders || settings.blockRevolutions != old.blockRevolutions ||
        settings.overlap != old.overlap || settings.window != old.window)
        m_cache->dropResults(); // the views' own analyses used the old settings
    m_campaign.analysis = settings;
}

void CampaignDocument::setModel(const core::CrankshaftModel &model)
{
    m_model = model;
    emit modelChanged();
}

void CampaignDocument::setModelValue(core::ModelQuantity quantity, int index, double value)
{
    core::setModelValue(m_model, quantity, index, value);
    emit modelChanged();
}

void CampaignDocument::restoreDamper(std::optional<core::DamperModel> damper)
{
    m_model.damper = std::move(damper);
    emit modelChanged();
}

const core::FigureSpec *CampaignDocument::figureSpec(const std::string &id) const
{
    for (const core::FigureSpec &f : m_campaign.figures)
        if (f.id == id)
            return &f;
    return nullptr;
}

void CampaignDocument::setFigureSpec(const core::FigureSpec &spec)
{
    for (core::FigureSpec &f : m_campaign.figures)
        if (f.id == spec.id)
            f = spec;
    rebuildFigures();
}

void CampaignDocument::insertFigure(const core::FigureSpec &spec)
{
    m_campaign.figures.push_back(spec);
    rebuildFigures();
}

void CampaignDocument::removeFigure(const std::string &id)
{
    std::erase_if(m_campaign.figures, [&id](const core::FigureSpec &f) { return f.id == id; });
    rebuildFigures();
}

void CampaignDocument::setFluidLaws(std::vector<core::CampaignFluidLaw> laws)
{
    m_campaign.fluidLaws = std::move(laws);
    emit fluidLawsChanged();
}

void CampaignDocument::rebuildFigures()
{
    if (!m_result)
        return;
    auto rebuilt = std::make_shared<core::CampaignResult>(*m_result);
    rebuilt->figures = core::buildFigures(rebuilt->runs, m_campaign.figures);
    if (rebuilt->fluidFit) // the fitted laws' lines over the k, c figures
        core::addFluidLawCurves(rebuilt->figures, m_campaign, rebuilt->runs, *rebuilt->fluidFit);
    setResult(std::move(rebuilt));
}

void CampaignDocument::setResult(std::shared_ptr<const core::CampaignResult> result)
{
    m_result = std::move(result);
    emit resultChanged();
}

std::shared_ptr<const core::RunResult> CampaignDocument::analysedRun(int row) const
{
    if (const core::CampaignRunResult *r = runResult(row); r && r->detail)
        return r->detail;
    if (row < 0 || row >= runCount())
        return nullptr;
    try {
        return m_cache->result(runSource(row));
    } catch (const std::exception &) {
        return nullptr; // an unreadable profile file: the views report it when they read
    }
}

const core::CampaignRunResult *CampaignDocument::runResult(int row) const
{
    if (!m_result || row < 0 || row >= runCount())
        return nullptr;
    const core::CampaignRun &r = run(row);
    for (const core::CampaignRunResult &res : m_result->runs)
        if (res.run.path == r.path && res.ok)
            return &res;
    return nullptr;
}

} // namespace torsion::app
