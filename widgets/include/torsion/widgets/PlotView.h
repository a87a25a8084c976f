#pragma once

#include <torsion/widgets/DisplayUnits.h>

#include <QEvent>
#include <QPen>
#include <QPointF>
#include <QString>
#include <QwtPlot>

#include <array>
#include <optional>
#include <vector>

class QMouseEvent;

class QwtPlotGrid;
class QwtPlotMarker;
class QwtPlotTextLabel;
class QwtPlotZoomer;
class QwtPlotPanner;
class QwtPlotMagnifier;
class QwtPlotPicker;

namespace torsion::widgets {

/// Base for every TorsionBench plot: a QwtPlot with a grid, a legend, rubber-band zoom (left
/// drag; right click steps back), pan (middle drag), wheel magnifier and a tracking picker whose
/// read-out is emitted as text for the status bar. Axis titles always carry units.
/// A/B cursors: Shift + left click sets cursor A, Ctrl + left click cursor B at the clicked point
/// (a vertical line with its letter); with both set, a read-out in the canvas corner gives both
/// points and their differences (and 1/dx as a frequency on a time axis, dx as a rotation
/// frequency on a speed axis, both in the frequency unit of displayUnits()). Esc on the canvas
/// clears them. Print copies have no cursors.
/// Synchronised cursor: with setSyncCursorEnabled(), a plain left click (no modifier, no drag:
/// the zoomer ignores it) emits syncCursorPicked() with the clicked x; showSyncCursor() draws
/// solid vertical lines at given x values (the application keeps the views in step). A left
/// double-click emits canvasDoubleClicked() for the views' own actions.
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

    enum class Cursor { A, B };
    /// Sets `cursor` at `pos` (plot coordinates of the bottom and left axes) and updates the
    /// read-out; the mouse does the same.
    void setCursorAt(Cursor cursor, QPointF pos);
    /// Removes both cursors and the read-out.
    void clearCursors();
    [[nodiscard]] std::optional<QPointF> cursorPosition(Cursor cursor) const;
    /// The cursors' read-out (empty unless both are set).
    [[nodiscard]] QString cursorText() const;

    /// The units the plot shows angles, speeds and frequencies in. Setting new units clears the
    /// A/B cursors (they sit at shown values) and calls displayUnitsChanged(), where a view
    /// rebuilds its series and axis titles.
    void setDisplayUnits(const DisplayUnits &units);
    [[nodiscard]] const DisplayUnits &displayUnits() const { return m_units; }
    /// Plain clicks pick the synchronised cursor (views whose x-axis is engine speed or time).
    void setSyncCursorEnabled(bool enabled) { m_syncEnabled = enabled; }
    [[nodiscard]] bool isSyncCursorEnabled() const { return m_syncEnabled; }
    /// Draws the synchronised cursor as vertical lines at `x` (bottom-axis coordinates, one line
    /// a value, labelled `label`); empty removes it. Emits nothing.
    void showSyncCursor(const std::vector<double> &x, const QString &label = {});
    [[nodiscard]] const std::vector<double> &syncCursor() const { return m_syncX; }

    [[nodiscard]] QwtPlotGrid *grid() const { return m_grid; }
    [[nodiscard]] QwtPlotZoomer *zoomer() const { return m_zoomer; }
    [[nodiscard]] QwtPlotPicker *picker() const { return m_picker; }

signals:
    /// Read-out of the point under the mouse in plot coordinates, formatted with axis units.
    void pointerTextChanged(const QString &text);
    /// The user placed the synchronised cursor at bottom-axis coordinate `x` (plain click).
    void syncCursorPicked(double x);
    /// Esc on the canvas: the user removed the cursors (the synchronised one too).
    void cursorsCleared();
    /// A left double-click at `pos` (bottom and left axis coordinates).
    void canvasDoubleClicked(QPointF pos);

protected:
    /// Formats a plot position for the status bar; views override it to add their own units.
    [[nodiscard]] virtual QString formatPosition(const QPointF &pos) const;
    bool eventFilter(QObject *watched, QEvent *event) override;
    /// Called by setDisplayUnits after the units changed; the default does nothing.
    virtual void displayUnitsChanged() {}

    /// Esc on the canvas: clears the A/B cursors and says whether there was any cursor (the
    /// synchronised one included: the application removes that through cursorsCleared()).
    /// Views with cursors of their own override it and call the base.
    virtual bool clearViewCursors();
    /// The pen of the synchronised cursor's lines (a view on a colour map wants another).
    void setSyncCursorPen(const QPen &pen);
    /// Makes `lines` one vertical cursor line (own run-time type, kept when a view clears its
    /// markers; label at the bottom right) per value of `x`, at those x, creating or deleting
    /// lines as needed. Does not replot.
    void placeVerticalLines(std::vector<QwtPlotMarker *> &lines, const std::vector<double> &x,
                            const QString &title, const QPen &pen, double z);
    /// Plot coordinates of a canvas pixel.
    [[nodiscard]] QPointF plotPosition(QPointF canvasPixel) const;

private:
    void updateCursors();
    bool canvasMouseEvent(QMouseEvent *mouse, QEvent::Type type);

    QwtPlotGrid *m_grid = nullptr;
    QwtPlotZoomer *m_zoomer = nullptr;
    QwtPlotPanner *m_panner = nullptr;
    QwtPlotMagnifier *m_magnifier = nullptr;
    QwtPlotPicker *m_picker = nullptr;
    std::array<std::optional<QPointF>, 2> m_cursors;
    std::array<QwtPlotMarker *, 2> m_cursorLines{};
    QwtPlotTextLabel *m_cursorLabel = nullptr;
    DisplayUnits m_units;
    bool m_syncEnabled = false;
    std::vector<double> m_syncX;
    std::vector<QwtPlotMarker *> m_syncLines;
    QPen m_syncPen;
    std::optional<QPointF> m_pressAt; ///< canvas pixel of a plain left press
};

/// The 2- and 1-sigma bands y +- k sigma around a computed line on `plot` (2 sigma lighter, under
/// 1 sigma, both under the lines; the lower edge clipped at 0, for amplitudes), in the display
/// scales xs, ys, titled `title` with %1 = k; points without a finite sigma are left out.
void attachSigmaBands(QwtPlot &plot, const std::vector<double> &x, const std::vector<double> &y,
                      const std::vector<double> &sigma, double xs, double ys, const QColor &colour,
                      const QString &title, bool inLegend);

/// Keeps the x-axes of stacked plots in step: zooming or panning one sets the same x range on the
/// others. While suspended (a view rescaling all its plots itself) nothing is passed on.
class XAxisLink final : public QObject
{
    Q_OBJECT

public:
    XAxisLink(std::vector<PlotView *> plots, QObject *parent);
    void setSuspended(bool suspended) { m_busy = suspended; }

private:
    std::vector<PlotView *> m_plots;
    bool m_busy = false;
};

} // namespace torsion::widgets
