#include <torsion/widgets/PlotView.h>

#include <QwtLegend>
#include <QwtPickerMachine>
#include <QwtPlotCanvas>
#include <QwtPlotGrid>
#include <QwtPlotIntervalCurve>
#include <QwtPlotMagnifier>
#include <QwtPlotMarker>
#include <QwtPlotPanner>
#include <QwtPlotPicker>
#include <QwtPlotTextLabel>
#include <QwtPlotZoomer>
#include <QwtScaleDiv>
#include <QwtScaleWidget>
#include <QwtText>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

namespace {

/// The unit in the last [brackets] of an axis title, or empty.
QString unitOf(const QString &title)
{
    const qsizetype open = title.lastIndexOf(QLatin1Char('['));
    const qsizetype close = title.lastIndexOf(QLatin1Char(']'));
    return open >= 0 && close > open ? title.mid(open + 1, close - open - 1) : QString();
}

QString withUnit(double value, const QString &unit)
{
    const QString number = QString::number(value, 'g', 6);
    return unit.isEmpty() || unit == QLatin1String("-") ? number : number + QLatin1Char(' ') + unit;
}

/// A cursor line: a marker of its own run-time type, so that views clearing their markers
/// (detachItems(Rtti_PlotMarker)) leave it alone.
class CursorLine final : public QwtPlotMarker
{
public:
    using QwtPlotMarker::QwtPlotMarker;
    [[nodiscard]] int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 1; }
};

/// The synchronised cursor's colour (dark green: apart from the violet A/B lines).
const QColor kSyncColour(0, 120, 70);

/// A press and release this close [pixels] are a click, not a zoom drag.
constexpr double kClickSlack = 3.0;

/// Picker that forwards its tracker position as text without drawing it on the canvas.
class StatusPicker final : public QwtPlotPicker
{
public:
    explicit StatusPicker(QWidget *canvas)
        : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand,
                        QwtPicker::AlwaysOff, canvas)
    {
        setStateMachine(new QwtPickerTrackerMachine);
    }
};

} // namespace

PlotView::PlotView(QWidget *parent) : QwtPlot(parent), m_syncPen(kSyncColour, 1.5)
{
    setAutoReplot(false);
    setCanvasBackground(Qt::white);
    if (auto *c = qobject_cast<QwtPlotCanvas *>(canvas()))
        c->setFrameStyle(QFrame::Box | QFrame::Plain);

    m_grid = new QwtPlotGrid;
    m_grid->setMajorPen(QPen(QColor(200, 200, 200), 0, Qt::DotLine));
    m_grid->attach(this);

    insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    // On screen the axis titles do not wrap: a wrapped title's height depends on the axis
    // length, which depends on the other axis' title, and Qwt's layout could then swing between
    // two layouts for ever (a full core at idle). Print copies wrap them again (FigureExporter).
    for (QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::XTop, QwtAxis::YLeft, QwtAxis::YRight}) {
        QwtText title = axisWidget(axis)->title();
        title.setRenderFlags(title.renderFlags() & ~Qt::TextWordWrap);
        axisWidget(axis)->setTitle(title);
    }

    m_zoomer = new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, canvas());
    m_zoomer->setTrackerMode(QwtPicker::AlwaysOff);
    m_zoomer->setRubberBandPen(QPen(Qt::darkBlue, 0, Qt::DashLine));

    m_panner = new QwtPlotPanner(canvas());
    m_panner->setMouseButton(Qt::MiddleButton);

    m_magnifier = new QwtPlotMagnifier(canvas());
    m_magnifier->setMouseButton(Qt::NoButton);

    m_picker = new StatusPicker(canvas());
    connect(m_picker, qOverload<const QPointF &>(&QwtPlotPicker::moved), this,
            [this](const QPointF &p) { emit pointerTextChanged(formatPosition(p)); });

    for (std::size_t i = 0; i < m_cursorLines.size(); ++i) {
        auto *line = new CursorLine(i == 0 ? tr("Cursor A") : tr("Cursor B"));
        line->setLineStyle(QwtPlotMarker::VLine);
        line->setLinePen(QPen(QColor(90, 20, 120), 1.0, i == 0 ? Qt::DashLine : Qt::DashDotLine));
        QwtText letter(i == 0 ? QStringLiteral("A") : QStringLiteral("B"));
        letter.setColor(QColor(90, 20, 120));
        line->setLabel(letter);
        line->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
        line->setZ(40.0);
        line->setVisible(false);
        line->attach(this);
        m_cursorLines[i] = line;
    }
    m_cursorLabel = new QwtPlotTextLabel;
    m_cursorLabel->setZ(41.0);
    m_cursorLabel->attach(this);
    canvas()->installEventFilter(this);
    if (canvas()->focusPolicy() == Qt::NoFocus)
        canvas()->setFocusPolicy(Qt::ClickFocus); // Esc clears the cursors
}

PlotView::~PlotView() = default;

void PlotView::setAxisTitles(const QString &xTitle, const QString &yTitle)
{
    setAxisTitle(QwtAxis::XBottom, xTitle);
    setAxisTitle(QwtAxis::YLeft, yTitle);
}

void PlotView::resetZoomBase()
{
    m_zoomer->setZoomBase(true);
}

void PlotView::copyViewStateFrom(const QwtPlot &other)
{
    setTitle(other.title());
    for (QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight}) {
        const QwtScaleDiv &div = other.axisScaleDiv(axis);
        setAxisScale(axis, div.lowerBound(), div.upperBound());
    }
    updateAxes(); // scale divisions valid at once, not only after the next replot
}

void PlotView::setCursorAt(Cursor cursor, QPointF pos)
{
    m_cursors[static_cast<std::size_t>(cursor)] = pos;
    updateCursors();
}

void PlotView::clearCursors()
{
    m_cursors = {};
    updateCursors();
}

std::optional<QPointF> PlotView::cursorPosition(Cursor cursor) const
{
    return m_cursors[static_cast<std::size_t>(cursor)];
}

QString PlotView::cursorText() const
{
    if (!m_cursors[0] || !m_cursors[1])
        return {};
    const QPointF a = *m_cursors[0], b = *m_cursors[1];
    const QString xUnit = unitOf(axisTitle(QwtAxis::XBottom).text());
    const QString yUnit = unitOf(axisTitle(QwtAxis::YLeft).text());
    const double dx = b.x() - a.x();
    QString text =
        tr("A: %1, %2\nB: %3, %4\nΔx = %5, Δy = %6")
            .arg(withUnit(a.x(), xUnit), withUnit(a.y(), yUnit), withUnit(b.x(), xUnit),
                 withUnit(b.y(), yUnit), withUnit(dx, xUnit), withUnit(b.y() - a.y(), yUnit));
    // What the difference means on the common abscissae: a period, or a speed step.
    // (A speed shown like its rotation frequency, r/min with cpm or Hz with Hz, needs no line.)
    if (xUnit == QLatin1String("s") && dx != 0.0)
        text += tr("\n1/Δx = %1")
                    .arg(withUnit(m_units.frequencyFrom_Hz(1.0 / std::abs(dx)),
                                  m_units.frequencyUnit()));
    else if (xUnit == m_units.speedUnit() && std::abs(m_units.frequencyPerSpeed() - 1.0) > 1e-12)
        text += tr("\nΔx = %1")
                    .arg(withUnit(dx * m_units.frequencyPerSpeed(), m_units.frequencyUnit()));
    if (a.y() != 0.0 && yUnit != QLatin1String("dB"))
        text += tr("\nB/A = %1").arg(b.y() / a.y(), 0, 'g', 4);
    return text;
}

void PlotView::setDisplayUnits(const DisplayUnits &units)
{
    if (units == m_units)
        return;
    m_units = units;
    const bool hadCursors = m_cursors[0] || m_cursors[1];
    m_cursors = {};
    displayUnitsChanged();
    if (hadCursors)
        updateCursors();
}

void PlotView::placeVerticalLines(std::vector<QwtPlotMarker *> &lines, const std::vector<double> &x,
                                  const QString &title, const QPen &pen, double z)
{
    while (lines.size() > x.size()) {
        lines.back()->detach();
        delete lines.back();
        lines.pop_back();
    }
    while (lines.size() < x.size()) {
        auto *line = new CursorLine(title);
        line->setLineStyle(QwtPlotMarker::VLine);
        line->setLinePen(pen);
        line->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
        line->setZ(z);
        line->attach(this);
        lines.push_back(line);
    }
    for (std::size_t i = 0; i < x.size(); ++i)
        lines[i]->setXValue(x[i]);
}

void PlotView::showSyncCursor(const std::vector<double> &x, const QString &label)
{
    m_syncX = x;
    placeVerticalLines(m_syncLines, x, tr("Speed cursor"), m_syncPen, 39.0);
    QwtText text(label);
    text.setColor(m_syncPen.color().darker(130));
    text.setBackgroundBrush(QColor(255, 255, 255, 200));
    for (QwtPlotMarker *line : m_syncLines)
        line->setLabel(text);
    replot();
}

void PlotView::setSyncCursorPen(const QPen &pen)
{
    m_syncPen = pen;
    for (QwtPlotMarker *line : m_syncLines)
        line->setLinePen(pen);
}

QPointF PlotView::plotPosition(QPointF canvasPixel) const
{
    return {invTransform(QwtAxis::XBottom, int(std::lround(canvasPixel.x()))),
            invTransform(QwtAxis::YLeft, int(std::lround(canvasPixel.y())))};
}

bool PlotView::clearViewCursors()
{
    const bool any = m_cursors[0] || m_cursors[1] || !m_syncX.empty();
    clearCursors();
    return any;
}

void PlotView::updateCursors()
{
    for (std::size_t i = 0; i < m_cursors.size(); ++i) {
        m_cursorLines[i]->setVisible(m_cursors[i].has_value());
        if (m_cursors[i])
            m_cursorLines[i]->setValue(*m_cursors[i]);
    }
    const QString readOut = cursorText();
    if (readOut.isEmpty()) { // no cursor: no empty framed box in the corner
        m_cursorLabel->setText(QwtText());
        replot();
        return;
    }
    QwtText text(readOut);
    text.setRenderFlags(Qt::AlignRight | Qt::AlignTop);
    text.setColor(QColor(60, 10, 90));
    text.setBackgroundBrush(QColor(255, 255, 255, 215));
    text.setBorderPen(QPen(QColor(90, 20, 120), 0.8));
    text.setBorderRadius(2.0);
    m_cursorLabel->setText(text);
    replot();
}

bool PlotView::canvasMouseEvent(QMouseEvent *mouse, QEvent::Type type)
{
    const Qt::KeyboardModifiers mods = mouse->modifiers() & Qt::KeyboardModifierMask;
    const QPointF p = mouse->position();
    if (mouse->button() != Qt::LeftButton)
        return false;
    if (type == QEvent::MouseButtonPress &&
        (mods == Qt::ShiftModifier || mods == Qt::ControlModifier)) {
        setCursorAt(mods == Qt::ShiftModifier ? Cursor::A : Cursor::B, plotPosition(p));
        return true;
    }
    if (type == QEvent::MouseButtonPress) {
        m_pressAt = mods == Qt::NoModifier ? std::optional<QPointF>(p) : std::nullopt;
    } else if (type == QEvent::MouseButtonRelease) {
        // Not consumed: the zoomer ends its (empty) rubber band and zooms nowhere.
        const bool click = m_pressAt && (p - *m_pressAt).manhattanLength() <= kClickSlack;
        m_pressAt.reset();
        if (click && m_syncEnabled)
            emit syncCursorPicked(plotPosition(p).x());
    } else if (type == QEvent::MouseButtonDblClick) {
        m_pressAt.reset();
        emit canvasDoubleClicked(plotPosition(p));
        return true;
    }
    return false;
}

bool PlotView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == canvas()) {
        const QEvent::Type type = event->type();
        if (type == QEvent::MouseButtonPress || type == QEvent::MouseButtonRelease ||
            type == QEvent::MouseButtonDblClick) {
            if (canvasMouseEvent(static_cast<QMouseEvent *>(event), type))
                return true;
        } else if (type == QEvent::KeyPress &&
                   static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape) {
            if (clearViewCursors()) {
                emit cursorsCleared();
                return true;
            }
        }
    }
    return QwtPlot::eventFilter(watched, event);
}

QString PlotView::formatPosition(const QPointF &pos) const
{
    return QStringLiteral("%1 = %2,  %3 = %4")
        .arg(axisTitle(QwtAxis::XBottom).text())
        .arg(pos.x(), 0, 'g', 6)
        .arg(axisTitle(QwtAxis::YLeft).text())
        .arg(pos.y(), 0, 'g', 6);
}

void attachSigmaBands(QwtPlot &plot, const std::vector<double> &x, const std::vector<double> &y,
                      const std::vector<double> &sigma, double xs, double ys, const QColor &colour,
                      const QString &title, bool inLegend)
{
    for (const double k : {2.0, 1.0}) {
        QVector<QwtIntervalSample> band;
        for (std::size_t j = 0; j < x.size() && j < y.size() && j < sigma.size(); ++j)
            if (std::isfinite(sigma[j]))
                band.push_back({x[j] * xs, ys * std::max(y[j] - k * sigma[j], 0.0),
                                ys * (y[j] + k * sigma[j])});
        if (band.isEmpty())
            continue;
        auto *tube = new QwtPlotIntervalCurve(title.arg(k));
        QColor fill = colour;
        fill.setAlphaF(k == 1.0 ? 0.30 : 0.15);
        tube->setBrush(fill);
        tube->setPen(QPen(Qt::NoPen));
        tube->setItemAttribute(QwtPlotItem::Legend, inLegend);
        tube->setZ(1.0);
        tube->setSamples(band);
        tube->attach(&plot);
    }
}

XAxisLink::XAxisLink(std::vector<PlotView *> plots, QObject *parent)
    : QObject(parent), m_plots(std::move(plots))
{
    for (PlotView *from : m_plots)
        connect(from->axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
                [this, from] {
                    if (m_busy)
                        return;
                    m_busy = true;
                    const QwtScaleDiv &div = from->axisScaleDiv(QwtAxis::XBottom);
                    for (PlotView *to : m_plots) {
                        // Only a real change: every replot announces its scale again, and
                        // setting an equal range would replot (and announce) back, for ever.
                        const QwtScaleDiv &has = to->axisScaleDiv(QwtAxis::XBottom);
                        if (to == from || (has.lowerBound() == div.lowerBound() &&
                                           has.upperBound() == div.upperBound()))
                            continue;
                        to->setAxisScale(QwtAxis::XBottom, div.lowerBound(), div.upperBound());
                        to->replot();
                    }
                    m_busy = false;
                });
}

} // namespace torsion::widgets
