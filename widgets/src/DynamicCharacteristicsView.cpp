#include <torsion/widgets/DynamicCharacteristicsView.h>

#include <torsion/widgets/ViewStyle.h>

#include <QHelpEvent>
#include <QToolTip>
#include <QwtIntervalSymbol>
#include <QwtPlotCanvas>
#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtScaleMap>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>
#include <map>

namespace torsion::widgets {

namespace {

/// `colour` at `opacity` over white, opaque (a translucent pen darkens where Qwt's polyline
/// pieces overlap).
QColor lighter(const QColor &colour, double opacity)
{
    const auto mix = [opacity](int c) {
        return int(std::lround(opacity * c + (1.0 - opacity) * 255));
    };
    return {mix(colour.red()), mix(colour.green()), mix(colour.blue())};
}

} // namespace

DynamicCharacteristicsView::DynamicCharacteristicsView(QWidget *parent) : PlotView(parent)
{
    canvas()->installEventFilter(this);
    rebuild();
}

DynamicCharacteristicsView::~DynamicCharacteristicsView() = default;

void DynamicCharacteristicsView::setData(const DynamicCharacteristicsData &data)
{
    m_data = data;
    rebuild();
}

void DynamicCharacteristicsView::setQuantity(Quantity quantity)
{
    m_quantity = quantity;
    rebuild();
}

void DynamicCharacteristicsView::setAbscissa(Abscissa abscissa)
{
    m_abscissa = abscissa;
    rebuild();
}

void DynamicCharacteristicsView::setRingFilter(const QStringList &rings)
{
    m_rings = rings;
    rebuild();
}

void DynamicCharacteristicsView::setSeriesFilter(const QString &series)
{
    m_series = series;
    rebuild();
}

QPointF DynamicCharacteristicsView::position(const DynamicPoint &p) const
{
    const double x = m_abscissa == Abscissa::Frequency
                         ? displayUnits().frequencyFrom_Hz(p.frequency_Hz)
                         : p.viscosity_m2_per_s;
    const double y = m_quantity == Quantity::Stiffness ? p.k_Nm_per_rad : p.c_Nms_per_rad;
    return {x, y};
}

std::vector<const DynamicPoint *> DynamicCharacteristicsView::visiblePoints() const
{
    std::vector<const DynamicPoint *> out;
    for (const DynamicPoint &p : m_data.points) {
        if (!m_rings.isEmpty() && !m_rings.contains(p.ring))
            continue;
        if (!m_series.isEmpty() && p.series != m_series && p.series != QLatin1String("S"))
            continue;
        const QPointF pos = position(p);
        if (std::isfinite(pos.x()) && std::isfinite(pos.y()))
            out.push_back(&p);
    }
    return out;
}

std::vector<const LawLine *> DynamicCharacteristicsView::visibleLines() const
{
    std::vector<const LawLine *> out;
    const bool stiffness = m_quantity == Quantity::Stiffness;
    const bool overFrequency = m_abscissa == Abscissa::Frequency;
    for (const LawLine &l : m_data.lines) {
        if (l.stiffness != stiffness || l.overFrequency != overFrequency || l.x.size() < 2)
            continue;
        if (!m_rings.isEmpty() && !m_rings.contains(l.ring))
            continue;
        if (!m_series.isEmpty() && l.series != m_series && l.series != QLatin1String("S"))
            continue;
        out.push_back(&l);
    }
    return out;
}

void DynamicCharacteristicsView::rebuild()
{
    const bool stiffness = m_quantity == Quantity::Stiffness;
    setAxisTitles(
        m_abscissa == Abscissa::Frequency ? tr("Frequency [%1]").arg(displayUnits().frequencyUnit())
                                          : tr("Kinematic viscosity [m²/s]"),
        stiffness ? tr("Torsional stiffness k [N m/rad]") : tr("Torsional damping c [N m s/rad]"));
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);

    // Group by ring, keeping the data's ring order.
    std::vector<QString> rings;
    std::map<QString, std::vector<const DynamicPoint *>> byRing;
    QVector<QPointF> illPoints;
    QVector<QwtIntervalSample> illBars;
    for (const DynamicPoint *p : visiblePoints()) {
        if (!byRing.count(p->ring))
            rings.push_back(p->ring);
        byRing[p->ring].push_back(p);
    }
    // Across the fluids (Figs. 6-8) each ring's points are joined in viscosity order, as in the
    // paper, by a thin line in the ring's dash pattern; over frequency (Fig. 5) they stay apart.
    const bool joined = m_abscissa == Abscissa::Viscosity;
    int colourIndex = 0;
    std::map<QString, QColor> colours;
    for (const QString &ring : rings) {
        const style::SeriesStyle look = style::seriesStyle(colourIndex++);
        const QColor colour = look.colour;
        colours[ring] = colour;
        QVector<QPointF> good;
        QVector<QwtIntervalSample> bars;
        for (const DynamicPoint *p : byRing[ring]) {
            const QPointF pos = position(*p);
            const double sigma = stiffness ? p->kStdErr_Nm_per_rad : p->cStdErr_Nms_per_rad;
            const QwtIntervalSample bar(pos.x(), pos.y() - sigma, pos.y() + sigma);
            if (p->illConditioned) {
                illPoints.push_back(pos);
                illBars.push_back(bar);
            } else {
                good.push_back(pos);
                bars.push_back(bar);
            }
        }
        auto *errors = new QwtPlotIntervalCurve(tr("%1 ±1σ").arg(ring));
        errors->setStyle(QwtPlotIntervalCurve::NoCurve);
        auto *bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
        bar->setWidth(7);
        bar->setPen(QPen(colour, 1.0));
        errors->setSymbol(bar);
        errors->setItemAttribute(QwtPlotItem::Legend, false);
        errors->setSamples(bars);
        errors->attach(this);

        auto *points = new QwtPlotCurve(ring);
        if (joined) {
            std::stable_sort(good.begin(), good.end(),
                             [](const QPointF &a, const QPointF &b) { return a.x() < b.x(); });
            points->setStyle(QwtPlotCurve::Lines);
            points->setPen(QPen(colour, 1.0, look.line));
            points->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            points->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        } else {
            points->setStyle(QwtPlotCurve::NoCurve);
        }
        points->setSymbol(new QwtSymbol(look.marker, QBrush(colour), QPen(colour), QSize(7, 7)));
        points->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        points->setSamples(good);
        points->attach(this);
    }
    if (!illPoints.isEmpty()) {
        const QColor red = style::illConditionedColour();
        auto *errors = new QwtPlotIntervalCurve(tr("ill-conditioned ±1σ"));
        errors->setStyle(QwtPlotIntervalCurve::NoCurve);
        auto *bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
        bar->setWidth(7);
        bar->setPen(QPen(red, 1.0, Qt::DotLine));
        errors->setSymbol(bar);
        errors->setItemAttribute(QwtPlotItem::Legend, false);
        errors->setSamples(illBars);
        errors->attach(this);
        auto *points = new QwtPlotCurve(tr("ill-conditioned: k, c not resolved, not used"));
        points->setStyle(QwtPlotCurve::NoCurve);
        points->setSymbol(
            new QwtSymbol(QwtSymbol::XCross, Qt::NoBrush, QPen(red, 2.0), QSize(11, 11)));
        points->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        points->setSamples(illPoints);
        points->attach(this);
    }
    addLawLines(colours, colourIndex);
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    resetZoomBase();
}

void DynamicCharacteristicsView::addLawLines(std::map<QString, QColor> &colours, int colourIndex)
{
    bool fitted = false, newtonian = false;
    for (const LawLine *l : visibleLines()) {
        if (!colours.count(l->ring))
            colours[l->ring] = style::seriesColour(colourIndex++);
        QVector<QPointF> xy;
        const double xs = l->overFrequency ? displayUnits().frequencyScale() : 1.0;
        for (std::size_t i = 0; i < l->x.size() && i < l->y.size(); ++i)
            xy.push_back({l->x[i] * xs, l->y[i]});
        auto *curve = new QwtPlotCurve(
            tr("%1: %2").arg(l->ring, l->newtonian ? tr("Newtonian") : tr("fitted fluid law")));
        // The laws are broad light lines behind the points and their thin joining lines; the
        // Newtonian references thin and dashed, and left out of the autoscale (they
        // rise far above the points at high viscosity).
        const QColor colour = lighter(colours[l->ring], l->newtonian ? 0.55 : 0.45);
        curve->setPen(
            QPen(colour, l->newtonian ? 1.0 : 3.0, l->newtonian ? Qt::DashLine : Qt::SolidLine));
        if (l->newtonian)
            curve->setItemAttribute(QwtPlotItem::AutoScale, false);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->setItemAttribute(QwtPlotItem::Legend, false);
        curve->setSamples(xy);
        curve->setZ(5.0); // under the points (Qwt's curves default to z = 20)
        curve->attach(this);
        (l->newtonian ? newtonian : fitted) = true;
    }
    // One neutral legend entry per kind of line (the colours are the rings').
    const auto legendEntry = [this](const QString &title, Qt::PenStyle style, double width,
                                    double alpha) {
        auto *entry = new QwtPlotCurve(title);
        entry->setPen(QPen(lighter(QColor(60, 60, 60), alpha), width, style));
        entry->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        entry->attach(this);
    };
    if (fitted)
        legendEntry(tr("fitted fluid law"), Qt::SolidLine, 3.0, 0.45);
    if (newtonian)
        legendEntry(tr("Newtonian c = K_g ρ ν (nominal ν)"), Qt::DashLine, 1.0, 0.55);
}

QString DynamicCharacteristicsView::toolTipAt(const QPoint &canvasPos) const
{
    const QwtScaleMap xMap = canvasMap(QwtAxis::XBottom), yMap = canvasMap(QwtAxis::YLeft);
    const DynamicPoint *best = nullptr;
    double bestDistance = 8.0;
    for (const DynamicPoint *p : visiblePoints()) {
        const QPointF pos = position(*p);
        const double d = std::hypot(xMap.transform(pos.x()) - canvasPos.x(),
                                    yMap.transform(pos.y()) - canvasPos.y());
        if (d <= bestDistance) {
            bestDistance = d;
            best = p;
        }
    }
    if (!best)
        return {};
    const DisplayUnits &units = displayUnits();
    const bool cpm = units.frequency == DisplayUnits::Frequency::CyclesPerMinute;
    QString text =
        tr("<b>%1</b> (series %2), ν = %3 m²/s<br>order %4, f = %5, N = %6"
           "<br>k = %7 ± %8 N m/rad<br>c = %9 ± %10 N m s/rad")
            .arg(best->ring.toHtmlEscaped(), best->series.toHtmlEscaped())
            .arg(best->viscosity_m2_per_s, 0, 'g', 3)
            .arg(best->order)
            .arg(QStringLiteral("%1 %2")
                     .arg(units.frequencyFrom_Hz(best->frequency_Hz), 0, 'f', cpm ? 0 : 1)
                     .arg(units.frequencyUnit()),
                 units.speedText(best->speed_rpm))
            .arg(best->k_Nm_per_rad, 0, 'g', 4)
            .arg(best->kStdErr_Nm_per_rad, 0, 'g', 2)
            .arg(best->c_Nms_per_rad, 0, 'g', 4)
            .arg(best->cStdErr_Nms_per_rad, 0, 'g', 2);
    // The reason is the core's (the conditioning note of the identification); the view never
    // supplies one of its own.
    if (best->illConditioned)
        text += best->reason.isEmpty()
                    ? tr("<br><font color='#c00000'><b>Ill-conditioned</b></font>")
                    : tr("<br><font color='#c00000'><b>Ill-conditioned:</b> %1</font>")
                          .arg(best->reason.toHtmlEscaped());
    if (best->tapeLimited)
        text += tr("<br><i>Integer order: carries the tapes' stripe-width error, which is not "
                   "in the stated uncertainty.</i>");
    return text;
}

bool DynamicCharacteristicsView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == canvas() && event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, canvas());
        return true;
    }
    return PlotView::eventFilter(watched, event);
}

QList<QwtPlot *> DynamicCharacteristicsView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> DynamicCharacteristicsView::createPrintCopy() const
{
    auto copy = std::make_unique<DynamicCharacteristicsView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_quantity = m_quantity;
    copy->m_abscissa = m_abscissa;
    copy->m_rings = m_rings;
    copy->m_series = m_series;
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString DynamicCharacteristicsView::dataCsv() const
{
    const DisplayUnits &units = displayUnits();
    QString out = QStringLiteral("ring,series,viscosity [m^2/s],order [-],frequency [%1],"
                                 "speed [%2],k [N m/rad],k sigma [N m/rad],c [N m s/rad],"
                                 "c sigma [N m s/rad],ill-conditioned,reason\n")
                      .arg(units.frequencyUnit(), units.speedUnit());
    for (const DynamicPoint *p : visiblePoints()) {
        QString reason = p->reason;
        reason.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        out += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,%10,%11,\"%12\"\n")
                   .arg(p->ring, p->series)
                   .arg(p->viscosity_m2_per_s, 0, 'g', 6)
                   .arg(p->order, 0, 'g', 6)
                   .arg(units.frequencyFrom_Hz(p->frequency_Hz), 0, 'g', 8)
                   .arg(units.speedFrom_rpm(p->speed_rpm), 0, 'g', 8)
                   .arg(p->k_Nm_per_rad, 0, 'g', 8)
                   .arg(p->kStdErr_Nm_per_rad, 0, 'g', 4)
                   .arg(p->c_Nms_per_rad, 0, 'g', 8)
                   .arg(p->cStdErr_Nms_per_rad, 0, 'g', 4)
                   .arg(p->illConditioned ? 1 : 0)
                   .arg(reason);
    }
    return out;
}

} // namespace torsion::widgets
