#include <torsion/widgets/OrderTrackView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

OrderTrackView::OrderTrackView(QWidget *parent) : PlotView(parent)
{
    rebuild();
}

OrderTrackView::~OrderTrackView() = default;

void OrderTrackView::setData(const OrderTrackData &data)
{
    m_data = data;
    rebuild();
}

void OrderTrackView::setVisibleOrders(const std::vector<double> &orders)
{
    m_visibleOrders = orders;
    rebuild();
}

void OrderTrackView::setRingVisible(bool visible)
{
    m_ringVisible = visible;
    rebuild();
}

void OrderTrackView::rebuild()
{
    const DisplayUnits &units = displayUnits();
    setAxisTitles(tr("Engine speed [%1]").arg(units.speedUnit()),
                  tr("Amplitude [%1]").arg(units.angleUnit()));
    const double xs = units.speedScale(), ys = units.angleScale();
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    int colour = 0;
    for (const OrderTrackData::Track &t : m_data.tracks) {
        const bool wanted = m_visibleOrders.empty() ||
                            std::any_of(m_visibleOrders.begin(), m_visibleOrders.end(),
                                        [&](double o) { return std::abs(o - t.order) < 1e-9; });
        if (!wanted)
            continue;
        const style::SeriesStyle look = style::seriesStyle(colour++);
        const QColor c = look.colour;
        const size_t n = t.speed_rpm.size();
        auto *casing = new QwtPlotCurve(tr("Order %1").arg(t.order));
        casing->setPen(c, 1.5);
        casing->setSymbol(new QwtSymbol(look.marker, QBrush(c), QPen(c), QSize(5, 5)));
        casing->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        casing->setSamples(DisplayUnits::scaled(t.speed_rpm, xs, t.casingAmplitude_rad.size()),
                           DisplayUnits::scaled(t.casingAmplitude_rad, ys, n));
        casing->attach(this);
        if (m_ringVisible && !t.ringAmplitude_rad.empty()) {
            auto *ring = new QwtPlotCurve(tr("Order %1 ring").arg(t.order));
            ring->setItemAttribute(QwtPlotItem::Legend, false); // same colour as its casing
            ring->setPen(QPen(c, 1.5, Qt::DashLine));
            ring->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            ring->setSamples(DisplayUnits::scaled(t.speed_rpm, xs, t.ringAmplitude_rad.size()),
                             DisplayUnits::scaled(t.ringAmplitude_rad, ys, n));
            ring->attach(this);
        }
    }
    setFooter(m_ringVisible ? tr("solid with markers: casing, dashed: ring") : QString());
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    resetZoomBase();
}

QList<QwtPlot *> OrderTrackView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> OrderTrackView::createPrintCopy() const
{
    auto copy = std::make_unique<OrderTrackView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_visibleOrders = m_visibleOrders;
    copy->m_ringVisible = m_ringVisible;
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString OrderTrackView::dataCsv() const
{
    return FigureExporter::curvesToCsv(*this);
}

} // namespace torsion::widgets
