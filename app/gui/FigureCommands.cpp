#include "FigureCommands.h"

#include <torsion/core/crankshaft/ModelEdit.h>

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

UseFluidLawsCommand::UseFluidLawsCommand(CampaignDocument *document,
                                         std::vector<core::CampaignFluidLaw> laws)
    : m_document(document), m_laws(std::move(laws))
{
    setText(QCoreApplication::translate("torsion::app::Commands", "Use the fitted fluid laws"));
    // The model's damper with the fitted modes of its fluid, if it names one (else unchanged).
    core::CrankshaftModel model = m_document->model();
    for (const core::CampaignFluidLaw &law : m_laws)
        (void)core::setDamperFluidModes(model, law.fluid, law.modes);
    m_damper = model.damper;
}

void UseFluidLawsCommand::swap()
{
    std::optional<core::DamperModel> damper = m_document->model().damper;
    m_document->restoreDamper(std::move(m_damper));
    m_damper = std::move(damper);
    std::vector<core::CampaignFluidLaw> laws = m_document->campaign().fluidLaws;
    m_document->setFluidLaws(std::move(m_laws));
    m_laws = std::move(laws);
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
