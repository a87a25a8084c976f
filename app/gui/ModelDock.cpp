#include "ModelDock.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"

#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftModelTableModel.h>

namespace torsion::app {

ModelDock::ModelDock(CampaignDocument *document, QWidget *parent)
    : QDockWidget(tr("Shaft-line model"), parent), m_document(document)
{
    setObjectName(QStringLiteral("modelDock"));
    m_view = new widgets::ModelView(this);
    setWidget(m_view);
    widgets::ShaftModelTableModel *table = m_view->tableModel();
    table->setEditHandler([this, table](int row, int column, double value) {
        return m_document->push(std::make_unique<SetModelValueCommand>(table, row, column, value));
    });
    // The table is the edited state; push it into the core model and redraw modes and FRF.
    connect(table, &widgets::ShaftModelTableModel::modelEdited, this, [this, table] {
        core::CrankshaftModel model = m_document->model();
        applyShaftModelData(model, table->shaftModel());
        m_applying = true;
        m_document->setModel(model);
        m_applying = false;
        m_view->setResults(shaftModelData(model));
    });
    connect(m_document, &CampaignDocument::modelChanged, this, [this] {
        if (!m_applying)
            showModel();
    });
}

void ModelDock::showModel()
{
    m_view->setShaftModel(shaftModelData(m_document->model()));
}

} // namespace torsion::app
