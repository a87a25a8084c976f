#pragma once
// Every user edit is one small QUndoCommand. They swap the stored value with the document's
// (LabPlot's pattern), so undo and redo are the same operation and cannot drift apart.

#include "CampaignDocument.h"

#include <QUndoCommand>
#include <QVariant>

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
