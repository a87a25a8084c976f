#include <torsion/widgets/MeasuredComputedView.h>

#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QSplitter>
#include <QVBoxLayout>
#include <QwtIntervalSymbol>
#include <QwtLegend>
#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtPlotMarker>
#include <QwtSymbol>
#include <QwtText>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

namespace {

/// 1-sigma bars at (x[i], y[i] +- sigma[i]) in the display scales; points without a sigma are
/// left out.
QwtPlotIntervalCurve *errorBars(const QString &title, const std::vector<double> &x,
                                const std::vector<double> &y, const std::vector<double> &sigma,
                                double xs, double ys, const QColor &colour)
{
    QVector<QwtIntervalSample> bars;
    for (std::size_t i = 0; i < x.size() && i < y.size() && i < sigma.size(); ++i)
        if (std::isfinite(sigma[i]))
            bars.push_back({x[i] * xs, ys * (y[i] - sigma[i]), ys * (y[i] + sigma[i])});
    auto *errors = new QwtPlotIntervalCurve(title);
    errors->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto *bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
    bar->setWidth(5);
    bar->setPen(QPen(colour, 1.0));
    errors->setSymbol(bar);
    errors->setItemAttribute(QwtPlotItem::Legend, false);
    errors->setSamples(bars);
    return errors;
}

/// Open markers at (x[i], y[i]) in the display scales: a run-up has a block every few r/min,
/// and filled markers that close would hide the computed line under them.
QwtPlotCurve *markers(const QString &title, const std::vector<double> &x,
                      const std::vector<double> &y, double xs, double ys, const QColor &colour,
                      QwtSymbol::Style shape)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setStyle(QwtPlotCurve::NoCurve);
    curve->setSymbol(new QwtSymbol(shape, Qt::NoBrush, QPen(colour, 1.2), QSize(7, 7)));
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    curve->setSamples(DisplayUnits::scaled(x, xs, y.size()), DisplayUnits::scaled(y, ys, x.size()));
    curve->setZ(30.0);
    return curve;
}

QString csvNumber(const std::vector<double> &v, std::size_t i, double scale)
{
    return i < v.size() && std::isfinite(v[i]) ? QString::number(v[i] * scale, 'g', 8) : QString();
}

} // namespace

MeasuredComputedView::MeasuredComputedView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // The user shares the height out; at first the amplitude gets the most.
    auto *split = new QSplitter(Qt::Vertical, this);
    split->setChildrenCollapsible(false);
    m_response = new PlotView(split);
    m_residual = new PlotView(split);
    m_loads = new ShaftLoadView(split);
    m_loads->setVisible(m_loadsVisible);
    split->setSizes({400, 260, 340}); // proportions: the splitter scales them to its height
    layout->addWidget(split);
    for (PlotView *p : {m_response, m_residual, static_cast<PlotView *>(m_loads)}) {
        p->setSyncCursorEnabled(true); // x is engine speed
        connect(p, &PlotView::pointerTextChanged, this, &MeasuredComputedView::pointerTextChanged);
    }
    // The lower plots are short: their y-axis titles in a smaller, regular font so that they fit
    // beside the canvas (the title text changes later keep this font).
    for (PlotView *p : {m_residual, static_cast<PlotView *>(m_loads)}) {
        QwtText title = p->axisTitle(QwtAxis::YLeft);
        QFont font = title.font();
        font.setBold(false);
        font.setPointSizeF(0.85 * font.pointSizeF());
        title.setFont(font);
        p->setAxisTitle(QwtAxis::YLeft, title);
    }
    // A shaft line has a dozen shafts: their legend beside the plot, not under it.
    m_loads->insertLegend(new QwtLegend, QwtPlot::RightLegend);
    m_link = new XAxisLink({m_response, m_residual, m_loads}, this);
    rebuild();
}

MeasuredComputedView::~MeasuredComputedView() = default;

void MeasuredComputedView::setData(const MeasuredComputedData &data)
{
    m_data = data;
    rebuild();
}

void MeasuredComputedView::setLoadQuantity(ShaftLoadView::Quantity quantity)
{
    m_loads->setQuantity(quantity);
}

void MeasuredComputedView::setLoadsVisible(bool visible)
{
    m_loadsVisible = visible;
    m_loads->setVisible(visible);
}

void MeasuredComputedView::setDisplayUnits(const DisplayUnits &units)
{
    m_units = units;
    m_link->setSuspended(true);
    for (PlotView *p : {m_response, m_residual, static_cast<PlotView *>(m_loads)})
        p->setDisplayUnits(units); // the load view rebuilds itself
    m_link->setSuspended(false);
    rebuild();
}

void MeasuredComputedView::rebuild()
{

    m_link->setSuspended(true);
    drawResponse();
    drawResidual();
    m_loads->setData(m_data.loads);
    m_residual->setVisible(!m_data.measuredChannel.isEmpty());
    for (PlotView *p : {m_response, m_residual}) {
        p->setAxisAutoScale(QwtAxis::XBottom, true);
        p->setAxisAutoScale(QwtAxis::YLeft, true);
        p->replot();
        p->resetZoomBase();
    }
    m_link->setSuspended(false);
}

void MeasuredComputedView::drawResponse()
{
    PlotView &plot = *m_response;
    const double xs = m_units.speedScale(), ys = m_units.angleScale();
    plot.setAxisTitles(tr("Engine speed [%1]").arg(m_units.speedUnit()),
                       tr("Amplitude [%1]").arg(m_units.angleUnit()));
    plot.detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot.detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
    if (m_data.speed_rpm.empty()) {
        plot.setTitle(tr("Measured vs computed"));
        plot.setFooter(m_data.note);
        return;
    }
    const bool measured = !m_data.measuredChannel.isEmpty();
    plot.setTitle(tr("%1, order %2 at %3").arg(m_data.runName).arg(m_data.order).arg(m_data.place));
    plot.setFooter(measured ? tr("markers: measured (%1) ±1σ; line: computed with %2, bands ±1σ "
                                 "and ±2σ")
                                  .arg(m_data.measuredChannel, m_data.computedFrom)
                            : tr("not measured at %1: computed with %2 only, bands ±1σ and ±2σ")
                                  .arg(m_data.place, m_data.computedFrom));
    const style::SeriesStyle measuredLook = style::seriesStyle(0);
    const style::SeriesStyle computedLook = style::seriesStyle(1);
    attachSigmaBands(plot, m_data.curveSpeed_rpm, m_data.curve_rad, m_data.curveStdErr_rad, xs, ys,
                     computedLook.colour, tr("computed ±%1σ"), true);
    auto *computed = new QwtPlotCurve(tr("computed"));
    computed->setPen(QPen(computedLook.colour, 1.5, computedLook.line));
    computed->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    computed->setZ(35.0); // over the markers: the line stays visible
    computed->setSamples(DisplayUnits::scaled(m_data.curveSpeed_rpm, xs, m_data.curve_rad.size()),
                         DisplayUnits::scaled(m_data.curve_rad, ys, m_data.curveSpeed_rpm.size()));
    computed->attach(&plot);
    if (measured) {
        errorBars(tr("measured ±1σ"), m_data.speed_rpm, m_data.measured_rad,
                  m_data.measuredStdErr_rad, xs, ys, measuredLook.colour)
            ->attach(&plot);
        markers(tr("measured"), m_data.speed_rpm, m_data.measured_rad, xs, ys, measuredLook.colour,
                measuredLook.marker)
            ->attach(&plot);
    }
}

void MeasuredComputedView::drawResidual()
{
    PlotView &plot = *m_residual;
    const double xs = m_units.speedScale(), ys = m_units.angleScale();
    plot.setAxisTitles(tr("Engine speed [%1]").arg(m_units.speedUnit()),
                       tr("Residual [%1]").arg(m_units.angleUnit()));
    plot.detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    plot.detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
    plot.detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    if (m_data.residual_rad.empty()) {
        plot.setTitle(QString());
        return;
    }
    plot.setTitle(tr("Residual: RMS %1 %2 (%3 %)")
                      .arg(m_data.residualRms_rad * ys, 0, 'g', 3)
                      .arg(m_units.angleUnit())
                      .arg(100.0 * m_data.residualRmsRelative, 0, 'g', 2));
    plot.setToolTip(tr("Bars: ±1σ of measured and computed together; the percentage is the RMS "
                       "residual relative to the RMS measured amplitude"));
    auto *zero = new QwtPlotMarker;
    zero->setLineStyle(QwtPlotMarker::HLine);
    zero->setLinePen(QPen(Qt::black, 1.0, Qt::DashLine));
    zero->setYValue(0.0);
    zero->attach(&plot);
    const style::SeriesStyle look = style::seriesStyle(0);
    errorBars(tr("residual ±1σ"), m_data.speed_rpm, m_data.residual_rad, m_data.residualStdErr_rad,
              xs, ys, look.colour)
        ->attach(&plot);
    markers(tr("residual"), m_data.speed_rpm, m_data.residual_rad, xs, ys, look.colour, look.marker)
        ->attach(&plot);
}

QList<QwtPlot *> MeasuredComputedView::figurePlots()
{
    QList<QwtPlot *> plots{m_response};
    if (!m_data.measuredChannel.isEmpty())
        plots.push_back(m_residual);
    if (m_loadsVisible)
        plots.push_back(m_loads);
    return plots;
}

std::unique_ptr<QWidget> MeasuredComputedView::createPrintCopy() const
{
    auto copy = std::make_unique<MeasuredComputedView>();
    copy->setDisplayUnits(m_units);
    copy->setLoadQuantity(m_loads->quantity());
    copy->setLoadsVisible(m_loadsVisible);
    copy->setData(m_data);
    copy->m_link->setSuspended(true);
    copy->m_response->copyViewStateFrom(*m_response);
    copy->m_residual->copyViewStateFrom(*m_residual);
    copy->m_loads->copyViewStateFrom(*m_loads);
    copy->m_link->setSuspended(false);
    return copy;
}

QString MeasuredComputedView::dataCsv() const
{
    const QString a = m_units.angleUnit();
    QString out = QStringLiteral("speed [%1],measured [%2],measured sigma [%2],computed [%2],"
                                 "computed sigma [%2],residual [%2],residual sigma [%2]\n")
                      .arg(m_units.speedUnit(), a);
    const double ys = m_units.angleScale();
    for (std::size_t i = 0; i < m_data.speed_rpm.size(); ++i)
        out += QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                   .arg(m_units.speedFrom_rpm(m_data.speed_rpm[i]), 0, 'g', 8)
                   .arg(csvNumber(m_data.measured_rad, i, ys),
                        csvNumber(m_data.measuredStdErr_rad, i, ys),
                        csvNumber(m_data.computed_rad, i, ys),
                        csvNumber(m_data.computedStdErr_rad, i, ys),
                        csvNumber(m_data.residual_rad, i, ys),
                        csvNumber(m_data.residualStdErr_rad, i, ys));
    return out;
}

} // namespace torsion::widgets
