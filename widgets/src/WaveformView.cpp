#include <torsion/widgets/WaveformView.h>

#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QVBoxLayout>
#include <QwtPlotCurve>
#include <QwtScaleDiv>
#include <QwtScaleWidget>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>
#include <limits>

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

/// y at x by linear interpolation in the n ascending samples xAt(i) (the ends beyond them).
template <class X, class Y> double lookUp(size_t n, const X &xAt, const Y &yAt, double x)
{
    if (n == 0)
        return x;
    size_t hi = 0, end = n; // the first sample above x
    while (hi < end) {
        const size_t mid = hi + (end - hi) / 2;
        if (xAt(mid) <= x)
            hi = mid + 1;
        else
            end = mid;
    }
    if (hi == 0)
        return yAt(0);
    if (hi == n)
        return yAt(n - 1);
    const double f = (x - xAt(hi - 1)) / (xAt(hi) - xAt(hi - 1));
    return yAt(hi - 1) + f * (yAt(hi) - yAt(hi - 1));
}

/// The series of `y` against the run's time or (`angle`) its crank angle, sharing `pyramid`
/// when it was built from `y`.
LevelOfDetailSeries *seriesOf(const WaveformData &run, bool angle, const SharedVector &y,
                              const std::shared_ptr<const LevelOfDetailPyramid> &pyramid,
                              double yScale)
{
    constexpr size_t buckets = LevelOfDetailSeries::defaultBucketsWithoutMap;
    auto *series = angle && run.crankAngle_deg
                       ? new LevelOfDetailSeries(*run.crankAngle_deg, y, buckets, pyramid)
                       : new LevelOfDetailSeries(run.time_s, y, buckets, pyramid);
    series->setYScale(yScale);
    return series;
}

/// Pixels between two markers of an overlaid record; runs start their markers at different
/// offsets so that markers of neighbouring runs do not sit on each other.
constexpr int markersPerRecord = 24;

/// Markers of an overlaid record: `markersPerRecord` of its samples, evenly spaced in index and
/// shifted by a fraction of a spacing per run (`phase` in [0, 1)) so that runs' markers do not
/// sit on each other. Drawn above every record's line (a dense record hides the lines below).
QwtPlotCurve *makeMarkers(const WaveformData &run, bool angle, const SharedVector &y, double yScale,
                          const QwtSymbol &symbol, double phase)
{
    QVector<double> mx, my;
    const bool onAngle = angle && run.crankAngle_deg;
    size_t n = 0;
    if (y)
        n = onAngle ? y->size() : run.time_s ? std::min(run.time_s->size(), y->size()) : 0;
    for (int k = 0; k < markersPerRecord && n > 0; ++k) {
        const size_t i =
            std::min(static_cast<size_t>((k + phase) * double(n) / markersPerRecord), n - 1);
        mx.push_back(onAngle ? run.crankAngle_deg->at(i) : (*run.time_s)[i]);
        my.push_back((*y)[i] * yScale);
    }
    const QString &title = run.runName;
    auto *markers = new QwtPlotCurve(title); // same title: hidden with its record (SeriesLegend)
    markers->setStyle(QwtPlotCurve::NoCurve);
    markers->setSymbol(new QwtSymbol(symbol.style(), symbol.brush(), symbol.pen(), symbol.size()));
    markers->setItemAttribute(QwtPlotItem::Legend, false);
    markers->setItemAttribute(QwtPlotItem::AutoScale, false);
    markers->setZ(30.0);
    markers->setSamples(mx, my);
    return markers;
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
    m_link = new XAxisLink({m_casingPlot, m_ringPlot}, this);
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        p->setSyncCursorEnabled(true);
        connect(p, &PlotView::syncCursorPicked, this, [this](double x) {
            emit timeCursorPicked(onCrankAngle() ? timeAtCrankAngle(x) : x);
        });
        connect(p, &PlotView::cursorsCleared, this, &WaveformView::cursorsCleared);
    }
    rebuild();
}

WaveformView::~WaveformView()
{
    for (QwtPlotCurve *c : {m_casingCurve, m_ringCurve})
        if (!c->plot())
            delete c; // detached while overlaid
}

void WaveformView::buildLevelOfDetail(WaveformData &data)
{
    data.casingPyramid = std::make_shared<const LevelOfDetailPyramid>(data.casing_rad);
    data.ringPyramid = std::make_shared<const LevelOfDetailPyramid>(data.ring_rad);
}

void WaveformView::setData(const WaveformData &data)
{
    m_data = data;
    rebuild();
}

void WaveformView::setOverlay(std::vector<WaveformData> runs)
{
    m_overlay = std::move(runs);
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

double WaveformView::timeAtCrankAngle(double angle_deg) const
{
    const std::vector<double> &t = *m_data.time_s;
    const EvenlySpaced &a = *m_data.crankAngle_deg;
    return lookUp(
        t.size(), [&a](size_t i) { return a.at(i); }, [&t](size_t i) { return t[i]; }, angle_deg);
}

double WaveformView::crankAngleAtTime(double time_s) const
{
    const std::vector<double> &t = *m_data.time_s;
    const EvenlySpaced &a = *m_data.crankAngle_deg;
    return lookUp(
        t.size(), [&t](size_t i) { return t[i]; }, [&a](size_t i) { return a.at(i); }, time_s);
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
            v = crankAngleAtTime(v);
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->showSyncCursor(x, m_cursorLabel);
}

void WaveformView::rebuild()
{
    const bool angle = m_xAxis == XAxis::CrankAngle && m_data.crankAngle_deg.has_value();
    const QString xTitle = angle ? tr("Crank angle [deg]") : tr("Time [s]");
    const QString unit = m_units.angleUnit();
    m_casingPlot->setAxisTitles(xTitle, tr("φ casing [%1]").arg(unit));
    m_ringPlot->setAxisTitles(xTitle, tr("φ ring [%1]").arg(unit));
    m_casingPlot->setTitle(m_data.cycleMeanRemoved ? tr("Casing (cycle mean removed)")
                                                   : tr("Casing"));
    m_ringPlot->setTitle(m_data.cycleMeanRemoved ? tr("Inertia ring (cycle mean removed)")
                                                 : tr("Inertia ring"));
    // The single-run curves stay the view's; the overlay's are rebuilt.
    m_casingCurve->detach();
    m_ringCurve->detach();
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    if (isOverlaid()) {
        rebuildOverlay(angle);
    } else {
        for (PlotView *p : {m_casingPlot, m_ringPlot})
            p->insertLegend(nullptr);
        m_casingCurve->attach(m_casingPlot);
        m_ringCurve->attach(m_ringPlot);
        m_casingCurve->setData(
            seriesOf(m_data, angle, m_data.casing_rad, m_data.casingPyramid, m_units.angleScale()));
        m_ringCurve->setData(
            seriesOf(m_data, angle, m_data.ring_rad, m_data.ringPyramid, m_units.angleScale()));
    }
    // One replot per plot: the time cursor's (it places its lines, then replots).
    m_link->setSuspended(true);
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        p->setAxisAutoScale(QwtAxis::XBottom, true);
        p->setAxisAutoScale(QwtAxis::YLeft, true);
    }
    drawTimeCursor();
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        p->resetZoomBase();
    m_link->setSuspended(false);
}

void WaveformView::rebuildOverlay(bool angle)
{
    // A legend under each plot (each shows its channel's styles); a click hides the run in both.
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        PlotView *other = p == m_casingPlot ? m_ringPlot : m_casingPlot;
        installSeriesLegend(
            *p, QwtPlot::BottomLegend, m_hidden, [this, other](const QString &title, bool visible) {
                for (QwtPlotItem *item : other->itemList(QwtPlotItem::Rtti_PlotCurve))
                    if (item->title().text() == title)
                        item->setVisible(visible);
                applyHiddenSeries(*other, m_hidden); // its check marks
                other->replot();
            });
    }
    for (size_t r = 0; r < m_overlay.size(); ++r) {
        const WaveformData &run = m_overlay[r];
        const int i = static_cast<int>(r);
        for (int channel = 0; channel < 2; ++channel) {
            const style::SeriesStyle look = style::seriesStyle(2 * i + channel);
            auto *curve = new LevelOfDetailCurve(run.runName);
            curve->setPen(QPen(look.colour, 0.0, look.line));
            curve->setSymbol(
                new QwtSymbol(look.marker, QBrush(look.colour), QPen(look.colour), QSize(7, 7)));
            curve->setSymbolSpacing(std::numeric_limits<double>::infinity()); // legend only
            curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
            curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
            curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
            curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
            curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
            const SharedVector &y = channel == 0 ? run.casing_rad : run.ring_rad;
            curve->setData(seriesOf(run, angle, y,
                                    channel == 0 ? run.casingPyramid : run.ringPyramid,
                                    m_units.angleScale()));
            PlotView *plot = channel == 0 ? m_casingPlot : m_ringPlot;
            curve->attach(plot);
            makeMarkers(run, angle, y, m_units.angleScale(), *curve->symbol(),
                        std::fmod(i * 0.37, 1.0))
                ->attach(plot);
        }
    }
    for (PlotView *p : {m_casingPlot, m_ringPlot})
        applyHiddenSeries(*p, m_hidden);
}

QList<QwtPlot *> WaveformView::figurePlots()
{
    return {m_casingPlot, m_ringPlot};
}

std::unique_ptr<QWidget> WaveformView::createPrintCopy() const
{
    auto copy = std::make_unique<WaveformView>();
    copy->setDisplayUnits(m_units);
    copy->m_hidden = m_hidden;
    copy->m_overlay = m_overlay;
    copy->setData(m_data);
    copy->setXAxis(m_xAxis);
    copy->m_link->setSuspended(true);
    copy->m_casingPlot->copyViewStateFrom(*m_casingPlot);
    copy->m_ringPlot->copyViewStateFrom(*m_ringPlot);
    copy->m_link->setSuspended(false);
    return copy;
}

QString WaveformView::dataCsv() const
{
    QString out;
    const bool hasAngle = m_data.crankAngle_deg.has_value();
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
        if (hasAngle)
            out += QString::number(m_data.crankAngle_deg->at(i), 'g', 8) + QLatin1Char(',');
        out += QString::number(m_units.angleFrom_rad((*m_data.casing_rad)[i]), 'g', 8) +
               QLatin1Char(',') +
               QString::number(m_units.angleFrom_rad((*m_data.ring_rad)[i]), 'g', 8) +
               QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
