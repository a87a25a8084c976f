// LevelOfDetailSeries: what it exposes to Qwt is a subset of the real samples that keeps every
// visible extreme, is bounded in size, and draws the same picture as all samples do (checked
// against a curve fed every sample through a plain QwtPointArrayData). The pyramid a Builder makes
// of a growing record answers as the constructor's and as a scan over the samples.
#include "PlotTestSupport.h"

#include <torsion/widgets/LevelOfDetailSeries.h>

#include <QTest>
#include <QwtPlot>
#include <QwtPlotCurve>
#include <QwtPointArrayData>
#include <QwtScaleMap>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <utility>

using torsion::widgets::EvenlySpaced;
using torsion::widgets::LevelOfDetailCurve;
using torsion::widgets::LevelOfDetailSeries;

namespace {

using Vec = std::shared_ptr<std::vector<double>>;

/// Time 0..1 s and a signal that is hard for an envelope: a tone, a slow drift, white noise and
/// a few isolated spikes a single sample wide.
std::pair<Vec, Vec> hostileRecord(size_t n, unsigned seed)
{
    auto t = std::make_shared<std::vector<double>>(n);
    auto y = std::make_shared<std::vector<double>>(n);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (size_t i = 0; i < n; ++i) {
        const double ti = double(i) / double(n - 1);
        (*t)[i] = ti;
        (*y)[i] = std::sin(2.0 * M_PI * 7.0 * ti) + 0.5 * ti + noise(rng);
    }
    for (size_t k = 1; k <= 5; ++k)
        (*y)[k * n / 6 + k * 7] = (k % 2 ? 4.0 : -4.0); // spikes of one sample
    return {t, y};
}

/// Per canvas pixel column: the topmost and bottommost row holding a curve pixel (-1 if none).
std::vector<std::pair<int, int>> columnExtents(const QImage &img)
{
    std::vector<std::pair<int, int>> out(size_t(img.width()), {-1, -1});
    for (int x = 0; x < img.width(); ++x)
        for (int y = 0; y < img.height(); ++y)
            if (qRed(img.pixel(x, y)) > 150 && qGreen(img.pixel(x, y)) < 100) {
                if (out[size_t(x)].first < 0)
                    out[size_t(x)].first = y;
                out[size_t(x)].second = y;
            }
    return out;
}

QImage drawCurve(QwtPlotCurve *curve, QwtSeriesData<QPointF> *series, double x0, double x1)
{
    QwtPlot plot;
    plot.setAxisScale(QwtAxis::XBottom, x0, x1);
    plot.setAxisScale(QwtAxis::YLeft, -5.0, 5.0);
    curve->setPen(QColor(220, 0, 0), 0.0);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setData(series);
    curve->attach(&plot);
    return torsion::test::renderCanvas(plot, {900, 400});
}

} // namespace

class TestLevelOfDetailSeries : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void exposesRealSamplesAndEveryVisibleExtreme_data()
    {
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("x1");
        QTest::newRow("whole record") << -0.1 << 1.1;
        QTest::newRow("middle third") << 0.33 << 0.66;
        QTest::newRow("odd window") << 0.123456 << 0.7654321;
        QTest::newRow("deep zoom (every sample)") << 0.5 << 0.50025;
    }

    void exposesRealSamplesAndEveryVisibleExtreme()
    {
        QFETCH(double, x0);
        QFETCH(double, x1);
        const size_t n = 2'000'003; // not a power of two: partial buckets at the end
        const auto [t, y] = hostileRecord(n, 7);
        LevelOfDetailSeries s(t, y, 1000); // 1000 equal x buckets without a paint map
        QVERIFY(s.hasLevelOfDetail());
        s.setRectOfInterest(QRectF(QPointF(x0, -5.0), QPointF(x1, 5.0)));

        // Truth by brute force over the visible samples (one beyond either edge included).
        const auto first = size_t(std::max<std::ptrdiff_t>(
            0, std::lower_bound(t->begin(), t->end(), x0) - t->begin() - 1));
        const auto last =
            std::min(n - 1, size_t(std::upper_bound(t->begin(), t->end(), x1) - t->begin()));
        const auto [lo, hi] = std::minmax_element(y->begin() + std::ptrdiff_t(first),
                                                  y->begin() + std::ptrdiff_t(last) + 1);

        const size_t m = s.size();
        QVERIFY(m > 0);
        QCOMPARE(s.sample(0).x(), (*t)[first]);
        QCOMPARE(s.sample(m - 1).x(), (*t)[last]);
        double seenLo = 1e9, seenHi = -1e9;
        for (size_t i = 0; i < m; ++i) {
            const QPointF p = s.sample(i);
            // A real sample: x found in the record with exactly this y.
            const auto at = size_t(std::lower_bound(t->begin(), t->end(), p.x()) - t->begin());
            QVERIFY(at < n && (*t)[at] == p.x() && (*y)[at] == p.y());
            if (i > 0)
                QVERIFY2(s.sample(i - 1).x() < p.x(), "samples not in their original order");
            seenLo = std::min(seenLo, p.y());
            seenHi = std::max(seenHi, p.y());
        }
        QCOMPARE(seenLo, *lo);
        QCOMPARE(seenHi, *hi);
        const size_t visible = last - first + 1;
        if (visible <= 1000)
            QCOMPARE(m, visible); // no more samples than buckets: every sample as it is
        else
            QVERIFY2(m <= 4 * 1001,
                     qPrintable(QStringLiteral("%1 points for 1000 buckets").arg(m)));
    }

    void drawsTheSamePictureAsAllSamples_data()
    {
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("x1");
        QTest::newRow("whole record") << 0.0 << 1.0;
        QTest::newRow("zoomed") << 0.4 << 0.47;
    }

    void drawsTheSamePictureAsAllSamples()
    {
        QFETCH(double, x0);
        QFETCH(double, x1);
        const auto [t, y] = hostileRecord(3'000'000, 11);
        const QImage all =
            drawCurve(new QwtPlotCurve,
                      new QwtPointArrayData<double>(t->data(), y->data(), t->size()), x0, x1);
        const QImage lod = drawCurve(new LevelOfDetailCurve, new LevelOfDetailSeries(t, y), x0, x1);
        QCOMPARE(all.size(), lod.size());
        const auto a = columnExtents(all);
        const auto b = columnExtents(lod);
        int drawn = 0, exact = 0, worst = 0;
        for (size_t c = 0; c < a.size(); ++c) {
            QCOMPARE(b[c].first < 0, a[c].first < 0); // same columns hold the curve
            if (a[c].first < 0)
                continue;
            ++drawn;
            const int d =
                std::max(std::abs(a[c].first - b[c].first), std::abs(a[c].second - b[c].second));
            worst = std::max(worst, d);
            exact += d == 0;
        }
        QVERIFY(drawn > 800);
        // Every column's vertical extent within a pixel, nearly all of them exact.
        // Each column holds the same extreme samples (paintMapGivesFourSamplesPerPixelColumn);
        // Qwt's first filter pass (runs of equal rows) can still join a rare column's segments
        // differently when it sees fewer samples: at most one pixel, in at most 1 % of columns.
        QVERIFY2(worst <= 1 && exact >= drawn * 99 / 100,
                 qPrintable(QStringLiteral("worst column off by %1 px, %2 of %3 exact")
                                .arg(worst)
                                .arg(exact)
                                .arg(drawn)));
    }

    void paintMapGivesFourSamplesPerPixelColumn()
    {
        const auto [t, y] = hostileRecord(1'000'000, 3);
        LevelOfDetailSeries s(t, y);
        QwtScaleMap map;
        map.setScaleInterval(0.25, 0.75);
        map.setPaintInterval(0.0, 499.0); // 500 columns
        const QRectF canvas(0.0, 0.0, 500.0, 300.0);
        s.prepareForPaint(map, canvas, 0);
        // Every column holds samples (1000 per column), plus the neighbour either side.
        QVERIFY(s.size() >= 2 * 500);
        QVERIFY(s.size() <= 4 * 502);
        // Per column the exposed samples hold its true lowest and highest sample.
        std::vector<double> lo(500, 1e9), hi(500, -1e9), tlo(500, 1e9), thi(500, -1e9);
        for (size_t i = 0; i < t->size(); ++i) {
            const int c = qRound(map.transform((*t)[i]));
            if (c >= 0 && c < 500) {
                tlo[size_t(c)] = std::min(tlo[size_t(c)], (*y)[i]);
                thi[size_t(c)] = std::max(thi[size_t(c)], (*y)[i]);
            }
        }
        for (size_t i = 0; i < s.size(); ++i) {
            const QPointF p = s.sample(i);
            const int c = qRound(map.transform(p.x()));
            if (c >= 0 && c < 500) {
                lo[size_t(c)] = std::min(lo[size_t(c)], p.y());
                hi[size_t(c)] = std::max(hi[size_t(c)], p.y());
            }
        }
        QVERIFY(lo == tlo);
        QVERIFY(hi == thi);
        // Vector devices: two buckets per unit, so about twice as many.
        s.prepareForPaint(map, canvas, 2);
        QVERIFY(s.size() >= 4 * 500);
        QVERIFY(s.size() <= 4 * 1004);
    }

    void unsortedRecordsShowEverySample()
    {
        auto x = std::make_shared<std::vector<double>>();
        auto y = std::make_shared<std::vector<double>>();
        for (int i = 0; i < 10'000; ++i) {
            x->push_back(std::sin(0.01 * i)); // goes back and forth
            y->push_back(std::cos(0.013 * i));
        }
        LevelOfDetailSeries s(x, y, 100);
        QVERIFY(!s.hasLevelOfDetail());
        s.setRectOfInterest(QRectF(-0.1, -1.0, 0.2, 2.0));
        QCOMPARE(s.size(), x->size());
        QCOMPARE(s.sample(1234), QPointF((*x)[1234], (*y)[1234]));
        QCOMPARE(s.boundingRect().left(), *std::min_element(x->begin(), x->end()));
    }

    void builderGivesTheConstructorsPyramid_data()
    {
        QTest::addColumn<int>("length");
        QTest::addColumn<int>("levels"); // quantisation steps of the values: ties when small
        QTest::newRow("63: no pyramid") << 63 << 0;
        QTest::newRow("64") << 64 << 0;
        QTest::newRow("2048: 64 buckets, one level") << 2048 << 0;
        QTest::newRow("2049") << 2049 << 0;
        QTest::newRow("4127") << 4127 << 0;
        QTest::newRow("100003, ties") << 100003 << 5;
        QTest::newRow("300000") << 300000 << 0;
    }
    void builderGivesTheConstructorsPyramid()
    {
        QFETCH(int, length);
        QFETCH(int, levels);
        // A tone in noise (hostileRecord's spikes need a longer record).
        auto y = std::make_shared<std::vector<double>>(size_t(length));
        std::mt19937_64 noise(11);
        std::normal_distribution<double> normal(0.0, 0.2);
        for (size_t i = 0; i < y->size(); ++i) {
            const double v =
                std::sin(2.0 * M_PI * 7.0 * double(i) / double(length)) + normal(noise);
            (*y)[i] = levels > 0 ? std::round(v * levels) / levels : v;
        }
        const torsion::widgets::LevelOfDetailPyramid batch(y);
        // The record grows in pieces of 1 to ~3000 samples; the builder sees it so far each time.
        auto growing = std::make_shared<std::vector<double>>();
        growing->reserve(y->size());
        torsion::widgets::LevelOfDetailPyramid::Builder builder;
        for (size_t piece = 1; growing->size() < y->size(); piece = (piece * 31 + 7) % 3001 + 1) {
            const size_t n = std::min(piece, y->size() - growing->size());
            growing->insert(growing->end(), y->begin() + std::ptrdiff_t(growing->size()),
                            y->begin() + std::ptrdiff_t(growing->size() + n));
            builder.extend(*growing);
        }
        const torsion::widgets::LevelOfDetailPyramid built = builder.finish(growing);
        QCOMPARE(built.isEmpty(), batch.isEmpty());
        QCOMPARE(built.isEmpty(), length < 64);
        if (built.isEmpty())
            return;
        // The same answers for ranges of every size, and those of a scan over the samples.
        std::mt19937_64 rng(5);
        for (int k = 0; k < 3000; ++k) {
            size_t a = size_t(rng() % size_t(length)), b = size_t(rng() % size_t(length));
            if (k % 3 == 0)
                b = std::min(size_t(length) - 1, a + size_t(rng() % 200));
            if (a > b)
                std::swap(a, b);
            const auto got = built.rangeMinMax(a, b);
            QCOMPARE(got, batch.rangeMinMax(a, b));
            const auto lo = std::min_element(y->begin() + std::ptrdiff_t(a),
                                             y->begin() + std::ptrdiff_t(b) + 1);
            const auto hi = std::max_element(y->begin() + std::ptrdiff_t(a),
                                             y->begin() + std::ptrdiff_t(b) + 1);
            QCOMPARE(got.first, size_t(lo - y->begin()));
            QCOMPARE(got.second, size_t(hi - y->begin()));
        }
    }

    void emptyAndTinyRecords()
    {
        LevelOfDetailSeries none(nullptr, nullptr);
        QCOMPARE(none.size(), size_t(0));
        auto x = std::make_shared<const std::vector<double>>(std::vector<double>{0.0, 1.0, 2.0});
        auto y = std::make_shared<const std::vector<double>>(std::vector<double>{5.0, -1.0, 2.0});
        LevelOfDetailSeries tiny(x, y);
        tiny.setRectOfInterest(QRectF(0.5, -2.0, 0.2, 8.0));
        QCOMPARE(tiny.size(), size_t(3));
        QCOMPARE(tiny.sample(1), QPointF(1.0, -1.0));
    }

    void evenlySpacedXEqualsStoredX()
    {
        // x as first + i * step, not stored: the same bounds, and the same samples exposed for
        // equal buckets and for paint maps, as with those x values stored.
        const auto y = hostileRecord(200'000, 5).second;
        const EvenlySpaced even{-12.5, 0.036};
        auto x = std::make_shared<std::vector<double>>(y->size());
        for (size_t i = 0; i < x->size(); ++i)
            (*x)[i] = even.at(i);
        LevelOfDetailSeries stored(x, y, 1000), spaced(even, y, 1000);
        QVERIFY(spaced.hasLevelOfDetail());
        QCOMPARE(spaced.sourceSize(), y->size());
        QCOMPARE(spaced.boundingRect(), stored.boundingRect());
        const auto sameExposed = [&] {
            QCOMPARE(spaced.size(), stored.size());
            for (size_t i = 0; i < stored.size(); ++i)
                QCOMPARE(spaced.sample(i), stored.sample(i));
        };
        for (const auto &[x0, x1] :
             {std::pair{-100.0, 8000.0}, std::pair{1000.0, 1000.5}, std::pair{3000.0, 3100.0}}) {
            for (LevelOfDetailSeries *s : {&stored, &spaced})
                s->setRectOfInterest(QRectF(QPointF(x0, -5.0), QPointF(x1, 5.0)));
            sameExposed();
            if (QTest::currentTestFailed())
                return;
            QwtScaleMap map;
            map.setScaleInterval(x0, x1);
            map.setPaintInterval(0.0, 800.0);
            const QRectF canvas(0.0, 0.0, 800.0, 400.0);
            for (const int bucketsPerUnit : {0, 2}) {
                for (LevelOfDetailSeries *s : {&stored, &spaced})
                    s->prepareForPaint(map, canvas, bucketsPerUnit);
                sameExposed();
                if (QTest::currentTestFailed())
                    return;
            }
        }
        // A falling axis is drawn sample by sample, as unsorted stored x are.
        LevelOfDetailSeries falling(EvenlySpaced{0.0, -1.0}, y);
        QVERIFY(!falling.hasLevelOfDetail());
        QCOMPARE(falling.size(), y->size());
        QCOMPARE(falling.sample(10).x(), -10.0);
    }
};

QTEST_MAIN(TestLevelOfDetailSeries)
#include "tst_levelofdetailseries.moc"
