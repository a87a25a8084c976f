#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/SeriesLegend.h>
#include <torsion/widgets/ViewData.h>

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotTextLabel;

namespace torsion::widgets {

/// Amplitude per engine order of casing and ring as sticks with a symbol on top (casing drawn
/// a little left of the order, ring a little right, so both stay visible); the phase of both
/// channels on demand on the right axis [deg]; amplitudes in the angle unit of displayUnits().
/// Harmonic cursor (an order family): a double-click sets the fundamental at the data's order
/// nearest the click; lines are drawn at n x fundamental (n = 1, 2, ...) across the visible
/// order range, and a read-out in the upper left corner gives the fundamental and the casing and
/// ring amplitudes of the data at each harmonic ("-" where the data has no such order). Esc
/// clears it with the A/B cursors; it stays through new data (the read-out then shows the new
/// data's values). Print copies have none.
/// Overlay: several runs at once, each channel of run i a line through its orders with markers
/// in style::seriesStyle(2 i) (casing) and seriesStyle(2 i + 1) (ring). The legend's check boxes
/// show or hide a series (and its phase), also in print copies.
class OrderSpectrumView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    /// Half-distance between the casing and ring sticks of one order [orders].
    static constexpr double stickOffset = 0.08;

    explicit OrderSpectrumView(QWidget *parent = nullptr);
    ~OrderSpectrumView() override;

    void setData(const OrderSpectrumData &data);
    [[nodiscard]] const OrderSpectrumData &data() const { return m_data; }

    /// Draws the spectra of `runs` together instead of data() (two or more; fewer = data()).
    void setOverlay(std::vector<OrderSpectrumData> runs);
    [[nodiscard]] const std::vector<OrderSpectrumData> &overlay() const { return m_overlay; }
    [[nodiscard]] bool isOverlaid() const { return m_overlay.size() >= 2; }
    [[nodiscard]] const HiddenSeries &hiddenSeries() const { return m_hidden; }

    /// Shows the phases [deg] on the right axis.
    void setPhaseVisible(bool visible);
    [[nodiscard]] bool isPhaseVisible() const { return m_phaseVisible; }

    /// Sets the harmonic cursor's fundamental order (> 0) as it is (the double-click snaps).
    void setHarmonicCursor(double fundamental);
    void clearHarmonicCursor();
    [[nodiscard]] std::optional<double> harmonicFundamental() const { return m_fundamental; }
    /// Orders of the harmonic lines drawn (those in the visible order range), ascending.
    [[nodiscard]] std::vector<double> harmonicLineOrders() const;
    /// The harmonic cursor's read-out (empty without one).
    [[nodiscard]] QString harmonicText() const;
    /// The read-out lists at most this many harmonics (the lines go on).
    static constexpr int maxListedHarmonics = 12;

    [[nodiscard]] QwtPlotCurve *casingCurve() const { return m_casing; }
    [[nodiscard]] QwtPlotCurve *ringCurve() const { return m_ring; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }
    bool clearViewCursors() override;

private:
    void rebuild();
    void updateHarmonicLines();
    void updateHarmonicText();
    void rebuildSingle();
    void rebuildOverlay();

    OrderSpectrumData m_data;
    std::vector<OrderSpectrumData> m_overlay;
    HiddenSeries m_hidden;
    bool m_phaseVisible = false;
    QwtPlotCurve *m_casing = nullptr;
    QwtPlotCurve *m_ring = nullptr;
    QwtPlotCurve *m_casingPhase = nullptr;
    QwtPlotCurve *m_ringPhase = nullptr;
    std::optional<double> m_fundamental;
    std::vector<QwtPlotMarker *> m_harmonicLines;
    QwtPlotTextLabel *m_harmonicLabel = nullptr;
};

} // namespace torsion::widgets
