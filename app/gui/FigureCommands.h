#pragma once
// Undoable edits of the campaign's figures (Campaign::figures). Like Commands.h they swap the
// stored value with the document's, so undo and redo are the same operation.

#include "CampaignDocument.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <QUndoCommand>

#include <optional>
#include <string>
#include <vector>

namespace torsion::app {

/// Sets the rings one figure shows (FigureSpec::rings; empty = every ring). The document
/// rebuilds that figure of its result (core buildFigures).
class SetFigureRingsCommand final : public QUndoCommand
{
public:
    SetFigureRingsCommand(CampaignDocument *document, std::string figureId,
                          std::vector<std::string> rings);
    void redo() override { swap(); }
    void undo() override { swap(); }

private:
    void swap();

    CampaignDocument *m_document;
    std::string m_id;
    std::vector<std::string> m_rings;
};

/// Makes the campaign's predictions use these fluid laws (Campaign::fluidLaws, typically the
/// document result's fit): Figs. 3-4 then compute the casing amplitude from k(omega), c(omega).
/// A model damper that refers to one of the fluids (fluid_model) takes its fitted modes too.
class UseFluidLawsCommand final : public QUndoCommand
{
public:
    UseFluidLawsCommand(CampaignDocument *document, std::vector<core::CampaignFluidLaw> laws);
    void redo() override { swap(); }
    void undo() override { swap(); }

private:
    void swap();

    CampaignDocument *m_document;
    std::vector<core::CampaignFluidLaw> m_laws;
    std::optional<core::DamperModel> m_damper; ///< the other state of the model's damper
};

/// Adds a figure at the end of the campaign's figures (its id must be new).
class AddFigureCommand final : public QUndoCommand
{
public:
    AddFigureCommand(CampaignDocument *document, core::FigureSpec spec);
    void redo() override;
    void undo() override;

private:
    CampaignDocument *m_document;
    core::FigureSpec m_spec;
};

} // namespace torsion::app
