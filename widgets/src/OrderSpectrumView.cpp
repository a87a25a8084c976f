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

QVector<double> shifted(const std::vector<double> &orders, double dx)
{
    QVector<double> out;
    out.reserve(static_cast<qsizetype>(orders.size()));
    for (double o : orders)
        out.push_back(o + dx);
    return out;
}

/// The first `n` values of `v` times `scale`.
QVector<double> scaled(const std::vector<double> &v, size_t n, double scale)
{
    QVector<double> out;
    for (size_t i = 0; i < std::min(n, v.size()); ++i)
        out.push_back(v[i] * scale);
    return out;
}

constexpr double toDeg = 180.0 / std::numbers::pi;

} // namespace

OrderSpectrumView::OrderSpectrumView(QWidget *parent) : PlotView(parent)
{
    setAxisTitles(tr("Engine order [-]"), tr("Amplitude [rad]"));
    setAxisTitle(QwtAxis::YRight, tr("Phase [deg]"));
    m_casing = makeSticks(tr("Casing"), style::casingColour(), this);
    m_ring = makeSticks(tr("Ring"), style::ringColour(), this);
    m_casingPhase = makePhase(tr("Casing phase"), style::casingColour(), this);
    m_ringPhase = makePhase(tr("Ring phase"), style::ringColour(), this);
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
    replot();
    // Amplitudes start at zero: the sticks stand on the axis.
    const QwtScaleDiv &yDiv = axisScaleDiv(QwtAxis::YLeft);
    setAxisScale(QwtAxis::YLeft, 0.0, std::max(yDiv.upperBound(), 1e-12));
    replot();
    resetZoomBase();
}

void OrderSpectrumView::rebuildSingle()
{
    for (QwtPlotCurve *c : {m_casing, m_ring, m_casingPhase, m_ringPhase})
        c->attach(this);
    const size_t n = m_data.order.size();
    const QVector<double> xc = shifted(m_data.order, -stickOffset);
    const QVector<double> xr = shifted(m_data.order, +stickOffset);
    const QVector<double> yc = scaled(m_data.casingAmplitude_rad, n, 1.0);
    const QVector<double> yr = scaled(m_data.ringAmplitude_rad, n, 1.0);
    m_casing->setSamples(xc.first(yc.size()), yc);
    m_ring->setSamples(xr.first(yr.size()), yr);

    const QVector<double> pc = scaled(m_data.casingPhase_rad, n, toDeg);
    const QVector<double> pr = scaled(m_data.ringPhase_rad, n, toDeg);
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
    for (size_t r = 0; r < m_overlay.size(); ++r) {
        const OrderSpectrumData &run = m_overlay[r];
        const size_t n = run.order.size();
        const QVector<double> x = shifted(run.order, 0.0);
        for (int channel = 0; channel < 2; ++channel) {
            const style::SeriesStyle look = style::seriesStyle(2 * static_cast<int>(r) + channel);
            const QString title =
                (channel == 0 ? tr("%1 casing, %2 r/min") : tr("%1 ring, %2 r/min"))
                    .arg(run.runName)
                    .arg(run.meanSpeed_rpm, 0, 'f', 0);
            const QVector<double> y =
                scaled(channel == 0 ? run.casingAmplitude_rad : run.ringAmplitude_rad, n, 1.0);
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
            const QVector<double> p =
                scaled(channel == 0 ? run.casingPhase_rad : run.ringPhase_rad, n, toDeg);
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
    QString out = QStringLiteral("order [-],casing amplitude [rad],ring amplitude [rad],"
                                 "casing phase [rad],ring phase [rad]\n");
    if (overlaid)
        out.prepend(QStringLiteral("run,mean speed [r/min],"));
    const auto at = [](const std::vector<double> &v, size_t i) {
        return i < v.size() ? QString::number(v[i], 'g', 10) : QString();
    };
    for (const OrderSpectrumData &run : overlaid ? m_overlay : std::vector{m_data}) {
        QString name = run.runName;
        name.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        const QString prefix =
            overlaid ? QStringLiteral("\"%1\",%2,").arg(name).arg(run.meanSpeed_rpm, 0, 'g', 8)
                     : QString();
        for (size_t i = 0; i < run.order.size(); ++i)
            out += prefix + QString::number(run.order[i], 'g', 6) + QLatin1Char(',') +
                   at(run.casingAmplitude_rad, i) + QLatin1Char(',') +
                   at(run.ringAmplitude_rad, i) + QLatin1Char(',') + at(run.casingPhase_rad, i) +
                   QLatin1Char(',') + at(run.ringPhase_rad, i) + QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
