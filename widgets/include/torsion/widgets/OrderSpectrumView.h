#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

class QwtPlotCurve;

namespace torsion::widgets {

/// Amplitude per engine order of casing and ring as sticks with a symbol on top (casing drawn
/// a little left of the order, ring a little right, so both stay visible); the phase of both
/// channels on demand on the right axis [deg]; amplitudes in the angle unit of displayUnits().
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

    /// Shows the phases [deg] on the right axis.
    void setPhaseVisible(bool visible);
    [[nodiscard]] bool isPhaseVisible() const { return m_phaseVisible; }

    [[nodiscard]] QwtPlotCurve *casingCurve() const { return m_casing; }
    [[nodiscard]] QwtPlotCurve *ringCurve() const { return m_ring; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();

    OrderSpectrumData m_data;
    bool m_phaseVisible = false;
    QwtPlotCurve *m_casing = nullptr;
    QwtPlotCurve *m_ring = nullptr;
    QwtPlotCurve *m_casingPhase = nullptr;
    QwtPlotCurve *m_ringPhase = nullptr;
};

} // namespace torsion::widgets
