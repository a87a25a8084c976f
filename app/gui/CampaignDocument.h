#pragma once

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVariant>

#include <memory>

namespace torsion::app {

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

    /// Loads a campaign file and its model ("default" = the built-in engine). Throws
    /// core::InputError; on error the document is unchanged.
    void openCampaign(const QString &path);
    /// Opens one run file (CSV or MAT) as a one-run campaign.
    void openRun(const QString &path);
    /// Saves the campaign (atomic) and marks the undo stack clean. Throws core::InputError.
    void save(const QString &path);

    [[nodiscard]] const core::Campaign &campaign() const { return m_campaign; }
    [[nodiscard]] QString path() const { return m_path; }
    [[nodiscard]] bool isOpen() const { return !m_path.isEmpty(); }
    [[nodiscard]] int runCount() const { return static_cast<int>(m_campaign.runs.size()); }
    [[nodiscard]] const core::CampaignRun &run(int row) const;
    /// Absolute path of the run file of `row`.
    [[nodiscard]] QString runPath(int row) const;
    /// Display name of a run ("No.03-L / No.02" or the file name).
    [[nodiscard]] QString runTitle(int row) const;
    /// Kinematic viscosity of the run's fluid [m^2/s] (override, else catalogue; 0 if unknown).
    [[nodiscard]] double runViscosity_m2_s(int row) const;

    [[nodiscard]] QVariant runField(int row, RunField field) const;
    /// Applies a run edit (no undo; commands call it). Emits runChanged(row).
    void setRunField(int row, RunField field, const QVariant &value);

    void setAnalysisSettings(const core::CampaignAnalysisSettings &settings);

    [[nodiscard]] const core::CrankshaftModel &model() const { return m_model; }
    /// Replaces the model (after an edit in the model table). Emits modelChanged.
    void setModel(const core::CrankshaftModel &model);

    [[nodiscard]] std::shared_ptr<const core::CampaignResult> result() const { return m_result; }
    void setResult(std::shared_ptr<const core::CampaignResult> result);
    /// The analysis result of run `row`, or null (not analysed, excluded, failed).
    [[nodiscard]] const core::CampaignRunResult *runResult(int row) const;

    [[nodiscard]] QUndoStack *undoStack() { return &m_undo; }

signals:
    void campaignOpened();
    void runChanged(int row);
    void modelChanged();
    void resultChanged();

private:
    core::Campaign m_campaign;
    QString m_path;
    core::CrankshaftModel m_model;
    std::shared_ptr<const core::CampaignResult> m_result;
    QUndoStack m_undo;
};

} // namespace torsion::app
