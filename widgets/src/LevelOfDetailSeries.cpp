#include <torsion/widgets/LevelOfDetailSeries.h>

#include <QwtPainter>
#include <QwtScaleMap>
#include <QwtSymbol>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace torsion::widgets {

namespace {

/// Samples per bucket of the finest level. A visible range of fewer than this many samples per
/// target bucket is exposed sample by sample (at most 32 x target, cheap for Qwt's filter).
constexpr size_t finestBucket = 32;
/// The pyramid stops once a level has this few buckets.
constexpr size_t coarsestBuckets = 64;

} // namespace

void LevelOfDetailPyramid::Builder::extend(std::span<const double> y)
{
    add(y, false);
}

void LevelOfDetailPyramid::Builder::add(std::span<const double> y, bool atEnd)
{
    const size_t n = y.size();
    if (n > size_t(std::numeric_limits<std::uint32_t>::max()))
        return; // no pyramid (finish() says so)
    if (m_levels.empty()) {
        m_levels.emplace_back();
        m_levels.front().bucket = finestBucket;
    }
    // The finest level's buckets; one the record has not filled yet waits for the end.
    Level &first = m_levels.front();
    const double *v = y.data();
    for (size_t begin = first.lo.size() * finestBucket;
         atEnd ? begin < n : begin + finestBucket <= n; begin += finestBucket) {
        const size_t end = std::min(n, begin + finestBucket);
        // Values in registers, indices by conditional moves: no reload per sample.
        double loValue = v[begin], hiValue = v[begin];
        std::uint32_t lo = std::uint32_t(begin), hi = lo;
        for (size_t i = begin + 1; i < end; ++i) {
            const double value = v[i];
            lo = value < loValue ? std::uint32_t(i) : lo;
            loValue = value < loValue ? value : loValue;
            hi = value > hiValue ? std::uint32_t(i) : hi;
            hiValue = value > hiValue ? value : hiValue;
        }
        first.lo.push_back(lo);
        first.hi.push_back(hi);
    }
    for (size_t l = 0; l < m_levels.size(); ++l)
        addCoarse(y, l, atEnd);
}

void LevelOfDetailPyramid::Builder::addCoarse(std::span<const double> y, size_t l, bool atEnd)
{
    // A level gets a coarser one once it has more than the coarsest level's buckets (it only
    // grows, so the whole record's has them too).
    if (l + 1 == m_levels.size()) {
        if (m_levels[l].lo.size() <= coarsestBuckets)
            return;
        Level coarse;
        coarse.bucket = 2 * m_levels[l].bucket;
        m_levels.push_back(std::move(coarse));
    }
    const Level &fine = m_levels[l];
    Level &coarse = m_levels[l + 1];
    const size_t count = atEnd ? (fine.lo.size() + 1) / 2 : fine.lo.size() / 2;
    for (size_t b = coarse.lo.size(); b < count; ++b) {
        std::uint32_t lo = fine.lo[2 * b], hi = fine.hi[2 * b];
        if (2 * b + 1 < fine.lo.size()) {
            // Ties keep the earlier sample, as a scan over the samples would.
            if (y[fine.lo[2 * b + 1]] < y[lo])
                lo = fine.lo[2 * b + 1];
            if (y[fine.hi[2 * b + 1]] > y[hi])
                hi = fine.hi[2 * b + 1];
        }
        coarse.lo.push_back(lo);
        coarse.hi.push_back(hi);
    }
}

LevelOfDetailPyramid
LevelOfDetailPyramid::Builder::finish(std::shared_ptr<const std::vector<double>> y)
{
    std::vector<Level> levels;
    const size_t n = y ? y->size() : 0;
    if (n >= 2 * finestBucket && n <= size_t(std::numeric_limits<std::uint32_t>::max())) {
        add(*y, true); // the last, partial bucket of the finest level and each level's last
        levels = std::move(m_levels);
    }
    *this = Builder();
    return LevelOfDetailPyramid(std::move(y), std::move(levels));
}

LevelOfDetailPyramid::LevelOfDetailPyramid(std::shared_ptr<const std::vector<double>> y)
{
    Builder builder;
    if (y)
        builder.extend(*y);
    *this = builder.finish(std::move(y));
}

std::pair<size_t, size_t> LevelOfDetailPyramid::rangeMinMax(size_t first, size_t last) const
{
    const double *y = m_y->data();
    size_t lo = first, hi = first;
    const auto take = [&](size_t l, size_t h) {
        if (y[l] < y[lo] || (y[l] == y[lo] && l < lo))
            lo = l;
        if (y[h] > y[hi] || (y[h] == y[hi] && h < hi))
            hi = h;
    };
    // Samples up to the first bucket boundary and after the last one, one by one; the aligned
    // middle as a segment-tree walk up the pyramid (two buckets per level at most).
    size_t i = first, end = last + 1;
    for (; i < end && i % finestBucket != 0; ++i)
        take(i, i);
    for (; end > i && end % finestBucket != 0; --end)
        take(end - 1, end - 1);
    size_t bl = i / finestBucket, br = end / finestBucket;
    for (size_t level = 0; bl < br; ++level) {
        const Level &lv = m_levels[level];
        if (level + 1 == m_levels.size()) {
            for (size_t b = bl; b < br; ++b)
                take(lv.lo[b], lv.hi[b]);
            break;
        }
        if (bl & 1U) {
            take(lv.lo[bl], lv.hi[bl]);
            ++bl;
        }
        if (br & 1U) {
            --br;
            take(lv.lo[br], lv.hi[br]);
        }
        bl /= 2;
        br /= 2;
    }
    return {lo, hi};
}

LevelOfDetailSeries::LevelOfDetailSeries(std::shared_ptr<const std::vector<double>> x,
                                         std::shared_ptr<const std::vector<double>> y,
                                         size_t bucketsWithoutMap,
                                         std::shared_ptr<const LevelOfDetailPyramid> pyramid)
    : m_x(std::move(x)), m_y(std::move(y)),
      m_bucketsWithoutMap(std::max<size_t>(1, bucketsWithoutMap))
{
    if (pyramid && pyramid->y() != m_y)
        pyramid.reset(); // another record's
    init(std::move(pyramid));
}

LevelOfDetailSeries::LevelOfDetailSeries(EvenlySpaced x,
                                         std::shared_ptr<const std::vector<double>> y,
                                         size_t bucketsWithoutMap,
                                         std::shared_ptr<const LevelOfDetailPyramid> pyramid)
    : m_even(x), m_y(std::move(y)), m_bucketsWithoutMap(std::max<size_t>(1, bucketsWithoutMap))
{
    if (pyramid && pyramid->y() != m_y)
        pyramid.reset();
    init(std::move(pyramid));
}

void LevelOfDetailSeries::init(std::shared_ptr<const LevelOfDetailPyramid> pyramid)
{
    if (!m_y)
        m_size = 0;
    else
        m_size = m_x ? std::min(m_x->size(), m_y->size()) : m_y->size();
    if (m_size == 0)
        return;
    const double *ys = m_y->data();
    const bool sorted = m_x ? std::is_sorted(m_x->data(), m_x->data() + m_size)
                            : std::isfinite(m_even.first) && m_even.step >= 0.0 &&
                                  std::isfinite(m_even.at(m_size - 1));
    if (m_size >= 2 * finestBucket && m_size <= size_t(std::numeric_limits<std::uint32_t>::max()) &&
        sorted) {
        m_pyramid =
            pyramid ? std::move(pyramid) : std::make_shared<const LevelOfDetailPyramid>(m_y);
        const auto [lo, hi] = m_pyramid->rangeMinMax(0, m_size - 1);
        m_bounds = QRectF(QPointF(xAt(0), ys[lo]), QPointF(xAt(m_size - 1), ys[hi]));
    } else {
        double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
        double ymin = xmin, ymax = -xmin;
        for (size_t i = 0; i < m_size; ++i) {
            xmin = std::min(xmin, xAt(i));
            xmax = std::max(xmax, xAt(i));
            ymin = std::min(ymin, ys[i]);
            ymax = std::max(ymax, ys[i]);
        }
        m_bounds = QRectF(QPointF(xmin, ymin), QPointF(xmax, ymax));
    }
    setRectOfInterest(m_bounds);
}

std::pair<size_t, size_t> LevelOfDetailSeries::visibleRange(double x0, double x1) const
{
    if (x1 < x0)
        std::swap(x0, x1);
    if (!(x1 > x0)) // empty or NaN range (before the first layout): everything
        return {0, m_size - 1};
    // The first index for which `below` is false (it is true, then false, along sorted x).
    const auto firstNot = [this](const auto &below) {
        size_t lo = 0, hi = m_size;
        while (lo < hi) {
            const size_t mid = lo + (hi - lo) / 2;
            if (below(xAt(mid)))
                lo = mid + 1;
            else
                hi = mid;
        }
        return lo;
    };
    const size_t begin = firstNot([x0](double x) { return x < x0; });  // lower bound of x0
    const size_t end = firstNot([x1](double x) { return !(x1 < x); }); // upper bound of x1
    return {begin > 0 ? begin - 1 : 0, std::min(m_size - 1, end)};
}

void LevelOfDetailSeries::expose(size_t i0, size_t i1,
                                 const std::function<long long(double)> &key) const
{
    m_view.clear();
    size_t i = i0;
    while (i <= i1) {
        const long long k = key(xAt(i));
        // End of the group: the first index whose key is larger (keys do not decrease).
        size_t a = i + 1, b = i1 + 1;
        while (a < b) {
            const size_t mid = a + (b - a) / 2;
            if (key(xAt(mid)) <= k)
                a = mid + 1;
            else
                b = mid;
        }
        const size_t last = a - 1;
        const auto [lo, hi] = m_pyramid->rangeMinMax(i, last);
        std::array<size_t, 4> keep{i, lo, hi, last};
        std::sort(keep.begin(), keep.end());
        for (size_t n = 0; n < keep.size(); ++n)
            if (n == 0 || keep[n] != keep[n - 1])
                m_view.push_back(std::uint32_t(keep[n]));
        i = a;
    }
}

void LevelOfDetailSeries::setRectOfInterest(const QRectF &rect)
{
    // Only noted: QwtPlot::updateAxes() hands every series the new scales at each replot, and
    // the paint that follows chooses the samples again through prepareForPaint() anyway.
    m_rectOfInterest = rect;
    m_viewStale = true;
}

void LevelOfDetailSeries::exposeRectOfInterest() const
{
    m_viewStale = false;
    if (!m_pyramid)
        return;
    const QRectF &rect = m_rectOfInterest;
    const auto [i0, i1] = visibleRange(rect.left(), rect.right());
    const double x0 = xAt(i0), x1 = xAt(i1);
    const double width = (x1 - x0) / double(m_bucketsWithoutMap);
    if (!(width > 0.0)) {
        expose(i0, i1, [](double) { return 0LL; });
        return;
    }
    expose(i0, i1, [x0, width](double x) { return static_cast<long long>((x - x0) / width); });
}

void LevelOfDetailSeries::prepareForPaint(const QwtScaleMap &xMap, const QRectF &canvasRect,
                                          int bucketsPerUnit) const
{
    m_viewStale = false;
    if (!m_pyramid)
        return;
    // The canvas reaches beyond the scale interval (axis border distances), and its edge columns
    // hold the samples up to half a unit further out.
    const double p0 = std::min({xMap.p1(), xMap.p2(), canvasRect.left()}) - 1.0;
    const double p1 = std::max({xMap.p1(), xMap.p2(), canvasRect.right()}) + 1.0;
    const auto [i0, i1] = visibleRange(xMap.invTransform(p0), xMap.invTransform(p1));
    // Device positions far outside the canvas (the neighbours beyond a deep zoom) are clamped:
    // they are single samples either way, and the clamp keeps the keys monotonic.
    const bool increasing = xMap.transform(xAt(i1)) >= xMap.transform(xAt(i0));
    const double sign = increasing ? 1.0 : -1.0;
    if (bucketsPerUnit <= 0) {
        // The very rounding QwtPointMapper applies (qRound of QwtScaleMap::transform).
        expose(i0, i1, [&xMap, sign](double x) {
            return static_cast<long long>(qRound(sign * std::clamp(xMap.transform(x), -1e9, 1e9)));
        });
    } else {
        const double scale = sign * double(bucketsPerUnit);
        expose(i0, i1, [&xMap, scale](double x) {
            return static_cast<long long>(
                std::floor(std::clamp(scale * xMap.transform(x), -1e12, 1e12)));
        });
    }
}

size_t LevelOfDetailSeries::size() const
{
    if (!m_pyramid)
        return m_size;
    if (m_viewStale)
        exposeRectOfInterest();
    return m_view.size();
}

QPointF LevelOfDetailSeries::sample(size_t i) const
{
    if (m_viewStale && m_pyramid)
        exposeRectOfInterest();
    const size_t j = m_pyramid ? m_view[i] : i;
    return {xAt(j), (*m_y)[j] * m_yScale};
}

QRectF LevelOfDetailSeries::boundingRect() const
{
    return QRectF(QPointF(m_bounds.left(), m_bounds.top() * m_yScale),
                  QPointF(m_bounds.right(), m_bounds.bottom() * m_yScale));
}

void LevelOfDetailSeries::setYScale(double scale)
{
    if (scale > 0.0)
        m_yScale = scale;
}

void LevelOfDetailCurve::drawSeries(QPainter *painter, const QwtScaleMap &xMap,
                                    const QwtScaleMap &yMap, const QRectF &canvasRect, int from,
                                    int to) const
{
    if (const auto *series = dynamic_cast<const LevelOfDetailSeries *>(data());
        series && from == 0 && to < 0) {
        // Raster devices: Qwt rounds to pixel columns and filters within them, so one bucket per
        // column. Vector devices: nothing is rounded, two buckets per device unit.
        series->prepareForPaint(xMap, canvasRect, QwtPainter::roundingAlignment(painter) ? 0 : 2);
    }
    QwtPlotCurve::drawSeries(painter, xMap, yMap, canvasRect, from, to);
}

void LevelOfDetailCurve::setSymbolSpacing(double spacing, double phase)
{
    m_symbolSpacing = spacing;
    m_symbolPhase = phase;
    itemChanged();
}

void LevelOfDetailCurve::drawSymbols(QPainter *painter, const QwtSymbol &symbol,
                                     const QwtScaleMap &xMap, const QwtScaleMap &yMap,
                                     const QRectF &canvasRect, int from, int to) const
{
    if (std::isinf(m_symbolSpacing))
        return; // the symbol shows in the legend only
    if (!(m_symbolSpacing > 0.0)) {
        QwtPlotCurve::drawSymbols(painter, symbol, xMap, yMap, canvasRect, from, to);
        return;
    }
    const int last = to < 0 ? int(dataSize()) - 1 : to;
    // The first sample at or right of each grid position (phase + k * spacing) gets a symbol.
    double next = canvasRect.left() + m_symbolPhase;
    QPolygonF points;
    for (int i = std::max(from, 0); i <= last; ++i) {
        const QPointF s = sample(static_cast<size_t>(i));
        const double px = xMap.transform(s.x());
        if (px < next)
            continue;
        if (px > canvasRect.right())
            break;
        points.push_back({px, yMap.transform(s.y())});
        next += m_symbolSpacing * (std::floor((px - next) / m_symbolSpacing) + 1.0);
    }
    symbol.drawSymbols(painter, points);
}

} // namespace torsion::widgets
