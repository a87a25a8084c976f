#include <torsion/widgets/AmplitudeCurveView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/ViewStyle.h>

#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtSymbol>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

namespace {

bool sameViscosity(double a, double b)
{
    return std::abs(a - b) <= 1e-9 + 1e-6 * std::abs(b);
}

/// At most this many measured markers per curve: a run-up has a point every few r/min, and
/// markers that close hide the computed line under them (every point stays in the CSV).
constexpr std::size_t kMaxMarkers = 40;

/// Every stride-th sample of x, y (the last one included), for at most kMaxMarkers markers,
/// times the display scales xs, ys.
std::pair<QVector<double>, QVector<double>>
thinned(const std::vector<double> &x, const std::vector<double> &y, double xs, double ys)
{
    const std::size_t n = std::min(x.size(), y.size());
    const std::size_t stride = std::max<std::size_t>(1, (n + kMaxMarkers - 1) / kMaxMarkers);
    QVector<double> xOut, yOut;
    for (std::size_t i = 0; i < n; i += stride) {
        xOut.push_back(x[i] * xs);
        yOut.push_back(y[i] * ys);
    }
    if (n > 0 && (n - 1) % stride != 0) {
        xOut.push_back(x[n - 1] * xs);
        yOut.push_back(y[n - 1] * ys);
    }
    return {xOut, yOut};
}

} // namespace

AmplitudeCurveView::AmplitudeCurveView(QWidget *parent) : PlotView(parent)
{
    setSyncCursorEnabled(true); // x is engine speed
    rebuild();
}

AmplitudeCurveView::~AmplitudeCurveView() = default;

void AmplitudeCurveView::setData(const AmplitudeCurveData &data)
{
    m_data = data;
    rebuild();
}

void AmplitudeCurveView::setSeriesFilter(const QString &series)
{
    m_series = series;
    rebuild();
}

void AmplitudeCurveView::setViscosityFilter(double viscosity_m2_per_s)
{
    m_viscosity = viscosity_m2_per_s;
    rebuild();
}

std::vector<double> AmplitudeCurveView::viscosities() const
{
    std::vector<double> out;
    for (const AmplitudeCurve &c : m_data.curves)
        if (std::none_of(out.begin(), out.end(),
                         [&](double v) { return sameViscosity(v, c.viscosity_m2_per_s); }))
            out.push_back(c.viscosity_m2_per_s);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<const AmplitudeCurve *> AmplitudeCurveView::visibleCurves() const
{
    std::vector<const AmplitudeCurve *> out;
    for (const AmplitudeCurve &c : m_data.curves) {
        const bool seriesOk =
            m_series.isEmpty() || c.series == m_series || c.series == QLatin1String("S");
        const bool viscosityOk =
            m_viscosity <= 0.0 || sameViscosity(c.viscosity_m2_per_s, m_viscosity);
        if (seriesOk && viscosityOk)
            out.push_back(&c);
    }
    return out;
}

void AmplitudeCurveView::addBands(const AmplitudeCurve &c, const QColor &colour)
{
    attachSigmaBands(*this, c.computedSpeed_rpm, c.computedAmplitude_rad, c.computedStdErr_rad,
                     displayUnits().speedScale(), displayUnits().angleScale(), colour,
                     tr("%1 computed ±%2σ").arg(c.ring, QStringLiteral("%1")), false);
}

void AmplitudeCurveView::rebuild()
{
    const QString orderText =
        m_data.order > 0.0 ? tr("order %1").arg(m_data.order) : tr("all orders");
    const DisplayUnits &units = displayUnits();
    setAxisTitles(tr("Engine speed [%1]").arg(units.speedUnit()),
                  tr("Casing amplitude [%1]").arg(units.angleUnit()));
    const double xs = units.speedScale(), ys = units.angleScale();
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
    const bool showViscosity = m_viscosity <= 0.0;
    int i = 0;
    for (const AmplitudeCurve *c : visibleCurves()) {
        const style::SeriesStyle look = style::seriesStyle(i);
        const QColor colour = look.colour;
        QString name = c->ring;
        if (showViscosity)
            name += tr(", %1 m²/s").arg(c->viscosity_m2_per_s, 0, 'g', 3);
        if (!c->measuredSpeed_rpm.empty()) {
            // One legend entry per ring: marker = measured, line = computed.
            auto *measured = new QwtPlotCurve(name);
            measured->setStyle(QwtPlotCurve::NoCurve);
            measured->setPen(QPen(colour, 1.5, look.line));
            measured->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
            measured->setSymbol(
                new QwtSymbol(look.marker, QBrush(colour), QPen(colour), QSize(6, 6)));
            measured->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
            const auto [x, y] = thinned(c->measuredSpeed_rpm, c->measuredAmplitude_rad, xs, ys);
            measured->setSamples(x, y);
            measured->attach(this);
        }
        if (!c->computedSpeed_rpm.empty()) {
            auto *computed = new QwtPlotCurve(tr("%1 computed").arg(name));
            computed->setItemAttribute(QwtPlotItem::Legend, false);
            computed->setPen(QPen(colour, 1.5, look.line));
            computed->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            computed->setZ(25.0); // over the markers (curves default to z = 20)
            computed->setSamples(
                DisplayUnits::scaled(c->computedSpeed_rpm, xs, c->computedAmplitude_rad.size()),
                DisplayUnits::scaled(c->computedAmplitude_rad, ys, c->computedSpeed_rpm.size()));
            computed->attach(this);
            addBands(*c, colour);
        }
        ++i;
    }
    const QString seriesText = m_series == QLatin1String("P")   ? tr("peripheral-gap series")
                               : m_series == QLatin1String("L") ? tr("lateral-gap series")
                                                                : tr("all rings");
    const QString title =
        showViscosity ? seriesText : tr("%1, %2 m²/s").arg(seriesText).arg(m_viscosity, 0, 'g', 3);
    setTitle(tr("%1, %2 (markers measured, lines computed)").arg(title, orderText));
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    resetZoomBase();
}

QList<QwtPlot *> AmplitudeCurveView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> AmplitudeCurveView::createPrintCopy() const
{
    auto copy = std::make_unique<AmplitudeCurveView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_series = m_series;
    copy->m_viscosity = m_viscosity;
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString AmplitudeCurveView::dataCsv() const
{
    const DisplayUnits &units = displayUnits();
    QString out =
        QStringLiteral("ring,series,viscosity [m^2/s],kind,speed [%1],casing amplitude [%2]\n")
            .arg(units.speedUnit(), units.angleUnit());
    for (const AmplitudeCurve *c : visibleCurves()) {
        const QString prefix = QStringLiteral("%1,%2,%3,")
                                   .arg(c->ring, c->series)
                                   .arg(c->viscosity_m2_per_s, 0, 'g', 6);
        for (size_t i = 0;
             i < std::min(c->measuredSpeed_rpm.size(), c->measuredAmplitude_rad.size()); ++i)
            out += prefix + QStringLiteral("measured,%1,%2\n")
                                .arg(units.speedFrom_rpm(c->measuredSpeed_rpm[i]), 0, 'g', 8)
                                .arg(units.angleFrom_rad(c->measuredAmplitude_rad[i]), 0, 'g', 8);
        for (size_t i = 0;
             i < std::min(c->computedSpeed_rpm.size(), c->computedAmplitude_rad.size()); ++i)
            out += prefix + QStringLiteral("computed,%1,%2\n")
                                .arg(units.speedFrom_rpm(c->computedSpeed_rpm[i]), 0, 'g', 8)
                                .arg(units.angleFrom_rad(c->computedAmplitude_rad[i]), 0, 'g', 8);
    }
    return out;
}

} // namespace torsion::widgets
