#include "ComparisonTab.h"

#include <torsion/widgets/MeasuredComputedView.h>

#include <QComboBox>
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
        m_view->setLoadQuantity(
            static_cast<widgets::ShaftLoadView::Quantity>(m_load->currentData().toInt()));
    });
}

ComparisonTab::~ComparisonTab() = default;

void ComparisonTab::setSource(Source source)
{
    m_source = std::move(source);
    refresh();
}

void ComparisonTab::setPlaces(const QStringList &stations, int casing)
{
    const QVariant chosen = m_place->currentData();
    {
        const QSignalBlocker block(m_place);
        m_place->clear();
        for (int i = 0; i < stations.size(); ++i)
            m_place->addItem(
                i == casing ? tr("%1 (measured: casing)").arg(stations[i]) : stations[i], i);
        if (casing >= 0)
            m_place->addItem(tr("inertia ring (measured: ring)"), kRing);
        const int keep = chosen.isValid() ? m_place->findData(chosen) : -1;
        m_place->setCurrentIndex(keep >= 0 ? keep : std::max(0, m_place->findData(casing)));
    }
    refresh();
}

void ComparisonTab::setRunViews(const std::shared_ptr<const RunViews> &views)
{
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
    if (!m_source)
        return;
    if (m_order->count() == 0) {
        widgets::MeasuredComputedData d;
        d.note = tr("Choose a run in the browser: its tracked orders are compared here.");
        m_view->setData(d);
        return;
    }
    m_view->setData(m_source(request()));
}

} // namespace torsion::app
