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
    setAxisTitles(tr("Engine order [-]"), tr("Amplitude [rad]"));
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    m_casing = makeSticks(tr("Casing"), style::casingColour(), this);
    m_ring = makeSticks(tr("Ring"), style::ringColour(), this);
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
    const auto toVector = [](const std::vector<double> &v, size_t n, double scale) {
        QVector<double> out;
        for (size_t i = 0; i < std::min(n, v.size()); ++i)
            out.push_back(v[i] * scale);
        return out;
    };
    const size_t n = m_data.order.size();
    const QVector<double> xc = shifted(m_data.order, -stickOffset);
    const QVector<double> xr = shifted(m_data.order, +stickOffset);
    const QVector<double> yc = toVector(m_data.casingAmplitude_rad, n, 1.0);
    const QVector<double> yr = toVector(m_data.ringAmplitude_rad, n, 1.0);
    m_casing->setSamples(xc.first(yc.size()), yc);
    m_ring->setSamples(xr.first(yr.size()), yr);

    const double toDeg = 180.0 / std::numbers::pi;
    const QVector<double> pc = toVector(m_data.casingPhase_rad, n, toDeg);
    const QVector<double> pr = toVector(m_data.ringPhase_rad, n, toDeg);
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
    copy->setData(m_data);
    copy->setPhaseVisible(m_phaseVisible);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString OrderSpectrumView::dataCsv() const
{
    QString out = QStringLiteral("order [-],casing amplitude [rad],ring amplitude [rad],"
                                 "casing phase [rad],ring phase [rad]\n");
    const auto at = [](const std::vector<double> &v, size_t i) {
        return i < v.size() ? QString::number(v[i], 'g', 10) : QString();
    };
    for (size_t i = 0; i < m_data.order.size(); ++i)
        out += QString::number(m_data.order[i], 'g', 6) + QLatin1Char(',') +
               at(m_data.casingAmplitude_rad, i) + QLatin1Char(',') +
               at(m_data.ringAmplitude_rad, i) + QLatin1Char(',') + at(m_data.casingPhase_rad, i) +
               QLatin1Char(',') + at(m_data.ringPhase_rad, i) + QLatin1Char('\n');
    return out;
}

} // namespace torsion::widgets
