#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

namespace torsion::widgets {

/// Amplitude of chosen engine orders against mean engine speed: one colour per order, casing
/// solid with markers, ring dashed; on demand the phases [deg] on the right axis (casing open
/// circles, ring open triangles, in the colour of their order). Plain clicks pick the
/// synchronised speed cursor (PlotView).
class OrderTrackView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    explicit OrderTrackView(QWidget *parent = nullptr);
    ~OrderTrackView() override;

    void setData(const OrderTrackData &data);
    [[nodiscard]] const OrderTrackData &data() const { return m_data; }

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

    OrderTrackData m_data;
    std::vector<double> m_visibleOrders;
    bool m_ringVisible = true;
    bool m_phaseVisible = false;
};

} // namespace torsion::widgets
