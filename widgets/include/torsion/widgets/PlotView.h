#pragma once

#include <QString>
#include <QwtPlot>

class QwtPlotGrid;
class QwtPlotZoomer;
class QwtPlotPanner;
class QwtPlotMagnifier;
class QwtPlotPicker;

namespace torsion::widgets {

/// Base for every TorsionBench plot: a QwtPlot with a grid, a legend, rubber-band zoom (left
/// drag; right click steps back), pan (middle drag), wheel magnifier and a tracking picker whose
/// read-out is emitted as text for the status bar. Axis titles always carry units.
class PlotView : public QwtPlot
{
    Q_OBJECT

public:
    explicit PlotView(QWidget *parent = nullptr);
    ~PlotView() override;

    /// Sets the axis titles, e.g. "Engine speed [r/min]", "Amplitude [rad]".
    void setAxisTitles(const QString &xTitle, const QString &yTitle);

    /// Makes the current axis scales the zoomer's base (call after new data arrived).
    void resetZoomBase();

    /// Takes the title and the bottom, left and right axis ranges of `other` (print copies).
    void copyViewStateFrom(const QwtPlot &other);

    [[nodiscard]] QwtPlotGrid *grid() const { return m_grid; }
    [[nodiscard]] QwtPlotZoomer *zoomer() const { return m_zoomer; }
    [[nodiscard]] QwtPlotPicker *picker() const { return m_picker; }

signals:
    /// Read-out of the point under the mouse in plot coordinates, formatted with axis units.
    void pointerTextChanged(const QString &text);

protected:
    /// Formats a plot position for the status bar; views override it to add their own units.
    [[nodiscard]] virtual QString formatPosition(const QPointF &pos) const;

private:
    QwtPlotGrid *m_grid = nullptr;
    QwtPlotZoomer *m_zoomer = nullptr;
    QwtPlotPanner *m_panner = nullptr;
    QwtPlotMagnifier *m_magnifier = nullptr;
    QwtPlotPicker *m_picker = nullptr;
};

} // namespace torsion::widgets
