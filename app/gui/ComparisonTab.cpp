#include "ComparisonTab.h"

#include "CampaignDocument.h"

#include <torsion/widgets/MeasuredComputedView.h>

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace torsion::app {

namespace {

/// Place chooser data: a station index, or this for the ring.
constexpr int kRing = -2;

/// The order the casing responds most at in `tracks` (its largest amplitude), NaN without any.
double dominantOrder(const widgets::OrderTrackData &tracks)
{
    double best = std::nan(""), peak = -1.0;
    for (const widgets::OrderTrackData::Track &t : tracks.tracks)
        for (double a : t.casingAmplitude_rad)
            if (std::isfinite(a) && a > peak) {
                peak = a;
                best = t.order;
            }
    return best;
}

} // namespace

ComparisonTab::ComparisonTab(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto *bar = new QWidget;
    auto *l = new QHBoxLayout(bar);
    l->setContentsMargins(4, 2, 4, 2);
    l->addWidget(new QLabel(tr("Order:")));
    m_order = new QComboBox;
    m_order->setObjectName(QStringLiteral("comparisonOrder"));
    l->addWidget(m_order);
    l->addWidget(new QLabel(tr("at:")));
    m_place = new QComboBox;
    m_place->setObjectName(QStringLiteral("comparisonPlace"));
    m_place->setToolTip(tr("The station of the shaft-line model (or the inertia ring) whose "
                           "computed amplitude is shown; the run is measured at the damper "
                           "casing (casing channel) and the ring (ring channel)"));
    l->addWidget(m_place);
    l->addWidget(new QLabel(tr("Shaft loads:")));
    m_load = new QComboBox;
    m_load->setObjectName(QStringLiteral("comparisonLoad"));
    m_load->addItem(tr("not shown"), -1);
    m_load->addItem(tr("Vibratory torque"), int(widgets::ShaftLoadView::Quantity::Torque));
    m_load->addItem(tr("Nominal shear stress"), int(widgets::ShaftLoadView::Quantity::ShearStress));
    l->addWidget(m_load);
    l->addStretch();
    layout->addWidget(bar);
    m_view = new widgets::MeasuredComputedView;
    m_view->setObjectName(QStringLiteral("measured_computed"));
    layout->addWidget(m_view, 1);

    connect(m_order, &QComboBox::currentIndexChanged, this, &ComparisonTab::refresh);
    connect(m_place, &QComboBox::currentIndexChanged, this, &ComparisonTab::refresh);
    connect(m_load, &QComboBox::currentIndexChanged, this, [this] {
        const int quantity = m_load->currentData().toInt();
        m_view->setLoadsVisible(quantity >= 0);
        if (quantity >= 0)
            m_view->setLoadQuantity(static_cast<widgets::ShaftLoadView::Quantity>(quantity));
    });
}

ComparisonTab::~ComparisonTab() = default;

void ComparisonTab::setDocument(const CampaignDocument *document, std::function<int()> shownRow)
{
    m_document = document;
    m_shownRow = std::move(shownRow);
    documentChanged();
}

void ComparisonTab::documentChanged()
{
    if (!m_document)
        return;
    m_preferred = m_document->campaign().analysis.orders;
    const core::CrankshaftModel &model = m_document->model();
    const int casing = model.damper ? model.damperStation() : -1;
    const QVariant chosen = m_place->currentData();
    {
        const QSignalBlocker block(m_place);
        m_place->clear();
        for (int i = 0; i < int(model.stations.size()); ++i) {
            const QString name = QString::fromStdString(model.stations[std::size_t(i)].name);
            m_place->addItem(i == casing ? tr("%1 (measured: casing)").arg(name) : name, i);
        }
        if (casing >= 0)
            m_place->addItem(tr("inertia ring (measured: ring)"), kRing);
        const int keep = chosen.isValid() ? m_place->findData(chosen) : -1;
        m_place->setCurrentIndex(keep >= 0 ? keep : std::max(0, m_place->findData(casing)));
    }
    refresh();
}

void ComparisonTab::setRunViews(const std::shared_ptr<const RunViews> &views)
{
    m_views = views;
    const QVariant chosen = m_order->currentData();
    {
        const QSignalBlocker block(m_order);
        m_order->clear();
        if (views)
            for (const widgets::OrderTrackData::Track &t : views->tracks.tracks)
                m_order->addItem(QString::number(t.order), t.order);
        int keep = chosen.isValid() ? m_order->findData(chosen) : -1;
        for (auto it = m_preferred.begin(); keep < 0 && it != m_preferred.end(); ++it)
            keep = m_order->findData(*it);
        if (keep < 0 && views)
            keep = m_order->findData(dominantOrder(views->tracks));
        m_order->setCurrentIndex(std::max(0, keep));
    }
    refresh();
}

core::MeasuredVsComputedRequest ComparisonTab::request() const
{
    core::MeasuredVsComputedRequest r;
    r.order = m_order->currentData().toDouble();
    const int place = m_place->currentData().isValid() ? m_place->currentData().toInt() : -1;
    r.ring = place == kRing;
    r.station = place == kRing ? -1 : place;
    return r;
}

void ComparisonTab::refresh()
{
    if (!m_document)
        return;
    if (m_order->count() == 0) {
        widgets::MeasuredComputedData d;
        d.note = tr("Choose a run in the browser: its tracked orders are compared here.");
        m_view->setData(d);
        return;
    }
    const int row = m_shownRow ? m_shownRow() : -1;
    const bool shown = row >= 0 && row < m_document->runCount();
    const QString model = core::resolveModelPath(m_document->path(), m_document->campaign());
    m_view->setData(measuredComputedData(
        m_document->campaign(), m_document->model(),
        model == QLatin1String("default") ? QString() : QFileInfo(model).absolutePath(),
        shown ? m_document->runResult(row) : nullptr, m_views.get(), request()));
}

} // namespace torsion::app
