#include "FigureCommands.h"

#include <QCoreApplication>

namespace torsion::app {

SetFigureRingsCommand::SetFigureRingsCommand(CampaignDocument *document, std::string figureId,
                                             std::vector<std::string> rings)
    : m_document(document), m_id(std::move(figureId)), m_rings(std::move(rings))
{
    setText(QCoreApplication::translate("torsion::app::Commands", "Choose the rings of %1")
                .arg(QString::fromStdString(m_id)));
}

void SetFigureRingsCommand::swap()
{
    const core::FigureSpec *current = m_document->figureSpec(m_id);
    if (!current)
        return;
    core::FigureSpec spec = *current;
    std::swap(spec.rings, m_rings);
    m_document->setFigureSpec(spec);
}

AddFigureCommand::AddFigureCommand(CampaignDocument *document, core::FigureSpec spec)
    : m_document(document), m_spec(std::move(spec))
{
    setText(QCoreApplication::translate("torsion::app::Commands", "Add figure %1")
                .arg(QString::fromStdString(m_spec.title)));
}

void AddFigureCommand::redo()
{
    m_document->insertFigure(m_spec);
}

void AddFigureCommand::undo()
{
    m_document->removeFigure(m_spec.id);
}

} // namespace torsion::app
