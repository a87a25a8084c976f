#include <torsion/widgets/GridRasterData.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace torsion::widgets {

GridRasterData::GridRasterData(const OrderMapData &data)
    : m_values(data.amplitude), m_columns(data.speed_rpm.size()), m_rows(data.rows)
{
    if (!m_values || m_values->size() < m_columns * m_rows ||
        !std::is_sorted(data.speed_rpm.begin(), data.speed_rpm.end()))
        m_columns = m_rows = 0;
    m_dy = m_rows > 1 ? (data.yMax - data.yMin) / double(m_rows - 1) : 1.0;
    m_y0 = data.yMin - 0.5 * m_dy;
    // Edges half-way between centres; the outer edges half a neighbour spacing outside.
    if (m_columns > 0) {
        const std::vector<double> &x = data.speed_rpm;
        const double firstHalf = m_columns > 1 ? 0.5 * (x[1] - x[0]) : 0.5;
        const double lastHalf = m_columns > 1 ? 0.5 * (x[m_columns - 1] - x[m_columns - 2]) : 0.5;
        m_xEdges.push_back(x.front() - firstHalf);
        for (size_t i = 1; i < m_columns; ++i)
            m_xEdges.push_back(0.5 * (x[i - 1] + x[i]));
        m_xEdges.push_back(x.back() + lastHalf);
    }
    m_valueRange = valueRange(false);
}

QwtInterval GridRasterData::interval(Qt::Axis axis) const
{
    switch (axis) {
    case Qt::XAxis:
        return m_xEdges.empty() ? QwtInterval() : QwtInterval(m_xEdges.front(), m_xEdges.back());
    case Qt::YAxis:
        return {m_y0, m_y0 + m_dy * double(m_rows)};
    case Qt::ZAxis:
        return m_valueRange;
    }
    return {};
}

QRectF GridRasterData::pixelHint(const QRectF &) const
{
    // The finest column decides the resolution the spectrogram needs.
    double dx = 1.0;
    for (size_t i = 1; i < m_xEdges.size(); ++i)
        dx = i == 1 ? m_xEdges[1] - m_xEdges[0] : std::min(dx, m_xEdges[i] - m_xEdges[i - 1]);
    return {m_xEdges.empty() ? 0.0 : m_xEdges.front(), m_y0, dx, m_dy};
}

double GridRasterData::value(double x, double y) const
{
    const double fy = std::floor((y - m_y0) / m_dy);
    if (m_columns == 0 || !(fy >= 0.0 && fy < double(m_rows)) || !(x >= m_xEdges.front()) ||
        !(x < m_xEdges.back()))
        return std::numeric_limits<double>::quiet_NaN();
    const auto upper = std::upper_bound(m_xEdges.begin(), m_xEdges.end(), x);
    const auto column = static_cast<size_t>(upper - m_xEdges.begin()) - 1;
    return (*m_values)[size_t(fy) * m_columns + column];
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
