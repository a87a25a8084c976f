#pragma once

#include <QwtSeriesData>

#include <memory>
#include <vector>

namespace torsion::widgets {

/// Thin adapter that shows two shared, immutable vectors of equal length as a Qwt series.
/// The data is shared, not copied, so a 10-million-point waveform costs no second copy. The
/// bounding rectangle is computed once. NaN/Inf samples must be removed by the caller (Qwt
/// slows down badly on them); the constructor drops the trailing samples of the longer vector.
class SeriesAdapter final : public QwtSeriesData<QPointF>
{
public:
    SeriesAdapter(std::shared_ptr<const std::vector<double>> x,
                  std::shared_ptr<const std::vector<double>> y);

    [[nodiscard]] size_t size() const override;
    [[nodiscard]] QPointF sample(size_t i) const override;
    [[nodiscard]] QRectF boundingRect() const override;

private:
    std::shared_ptr<const std::vector<double>> m_x;
    std::shared_ptr<const std::vector<double>> m_y;
    size_t m_size = 0;
    QRectF m_bounds;
};

} // namespace torsion::widgets
