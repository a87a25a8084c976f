#include <torsion/widgets/GridRasterData.h>

#include <cmath>
#include <limits>

namespace torsion::widgets {

GridRasterData::GridRasterData(const OrderMapData &data)
    : m_values(data.amplitude), m_columns(data.columns), m_rows(data.rows)
{
    if (!m_values || m_values->size() < m_columns * m_rows)
        m_columns = m_rows = 0;
    m_dx = m_columns > 1 ? (data.speedMax_rpm - data.speedMin_rpm) / double(m_columns - 1) : 1.0;
    m_dy = m_rows > 1 ? (data.yMax - data.yMin) / double(m_rows - 1) : 1.0;
    // Cell edges lie half a cell outside the first and last centres.
    m_x0 = data.speedMin_rpm - 0.5 * m_dx;
    m_y0 = data.yMin - 0.5 * m_dy;
    m_valueRange = valueRange(false);
}

QwtInterval GridRasterData::interval(Qt::Axis axis) const
{
    switch (axis) {
    case Qt::XAxis:
        return {m_x0, m_x0 + m_dx * double(m_columns)};
    case Qt::YAxis:
        return {m_y0, m_y0 + m_dy * double(m_rows)};
    case Qt::ZAxis:
        return m_valueRange;
    }
    return {};
}

QRectF GridRasterData::pixelHint(const QRectF &) const
{
    return {m_x0, m_y0, m_dx, m_dy};
}

double GridRasterData::value(double x, double y) const
{
    const double fx = std::floor((x - m_x0) / m_dx), fy = std::floor((y - m_y0) / m_dy);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < double(m_columns) && fy < double(m_rows)))
        return std::numeric_limits<double>::quiet_NaN();
    return (*m_values)[size_t(fy) * m_columns + size_t(fx)];
}

QwtInterval GridRasterData::valueRange(bool positiveOnly) const
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (m_values)
        for (size_t i = 0; i < m_columns * m_rows; ++i) {
            const double v = (*m_values)[i];
            if (!std::isfinite(v) || (positiveOnly && v <= 0.0))
                continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (!(lo <= hi))
        return positiveOnly ? QwtInterval(1e-12, 1.0) : QwtInterval(0.0, 1.0);
    if (hi == lo)
        hi = lo + (lo == 0.0 ? 1.0 : std::abs(lo) * 1e-6);
    return {lo, hi};
}

} // namespace torsion::widgets
