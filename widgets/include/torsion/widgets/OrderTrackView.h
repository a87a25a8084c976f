#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/SeriesLegend.h>
#include <torsion/widgets/ViewData.h>

namespace torsion::widgets {

/// Amplitude of chosen engine orders against mean engine speed: one colour per order, casing
/// solid with markers, ring dashed; on demand the phases [deg] on the right axis (casing open
/// circles, ring open triangles, in the colour of their order). Plain clicks pick the
/// synchronised speed cursor (PlotView).
/// Overlay: several runs at once at one order (overlayOrder()), run i's casing track in
/// style::seriesStyle(2 i), its ring track in seriesStyle(2 i + 1). The legend's check boxes
/// show or hide a series, also in print copies.
class OrderTrackView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    explicit OrderTrackView(QWidget *parent = nullptr);
    ~OrderTrackView() override;

    void setData(const OrderTrackData &data);
    [[nodiscard]] const OrderTrackData &data() const { return m_data; }

    /// Draws the tracks of `runs` together instead of data() (two or more; fewer = data()).
    void setOverlay(std::vector<OrderTrackData> runs);
    [[nodiscard]] const std::vector<OrderTrackData> &overlay() const { return m_overlay; }
    [[nodiscard]] bool isOverlaid() const { return m_overlay.size() >= 2; }
    /// The order an overlay draws: the first visible order some run has a track of (with all
    /// orders visible, the first run's first track); NaN when there is none.
    [[nodiscard]] double overlayOrder() const;
    [[nodiscard]] const HiddenSeries &hiddenSeries() const { return m_hidden; }

    /// Only these orders are drawn; empty = all tracks of the data.
    void setVisibleOrders(const std::vector<double> &orders);
    void setRingVisible(bool visible);
    /// Shows the phases of the tracks that carry them on the right axis [deg].
    void setPhaseVisible(bool visible);
    [[nodiscard]] bool isPhaseVisible() const { return m_phaseVisible; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();
    void rebuildSingle();
    void rebuildOverlay();

    OrderTrackData m_data;
    std::vector<OrderTrackData> m_overlay;
    HiddenSeries m_hidden;
    std::vector<double> m_visibleOrders;
    bool m_ringVisible = true;
    bool m_phaseVisible = false;
};

} // namespace torsion::widgets
