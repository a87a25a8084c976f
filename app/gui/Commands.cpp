#include "Commands.h"

#include <torsion/widgets/ShaftModelTableModel.h>

#include <QCoreApplication>
#include <QFileInfo>

namespace torsion::app {

namespace {

QString describe(CampaignDocument::RunField field, const QVariant &value, const QString &run)
{
    switch (field) {
    case CampaignDocument::RunField::Included:
        return (value.toBool()
                    ? QCoreApplication::translate("torsion::app::Commands", "Include %1")
                    : QCoreApplication::translate("torsion::app::Commands", "Exclude %1"))
            .arg(run);
    case CampaignDocument::RunField::Notes:
        return QCoreApplication::translate("torsion::app::Commands", "Edit notes of %1").arg(run);
    case CampaignDocument::RunField::ViscosityOverride:
        return QCoreApplication::translate("torsion::app::Commands", "Set viscosity of %1")
            .arg(run);
    case CampaignDocument::RunField::InertiaOverride:
        return QCoreApplication::translate("torsion::app::Commands", "Set ring inertia of %1")
            .arg(run);
    }
    return {};
}

} // namespace

SetRunFieldCommand::SetRunFieldCommand(CampaignDocument *document, int row,
                                       CampaignDocument::RunField field, QVariant value)
    : m_document(document), m_row(row), m_field(field), m_value(std::move(value))
{
    setText(describe(field, m_value, document->runTitle(row)));
}

void SetRunFieldCommand::swap()
{
    const QVariant old = m_document->runField(m_row, m_field);
    m_document->setRunField(m_row, m_field, m_value);
    m_value = old;
}

bool SetRunFieldCommand::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const SetRunFieldCommand *>(other);
    // After redo() m_value holds the value before this command: keep it, so one undo restores
    // the text as it was before the first keystroke.
    return o->m_row == m_row && o->m_field == m_field &&
           m_field == CampaignDocument::RunField::Notes;
}

SetModelValueCommand::SetModelValueCommand(widgets::ShaftModelTableModel *table, int row,
                                           int column, double value)
    : m_table(table), m_row(row), m_column(column), m_value(value)
{
    const QString name = table->data(table->index(row, 0), Qt::DisplayRole).toString();
    const QString what = table->headerData(column, Qt::Horizontal, Qt::DisplayRole).toString();
    setText(QCoreApplication::translate("torsion::app::Commands", "Set %1 of %2").arg(what, name));
}

void SetModelValueCommand::swap()
{
    const double old = m_table->value(m_row, m_column);
    m_table->setValue(m_row, m_column, m_value);
    m_value = old;
}

AddRunCommand::AddRunCommand(CampaignDocument *document, core::CampaignRun run,
                             std::shared_ptr<const core::Run> loaded)
    : m_document(document), m_run(std::move(run)), m_loaded(std::move(loaded)),
      m_row(document->runCount())
{
    setText(QCoreApplication::translate("torsion::app::Commands", "Add run %1")
                .arg(QFileInfo(QString::fromStdString(m_run.path)).fileName()));
}

void AddRunCommand::redo()
{
    m_document->insertRun(m_row, m_run);
    if (m_loaded)
        m_document->keepLoadedRun(m_run, m_loaded);
}

void AddRunCommand::undo()
{
    m_document->removeRun(m_row);
}

} // namespace torsion::app
