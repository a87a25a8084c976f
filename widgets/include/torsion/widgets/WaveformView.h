#pragma once

#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/SeriesLegend.h>
#include <torsion/widgets/ViewData.h>

#include <QWidget>

class QwtPlotCurve;

namespace torsion::widgets {

class PlotView;
class XAxisLink;

/// Casing and ring torsional displacement of one run, in two stacked plots whose x-axes are
/// linked (zooming or panning one moves the other). Draws tens of millions of samples smoothly:
/// a LevelOfDetailCurve shows, per pixel column, the four samples Qwt's aggressive point filter
/// would keep, found in a min/max pyramid instead of by mapping every sample.
/// Synchronised cursor: a plain click on either plot emits timeCursorPicked() with the time of
/// the clicked sample; showTimeCursor() draws lines at given times on both plots (at the
/// crank angles of those times when the x-axis is the crank angle, read from the data).
/// Overlay: several runs at once, run i's casing in style::seriesStyle(2 i), its ring in
/// seriesStyle(2 i + 1) (colour, dash pattern, 24 markers along the record above all lines), with a
/// legend under each plot whose check boxes show or hide a run in both plots.
class WaveformView final : public QWidget, public Figure
{
    Q_OBJECT

public:
    enum class XAxis { Time, CrankAngle };

    explicit WaveformView(QWidget *parent = nullptr);
    ~WaveformView() override;

    /// Builds the min/max pyramids of `data` that the view draws it with (O(n); any thread:
    /// call it where the data are made, so that setData() and setOverlay() only attach).
    static void buildLevelOfDetail(WaveformData &data);

    /// Shows `data` (shared, not copied). Vectors must have equal length and finite values.
    void setData(const WaveformData &data);
    [[nodiscard]] const WaveformData &data() const { return m_data; }

    /// Draws `runs` together instead of data() (two or more; fewer = data() alone). Shared.
    void setOverlay(std::vector<WaveformData> runs);
    [[nodiscard]] const std::vector<WaveformData> &overlay() const { return m_overlay; }
    [[nodiscard]] bool isOverlaid() const { return m_overlay.size() >= 2; }
    /// Titles of the runs hidden through the legend.
    [[nodiscard]] const HiddenSeries &hiddenSeries() const { return m_hidden; }

    /// Time [s] or crank angle [deg] on the x-axes (crank angle falls back to time if absent).
    void setXAxis(XAxis axis);
    [[nodiscard]] XAxis xAxis() const { return m_xAxis; }

    /// Shows the displacements in `units.angle` (the crank angle stays in degrees of crank
    /// angle) and rebuilds; the CSV follows.
    void setDisplayUnits(const DisplayUnits &units);
    [[nodiscard]] const DisplayUnits &displayUnits() const { return m_units; }
    /// Lines at `times_s` [s] on both plots (empty removes them), labelled `label`.
    void showTimeCursor(const std::vector<double> &times_s, const QString &label = {});
    [[nodiscard]] const std::vector<double> &timeCursor() const { return m_cursorTimes; }

    [[nodiscard]] PlotView *casingPlot() const { return m_casingPlot; }
    [[nodiscard]] PlotView *ringPlot() const { return m_ringPlot; }
    [[nodiscard]] QwtPlotCurve *casingCurve() const { return m_casingCurve; }
    [[nodiscard]] QwtPlotCurve *ringCurve() const { return m_ringCurve; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

signals:
    void pointerTextChanged(const QString &text);
    /// The user placed the synchronised cursor at `time_s` [s].
    void timeCursorPicked(double time_s);
    /// Esc on a plot removed the cursors.
    void cursorsCleared();

private:
    void rebuild();
    void rebuildOverlay(bool angle);
    void drawTimeCursor();
    [[nodiscard]] bool onCrankAngle() const;
    /// The time of a crank angle and back, by linear interpolation between samples (the ends
    /// beyond them); onCrankAngle() only.
    [[nodiscard]] double timeAtCrankAngle(double angle_deg) const;
    [[nodiscard]] double crankAngleAtTime(double time_s) const;

    WaveformData m_data;
    std::vector<WaveformData> m_overlay;
    HiddenSeries m_hidden;
    XAxis m_xAxis = XAxis::Time;
    DisplayUnits m_units;
    PlotView *m_casingPlot = nullptr;
    PlotView *m_ringPlot = nullptr;
    QwtPlotCurve *m_casingCurve = nullptr;
    QwtPlotCurve *m_ringCurve = nullptr;
    XAxisLink *m_link = nullptr;
    std::vector<double> m_cursorTimes;
    QString m_cursorLabel;
};

} // namespace torsion::widgets
