#include <torsion/widgets/OrderSpectrumView.h>

#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtScaleDiv>
#include <QwtSymbol>

#include <cmath>
#include <numbers>

namespace torsion::widgets {

namespace {

QwtPlotCurve *makeSticks(const QString &title, const QColor &colour, QwtPlot *plot)
{
    auto *c = new QwtPlotCurve(title);
    c->setStyle(QwtPlotCurve::Sticks);
    c->setBaseline(0.0);
    c->setPen(colour, 2.0);
    c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(6, 6)));
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->attach(plot);
    return c;
}

QwtPlotCurve *makePhase(const QString &title, const QColor &colour, QwtPlot *plot)
{
    auto *c = new QwtPlotCurve(title);
    c->setStyle(QwtPlotCurve::NoCurve);
    c->setSymbol(
        new QwtSymbol(QwtSymbol::Diamond, QBrush(Qt::white), QPen(colour, 1.5), QSize(7, 7)));
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setYAxis(QwtAxis::YRight);
    c->attach(plot);
    return c;
}

} // namespace

OrderSpectrumView::OrderSpectrumView(QWidget *parent) : PlotView(parent)
{
    m_casing = makeSticks(tr("Casing"), style::casingColour(), this);
    m_ring = makeSticks(tr("Ring"), style::ringColour(), this);
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    m_casingPhase = makePhase(tr("Casing phase"), style::casingColour(), this);
    m_ringPhase = makePhase(tr("Ring phase"), style::ringColour(), this);
    rebuild();
}

OrderSpectrumView::~OrderSpectrumView() = default;

void OrderSpectrumView::setData(const OrderSpectrumData &data)
{
    m_data = data;
    rebuild();
}

void OrderSpectrumView::setPhaseVisible(bool visible)
{
    m_phaseVisible = visible;
    rebuild();
}

void OrderSpectrumView::rebuild()
{
    const auto shifted = [](const std::vector<double> &orders, double dx) {
        QVector<double> out;
        out.reserve(static_cast<qsizetype>(orders.size()));
        for (double o : orders)
            out.push_back(o + dx);
        return out;
    };
    const DisplayUnits &units = displayUnits();
    setAxisTitles(tr("Engine order [-]"), tr("Amplitude [%1]").arg(units.angleUnit()));
    const double scale = units.angleScale();
    const size_t n = m_data.order.size();
    const QVector<double> xc = shifted(m_data.order, -stickOffset);
    const QVector<double> xr = shifted(m_data.order, +stickOffset);
    const QVector<double> yc = DisplayUnits::scaled(m_data.casingAmplitude_rad, scale, n);
    const QVector<double> yr = DisplayUnits::scaled(m_data.ringAmplitude_rad, scale, n);
    m_casing->setSamples(xc.first(yc.size()), yc);
    m_ring->setSamples(xr.first(yr.size()), yr);

    // Phases keep degrees, +-180 (a position on the cycle, like the crank angle).
    const double toDeg = 180.0 / std::numbers::pi;
    const QVector<double> pc = DisplayUnits::scaled(m_data.casingPhase_rad, toDeg, n);
    const QVector<double> pr = DisplayUnits::scaled(m_data.ringPhase_rad, toDeg, n);
    m_casingPhase->setSamples(xc.first(pc.size()), pc);
    m_ringPhase->setSamples(xr.first(pr.size()), pr);
    m_casingPhase->setVisible(m_phaseVisible);
    m_ringPhase->setVisible(m_phaseVisible);
    m_casingPhase->setItemAttribute(QwtPlotItem::Legend, m_phaseVisible);
    m_ringPhase->setItemAttribute(QwtPlotItem::Legend, m_phaseVisible);
    setAxisVisible(QwtAxis::YRight, m_phaseVisible);
    setAxisScale(QwtAxis::YRight, -180.0, 180.0, 90.0);

    double maxOrder = 1.0;
    for (double o : m_data.order)
        maxOrder = std::max(maxOrder, o);
    setAxisScale(QwtAxis::XBottom, 0.0, std::ceil(maxOrder) + 0.5);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    // Amplitudes start at zero: the sticks stand on the axis.
    const QwtScaleDiv &yDiv = axisScaleDiv(QwtAxis::YLeft);
    setAxisScale(QwtAxis::YLeft, 0.0, std::max(yDiv.upperBound(), 1e-12));
    replot();
    resetZoomBase();
}

QList<QwtPlot *> OrderSpectrumView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> OrderSpectrumView::createPrintCopy() const
{
    auto copy = std::make_unique<OrderSpectrumView>();
    copy->setDisplayUnits(displayUnits());
    copy->setData(m_data);
    copy->setPhaseVisible(m_phaseVisible);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString OrderSpectrumView::dataCsv() const
{
    const double scale = displayUnits().angleScale();
    QString out = QStringLiteral("order [-],casing amplitude [%1],ring amplitude [%1],"
                                 "casing phase [rad],ring phase [rad]\n")
                      .arg(displayUnits().angleUnit());
    const auto at = [](const std::vector<double> &v, size_t i, double factor) {
        return i < v.size() ? QString::number(v[i] * factor, 'g', 10) : QString();
    };
    for (size_t i = 0; i < m_data.order.size(); ++i)
        out += QString::number(m_data.order[i], 'g', 6) + QLatin1Char(',') +
               at(m_data.casingAmplitude_rad, i, scale) + QLatin1Char(',') +
               at(m_data.ringAmplitude_rad, i, scale) + QLatin1Char(',') +
               at(m_data.casingPhase_rad, i, 1.0) + QLatin1Char(',') +
               at(m_data.ringPhase_rad, i, 1.0) + QLatin1Char('\n');
    return out;
}

} // namespace torsion::widgets
