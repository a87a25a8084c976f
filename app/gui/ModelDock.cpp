#include "ModelDock.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"

#include <torsion/core/Error.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftModelTableModel.h>

#include <QLabel>
#include <QVBoxLayout>

namespace torsion::app {

ModelDock::ModelDock(CampaignDocument *document, QWidget *parent)
    : QDockWidget(tr("Shaft-line model"), parent), m_document(document)
{
    setObjectName(QStringLiteral("modelDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 0, 0);
    m_view = new widgets::ModelView(content);
    m_message = new QLabel(content);
    m_message->setObjectName(QStringLiteral("modelMessage"));
    m_message->setWordWrap(true);
    m_message->setVisible(false);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_message);
    setWidget(content);
    m_view->tableModel()->setEditHandler(
        [this](core::ModelQuantity quantity, int index, double value) {
            return edit(quantity, index, value);
        });
    connect(m_document, &CampaignDocument::modelChanged, this, &ModelDock::showModel);
    showModel();
}

QString ModelDock::message() const
{
    return m_message->text();
}

bool ModelDock::edit(core::ModelQuantity quantity, int index, double value)
{
    if (m_document->isReadOnly()) {
        showMessage(tr("The document is read-only: the model was not changed."));
        return false;
    }
    try {
        // Typing the value already shown is no edit (and keeps a fluid law as it is).
        if (core::modelValue(m_document->model(), quantity, index) == value)
            return true;
        return m_document->push(
            std::make_unique<SetModelValueCommand>(m_document, quantity, index, value));
    } catch (const core::InputError &e) {
        showMessage(tr("Not applied: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void ModelDock::showModel()
{
    showMessage({});
    if (m_document->model().stations.empty()) { // nothing opened yet
        m_view->setShaftModel({});
        return;
    }
    try {
        m_view->setShaftModel(shaftModelData(m_document->model()));
    } catch (const std::exception &e) { // InputError, ComputationError: say why, show nothing
        m_view->setShaftModel({});
        showMessage(tr("The model cannot be shown: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ModelDock::showMessage(const QString &text)
{
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

} // namespace torsion::app
