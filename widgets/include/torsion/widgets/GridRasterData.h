#pragma once

#include <torsion/widgets/ViewData.h>

#include <QRectF>
#include <QwtInterval>
#include <QwtRasterData>

#include <vector>

namespace torsion::widgets {

/// Thin QwtRasterData adapter over an OrderMapData grid (amplitudes shared, not copied):
/// nearest-cell look-up, so every cell is drawn as a flat rectangle exactly where its speed and
/// frequency (or order) are; columns may be unevenly spaced (binary search on the cell edges).
/// Thread-safe for reading (QwtPlotSpectrogram renders tiles in parallel).
class GridRasterData final : public QwtRasterData
{
public:
    explicit GridRasterData(const OrderMapData &data);

    [[nodiscard]] QwtInterval interval(Qt::Axis axis) const override;
    [[nodiscard]] QRectF pixelHint(const QRectF &area) const override;
    [[nodiscard]] double value(double x, double y) const override;

    /// The z (colour) interval reported to the spectrogram; defaults to all finite values.
    void setValueRange(const QwtInterval &range) { m_valueRange = range; }

    /// Smallest and largest finite (and for `positiveOnly`, positive) cell values.
    [[nodiscard]] QwtInterval valueRange(bool positiveOnly) const;

private:
    SharedVector m_values;
    std::vector<double> m_xEdges; ///< columns + 1 cell edges [r/min], ascending
    size_t m_columns = 0, m_rows = 0;
    double m_y0 = 0.0, m_dy = 1.0;
    QwtInterval m_valueRange;
};

} // namespace torsion::widgets
