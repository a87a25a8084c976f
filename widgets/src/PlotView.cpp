#include <torsion/widgets/PlotView.h>

#include <QwtLegend>
#include <QwtPickerMachine>
#include <QwtPlotCanvas>
#include <QwtPlotGrid>
#include <QwtPlotMagnifier>
#include <QwtPlotPanner>
#include <QwtPlotPicker>
#include <QwtPlotZoomer>
#include <QwtScaleDiv>
#include <QwtText>

#include <QPen>

namespace torsion::widgets {

namespace {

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

QString PlotView::formatPosition(const QPointF &pos) const
{
    return QStringLiteral("%1 = %2,  %3 = %4")
        .arg(axisTitle(QwtAxis::XBottom).text())
        .arg(pos.x(), 0, 'g', 6)
        .arg(axisTitle(QwtAxis::YLeft).text())
        .arg(pos.y(), 0, 'g', 6);
}

} // namespace torsion::widgets
