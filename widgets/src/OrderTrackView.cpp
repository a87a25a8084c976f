#include <torsion/widgets/OrderTrackView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace torsion::widgets {

namespace {

/// Phase [rad] -> [deg] of the first `n` values (phases stay in degrees whatever the units).
QVector<double> degrees(const std::vector<double> &phase_rad, size_t n)
{
    QVector<double> out;
    for (size_t i = 0; i < std::min(n, phase_rad.size()); ++i)
        out.push_back(phase_rad[i] * 180.0 / std::numbers::pi);
    return out;
}

/// A phase curve on the right axis; `speedScale` converts r/min to the shown speed unit.
void addPhase(QwtPlot *plot, const QString &title, const std::vector<double> &speed_rpm,
              double speedScale, const std::vector<double> &phase_rad, const QColor &colour,
              QwtSymbol::Style shape, bool legend)
{
    if (phase_rad.empty())
        return;
    auto *c = new QwtPlotCurve(title);
    c->setStyle(QwtPlotCurve::NoCurve);
    c->setSymbol(new QwtSymbol(shape, QBrush(Qt::white), QPen(colour, 1.2), QSize(6, 6)));
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setItemAttribute(QwtPlotItem::Legend, legend);
    c->setYAxis(QwtAxis::YRight);
    const QVector<double> y = degrees(phase_rad, speed_rpm.size());
    c->setSamples(DisplayUnits::scaled(speed_rpm, speedScale, size_t(y.size())), y);
    c->attach(plot);
}

} // namespace

OrderTrackView::OrderTrackView(QWidget *parent) : PlotView(parent)
{
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    setSyncCursorEnabled(true);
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

void OrderTrackView::setPhaseVisible(bool visible)
{
    m_phaseVisible = visible;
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
        if (m_phaseVisible) {
            addPhase(this, tr("Order %1 phase [deg]").arg(t.order), t.speed_rpm, xs,
                     t.casingPhase_rad, c, QwtSymbol::Ellipse, true);
            if (m_ringVisible)
                addPhase(this, tr("Order %1 ring phase [deg]").arg(t.order), t.speed_rpm, xs,
                         t.ringPhase_rad, c, QwtSymbol::Triangle, false);
        }
    }
    setAxisVisible(QwtAxis::YRight, m_phaseVisible);
    setAxisScale(QwtAxis::YRight, -180.0, 180.0, 90.0);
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
    copy->m_phaseVisible = m_phaseVisible;
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString OrderTrackView::dataCsv() const
{
    return FigureExporter::curvesToCsv(*this);
}

} // namespace torsion::widgets
