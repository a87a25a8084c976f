#include <torsion/widgets/SeriesAdapter.h>

#include <algorithm>
#include <limits>

namespace torsion::widgets {

SeriesAdapter::SeriesAdapter(std::shared_ptr<const std::vector<double>> x,
                             std::shared_ptr<const std::vector<double>> y)
    : m_x(std::move(x)), m_y(std::move(y))
{
    m_size = (m_x && m_y) ? std::min(m_x->size(), m_y->size()) : 0;
    if (m_size == 0)
        return;
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    double ymin = xmin, ymax = -xmin;
    for (size_t i = 0; i < m_size; ++i) {
        xmin = std::min(xmin, (*m_x)[i]);
        xmax = std::max(xmax, (*m_x)[i]);
        ymin = std::min(ymin, (*m_y)[i]);
        ymax = std::max(ymax, (*m_y)[i]);
    }
    m_bounds = QRectF(QPointF(xmin, ymin), QPointF(xmax, ymax));
}

size_t SeriesAdapter::size() const
{
    return m_size;
}

QPointF SeriesAdapter::sample(size_t i) const
{
    return {(*m_x)[i], (*m_y)[i]};
}

QRectF SeriesAdapter::boundingRect() const
{
    return m_bounds;
}

} // namespace torsion::widgets
