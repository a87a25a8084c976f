#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

#include <QwtInterval>

class QwtPlotSpectrogram;
class QwtPlotCurve;
class QwtPlotMarker;

namespace torsion::widgets {

/// Order map or Campbell diagram: amplitude over engine speed (x) and frequency [Hz] or order
/// (y) as a QwtPlotSpectrogram, colour bar on the right axis with a linear or logarithmic
/// scale, the order lines (f = n * N / 60), the model's natural frequencies and resonance
/// markers. With y = frequency it is a Campbell diagram; with y = order the order lines are
/// horizontal and each natural frequency f_n draws the curve n = 60 f_n / N. Plain clicks pick
/// the synchronised speed cursor; a double-click emits PlotView::canvasDoubleClicked (the
/// application cuts the order or the speed slice there).
class OrderMapView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    explicit OrderMapView(QWidget *parent = nullptr);
    ~OrderMapView() override;

    void setData(const OrderMapData &data);
    [[nodiscard]] const OrderMapData &data() const { return m_data; }

    /// Logarithmic colour scale (positive amplitudes only; others are transparent).
    void setLogScale(bool log);
    [[nodiscard]] bool isLogScale() const { return m_log; }

    /// The colour range currently mapped (shown amplitude unit: the angle unit of
    /// displayUnits() for amplitudes in rad, else the data's unit).
    [[nodiscard]] QwtInterval colourRange() const;

    [[nodiscard]] QwtPlotSpectrogram *spectrogram() const { return m_spectrogram; }
    /// The colour the map gives `amplitude` (same mapping as the spectrogram and colour bar).
    [[nodiscard]] QRgb colourOf(double amplitude) const;

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    [[nodiscard]] QString formatPosition(const QPointF &pos) const override;
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();
    void clearOverlays();
    /// The natural frequencies of `data` (shown units) over speeds x0..x1 up to y1.
    void addNaturalFrequencies(const OrderMapData &data, double x0, double x1, double y1);

    OrderMapData m_data;
    bool m_log = false;
    QwtPlotSpectrogram *m_spectrogram = nullptr;
    QList<QwtPlotItem *> m_overlays;
};

} // namespace torsion::widgets
