#include <torsion/widgets/OrderMapView.h>

#include <torsion/widgets/GridRasterData.h>

#include <QwtAbstractLegend>
#include <QwtColorMap>
#include <QwtLinearScaleEngine>
#include <QwtLogScaleEngine>
#include <QwtPlotCurve>
#include <QwtPlotGrid>
#include <QwtPlotMarker>
#include <QwtPlotSpectrogram>
#include <QwtScaleDiv>
#include <QwtScaleWidget>
#include <QwtSymbol>
#include <QwtText>

#include <cmath>

namespace torsion::widgets {

namespace {

/// Labels over the colour map sit on a dark translucent box: white on the map's bright end
/// (yellow) cannot be read otherwise.
void onDarkBox(QwtText &text)
{
    text.setBackgroundBrush(QColor(10, 10, 30, 200));
    text.setBorderRadius(2.0);
    text.setBorderPen(QPen(Qt::NoPen));
}

/// Perceptually ordered dark-blue -> teal -> yellow map; `log` maps log10 of the value.
class AmplitudeColourMap final : public QwtLinearColorMap
{
public:
    explicit AmplitudeColourMap(bool log)
        : QwtLinearColorMap(QColor(15, 15, 70), QColor(255, 250, 210)), m_log(log)
    {
        addColorStop(0.25, QColor(40, 70, 190));
        addColorStop(0.5, QColor(20, 165, 150));
        addColorStop(0.75, QColor(240, 200, 30));
    }

    QRgb rgb(const QwtInterval &interval, double value) const override
    {
        if (!std::isfinite(value))
            return 0u; // transparent
        if (!m_log)
            return QwtLinearColorMap::rgb(interval, value);
        if (!(value > 0.0) || !(interval.minValue() > 0.0))
            return 0u;
        return QwtLinearColorMap::rgb(
            QwtInterval(std::log10(interval.minValue()), std::log10(interval.maxValue())),
            std::log10(value));
    }

private:
    bool m_log;
};

QString yTitle(OrderMapData::YKind kind, const DisplayUnits &units)
{
    return kind == OrderMapData::YKind::Order
               ? OrderMapView::tr("Engine order [-]")
               : OrderMapView::tr("Frequency [%1]").arg(units.frequencyUnit());
}

/// `data` in the shown units: speeds, frequencies (rows, natural frequencies, resonances) and
/// amplitudes in rad scaled (the grid copied only when its scale is not 1).
OrderMapData shown(const OrderMapData &data, const DisplayUnits &units)
{
    OrderMapData out = data;
    const double xs = units.speedScale(), fs = units.frequencyScale();
    for (double &x : out.speed_rpm)
        x *= xs;
    if (data.yKind == OrderMapData::YKind::Frequency_Hz) {
        out.yMin *= fs;
        out.yMax *= fs;
    }
    for (double &f : out.naturalFrequencies_Hz)
        f *= fs;
    for (ResonanceMarker &r : out.resonances) {
        r.speed_rpm *= xs;
        r.frequency_Hz *= fs;
    }
    if (data.amplitudeUnit == QLatin1String("rad")) {
        out.amplitudeUnit = units.angleUnit();
        if (data.amplitude && units.angleScale() != 1.0) {
            auto values = std::make_shared<std::vector<double>>(*data.amplitude);
            for (double &v : *values)
                v *= units.angleScale();
            out.amplitude = std::move(values);
        }
    }
    return out;
}

} // namespace

OrderMapView::OrderMapView(QWidget *parent) : PlotView(parent)
{
    m_spectrogram = new QwtPlotSpectrogram(tr("Amplitude"));
    m_spectrogram->setRenderThreadCount(0); // one tile per core
    m_spectrogram->setCachePolicy(QwtPlotRasterItem::PaintCache);
    m_spectrogram->setDisplayMode(QwtPlotSpectrogram::ImageMode, true);
    m_spectrogram->setItemAttribute(QwtPlotItem::Legend, false);
    m_spectrogram->attach(this);
    setAxisVisible(QwtAxis::YRight, true);
    axisWidget(QwtAxis::YRight)->setColorBarEnabled(true);
    axisWidget(QwtAxis::YRight)->setColorBarWidth(14);
    if (auto *legend = this->legend())
        legend->hide();
    grid()->hide(); // the cells are the picture; the order lines give orientation
    setSyncCursorEnabled(true);
    setSyncCursorPen(QPen(QColor(255, 70, 200), 2.0)); // magenta: not in the colour map
    rebuild();
}

OrderMapView::~OrderMapView() = default;

void OrderMapView::setData(const OrderMapData &data)
{
    m_data = data;
    rebuild();
}

void OrderMapView::setLogScale(bool log)
{
    m_log = log;
    rebuild();
}

QwtInterval OrderMapView::colourRange() const
{
    return m_spectrogram->data() ? m_spectrogram->data()->interval(Qt::ZAxis) : QwtInterval();
}

QRgb OrderMapView::colourOf(double amplitude) const
{
    return AmplitudeColourMap(m_log).rgb(colourRange(), amplitude);
}

void OrderMapView::clearOverlays()
{
    for (QwtPlotItem *item : std::as_const(m_overlays)) {
        item->detach();
        delete item;
    }
    m_overlays.clear();
}

void OrderMapView::addNaturalFrequencies(const OrderMapData &data, double x0, double x1, double y1)
{
    const DisplayUnits &units = displayUnits();
    const bool byOrder = data.yKind == OrderMapData::YKind::Order;
    const double perSpeed = units.frequencyPerSpeed();
    const QPen naturalPen(QColor(255, 80, 80), 1.5, Qt::DashDotLine);
    for (size_t i = 0; i < data.naturalFrequencies_Hz.size(); ++i) {
        const double f = data.naturalFrequencies_Hz[i]; // shown unit
        const QString title =
            tr("Mode %1: %2 %3").arg(i + 1).arg(f, 0, 'f', 1).arg(units.frequencyUnit());
        if (byOrder) {
            // n = 60 f / N (in shown units n = f / (perSpeed N)), sampled densely enough to
            // look smooth.
            QVector<double> xs, ys;
            const int steps = 200;
            for (int k = 0; k <= steps; ++k) {
                const double speed = x0 + (x1 - x0) * k / steps;
                if (speed > 0.0 && f / (perSpeed * speed) <= y1) {
                    xs.push_back(speed);
                    ys.push_back(f / (perSpeed * speed));
                }
            }
            auto *curve = new QwtPlotCurve(title);
            curve->setItemAttribute(QwtPlotItem::Legend, false);
            curve->setPen(naturalPen);
            curve->setSamples(xs, ys);
            curve->attach(this);
            m_overlays.push_back(curve);
        } else {
            auto *marker = new QwtPlotMarker(title);
            marker->setLineStyle(QwtPlotMarker::HLine);
            marker->setLinePen(naturalPen);
            marker->setYValue(f);
            QwtText text(tr("f%1 = %2 %3").arg(i + 1).arg(f, 0, 'f', 0).arg(units.frequencyUnit()));
            QFont font = text.font();
            font.setPointSizeF(font.pointSizeF() * 0.85);
            text.setFont(font);
            text.setColor(QColor(255, 170, 170));
            onDarkBox(text);
            marker->setLabel(text);
            marker->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
            marker->attach(this);
            m_overlays.push_back(marker);
        }
    }
}

void OrderMapView::rebuild()
{
    clearOverlays();
    const DisplayUnits &units = displayUnits();
    const OrderMapData data = shown(m_data, units); // what is drawn, in the shown units
    auto *raster = new GridRasterData(data);
    const QwtInterval range = raster->valueRange(m_log);
    raster->setValueRange(range);
    m_spectrogram->setData(raster);
    m_spectrogram->setColorMap(new AmplitudeColourMap(m_log));

    const QString unit = data.amplitudeUnit;
    setAxisTitles(tr("Engine speed [%1]").arg(units.speedUnit()), yTitle(data.yKind, units));
    setAxisTitle(QwtAxis::YRight, tr("Amplitude [%1]").arg(unit));
    axisWidget(QwtAxis::YRight)->setColorMap(range, new AmplitudeColourMap(m_log));
    if (m_log)
        setAxisScaleEngine(QwtAxis::YRight, new QwtLogScaleEngine);
    else
        setAxisScaleEngine(QwtAxis::YRight, new QwtLinearScaleEngine);
    setAxisScale(QwtAxis::YRight, range.minValue(), range.maxValue());

    const QwtInterval xr = raster->interval(Qt::XAxis), yr = raster->interval(Qt::YAxis);
    const bool haveGrid = !data.speed_rpm.empty() && data.rows > 0;
    const bool byOrder = data.yKind == OrderMapData::YKind::Order;
    const double x0 = haveGrid ? xr.minValue() : 0.0;
    const double x1 = haveGrid ? xr.maxValue() : units.speedFrom_rpm(3000.0);
    const double y0 = haveGrid ? yr.minValue() : 0.0;
    const double y1 = haveGrid ? yr.maxValue() : units.frequencyFrom_Hz(500.0);
    // Shown frequency per shown speed of order 1 (f = n N / 60 in Hz and r/min).
    const double perSpeed = units.frequencyPerSpeed();

    // White order lines with a dark edge: readable on both ends of the colour map.
    const QPen orderPen(QColor(255, 255, 255, 220), 1.0);
    const QPen orderEdgePen(QColor(10, 10, 30, 120), 3.0);
    for (double n : byOrder ? std::vector<double>{} : data.orders) {
        QVector<double> xs, ys;
        QPointF labelAt;
        // The label sits above the line just before its visible end, inside the canvas.
        if (byOrder) {
            xs = {x0, x1};
            ys = {n, n};
            labelAt = {x0 + 0.97 * (x1 - x0), n};
        } else {
            // f = n N / 60, clipped to the visible frequency range.
            const double xEnd = std::min(x1, y1 / (n * perSpeed));
            xs = {x0, xEnd};
            ys = {n * perSpeed * x0, n * perSpeed * xEnd};
            const double xLabel = x0 + 0.93 * (xEnd - x0);
            labelAt = {xLabel, n * perSpeed * xLabel};
        }
        for (const bool edge : {true, false}) {
            auto *line = new QwtPlotCurve(tr("Order %1").arg(n));
            line->setItemAttribute(QwtPlotItem::Legend, false);
            line->setPen(edge ? orderEdgePen : orderPen);
            line->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            line->setSamples(xs, ys);
            if (edge)
                line->setZ(line->z() - 0.5);
            line->attach(this);
            m_overlays.push_back(line);
        }
        auto *label = new QwtPlotMarker;
        QwtText text(QString::number(n));
        text.setColor(Qt::white);
        onDarkBox(text);
        label->setLabel(text);
        label->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
        label->setValue(labelAt);
        label->attach(this);
        m_overlays.push_back(label);
    }

    addNaturalFrequencies(data, x0, x1, y1);

    for (const ResonanceMarker &r : data.resonances) {
        auto *marker = new QwtPlotMarker(r.label);
        marker->setSymbol(
            new QwtSymbol(QwtSymbol::Ellipse, Qt::NoBrush, QPen(Qt::red, 2.0), QSize(12, 12)));
        marker->setValue(r.speed_rpm, byOrder ? r.order : r.frequency_Hz);
        marker->attach(this);
        m_overlays.push_back(marker);
    }

    setAxisScale(QwtAxis::XBottom, x0, x1);
    setAxisScale(QwtAxis::YLeft, y0, y1);
    replot();
    resetZoomBase();
}

QList<QwtPlot *> OrderMapView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> OrderMapView::createPrintCopy() const
{
    auto copy = std::make_unique<OrderMapView>();
    copy->setDisplayUnits(displayUnits());
    copy->setData(m_data);
    copy->setLogScale(m_log);
    const QwtScaleDiv colourDiv = copy->axisScaleDiv(QwtAxis::YRight);
    copy->copyViewStateFrom(*this);
    copy->setAxisScale(QwtAxis::YRight, colourDiv.lowerBound(), colourDiv.upperBound());
    copy->updateAxes();
    return copy;
}

QString OrderMapView::dataCsv() const
{
    const DisplayUnits &units = displayUnits();
    const bool byOrder = m_data.yKind == OrderMapData::YKind::Order;
    const bool angle = m_data.amplitudeUnit == QLatin1String("rad");
    const double ys = byOrder ? 1.0 : units.frequencyScale();
    const double zs = angle ? units.angleScale() : 1.0;
    QString out = QStringLiteral("speed [%1],%2,amplitude [%3]\n")
                      .arg(units.speedUnit(),
                           byOrder ? QStringLiteral("order [-]")
                                   : QStringLiteral("frequency [%1]").arg(units.frequencyUnit()),
                           angle ? units.angleUnit() : m_data.amplitudeUnit);
    const size_t columns = m_data.speed_rpm.size();
    if (!m_data.amplitude || m_data.amplitude->size() < m_data.rows * columns)
        return out;
    const double dy = m_data.rows > 1 ? (m_data.yMax - m_data.yMin) / double(m_data.rows - 1) : 0.0;
    for (size_t iy = 0; iy < m_data.rows; ++iy)
        for (size_t ix = 0; ix < columns; ++ix)
            out += QString::number(units.speedFrom_rpm(m_data.speed_rpm[ix]), 'g', 8) +
                   QLatin1Char(',') +
                   QString::number((m_data.yMin + dy * double(iy)) * ys, 'g', 8) +
                   QLatin1Char(',') +
                   QString::number((*m_data.amplitude)[iy * columns + ix] * zs, 'g', 8) +
                   QLatin1Char('\n');
    return out;
}

QString OrderMapView::formatPosition(const QPointF &pos) const
{
    const double a =
        m_spectrogram->data() ? m_spectrogram->data()->value(pos.x(), pos.y()) : std::nan("");
    const DisplayUnits &units = displayUnits();
    const bool byOrder = m_data.yKind == OrderMapData::YKind::Order;
    const QString amplitudeUnit =
        m_data.amplitudeUnit == QLatin1String("rad") ? units.angleUnit() : m_data.amplitudeUnit;
    // Whole r/min or cpm; a speed in Hz (or cpm / Hz ratio) keeps two decimals.
    const int speedDecimals = units.speed == DisplayUnits::Speed::Hertz ? 2 : 0;
    const int frequencyDecimals =
        units.frequency == DisplayUnits::Frequency::CyclesPerMinute ? 0 : 1;
    return tr("Speed %1 %2, %3 %4, amplitude %5 %6")
        .arg(pos.x(), 0, 'f', speedDecimals)
        .arg(units.speedUnit(), byOrder ? tr("order") : tr("frequency"),
             byOrder ? QString::number(pos.y(), 'f', 2)
                     : QStringLiteral("%1 %2")
                           .arg(pos.y(), 0, 'f', frequencyDecimals)
                           .arg(units.frequencyUnit()))
        .arg(a, 0, 'g', 4)
        .arg(amplitudeUnit);
}

} // namespace torsion::widgets
