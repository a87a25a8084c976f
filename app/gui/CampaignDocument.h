#pragma once

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/core/io/ImportProfile.h>

#include "RunCache.h"

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVariant>

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

namespace torsion::app {

/// Thrown by the open functions when the load guard declined a file (the user said no).
class LoadCancelled final : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// The open campaign: its runs and settings (core::Campaign), the shaft-line model, the last
/// analysis result and the undo stack of every edit. Views observe it through its signals;
/// edits arrive as QUndoCommands (Commands.h) that call the setters here. GUI thread only.
class CampaignDocument final : public QObject
{
    Q_OBJECT

public:
    /// Run fields editable in the properties dock (each a small undoable edit).
    enum class RunField { Included, Notes, ViscosityOverride, InertiaOverride };

    explicit CampaignDocument(QObject *parent = nullptr);
    ~CampaignDocument() override;

    /// Called once a campaign is parsed, before it replaces the current one, with the absolute
    /// paths of the files it refers to (model file, run files); returning false cancels the
    /// open with LoadCancelled. The window asks about large files here (it checks the opened
    /// file itself before calling the open functions).
    using LoadGuard = std::function<bool(const QStringList &files)>;
    void setLoadGuard(LoadGuard guard) { m_loadGuard = std::move(guard); }

    /// Loads a campaign file and its model ("default" = the built-in engine). Throws
    /// core::InputError or LoadCancelled; on error the document is unchanged.
    void openCampaign(const QString &path);
    /// Loads campaign JSON `contents` as the campaign file `path` (run paths resolved against
    /// it): a recovered autosaveSnapshot() of that file, with its edited model when it holds
    /// one (the model then counts as edited). Throws core::InputError (file = path) or
    /// LoadCancelled; on error the document is unchanged.
    void openCampaign(const QString &path, const QByteArray &contents);
    /// Opens one native run file (run CSV v1, TorsionBench MAT: core::loadRunFile without a
    /// profile) as a one-run campaign. The file is not read here (never on the GUI thread): the
    /// views read it through runCache(), and once it is read the entry's ring, fluid and series
    /// are taken from its metadata (runChanged(0)). A file that cannot be read shows its error
    /// where it is read (the views' task, the log). Throws core::InputError when `path` is not a
    /// file.
    void openRun(const QString &path);
    /// Opens a run imported from a foreign file (the import dialog) as a one-run campaign whose
    /// run entry carries `profile` inline; `run` is kept for the views (not read again).
    void openImportedRun(const QString &path, const core::ImportProfile &profile,
                         std::shared_ptr<const core::Run> run);
    /// The campaign entry of an imported file: its path (relative to the campaign's folder
    /// when below it), the profile inline, ring, fluid and series from the run's metadata.
    [[nodiscard]] core::CampaignRun importedRunEntry(const QString &path,
                                                     const core::ImportProfile &profile,
                                                     const core::Run &run) const;
    /// Inserts / removes a run entry (no undo; AddRunCommand calls them). Emit runsChanged.
    void insertRun(int row, const core::CampaignRun &run);
    void removeRun(int row);
    /// Keeps `run`, already read, in the run cache as the data of `entry` (the views use it
    /// instead of reading the file again).
    void keepLoadedRun(const core::CampaignRun &entry, std::shared_ptr<const core::Run> run);
    /// Saves the campaign (atomic) and marks the undo stack clean. Saving into another folder
    /// rewrites relative run and model paths so that they still name the same files (absolute
    /// when the new folder is not above them). An edited shaft-line model is saved too, first:
    /// into the model file the campaign refers to when saved in place, else into
    /// "<campaign name>.model.json" beside `path`, which the campaign then refers to. Throws
    /// core::InputError; on error the document is unchanged (a model file may have been
    /// written when only the campaign failed).
    void save(const QString &path);
    /// The campaign's bytes as save() writes them (serializeCampaign).
    [[nodiscard]] QByteArray serialized() const;
    /// What the autosave keeps: serialized(), plus the edited shaft-line model under the extra
    /// key "autosave_model" when isModelEdited() (parseCampaign ignores it; the
    /// openCampaign(path, contents) overload restores it).
    [[nodiscard]] QByteArray autosaveSnapshot() const;
    /// True when path() is a campaign file (.json), false for a run file opened alone.
    [[nodiscard]] bool isCampaignFile() const;

    /// A read-only document refuses edits (push() drops them): another instance edits its file.
    void setReadOnly(bool readOnly);
    [[nodiscard]] bool isReadOnly() const { return m_readOnly; }
    /// Pushes an edit onto the undo stack; false (edit dropped) when the document is read-only.
    /// Every view edits through this.
    bool push(std::unique_ptr<QUndoCommand> command);

    [[nodiscard]] const core::Campaign &campaign() const { return m_campaign; }
    [[nodiscard]] QString path() const { return m_path; }
    [[nodiscard]] bool isOpen() const { return !m_path.isEmpty(); }
    [[nodiscard]] int runCount() const { return static_cast<int>(m_campaign.runs.size()); }
    [[nodiscard]] const core::CampaignRun &run(int row) const;
    /// Absolute path of the run file of `row`.
    [[nodiscard]] QString runPath(int row) const;
    /// The import profile of run `row`: inline, else its profile file (resolved against the
    /// campaign's folder) loaded; nullopt for a native run file. Throws core::InputError when
    /// the profile file cannot be read.
    [[nodiscard]] std::optional<core::ImportProfile> runProfile(int row) const;
    /// Where the data of run `row` come from (resolved path, profile). Throws core::InputError
    /// when the profile file cannot be read.
    [[nodiscard]] RunSource runSource(int row) const;
    /// The data of run `row` when the run cache holds it already (read, or imported), else null.
    /// Never reads.
    [[nodiscard]] std::shared_ptr<const core::Run> loadedRun(int row) const;
    /// The store every run is read into once (views, campaign analysis, export share it).
    /// Thread-safe; shared so that background work may hold it past the document.
    [[nodiscard]] std::shared_ptr<RunCache> runCache() const { return m_cache; }
    /// Display name of a run ("No.03-L / No.02" or the file name).
    [[nodiscard]] QString runTitle(int row) const;
    /// Kinematic viscosity of the run's fluid [m^2/s] (override, else catalogue; 0 if unknown).
    [[nodiscard]] double runViscosity_m2_s(int row) const;

    [[nodiscard]] QVariant runField(int row, RunField field) const;
    /// Applies a run edit (no undo; commands call it). Emits runChanged(row).
    void setRunField(int row, RunField field, const QVariant &value);

    void setAnalysisSettings(const core::CampaignAnalysisSettings &settings);

    [[nodiscard]] const core::CrankshaftModel &model() const { return m_model; }
    /// The model differs from the one last loaded or saved (save() writes it).
    [[nodiscard]] bool isModelEdited() const;
    /// Replaces the model (no undo). Emits modelChanged.
    void setModel(const core::CrankshaftModel &model);
    /// Sets one editable value of the model with core::setModelValue (a station, shaft or
    /// ring-inertia edit keeps the damper's law; see ModelEdit.h). No undo: SetModelValueCommand
    /// calls it. Throws core::InputError with the model unchanged. Emits modelChanged.
    void setModelValue(core::ModelQuantity quantity, int index, double value);
    /// Puts the damper back exactly as given (law and fluid reference included): the undo of a
    /// damper edit. No undo. Emits modelChanged.
    void restoreDamper(std::optional<core::DamperModel> damper);

    /// Replaces the campaign's fluid laws (Campaign::fluidLaws; no undo: UseFluidLawsCommand
    /// calls it) and emits fluidLawsChanged: the predictions of Figs. 3-4 need a new analysis.
    void setFluidLaws(std::vector<core::CampaignFluidLaw> laws);

    /// The figure of Campaign::figures with this id, null when none.
    [[nodiscard]] const core::FigureSpec *figureSpec(const std::string &id) const;
    /// Replace the figure with spec.id, add one at the end, remove one (no undo:
    /// FigureCommands call them). Each rebuilds the figures of the current result from its runs
    /// (core buildFigures, no new analysis): resultChanged.
    void setFigureSpec(const core::FigureSpec &spec);
    void insertFigure(const core::FigureSpec &spec);
    void removeFigure(const std::string &id);

    [[nodiscard]] std::shared_ptr<const core::CampaignResult> result() const { return m_result; }
    void setResult(std::shared_ptr<const core::CampaignResult> result);
    /// The analysis of run `row` the per-run views draw: the campaign result's
    /// (CampaignRunResult::detail), else the one the views made before (RunCache::result), else
    /// null (then the views analyse it once and keep it in the cache).
    [[nodiscard]] std::shared_ptr<const core::RunResult> analysedRun(int row) const;
    /// The analysis result of run `row`, or null (not analysed, excluded, failed).
    [[nodiscard]] const core::CampaignRunResult *runResult(int row) const;

    [[nodiscard]] QUndoStack *undoStack() { return &m_undo; }

signals:
    void campaignOpened();
    /// Runs were inserted or removed (the row numbers changed).
    void runsChanged();
    void runChanged(int row);
    void modelChanged();
    void resultChanged();
    void fluidLawsChanged();
    void readOnlyChanged(bool readOnly);

private:
    void adopt(const QString &path, core::Campaign campaign,
               std::optional<core::CrankshaftModel> editedModel = std::nullopt);
    void guard(const QStringList &files) const;
    void adoptSingleRun(const QString &path, core::CampaignRun entry);
    [[nodiscard]] RunSource sourceOf(const core::CampaignRun &entry) const;
    void onRunRead(const std::string &key);
    void rebuildFigures();

    core::Campaign m_campaign;
    QString m_path;
    core::CrankshaftModel m_model;
    QByteArray m_savedModel; ///< modelToJson of the model as last loaded or saved
    std::shared_ptr<const core::CampaignResult> m_result;
    QUndoStack m_undo;
    bool m_readOnly = false;
    LoadGuard m_loadGuard;
    std::shared_ptr<RunCache> m_cache = std::make_shared<RunCache>();
    /// RunCache key of the run file opened alone whose entry still lacks its metadata.
    std::string m_describeKey;
};

} // namespace torsion::app
