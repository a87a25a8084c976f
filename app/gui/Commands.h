#pragma once
// Every user edit is one small QUndoCommand. They swap the stored value with the document's
// (LabPlot's pattern), so undo and redo are the same operation and cannot drift apart.

#include "CampaignDocument.h"

#include <QUndoCommand>
#include <QVariant>

#include <memory>

namespace torsion::widgets {
class ShaftModelTableModel;
}

namespace torsion::app {

/// Sets one field of one run (include/exclude, notes, viscosity or inertia override).
class SetRunFieldCommand final : public QUndoCommand
{
public:
    SetRunFieldCommand(CampaignDocument *document, int row, CampaignDocument::RunField field,
                       QVariant value);
    void redo() override { swap(); }
    void undo() override { swap(); }
    [[nodiscard]] int id() const override { return 1; }
    /// Consecutive edits of the same text field of the same run merge (typing a note).
    bool mergeWith(const QUndoCommand *other) override;

private:
    void swap();

    CampaignDocument *m_document;
    int m_row;
    CampaignDocument::RunField m_field;
    QVariant m_value;
};

/// Adds an imported run (path and import profile, not a copy of its data) to the campaign.
class AddRunCommand final : public QUndoCommand
{
public:
    /// `loaded` (may be null) is the run's data, kept by the document for the views.
    AddRunCommand(CampaignDocument *document, core::CampaignRun run,
                  std::shared_ptr<const core::Run> loaded);
    void redo() override;
    void undo() override;
    /// Row of the added run.
    [[nodiscard]] int row() const { return m_row; }

private:
    CampaignDocument *m_document;
    core::CampaignRun m_run;
    std::shared_ptr<const core::Run> m_loaded;
    int m_row;
};

/// Sets one numeric cell of the shaft-line table (inertia, stiffness, damping, damper k, c).
class SetModelValueCommand final : public QUndoCommand
{
public:
    SetModelValueCommand(widgets::ShaftModelTableModel *table, int row, int column, double value);
    void redo() override { swap(); }
    void undo() override { swap(); }

private:
    void swap();

    widgets::ShaftModelTableModel *m_table;
    int m_row, m_column;
    double m_value;
};

} // namespace torsion::app
