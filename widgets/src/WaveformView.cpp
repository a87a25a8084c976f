#include <torsion/widgets/WaveformView.h>

#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/SeriesAdapter.h>
#include <torsion/widgets/ViewStyle.h>

#include <QVBoxLayout>
#include <QwtPlotCurve>
#include <QwtScaleDiv>
#include <QwtScaleWidget>

#include <algorithm>
#include <array>
#include <cmath>

namespace torsion::widgets {

namespace {

QwtPlotCurve *makeWaveCurve(const QString &title, const QColor &colour, PlotView *plot)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setPen(colour, 0.0);
    curve->setStyle(QwtPlotCurve::Lines);
    // The per-pixel-column reduction keeps 10 M samples interactive; it only acts on integer
    // (screen/raster) devices, vector export paints every sample.
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->attach(plot);
    return curve;
}

/// Print level of detail: Qwt's FilterPointsAggressive acts only on integer (raster) devices,
/// so a vector export would write every sample (10 M samples = hundreds of MB of SVG). The same
/// reduction Qwt applies on screen - per x bucket the first, min, max and last sample, in their
/// original order - keeps the drawn envelope identical at print resolution.
std::pair<SharedVector, SharedVector> reduceForPrint(const std::vector<double> &x,
                                                     const std::vector<double> &y, double x0,
                                                     double x1, size_t buckets)
{
    auto xs = std::make_shared<std::vector<double>>();
    auto ys = std::make_shared<std::vector<double>>();
    const size_t n = std::min(x.size(), y.size());
    const auto begin =
        size_t(std::lower_bound(x.begin(), x.begin() + std::ptrdiff_t(n), x0) - x.begin());
    const auto end =
        size_t(std::upper_bound(x.begin(), x.begin() + std::ptrdiff_t(n), x1) - x.begin());
    const double width = (x1 - x0) / double(buckets);
    size_t i = begin > 0 ? begin - 1 : 0; // one sample either side keeps the edges drawn
    const size_t last = std::min(n, end + 1);
    while (i < last) {
        const double bucketEnd = x0 + width * (std::floor((x[i] - x0) / width) + 1.0);
        size_t lo = i, hi = i, j = i;
        for (; j < last && x[j] < bucketEnd; ++j) {
            if (y[j] < y[lo])
                lo = j;
            if (y[j] > y[hi])
                hi = j;
        }
        const size_t end_j = j > i ? j - 1 : i;
        std::array<size_t, 4> keep{i, lo, hi, end_j};
        std::sort(keep.begin(), keep.end());
        for (size_t k = 0; k < keep.size(); ++k)
            if (k == 0 || keep[k] != keep[k - 1]) {
                xs->push_back(x[keep[k]]);
                ys->push_back(y[keep[k]]);
            }
        i = std::max(j, i + 1);
    }
    return {xs, ys};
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

void WaveformView::rebuild()
{
    const bool angle = m_xAxis == XAxis::CrankAngle && m_data.crankAngle_deg;
    const SharedVector x = angle ? m_data.crankAngle_deg : m_data.time_s;
    const QString xTitle = angle ? tr("Crank angle [deg]") : tr("Time [s]");
    m_casingPlot->setAxisTitles(xTitle, tr("φ casing [rad]"));
    m_ringPlot->setAxisTitles(xTitle, tr("φ ring [rad]"));
    m_casingCurve->setData(new SeriesAdapter(x, m_data.casing_rad));
    m_ringCurve->setData(new SeriesAdapter(x, m_data.ring_rad));
    m_syncing = true;
    for (PlotView *p : {m_casingPlot, m_ringPlot}) {
        p->setAxisAutoScale(QwtAxis::XBottom, true);
        p->setAxisAutoScale(QwtAxis::YLeft, true);
        p->replot();
        p->resetZoomBase();
    }
    m_syncing = false;
}

QList<QwtPlot *> WaveformView::figurePlots()
{
    return {m_casingPlot, m_ringPlot};
}

std::unique_ptr<QWidget> WaveformView::createPrintCopy() const
{
    auto copy = std::make_unique<WaveformView>();
    copy->setData(m_data);
    copy->setXAxis(m_xAxis);
    copy->m_syncing = true;
    copy->m_casingPlot->copyViewStateFrom(*m_casingPlot);
    copy->m_ringPlot->copyViewStateFrom(*m_ringPlot);
    copy->m_syncing = false;
    const bool angle = m_xAxis == XAxis::CrankAngle && m_data.crankAngle_deg;
    const SharedVector x = angle ? m_data.crankAngle_deg : m_data.time_s;
    constexpr size_t printBuckets = 4000; // finer than a 190 mm figure at 600 dpi needs
    if (x && m_data.casing_rad && m_data.ring_rad && x->size() > 4 * printBuckets) {
        const QwtScaleDiv &div = m_casingPlot->axisScaleDiv(QwtAxis::XBottom);
        const auto [xc, yc] = reduceForPrint(*x, *m_data.casing_rad, div.lowerBound(),
                                             div.upperBound(), printBuckets);
        const auto [xr, yr] =
            reduceForPrint(*x, *m_data.ring_rad, div.lowerBound(), div.upperBound(), printBuckets);
        copy->m_casingCurve->setData(new SeriesAdapter(xc, yc));
        copy->m_ringCurve->setData(new SeriesAdapter(xr, yr));
    }
    return copy;
}

QString WaveformView::dataCsv() const
{
    QString out;
    const bool hasAngle = m_data.crankAngle_deg != nullptr;
    out += hasAngle ? QStringLiteral("time [s],crank angle [deg],casing [rad],ring [rad]\n")
                    : QStringLiteral("time [s],casing [rad],ring [rad]\n");
    if (!m_data.time_s || !m_data.casing_rad || !m_data.ring_rad)
        return out;
    const size_t n =
        std::min({m_data.time_s->size(), m_data.casing_rad->size(), m_data.ring_rad->size()});
    out.reserve(static_cast<qsizetype>(n * 48));
    for (size_t i = 0; i < n; ++i) {
        out += QString::number((*m_data.time_s)[i], 'g', 10) + QLatin1Char(',');
        if (hasAngle && i < m_data.crankAngle_deg->size())
            out += QString::number((*m_data.crankAngle_deg)[i], 'g', 8) + QLatin1Char(',');
        out += QString::number((*m_data.casing_rad)[i], 'g', 8) + QLatin1Char(',') +
               QString::number((*m_data.ring_rad)[i], 'g', 8) + QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
