#include <torsion/widgets/OrderTrackView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>
#include <limits>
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

bool sameOrder(double a, double b)
{
    return std::abs(a - b) < 1e-9;
}

} // namespace

OrderTrackView::OrderTrackView(QWidget *parent) : PlotView(parent)
{
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    setSyncCursorEnabled(true);
    installSeriesLegend(*this, QwtPlot::BottomLegend, m_hidden);
    rebuild();
}

OrderTrackView::~OrderTrackView() = default;

void OrderTrackView::setData(const OrderTrackData &data)
{
    m_data = data;
    rebuild();
}

void OrderTrackView::setOverlay(std::vector<OrderTrackData> runs)
{
    m_overlay = std::move(runs);
    rebuild();
}

double OrderTrackView::overlayOrder() const
{
    for (double wanted : m_visibleOrders)
        for (const OrderTrackData &run : m_overlay)
            for (const OrderTrackData::Track &t : run.tracks)
                if (sameOrder(t.order, wanted))
                    return t.order;
    if (m_visibleOrders.empty())
        for (const OrderTrackData &run : m_overlay)
            if (!run.tracks.empty())
                return run.tracks.front().order;
    return std::numeric_limits<double>::quiet_NaN();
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
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    if (isOverlaid())
        rebuildOverlay();
    else
        rebuildSingle();
    applyHiddenSeries(*this, m_hidden);
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    resetZoomBase();
}

void OrderTrackView::rebuildSingle()
{
    const double xs = displayUnits().speedScale(), ys = displayUnits().angleScale();
    int colour = 0;
    for (const OrderTrackData::Track &t : m_data.tracks) {
        const bool wanted =
            m_visibleOrders.empty() || std::any_of(m_visibleOrders.begin(), m_visibleOrders.end(),
                                                   [&](double o) { return sameOrder(o, t.order); });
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
            // No legend entry of its own: hidden with its casing (SeriesLegend.h).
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
}

void OrderTrackView::rebuildOverlay()
{
    const double xs = displayUnits().speedScale(), ys = displayUnits().angleScale();
    const double order = overlayOrder();
    for (size_t r = 0; r < m_overlay.size(); ++r) {
        const OrderTrackData &run = m_overlay[r];
        const auto track =
            std::find_if(run.tracks.begin(), run.tracks.end(),
                         [order](const auto &t) { return sameOrder(t.order, order); });
        if (track == run.tracks.end())
            continue;
        for (int channel = 0; channel < (m_ringVisible ? 2 : 1); ++channel) {
            const std::vector<double> &y =
                channel == 0 ? track->casingAmplitude_rad : track->ringAmplitude_rad;
            if (y.empty())
                continue;
            const int series = 2 * static_cast<int>(r) + channel;
            const style::SeriesStyle look = style::seriesStyle(series);
            auto *curve = new LevelOfDetailCurve(
                (channel == 0 ? tr("%1 casing") : tr("%1 ring")).arg(run.runName));
            curve->setPen(QPen(look.colour, 1.5, look.line));
            curve->setSymbol(
                new QwtSymbol(look.marker, QBrush(look.colour), QPen(look.colour), QSize(7, 7)));
            // A run-up has a point every few r/min: markers every 40 pixels keep the dash
            // patterns visible, each series starting elsewhere so that markers do not stack.
            curve->setSymbolSpacing(40.0, std::fmod(series * 7.0, 40.0));
            curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
            curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
            curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            curve->setSamples(DisplayUnits::scaled(track->speed_rpm, xs, y.size()),
                              DisplayUnits::scaled(y, ys, track->speed_rpm.size()));
            curve->attach(this);
        }
    }
    setAxisVisible(QwtAxis::YRight, false); // the overlay compares amplitudes only
    setFooter(std::isfinite(order)
                  ? tr("Order %1 of %2 runs overlaid").arg(order).arg(m_overlay.size())
                  : tr("None of the overlaid runs has a track of the chosen orders"));
}

QList<QwtPlot *> OrderTrackView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> OrderTrackView::createPrintCopy() const
{
    auto copy = std::make_unique<OrderTrackView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_hidden = m_hidden;
    copy->m_overlay = m_overlay;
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
