#include "BrowserDock.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QStandardItemModel>
#include <QTreeView>

#include <algorithm>
#include <map>

namespace torsion::app {

namespace {

constexpr int RowRole = Qt::UserRole + 1;

QString seriesTitle(const QString &letter)
{
    if (letter == QLatin1String("P"))
        return BrowserDock::tr("Peripheral-gap series (P)");
    if (letter == QLatin1String("L"))
        return BrowserDock::tr("Lateral-gap series (L)");
    return BrowserDock::tr("Standard damper (S)");
}

} // namespace

BrowserDock::BrowserDock(CampaignDocument *document, QWidget *parent)
    : QDockWidget(tr("Campaign"), parent), m_document(document)
{
    setObjectName(QStringLiteral("browserDock"));
    m_model = new QStandardItemModel(this);
    m_view = new QTreeView(this);
    m_view->setObjectName(QStringLiteral("campaignTree"));
    m_view->setModel(m_model);
    m_view->setAlternatingRowColors(true);
    m_view->setUniformRowHeights(true);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    setWidget(m_view);

    connect(m_document, &CampaignDocument::campaignOpened, this, &BrowserDock::rebuild);
    connect(m_document, &CampaignDocument::runsChanged, this, &BrowserDock::rebuild);
    connect(m_document, &CampaignDocument::resultChanged, this, [this] {
        for (int r = 0; r < m_document->runCount(); ++r)
            updateRun(r);
    });
    connect(m_document, &CampaignDocument::runChanged, this, &BrowserDock::updateRun);
    connect(m_model, &QStandardItemModel::itemChanged, this, [this](QStandardItem *item) {
        if (m_updating || !item->isCheckable() || !item->data(RowRole).isValid())
            return;
        const int row = item->data(RowRole).toInt();
        const bool included = item->checkState() == Qt::Checked;
        if (included == m_document->run(row).included)
            return;
        if (!m_document->push(std::make_unique<SetRunFieldCommand>(
                m_document, row, CampaignDocument::RunField::Included, included)))
            QMetaObject::invokeMethod(
                this, [this, row] { updateRun(row); }, Qt::QueuedConnection); // read-only
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                const QVariant row = current.siblingAtColumn(0).data(RowRole);
                if (row.isValid())
                    emit runSelected(row.toInt());
            });
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { emit runsSelected(selectedRuns()); });
}

QList<int> BrowserDock::selectedRuns() const
{
    QList<int> rows;
    for (const QModelIndex &index : m_view->selectionModel()->selectedRows())
        if (const QVariant row = index.data(RowRole); row.isValid())
            rows.push_back(row.toInt());
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    return rows;
}

void BrowserDock::selectRuns(const QList<int> &rows)
{
    QItemSelection selection;
    for (int row : rows)
        if (QStandardItem *item = runItem(row))
            selection.select(item->index(), item->index());
    if (!rows.isEmpty())
        if (QStandardItem *first = runItem(rows.front()))
            m_view->selectionModel()->setCurrentIndex(first->index(),
                                                      QItemSelectionModel::NoUpdate);
    m_view->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect |
                                                    QItemSelectionModel::Rows);
}

void BrowserDock::rebuild()
{
    m_updating = true;
    m_model->clear();
    m_model->setHorizontalHeaderLabels({tr("Run"), tr("Ring"), tr("Fluid"), tr("ν [m²/s]"),
                                        tr("k [N m/rad]"), tr("c [N m s/rad]"), tr("Status")});
    std::map<QString, QStandardItem *> seriesItems;
    std::map<QString, QStandardItem *> fluidItems;
    for (int row = 0; row < m_document->runCount(); ++row) {
        const core::CampaignRun &run = m_document->run(row);
        const QString letter = seriesLetter(run.series);
        QStandardItem *&series = seriesItems[letter];
        if (!series) {
            series = new QStandardItem(seriesTitle(letter));
            series->setEditable(false);
            m_model->appendRow(series);
        }
        const QString fluidKey = letter + QString::fromStdString(run.fluid);
        QStandardItem *&fluid = fluidItems[fluidKey];
        if (!fluid) {
            fluid = new QStandardItem(tr("Fluid %1 (%2 m²/s)")
                                          .arg(QString::fromStdString(run.fluid))
                                          .arg(m_document->runViscosity_m2_s(row), 0, 'g', 3));
            fluid->setEditable(false);
            series->appendRow(fluid);
        }
        QList<QStandardItem *> items;
        for (int c = 0; c < ColumnCount; ++c) {
            auto *item = new QStandardItem;
            item->setEditable(false);
            item->setData(row, RowRole);
            items.push_back(item);
        }
        items[RunColumn]->setCheckable(true);
        items[RunColumn]->setToolTip(m_document->runPath(row));
        fluid->appendRow(items);
    }
    m_updating = false;
    for (int row = 0; row < m_document->runCount(); ++row)
        updateRun(row);
    m_view->expandAll();
    m_view->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    emit runsSelected({}); // the model's reset dropped the selection without a signal
}

QStandardItem *BrowserDock::runItem(int row) const
{
    for (int s = 0; s < m_model->rowCount(); ++s) {
        QStandardItem *series = m_model->item(s);
        for (int f = 0; f < series->rowCount(); ++f) {
            QStandardItem *fluid = series->child(f);
            for (int r = 0; r < fluid->rowCount(); ++r)
                if (fluid->child(r)->data(RowRole).toInt() == row)
                    return fluid->child(r);
        }
    }
    return nullptr;
}

void BrowserDock::updateRun(int row)
{
    QStandardItem *item = runItem(row);
    if (!item)
        return;
    m_updating = true;
    const core::CampaignRun &run = m_document->run(row);
    QStandardItem *parent = item->parent();
    const auto cell = [&](int column) { return parent->child(item->row(), column); };
    item->setText(QFileInfo(QString::fromStdString(run.path)).completeBaseName());
    item->setCheckState(run.included ? Qt::Checked : Qt::Unchecked);
    cell(RingColumn)->setText(QString::fromStdString(run.ring));
    cell(FluidColumn)->setText(QString::fromStdString(run.fluid));
    cell(ViscosityColumn)->setText(QString::number(m_document->runViscosity_m2_s(row), 'g', 3));
    if (const core::CampaignRunResult *r = m_document->runResult(row)) {
        cell(KColumn)->setText(
            formatWithUncertainty(r->stiffness_Nm_per_rad, r->stiffnessStdErr_Nm_per_rad));
        cell(CColumn)->setText(
            formatWithUncertainty(r->damping_Nms_per_rad, r->dampingStdErr_Nms_per_rad));
        cell(StatusColumn)->setText(tr("analysed (%1 points)").arg(r->wellConditionedPoints));
    } else {
        cell(KColumn)->setText(QString());
        cell(CColumn)->setText(QString());
        cell(StatusColumn)->setText(run.included ? tr("not analysed") : tr("excluded"));
    }
    for (int c = 0; c < ColumnCount; ++c)
        cell(c)->setForeground(run.included ? QBrush() : QBrush(Qt::gray));
    m_updating = false;
}

void BrowserDock::selectRun(int row)
{
    if (QStandardItem *item = runItem(row))
        m_view->setCurrentIndex(item->index());
}

void BrowserDock::setRunStatus(const QString &runPathOrName, const QString &status)
{
    for (int row = 0; row < m_document->runCount(); ++row) {
        const QString path = QString::fromStdString(m_document->run(row).path);
        if (path == runPathOrName || QFileInfo(path).fileName() == runPathOrName ||
            QFileInfo(path).completeBaseName() == runPathOrName) {
            if (QStandardItem *item = runItem(row)) {
                m_updating = true;
                item->parent()->child(item->row(), StatusColumn)->setText(status);
                m_updating = false;
            }
        }
    }
}

} // namespace torsion::app
