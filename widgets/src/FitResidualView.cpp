#include <torsion/widgets/FitResidualView.h>

#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtPlotMarker>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

FitResidualView::FitResidualView(QWidget *parent) : PlotView(parent)
{
    rebuild();
}

FitResidualView::~FitResidualView() = default;

void FitResidualView::setData(const FitResidualData &data)
{
    m_data = data;
    rebuild();
}

void FitResidualView::rebuild()
{
    const DisplayUnits &units = displayUnits();
    setAxisTitles(tr("Frequency [%1]").arg(units.frequencyUnit()),
                  tr("(observed - fitted) / stated error [-]"));
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    for (const double y : {0.0, -2.0, 2.0}) {
        auto *line = new QwtPlotMarker();
        line->setLineStyle(QwtPlotMarker::HLine);
        line->setYValue(y);
        line->setLinePen(QPen(QColor(110, 110, 110), 1.0, y == 0.0 ? Qt::SolidLine : Qt::DashLine));
        line->attach(this);
    }
    int colourIndex = 0;
    for (const QString &fluid : m_data.fluids) {
        const QColor colour = style::seriesColour(colourIndex++);
        QVector<QPointF> k, c;
        for (const FitResidualData::Point &p : m_data.points)
            if (p.fluid == fluid) {
                k.push_back({units.frequencyFrom_Hz(p.frequency_Hz), p.stiffnessPull});
                c.push_back({units.frequencyFrom_Hz(p.frequency_Hz), p.dampingPull});
            }
        auto *kc = new QwtPlotCurve(tr("%1: k").arg(fluid));
        kc->setStyle(QwtPlotCurve::NoCurve);
        kc->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(5, 5)));
        kc->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        kc->setSamples(k);
        kc->attach(this);
        auto *cc = new QwtPlotCurve(tr("%1: c").arg(fluid));
        cc->setStyle(QwtPlotCurve::NoCurve);
        cc->setSymbol(new QwtSymbol(QwtSymbol::Rect, Qt::NoBrush, QPen(colour, 1.2), QSize(6, 6)));
        cc->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        cc->setSamples(c);
        cc->attach(this);
    }
    // The +-2 sigma lines always in view: the question the plot answers is how the residuals
    // compare with them.
    double lo = -2.5, hi = 2.5;
    for (const FitResidualData::Point &p : m_data.points)
        for (const double v : {p.stiffnessPull, p.dampingPull})
            if (std::isfinite(v)) {
                lo = std::min(lo, 1.05 * v);
                hi = std::max(hi, 1.05 * v);
            }
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisScale(QwtAxis::YLeft, lo, hi);
    replot();
    resetZoomBase();
}

QList<QwtPlot *> FitResidualView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> FitResidualView::createPrintCopy() const
{
    auto copy = std::make_unique<FitResidualView>();
    copy->setDisplayUnits(displayUnits());
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString FitResidualView::dataCsv() const
{
    QString out = QStringLiteral(
                      "fluid,ring,order [-],frequency [%1],k residual [sigma],c residual [sigma]\n")
                      .arg(displayUnits().frequencyUnit());
    for (const FitResidualData::Point &p : m_data.points)
        out += QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                   .arg(p.fluid, p.ring)
                   .arg(p.order, 0, 'g', 6)
                   .arg(displayUnits().frequencyFrom_Hz(p.frequency_Hz), 0, 'g', 8)
                   .arg(p.stiffnessPull, 0, 'g', 6)
                   .arg(p.dampingPull, 0, 'g', 6);
    return out;
}

} // namespace torsion::widgets
