#include <torsion/widgets/WaveformView.h>

#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QVBoxLayout>
#include <QwtPlotCurve>
#include <QwtScaleDiv>
#include <QwtScaleWidget>

#include <algorithm>

namespace torsion::widgets {

namespace {

QwtPlotCurve *makeWaveCurve(const QString &title, const QColor &colour, PlotView *plot)
{
    auto *curve = new LevelOfDetailCurve(title);
    curve->setPen(colour, 0.0);
    curve->setStyle(QwtPlotCurve::Lines);
    // LevelOfDetailCurve exposes per pixel column what Qwt's aggressive filter would keep; the
    // filter still runs (on a few thousand points) and rounds exactly as for all samples.
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->attach(plot);
    return curve;
}

/// y at x by linear interpolation in the ascending samples xs (the ends beyond them).
double lookUp(const std::vector<double> &xs, const std::vector<double> &ys, double x)
{
    const size_t n = std::min(xs.size(), ys.size());
    if (n == 0)
        return x;
    const auto hi =
        size_t(std::upper_bound(xs.begin(), xs.begin() + std::ptrdiff_t(n), x) - xs.begin());
    if (hi == 0)
        return ys.front();
    if (hi == n)
        return ys[n - 1];
    const double f = (x - xs[hi - 1]) / (xs[hi] - xs[hi - 1]);
    return ys[hi - 1] + f * (ys[hi] - ys[hi - 1]);
}

} // namespace

WaveformView::WaveformView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    m_casingPlot = new PlotView(this);
    m_ringPlot = new PlotView(this);
    m_casingPlot->setObjectName(QStringLiteral("casingWaveform"));
    m_ringPlot->setObjectName(QStringLiteral("ringWaveform"));
    m_casingPlot->setTitle(tr("Casing"));
    m_ringPlot->setTitle(tr("Inertia ring"));
    // The plot titles name the channels: no legend, more room for the signal.
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->insertLegend(nullptr);
    layout->addWidget(m_casingPlot);
    layout->addWidget(m_ringPlot);
    m_casingCurve = makeWaveCurve(tr("Casing"), style::casingColour(), m_casingPlot);
    m_ringCurve = makeWaveCurve(tr("Ring"), style::ringColour(), m_ringPlot);
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        connect(p, &PlotView::pointerTextChanged, this, &WaveformView::pointerTextChanged);
    linkXAxis(m_casingPlot, m_ringPlot);
    linkXAxis(m_ringPlot, m_casingPlot);
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        p->setSyncCursorEnabled(true);
        connect(p, &PlotView::syncCursorPicked, this, [this](double x) {
            emit timeCursorPicked(onCrankAngle() ? lookUp(*m_data.crankAngle_deg, *m_data.time_s, x)
                                                 : x);
        });
        connect(p, &PlotView::cursorsCleared, this, &WaveformView::cursorsCleared);
    }
    rebuild();
}

WaveformView::~WaveformView() = default;

void WaveformView::linkXAxis(PlotView *from, PlotView *to)
{
    connect(from->axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
            [this, from, to] {
                if (m_syncing)
                    return;
                m_syncing = true;
                const QwtScaleDiv &div = from->axisScaleDiv(QwtAxis::XBottom);
                to->setAxisScale(QwtAxis::XBottom, div.lowerBound(), div.upperBound());
                to->replot();
                m_syncing = false;
            });
}

void WaveformView::setData(const WaveformData &data)
{
    m_data = data;
    rebuild();
}

void WaveformView::setXAxis(XAxis axis)
{
    if (axis == m_xAxis)
        return;
    m_xAxis = axis;
    rebuild();
}

void WaveformView::setDisplayUnits(const DisplayUnits &units)
{
    if (units == m_units)
        return;
    m_units = units;
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->setDisplayUnits(units);
    rebuild();
}

bool WaveformView::onCrankAngle() const
{
    return m_xAxis == XAxis::CrankAngle && m_data.crankAngle_deg && m_data.time_s;
}

void WaveformView::showTimeCursor(const std::vector<double> &times_s, const QString &label)
{
    m_cursorTimes = times_s;
    m_cursorLabel = label;
    drawTimeCursor();
}

void WaveformView::drawTimeCursor()
{
    std::vector<double> x = m_cursorTimes;
    if (onCrankAngle())
        for (double &v : x)
            v = lookUp(*m_data.time_s, *m_data.crankAngle_deg, v);
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->showSyncCursor(x, m_cursorLabel);
}

void WaveformView::rebuild()
{
    const bool angle = m_xAxis == XAxis::CrankAngle && m_data.crankAngle_deg;
    const SharedVector x = angle ? m_data.crankAngle_deg : m_data.time_s;
    const QString xTitle = angle ? tr("Crank angle [deg]") : tr("Time [s]");
    const QString unit = m_units.angleUnit();
    m_casingPlot->setAxisTitles(xTitle, tr("φ casing [%1]").arg(unit));
    m_ringPlot->setAxisTitles(xTitle, tr("φ ring [%1]").arg(unit));
    m_casingPlot->setTitle(m_data.cycleMeanRemoved ? tr("Casing (cycle mean removed)")
                                                   : tr("Casing"));
    m_ringPlot->setTitle(m_data.cycleMeanRemoved ? tr("Inertia ring (cycle mean removed)")
                                                 : tr("Inertia ring"));
    for (auto [curve, y] :
         {std::pair{m_casingCurve, m_data.casing_rad}, std::pair{m_ringCurve, m_data.ring_rad}}) {
        auto *series = new LevelOfDetailSeries(x, y);
        series->setYScale(m_units.angleScale());
        curve->setData(series);
    }
    m_syncing = true;
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        p->setAxisAutoScale(QwtAxis::XBottom, true);
        p->setAxisAutoScale(QwtAxis::YLeft, true);
        p->replot();
        p->resetZoomBase();
    }
    m_syncing = false;
    drawTimeCursor();
}

QList<QwtPlot *> WaveformView::figurePlots()
{
    return {m_casingPlot, m_ringPlot};
}

std::unique_ptr<QWidget> WaveformView::createPrintCopy() const
{
    auto copy = std::make_unique<WaveformView>();
    copy->setDisplayUnits(m_units);
    copy->setData(m_data);
    copy->setXAxis(m_xAxis);
    copy->m_syncing = true;
    copy->m_casingPlot->copyViewStateFrom(*m_casingPlot);
    copy->m_ringPlot->copyViewStateFrom(*m_ringPlot);
    copy->m_syncing = false;
    return copy;
}

QString WaveformView::dataCsv() const
{
    QString out;
    const bool hasAngle = m_data.crankAngle_deg != nullptr;
    out += (hasAngle ? QStringLiteral("time [s],crank angle [deg],casing [%1],ring [%1]\n")
                     : QStringLiteral("time [s],casing [%1],ring [%1]\n"))
               .arg(m_units.angleUnit());
    if (!m_data.time_s || !m_data.casing_rad || !m_data.ring_rad)
        return out;
    const size_t n =
        std::min({m_data.time_s->size(), m_data.casing_rad->size(), m_data.ring_rad->size()});
    out.reserve(static_cast<qsizetype>(n * 48));
    for (size_t i = 0; i < n; ++i) {
        out += QString::number((*m_data.time_s)[i], 'g', 10) + QLatin1Char(',');
        if (hasAngle && i < m_data.crankAngle_deg->size())
            out += QString::number((*m_data.crankAngle_deg)[i], 'g', 8) + QLatin1Char(',');
        out += QString::number(m_units.angleFrom_rad((*m_data.casing_rad)[i]), 'g', 8) +
               QLatin1Char(',') +
               QString::number(m_units.angleFrom_rad((*m_data.ring_rad)[i]), 'g', 8) +
               QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
