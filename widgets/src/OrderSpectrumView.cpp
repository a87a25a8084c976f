#include <torsion/widgets/OrderSpectrumView.h>

#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtPlotMarker>
#include <QwtPlotTextLabel>
#include <QwtScaleDiv>
#include <QwtScaleWidget>
#include <QwtSymbol>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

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

/// Green: apart from the blue casing, the orange ring and the violet A/B cursors.
const QColor kHarmonicColour(20, 140, 60);

/// Index of the data order equal to `order` (to rounding), or -1.
qsizetype indexOfOrder(const std::vector<double> &orders, double order)
{
    for (std::size_t i = 0; i < orders.size(); ++i)
        if (std::abs(orders[i] - order) <= 1e-6 * std::max(1.0, std::abs(order)))
            return qsizetype(i);
    return -1;
}

/// Value i of `values_rad` in the shown angle unit, "-" where there is none.
QString amplitudeAt(const std::vector<double> &values_rad, qsizetype i, const DisplayUnits &units)
{
    return i >= 0 && std::size_t(i) < values_rad.size()
               ? QString::number(units.angleFrom_rad(values_rad[size_t(i)]), 'g', 3) +
                     QLatin1Char(' ') + units.angleUnit()
               : QStringLiteral("-");
}

QVector<double> shifted(const std::vector<double> &orders, double dx)
{
    QVector<double> out;
    out.reserve(static_cast<qsizetype>(orders.size()));
    for (double o : orders)
        out.push_back(o + dx);
    return out;
}

constexpr double toDeg = 180.0 / std::numbers::pi;

} // namespace

OrderSpectrumView::OrderSpectrumView(QWidget *parent) : PlotView(parent)
{
    m_casing = makeSticks(tr("Casing"), style::casingColour(), this);
    m_ring = makeSticks(tr("Ring"), style::ringColour(), this);
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    m_casingPhase = makePhase(tr("Casing phase"), style::casingColour(), this);
    m_ringPhase = makePhase(tr("Ring phase"), style::ringColour(), this);
    m_harmonicLabel = new QwtPlotTextLabel;
    m_harmonicLabel->setZ(41.0);
    m_harmonicLabel->attach(this);
    connect(this, &PlotView::canvasDoubleClicked, this, [this](QPointF pos) {
        // Snap to the nearest analysed order: the spectrum has values only there.
        std::optional<double> nearest;
        for (double o : m_data.order)
            if (o > 0.0 && (!nearest || std::abs(o - pos.x()) < std::abs(*nearest - pos.x())))
                nearest = o;
        setHarmonicCursor(nearest.value_or(pos.x()));
    });
    // The lines span the visible range: follow zoom and pan.
    connect(axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
            &OrderSpectrumView::updateHarmonicLines);
    installSeriesLegend(*this, QwtPlot::BottomLegend, m_hidden);
    rebuild();
}

OrderSpectrumView::~OrderSpectrumView()
{
    for (QwtPlotCurve *c : {m_casing, m_ring, m_casingPhase, m_ringPhase})
        if (!c->plot())
            delete c; // detached while overlaid
}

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

void OrderSpectrumView::setOverlay(std::vector<OrderSpectrumData> runs)
{
    m_overlay = std::move(runs);
    rebuild();
}

void OrderSpectrumView::rebuild()
{
    const DisplayUnits &units = displayUnits();
    setAxisTitles(tr("Engine order [-]"), tr("Amplitude [%1]").arg(units.angleUnit()));
    // The single-run curves stay the view's; the overlay's are rebuilt.
    for (QwtPlotCurve *c : {m_casing, m_ring, m_casingPhase, m_ringPhase})
        c->detach();
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    if (isOverlaid())
        rebuildOverlay();
    else
        rebuildSingle();
    applyHiddenSeries(*this, m_hidden);
    setAxisVisible(QwtAxis::YRight, m_phaseVisible);
    setAxisScale(QwtAxis::YRight, -180.0, 180.0, 90.0);

    double maxOrder = 1.0;
    for (double o : m_data.order)
        maxOrder = std::max(maxOrder, o);
    for (const OrderSpectrumData &run : m_overlay)
        for (double o : run.order)
            maxOrder = std::max(maxOrder, o);
    setAxisScale(QwtAxis::XBottom, 0.0, std::ceil(maxOrder) + 0.5);
    setAxisAutoScale(QwtAxis::YLeft, true);
    updateAxes(); // the autoscaled range, without a replot of its own
    // Amplitudes start at zero: the sticks stand on the axis.
    const QwtScaleDiv &yDiv = axisScaleDiv(QwtAxis::YLeft);
    setAxisScale(QwtAxis::YLeft, 0.0, std::max(yDiv.upperBound(), 1e-12));
    updateHarmonicText();
    replot();
    resetZoomBase();
}

void OrderSpectrumView::setHarmonicCursor(double fundamental)
{
    if (!(fundamental > 0.0) || !std::isfinite(fundamental))
        return;
    m_fundamental = fundamental;
    updateHarmonicLines();
    updateHarmonicText();
    replot();
}

void OrderSpectrumView::clearHarmonicCursor()
{
    m_fundamental.reset();
    updateHarmonicLines();
    updateHarmonicText();
    replot();
}

bool OrderSpectrumView::clearViewCursors()
{
    const bool had = m_fundamental.has_value();
    clearHarmonicCursor();
    return PlotView::clearViewCursors() || had;
}

std::vector<double> OrderSpectrumView::harmonicLineOrders() const
{
    std::vector<double> out;
    if (!m_fundamental)
        return out;
    const QwtScaleDiv &div = axisScaleDiv(QwtAxis::XBottom);
    const double lo = std::min(div.lowerBound(), div.upperBound());
    const double hi = std::max(div.lowerBound(), div.upperBound());
    const double f = *m_fundamental;
    for (double n = std::max(1.0, std::ceil(lo / f - 1e-9)); n * f <= hi * (1.0 + 1e-12); ++n)
        out.push_back(n * f);
    return out;
}

void OrderSpectrumView::updateHarmonicLines()
{
    const std::vector<double> orders = harmonicLineOrders();
    placeVerticalLines(m_harmonicLines, orders, tr("Harmonic cursor"),
                       QPen(kHarmonicColour, 1.0, Qt::DashLine), 38.0);
    for (std::size_t i = 0; i < orders.size(); ++i) {
        QwtText label(tr("%1×").arg(std::lround(orders[i] / *m_fundamental)));
        label.setColor(kHarmonicColour);
        m_harmonicLines[i]->setLabel(label);
    }
}

QString OrderSpectrumView::harmonicText() const
{
    if (!m_fundamental)
        return {};
    const double f = *m_fundamental;
    QString text = tr("Harmonic cursor: fundamental order %1").arg(f, 0, 'g', 6);
    double maxOrder = 0.0;
    for (double o : m_data.order)
        maxOrder = std::max(maxOrder, o);
    int listed = 0;
    for (int n = 1; n * f <= maxOrder * (1.0 + 1e-12); ++n) {
        if (listed == maxListedHarmonics) {
            text += tr("\n…");
            break;
        }
        const qsizetype i = indexOfOrder(m_data.order, n * f);
        text += tr("\n%1× (order %2): casing %3, ring %4")
                    .arg(n)
                    .arg(n * f, 0, 'g', 6)
                    .arg(amplitudeAt(m_data.casingAmplitude_rad, i, displayUnits()),
                         amplitudeAt(m_data.ringAmplitude_rad, i, displayUnits()));
        ++listed;
    }
    return text;
}

void OrderSpectrumView::updateHarmonicText()
{
    if (!m_fundamental) {
        m_harmonicLabel->setText(QwtText()); // no empty box with a border
        return;
    }
    QwtText text(harmonicText());
    text.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
    text.setColor(kHarmonicColour.darker(150));
    text.setBackgroundBrush(QColor(255, 255, 255, 215));
    text.setBorderPen(QPen(kHarmonicColour, 0.8));
    text.setBorderRadius(2.0);
    m_harmonicLabel->setText(text);
}

void OrderSpectrumView::rebuildSingle()
{
    for (QwtPlotCurve *c : {m_casing, m_ring, m_casingPhase, m_ringPhase})
        c->attach(this);
    const double scale = displayUnits().angleScale();
    const size_t n = m_data.order.size();
    const QVector<double> xc = shifted(m_data.order, -stickOffset);
    const QVector<double> xr = shifted(m_data.order, +stickOffset);
    const QVector<double> yc = DisplayUnits::scaled(m_data.casingAmplitude_rad, scale, n);
    const QVector<double> yr = DisplayUnits::scaled(m_data.ringAmplitude_rad, scale, n);
    m_casing->setSamples(xc.first(yc.size()), yc);
    m_ring->setSamples(xr.first(yr.size()), yr);

    // Phases keep degrees, +-180 (a position on the cycle, like the crank angle).
    const QVector<double> pc = DisplayUnits::scaled(m_data.casingPhase_rad, toDeg, n);
    const QVector<double> pr = DisplayUnits::scaled(m_data.ringPhase_rad, toDeg, n);
    m_casingPhase->setSamples(xc.first(pc.size()), pc);
    m_ringPhase->setSamples(xr.first(pr.size()), pr);
    m_casing->setVisible(true);
    m_ring->setVisible(true);
    m_casingPhase->setVisible(m_phaseVisible);
    m_ringPhase->setVisible(m_phaseVisible);
    m_casingPhase->setItemAttribute(QwtPlotItem::Legend, m_phaseVisible);
    m_ringPhase->setItemAttribute(QwtPlotItem::Legend, m_phaseVisible);
}

void OrderSpectrumView::rebuildOverlay()
{
    const DisplayUnits &units = displayUnits();
    for (size_t r = 0; r < m_overlay.size(); ++r) {
        const OrderSpectrumData &run = m_overlay[r];
        const size_t n = run.order.size();
        const QVector<double> x = shifted(run.order, 0.0);
        for (int channel = 0; channel < 2; ++channel) {
            const style::SeriesStyle look = style::seriesStyle(2 * static_cast<int>(r) + channel);
            const QString title = (channel == 0 ? tr("%1 casing, %2") : tr("%1 ring, %2"))
                                      .arg(run.runName, units.speedText(run.meanSpeed_rpm));
            const QVector<double> y =
                DisplayUnits::scaled(channel == 0 ? run.casingAmplitude_rad : run.ringAmplitude_rad,
                                     units.angleScale(), n);
            auto *amplitude = new QwtPlotCurve(title);
            amplitude->setPen(QPen(look.colour, 1.5, look.line));
            amplitude->setSymbol(
                new QwtSymbol(look.marker, QBrush(look.colour), QPen(look.colour), QSize(7, 7)));
            amplitude->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
            amplitude->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
            amplitude->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            amplitude->setSamples(x.first(y.size()), y);
            amplitude->attach(this);
            if (!m_phaseVisible)
                continue;
            // The phase: same title (the legend entry hides both), no entry of its own.
            const QVector<double> p = DisplayUnits::scaled(
                channel == 0 ? run.casingPhase_rad : run.ringPhase_rad, toDeg, n);
            auto *phase = new QwtPlotCurve(title);
            phase->setStyle(QwtPlotCurve::NoCurve);
            phase->setSymbol(
                new QwtSymbol(look.marker, QBrush(Qt::white), QPen(look.colour, 1.5), QSize(7, 7)));
            phase->setYAxis(QwtAxis::YRight);
            phase->setItemAttribute(QwtPlotItem::Legend, false);
            phase->setSamples(x.first(p.size()), p);
            phase->attach(this);
        }
    }
}

QList<QwtPlot *> OrderSpectrumView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> OrderSpectrumView::createPrintCopy() const
{
    auto copy = std::make_unique<OrderSpectrumView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_hidden = m_hidden;
    copy->m_overlay = m_overlay;
    copy->setData(m_data);
    copy->setPhaseVisible(m_phaseVisible);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString OrderSpectrumView::dataCsv() const
{
    // Overlaid: every run's rows, after its name and speed.
    const bool overlaid = isOverlaid();
    const DisplayUnits &units = displayUnits();
    const double scale = units.angleScale();
    QString out = QStringLiteral("order [-],casing amplitude [%1],ring amplitude [%1],"
                                 "casing phase [rad],ring phase [rad]\n")
                      .arg(units.angleUnit());
    if (overlaid)
        out.prepend(QStringLiteral("run,mean speed [%1],").arg(units.speedUnit()));
    const auto at = [](const std::vector<double> &v, size_t i, double factor) {
        return i < v.size() ? QString::number(v[i] * factor, 'g', 10) : QString();
    };
    for (const OrderSpectrumData &run : overlaid ? m_overlay : std::vector{m_data}) {
        QString name = run.runName;
        name.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        const QString prefix = overlaid
                                   ? QStringLiteral("\"%1\",%2,")
                                         .arg(name)
                                         .arg(units.speedFrom_rpm(run.meanSpeed_rpm), 0, 'g', 8)
                                   : QString();
        for (size_t i = 0; i < run.order.size(); ++i)
            out += prefix + QString::number(run.order[i], 'g', 6) + QLatin1Char(',') +
                   at(run.casingAmplitude_rad, i, scale) + QLatin1Char(',') +
                   at(run.ringAmplitude_rad, i, scale) + QLatin1Char(',') +
                   at(run.casingPhase_rad, i, 1.0) + QLatin1Char(',') +
                   at(run.ringPhase_rad, i, 1.0) + QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
