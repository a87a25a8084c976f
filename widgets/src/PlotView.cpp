#include <torsion/widgets/PlotView.h>

#include <QwtLegend>
#include <QwtPickerMachine>
#include <QwtPlotCanvas>
#include <QwtPlotGrid>
#include <QwtPlotMagnifier>
#include <QwtPlotMarker>
#include <QwtPlotPanner>
#include <QwtPlotPicker>
#include <QwtPlotTextLabel>
#include <QwtPlotZoomer>
#include <QwtScaleDiv>
#include <QwtText>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPen>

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

PlotView::PlotView(QWidget *parent) : QwtPlot(parent)
{
    setAutoReplot(false);
    setCanvasBackground(Qt::white);
    if (auto *c = qobject_cast<QwtPlotCanvas *>(canvas()))
        c->setFrameStyle(QFrame::Box | QFrame::Plain);

    m_grid = new QwtPlotGrid;
    m_grid->setMajorPen(QPen(QColor(200, 200, 200), 0, Qt::DotLine));
    m_grid->attach(this);

    insertLegend(new QwtLegend, QwtPlot::BottomLegend);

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

void PlotView::updateCursors()
{
    for (std::size_t i = 0; i < m_cursors.size(); ++i) {
        m_cursorLines[i]->setVisible(m_cursors[i].has_value());
        if (m_cursors[i])
            m_cursorLines[i]->setValue(*m_cursors[i]);
    }
    QwtText text(cursorText());
    text.setRenderFlags(Qt::AlignRight | Qt::AlignTop);
    text.setColor(QColor(60, 10, 90));
    text.setBackgroundBrush(QColor(255, 255, 255, 215));
    text.setBorderPen(QPen(QColor(90, 20, 120), 0.8));
    text.setBorderRadius(2.0);
    m_cursorLabel->setText(text);
    replot();
}

bool PlotView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == canvas()) {
        if (event->type() == QEvent::MouseButtonPress) {
            auto *mouse = static_cast<QMouseEvent *>(event);
            const Qt::KeyboardModifiers mods = mouse->modifiers() & Qt::KeyboardModifierMask;
            if (mouse->button() == Qt::LeftButton &&
                (mods == Qt::ShiftModifier || mods == Qt::ControlModifier)) {
                const QPointF p = mouse->position();
                setCursorAt(mods == Qt::ShiftModifier ? Cursor::A : Cursor::B,
                            {invTransform(QwtAxis::XBottom, int(std::lround(p.x()))),
                             invTransform(QwtAxis::YLeft, int(std::lround(p.y())))});
                return true;
            }
        } else if (event->type() == QEvent::KeyPress &&
                   static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape &&
                   (m_cursors[0] || m_cursors[1])) {
            clearCursors();
            return true;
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

} // namespace torsion::widgets
