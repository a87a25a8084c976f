#include "ModelDock.h"

#include "BackgroundTask.h"
#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"
#include "DesignPanel.h"

#include <torsion/core/Error.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftLoadView.h>
#include <torsion/widgets/ShaftModelTableModel.h>

#include <QComboBox>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

namespace torsion::app {

ModelDock::ModelDock(CampaignDocument *document, QWidget *parent)
    : QDockWidget(tr("Shaft-line model"), parent), m_document(document)
{
    setObjectName(QStringLiteral("modelDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 0, 0);
    m_tabs = new QTabWidget(content);
    m_tabs->setObjectName(QStringLiteral("modelTabs"));
    m_view = new widgets::ModelView(m_tabs);
    m_tabs->addTab(m_view, tr("Modes and FRF"));
    m_tabs->addTab(createLoadsPage(), tr("Shaft loads"));
    m_design = new DesignPanel(m_document, m_tabs);
    m_tabs->addTab(m_design, tr("Design"));
    m_message = new QLabel(content);
    m_message->setObjectName(QStringLiteral("modelMessage"));
    m_message->setWordWrap(true);
    m_message->setVisible(false);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_message);
    setWidget(content);
    m_loadTask = new BackgroundTask(this);
    connect(m_loadTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        m_loads->setData(std::any_cast<widgets::ShaftLoadData>(result));
    });
    connect(m_loadTask, &BackgroundTask::failed, this, [this](const QString &message) {
        m_loads->setData({});
        showMessage(tr("No shaft loads: %1").arg(message));
    });
    m_view->tableModel()->setEditHandler(
        [this](core::ModelQuantity quantity, int index, double value) {
            return edit(quantity, index, value);
        });
    connect(m_document, &CampaignDocument::modelChanged, this, &ModelDock::showModel);
    showModel();
}

QWidget *ModelDock::createLoadsPage()
{
    auto *page = new QWidget(m_tabs);
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    m_loadQuantity = new QComboBox(page);
    m_loadQuantity->setObjectName(QStringLiteral("shaftLoadQuantity"));
    m_loadQuantity->addItem(tr("Vibratory torque [N m]"),
                            int(widgets::ShaftLoadView::Quantity::Torque));
    m_loadQuantity->addItem(tr("Nominal shear stress [MPa]"),
                            int(widgets::ShaftLoadView::Quantity::ShearStress));
    m_loads = new widgets::ShaftLoadView(page);
    m_loads->setObjectName(QStringLiteral("shaftLoadView"));
    layout->addWidget(m_loadQuantity);
    layout->addWidget(m_loads, 1);
    connect(m_loadQuantity, &QComboBox::currentIndexChanged, this, [this] {
        m_loads->setQuantity(
            static_cast<widgets::ShaftLoadView::Quantity>(m_loadQuantity->currentData().toInt()));
    });
    connect(m_loads, &widgets::PlotView::pointerTextChanged, m_view,
            &widgets::ModelView::pointerTextChanged);
    return page;
}

void ModelDock::setDisplayUnits(const widgets::DisplayUnits &units)
{
    m_view->setDisplayUnits(units);
    m_loads->setDisplayUnits(units);
}

void ModelDock::waitForLoads()
{
    m_loadTask->waitForFinished();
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
    const core::CrankshaftModel &model = m_document->model();
    if (model.stations.empty()) { // nothing opened yet
        m_view->setShaftModel({});
        m_loads->setData({});
        return;
    }
    try {
        m_view->setShaftModel(shaftModelData(model));
        m_loadTask->start([model](std::stop_token, const BackgroundTask::Progress &) {
            return std::any(shaftLoadData(model));
        });
    } catch (const std::exception &e) { // InputError, ComputationError: say why, show nothing
        m_view->setShaftModel({});
        m_loads->setData({});
        showMessage(tr("The model cannot be shown: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ModelDock::showMessage(const QString &text)
{
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
}

} // namespace torsion::app
