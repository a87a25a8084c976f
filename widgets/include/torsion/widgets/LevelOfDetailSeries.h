#pragma once

#include <torsion/widgets/EvenlySpaced.h>

#include <QwtPlotCurve>
#include <QwtSeriesData>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

class QwtScaleMap;

namespace torsion::widgets {

/// The min/max pyramid of a record's y values: per level (32, 64, 128 ... samples a bucket) the
/// index of each bucket's lowest and highest sample, up to a level of at most 64 buckets; it
/// answers "lowest and highest sample of index range [a, b]" in O(log n). Built once per record
/// in O(n), on any thread (a worker builds it with the data, so that the GUI thread only
/// attaches), and shared by every LevelOfDetailSeries that draws the record, against any x.
/// Immutable once built. A record that grows (a waveform made while its file is read) is given
/// to a Builder piece by piece instead: the pyramid is done when the record is, the same one.
class LevelOfDetailPyramid
{
    struct Level;

public:
    /// Makes the pyramid of a record that grows at its end, from each piece as it comes: what
    /// the constructor makes of the whole record, with no pass over it at the end.
    class Builder
    {
    public:
        /// Takes the samples of `y` past those it took before; `y` holds the whole record so
        /// far (the samples taken before unchanged: it may read them again).
        void extend(std::span<const double> y);
        /// The pyramid of `y`, the whole record (the samples it has not taken yet are taken
        /// now). The builder is left empty.
        [[nodiscard]] LevelOfDetailPyramid finish(std::shared_ptr<const std::vector<double>> y);

    private:
        /// The finest level's new whole buckets (at the end also the partial last one), then
        /// the coarser levels'.
        void add(std::span<const double> y, bool atEnd);
        /// Fills the buckets of level `l + 1` whose two halves (or, at the end, one) are there.
        void addCoarse(std::span<const double> y, size_t l, bool atEnd);

        std::vector<Level> m_levels;
    };

    /// The pyramid of `y`; none (isEmpty()) for null, fewer than 64 or more than 2^32 samples.
    explicit LevelOfDetailPyramid(std::shared_ptr<const std::vector<double>> y);

    [[nodiscard]] const std::shared_ptr<const std::vector<double>> &y() const { return m_y; }
    [[nodiscard]] bool isEmpty() const { return m_levels.empty(); }
    /// Indices of the lowest and highest of the samples [first, last] (ties: the earlier one);
    /// last < y()->size(), not isEmpty().
    [[nodiscard]] std::pair<size_t, size_t> rangeMinMax(size_t first, size_t last) const;

private:
    struct Level
    {
        size_t bucket = 0;             ///< samples per bucket
        std::vector<std::uint32_t> lo; ///< per bucket: index of the lowest sample
        std::vector<std::uint32_t> hi; ///< per bucket: index of the highest sample
    };

    LevelOfDetailPyramid(std::shared_ptr<const std::vector<double>> y, std::vector<Level> levels)
        : m_y(std::move(y)), m_levels(std::move(levels))
    {}

    std::shared_ptr<const std::vector<double>> m_y;
    std::vector<Level> m_levels;
};

/// A long record (x sorted ascending, e.g. time or crank angle) that exposes to Qwt only the
/// samples that can change the picture: the visible index range and, within it, per device
/// pixel column the first, the lowest, the highest and the last sample, in their original order.
///
/// QwtPlotCurve::FilterPointsAggressive keeps exactly those four per pixel column, but finds them
/// by mapping every sample (350 ms for 10 million). Here a min/max pyramid built once answers
/// "lowest and highest sample of index range [a, b]" in O(log n), so a frame costs a few
/// thousand lookups whatever the record length. Columns are those Qwt rounds to (same scale map,
/// same rounding), so every column gets the extremes it gets from all samples; the image matches
/// the one drawn from every sample except for rare one-pixel joins (tst_levelofdetailseries).
/// Every exposed point is a real sample.
///
/// LevelOfDetailCurve hands the series the scale map of each paint. Outside a paint (and for
/// other curve classes) the series answers QwtSeriesData::setRectOfInterest with a fixed number
/// of equal x buckets, chosen when size() or sample() next asks (a replot hands every series
/// its rectangle; choosing then would be wasted on the paint's own choice). Records whose x is
/// not sorted expose every sample.
class LevelOfDetailSeries final : public QwtSeriesData<QPointF>
{
public:
    static constexpr size_t defaultBucketsWithoutMap = 4096;

    /// `y` against `x`. `pyramid`, when it is y's (LevelOfDetailPyramid::y() == y), is shared:
    /// then no pass over the samples is made but the check that x is sorted; otherwise the
    /// series builds its own.
    LevelOfDetailSeries(std::shared_ptr<const std::vector<double>> x,
                        std::shared_ptr<const std::vector<double>> y,
                        size_t bucketsWithoutMap = defaultBucketsWithoutMap,
                        std::shared_ptr<const LevelOfDetailPyramid> pyramid = nullptr);
    /// `y` against evenly spaced x (x of sample i is x.at(i)): no x is stored.
    LevelOfDetailSeries(EvenlySpaced x, std::shared_ptr<const std::vector<double>> y,
                        size_t bucketsWithoutMap = defaultBucketsWithoutMap,
                        std::shared_ptr<const LevelOfDetailPyramid> pyramid = nullptr);

    [[nodiscard]] size_t size() const override;
    [[nodiscard]] QPointF sample(size_t i) const override;
    [[nodiscard]] QRectF boundingRect() const override;
    void setRectOfInterest(const QRectF &rect) override;

    /// Chooses the exposed samples for a paint through `xMap` onto `canvasRect` (device
    /// coordinates, as QwtPlotItem::draw gets them). `bucketsPerUnit` = 0: buckets are
    /// the integer columns Qwt rounds to (raster devices); otherwise that many equal buckets per
    /// device unit (vector devices, where Qwt filters nothing). Const: the exposed set is a cache.
    void prepareForPaint(const QwtScaleMap &xMap, const QRectF &canvasRect,
                         int bucketsPerUnit) const;

    /// Multiplies every y by `scale` (> 0, so the lowest and highest samples stay the same;
    /// display units: rad to deg, say) without copying the record. Default 1.
    void setYScale(double scale);
    [[nodiscard]] double yScale() const { return m_yScale; }

    [[nodiscard]] size_t sourceSize() const { return m_size; }
    /// False when x is not sorted: then every sample is exposed.
    [[nodiscard]] bool hasLevelOfDetail() const { return m_pyramid != nullptr; }
    /// The pyramid the series draws with (shared with other series of the record), or null.
    [[nodiscard]] const std::shared_ptr<const LevelOfDetailPyramid> &pyramid() const
    {
        return m_pyramid;
    }

private:
    /// Size, bounds and pyramid (`pyramid`, else a new one when x is sorted).
    void init(std::shared_ptr<const LevelOfDetailPyramid> pyramid);
    /// x of sample i (stored or evenly spaced).
    [[nodiscard]] double xAt(size_t i) const { return m_x ? (*m_x)[i] : m_even.at(i); }
    /// Index range of the samples in [x0, x1], one more either side (lines leaving the canvas).
    [[nodiscard]] std::pair<size_t, size_t> visibleRange(double x0, double x1) const;
    /// Groups [i0, i1] by `key` (non-decreasing in the index) and exposes per group the first,
    /// lowest, highest and last sample.
    void expose(size_t i0, size_t i1, const std::function<long long(double)> &key) const;
    /// Exposes the samples of the last rectangle of interest (equal x buckets).
    void exposeRectOfInterest() const;

    std::shared_ptr<const std::vector<double>> m_x; ///< null: x is m_even
    EvenlySpaced m_even;
    std::shared_ptr<const std::vector<double>> m_y;
    size_t m_size = 0;
    size_t m_bucketsWithoutMap = 4096;
    QRectF m_bounds; ///< of the unscaled samples
    double m_yScale = 1.0;
    std::shared_ptr<const LevelOfDetailPyramid> m_pyramid; ///< null: every sample is exposed
    mutable std::vector<std::uint32_t> m_view;             ///< exposed sample indices, ascending
    QRectF m_rectOfInterest;
    mutable bool m_viewStale = false; ///< m_view is not yet that of m_rectOfInterest
};

/// A QwtPlotCurve that gives its LevelOfDetailSeries the scale map of every paint (screen, image
/// or vector export) before drawing; with any other series it is a plain QwtPlotCurve.
/// With a symbol spacing set, the curve's symbol is drawn at one sample every `spacing` device
/// units along x (from `phase` on) instead of at every sample: a marker that tells overlaid
/// records apart without covering a dense record.
class LevelOfDetailCurve final : public QwtPlotCurve
{
public:
    using QwtPlotCurve::QwtPlotCurve;

    /// Symbols at most every `spacing` device units, the first at `phase` (0 <= phase <
    /// spacing) from the canvas' left edge; spacing <= 0 draws one at every sample (Qwt's way),
    /// an infinite spacing none (the symbol shows in the legend only).
    void setSymbolSpacing(double spacing, double phase = 0.0);
    [[nodiscard]] double symbolSpacing() const { return m_symbolSpacing; }

protected:
    void drawSeries(QPainter *painter, const QwtScaleMap &xMap, const QwtScaleMap &yMap,
                    const QRectF &canvasRect, int from, int to) const override;
    void drawSymbols(QPainter *painter, const QwtSymbol &symbol, const QwtScaleMap &xMap,
                     const QwtScaleMap &yMap, const QRectF &canvasRect, int from,
                     int to) const override;

private:
    double m_symbolSpacing = 0.0;
    double m_symbolPhase = 0.0;
};

} // namespace torsion::widgets
