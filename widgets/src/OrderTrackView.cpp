#include <torsion/widgets/OrderTrackView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>
#include <limits>

namespace torsion::widgets {

namespace {

QVector<double> toQVector(const std::vector<double> &v, size_t n)
{
    return QVector<double>(v.begin(),
                           v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size())));
}

bool sameOrder(double a, double b)
{
    return std::abs(a - b) < 1e-9;
}

} // namespace

OrderTrackView::OrderTrackView(QWidget *parent) : PlotView(parent)
{
    setAxisTitles(tr("Engine speed [r/min]"), tr("Amplitude [rad]"));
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

void OrderTrackView::rebuild()
{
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
        casing->setSamples(toQVector(t.speed_rpm, t.casingAmplitude_rad.size()),
                           toQVector(t.casingAmplitude_rad, n));
        casing->attach(this);
        if (m_ringVisible && !t.ringAmplitude_rad.empty()) {
            // No legend entry of its own: hidden with its casing (SeriesLegend.h).
            auto *ring = new QwtPlotCurve(tr("Order %1 ring").arg(t.order));
            ring->setItemAttribute(QwtPlotItem::Legend, false); // same colour as its casing
            ring->setPen(QPen(c, 1.5, Qt::DashLine));
            ring->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            ring->setSamples(toQVector(t.speed_rpm, t.ringAmplitude_rad.size()),
                             toQVector(t.ringAmplitude_rad, n));
            ring->attach(this);
        }
    }
    setFooter(m_ringVisible ? tr("solid with markers: casing, dashed: ring") : QString());
}

void OrderTrackView::rebuildOverlay()
{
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
            curve->setSamples(toQVector(track->speed_rpm, y.size()),
                              toQVector(y, track->speed_rpm.size()));
            curve->attach(this);
        }
    }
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
    copy->m_hidden = m_hidden;
    copy->m_overlay = m_overlay;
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
