// Run overlays in the waveform, order-spectrum and order-track views: N runs give 2N series
// (casing and ring of each), pairwise distinct in colour, marker and line style together, from
// the colour-blind-safe palette; a legend entry's check box hides its series (not drawn on
// screen nor in the export, no legend entry in the export); hidden stays hidden in print copies
// and rebuilds; an empty overlay brings back the single run; the waveform's markers are sparse;
// the waveform draws with the level of detail built with the data (shared by the overlay, the
// single run and print copies, not built again on the GUI thread).
#include "LegendTestSupport.h"
#include "PlotTestSupport.h"
#include "TestCompare.h"

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <QTest>
#include <QwtLegend>
#include <QwtLegendLabel>
#include <QwtPlotCurve>
#include <QwtSymbol>

#include <cmath>
#include <memory>
#include <numbers>
#include <set>
#include <tuple>

using namespace torsion;
using torsion::test::legendCurves;
using namespace torsion::widgets;

namespace {

QString runName(int r)
{
    return QStringLiteral("run%1").arg(r, 2, 10, QLatin1Char('0'));
}

SharedVector shared(std::vector<double> v)
{
    return std::make_shared<const std::vector<double>>(std::move(v));
}

/// Run r: a 2000-sample record, casing amplitude (r + 1) mrad, ring twice that.
WaveformData waveform(int r)
{
    std::vector<double> t(2000), c(2000), g(2000);
    for (size_t i = 0; i < t.size(); ++i) {
        t[i] = double(i) * 1e-3;
        c[i] = (r + 1) * 1e-3 * std::sin(2.0 * std::numbers::pi * 5.0 * t[i]);
        g[i] = 2.0 * c[i];
    }
    WaveformData d;
    d.runName = runName(r);
    d.time_s = shared(t);
    d.casing_rad = shared(c);
    d.ring_rad = shared(g);
    return d;
}

/// Run r: orders 1..6, casing (r + 1) * order mrad, ring 0.3 times that (no two series coincide).
OrderSpectrumData spectrum(int r)
{
    OrderSpectrumData d;
    d.runName = runName(r);
    d.meanSpeed_rpm = 1500.0 + 10.0 * r;
    for (int k = 1; k <= 6; ++k) {
        d.order.push_back(k);
        d.casingAmplitude_rad.push_back((r + 1) * k * 1e-3);
        d.ringAmplitude_rad.push_back((r + 1) * k * 0.3e-3);
        d.casingPhase_rad.push_back(0.1 * k);
        d.ringPhase_rad.push_back(-0.1 * k);
    }
    return d;
}

/// Run r: tracks of orders 3, 4.5 and 6 over 1000..3000 r/min.
OrderTrackData tracks(int r, std::vector<double> orders = {3.0, 4.5, 6.0})
{
    OrderTrackData d;
    d.runName = runName(r);
    for (double o : orders) {
        OrderTrackData::Track t;
        t.order = o;
        for (int i = 0; i <= 20; ++i) {
            t.speed_rpm.push_back(1000.0 + 100.0 * i);
            t.casingAmplitude_rad.push_back((r + 1) * o * 1e-4 * (1.0 + 0.01 * i));
            t.ringAmplitude_rad.push_back((r + 1) * o * 2e-4 * (1.0 + 0.01 * i));
        }
        d.tracks.push_back(t);
    }
    return d;
}

QwtPlotCurve *curveTitled(const QwtPlot &plot, const QString &title)
{
    for (QwtPlotCurve *c : legendCurves(plot))
        if (c->title().text() == title)
            return c;
    return nullptr;
}

/// The Okabe-Ito colours (Okabe & Ito 2008, with a near-black and a darker brown in place of
/// pure black and the vermillion's twin), written here independently of ViewStyle.
bool isPaletteColour(const QColor &c)
{
    static const std::set<QRgb> palette{qRgb(0, 114, 178),   qRgb(213, 94, 0),  qRgb(0, 158, 115),
                                        qRgb(204, 121, 167), qRgb(230, 159, 0), qRgb(86, 180, 233),
                                        qRgb(140, 60, 20),   qRgb(40, 40, 40)};
    return palette.count(c.rgb()) == 1;
}

/// Checks that every curve in `curves` has a palette colour and that their (colour, marker,
/// pen style) combinations are pairwise distinct.
void verifyDistinctStyles(const QList<QwtPlotCurve *> &curves)
{
    std::set<std::tuple<QRgb, int, int>> seen;
    for (const QwtPlotCurve *c : curves) {
        QVERIFY(c->symbol());
        QVERIFY2(isPaletteColour(c->pen().color()), qPrintable(c->title().text()));
        QCOMPARE(c->symbol()->brush().color(), c->pen().color());
        QVERIFY(c->pen().style() != Qt::NoPen);
        const auto key = std::make_tuple(c->pen().color().rgb(), int(c->symbol()->style()),
                                         int(c->pen().style()));
        QVERIFY2(seen.insert(key).second, qPrintable(c->title().text()));
    }
}

/// Clicks the legend entry of `item` on `plot`.
void clickLegend(QwtPlot &plot, QwtPlotItem *item)
{
    auto *legend = qobject_cast<QwtLegend *>(plot.legend());
    QVERIFY(legend);
    const QList<QWidget *> widgets = legend->legendWidgets(plot.itemToInfo(item));
    QCOMPARE(widgets.size(), 1);
    auto *label = qobject_cast<QwtLegendLabel *>(widgets.front());
    QVERIFY(label);
    QVERIFY(label->isChecked());
    QTest::mouseClick(label, Qt::LeftButton);
}

/// Pixels of `image` within 30 of `colour` in every channel.
int pixelsOf(const QImage &image, const QColor &colour)
{
    const test::ColourTest near = test::closeTo(colour, 30);
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += near(image.pixel(x, y)) ? 1 : 0;
    return n;
}

ExportOptions pngOptions()
{
    ExportOptions o;
    o.format = QStringLiteral("png");
    o.size_mm = {160.0, 110.0};
    o.dpi = 150;
    return o;
}

} // namespace

class TestOverlayViews : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { test::setUpDeterministicRendering(); }

    void overlaysGiveTwoDistinctSeriesPerRun_data()
    {
        QTest::addColumn<int>("runs");
        QTest::newRow("2 runs") << 2;
        QTest::newRow("3 runs") << 3;
        QTest::newRow("33 runs (the demo)") << 33;
    }

    void overlaysGiveTwoDistinctSeriesPerRun()
    {
        QFETCH(int, runs);
        std::vector<WaveformData> w;
        std::vector<OrderSpectrumData> s;
        std::vector<OrderTrackData> t;
        for (int r = 0; r < runs; ++r) {
            w.push_back(waveform(r));
            s.push_back(spectrum(r));
            t.push_back(tracks(r));
        }
        WaveformView wave;
        wave.setData(w.front());
        wave.setOverlay(w);
        QVERIFY(wave.isOverlaid());
        // Per run a record and its 24 markers (drawn above every line, no legend entry).
        const auto casing = wave.casingPlot()->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(casing.size(), 2 * runs);
        int markers = 0;
        for (const QwtPlotItem *item : casing)
            if (static_cast<const QwtPlotCurve *>(item)->style() == QwtPlotCurve::NoCurve) {
                ++markers;
                QCOMPARE(static_cast<const QwtPlotCurve *>(item)->dataSize(), size_t(24));
                QVERIFY(item->z() > legendCurves(*wave.casingPlot()).front()->z());
            }
        QCOMPARE(markers, runs);
        // A legend under each plot, one entry per run.
        QCOMPARE(legendCurves(*wave.ringPlot()).size(), runs);
        QCOMPARE(legendCurves(*wave.casingPlot()).size(), runs);
        QList<QwtPlotCurve *> all = legendCurves(*wave.ringPlot());
        all.append(legendCurves(*wave.casingPlot()));
        verifyDistinctStyles(all);
        // Each run's record itself, not a copy of the first.
        QCOMPARE(all.front()->title().text(), runName(0));
        QCOMPARE(all.back()->title().text(), runName(runs - 1));
        TORSION_COMPARE_NEAR(all.back()->boundingRect().bottom(), 1e-3 * runs, 1e-12, 0.0);

        OrderSpectrumView spec;
        spec.setData(s.front());
        spec.setOverlay(s);
        const QList<QwtPlotCurve *> specCurves = legendCurves(spec);
        QCOMPARE(specCurves.size(), 2 * runs);
        verifyDistinctStyles(specCurves);
        // Run r's casing at order 6 is 6 (r + 1) mrad.
        const QwtPlotCurve *last = specCurves[2 * runs - 2];
        QVERIFY(last->title().text().startsWith(runName(runs - 1) + QStringLiteral(" casing")));
        QCOMPARE(last->dataSize(), size_t(6));
        TORSION_COMPARE_NEAR(last->sample(5).y(), 6e-3 * runs, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(last->sample(5).x(), 6.0, 1e-12, 0.0);

        OrderTrackView track;
        track.setVisibleOrders({4.5, 6.0});
        track.setData(t.front());
        track.setOverlay(t);
        TORSION_COMPARE_NEAR(track.overlayOrder(), 4.5, 1e-12, 0.0);
        const QList<QwtPlotCurve *> trackCurves = legendCurves(track);
        QCOMPARE(trackCurves.size(), 2 * runs);
        verifyDistinctStyles(trackCurves);
        const QwtPlotCurve *ring = trackCurves.back();
        QCOMPARE(ring->title().text(), runName(runs - 1) + QStringLiteral(" ring"));
        TORSION_COMPARE_NEAR(ring->sample(0).y(), runs * 4.5 * 2e-4, 1e-12, 0.0);
        track.setRingVisible(false);
        QCOMPARE(legendCurves(track).size(), runs);
    }

    void overlayOrderIsTheFirstVisibleOrderARunHas()
    {
        OrderTrackView track;
        track.setVisibleOrders({7.5, 6.0, 3.0});
        track.setOverlay({tracks(0, {3.0, 4.5}), tracks(1, {4.5, 6.0})});
        TORSION_COMPARE_NEAR(track.overlayOrder(), 6.0, 1e-12,
                             0.0);               // 7.5 nowhere, 6 in the second run
        QCOMPARE(legendCurves(track).size(), 2); // only run 1 has order 6
        track.setVisibleOrders({});
        TORSION_COMPARE_NEAR(track.overlayOrder(), 3.0, 1e-12, 0.0);
        track.setVisibleOrders({12.0});
        QVERIFY(std::isnan(track.overlayOrder()));
        QVERIFY(legendCurves(track).isEmpty());
    }

    void legendEntryHidesItsSeriesOnScreenAndInTheExport()
    {
        OrderSpectrumView spec;
        spec.setData(spectrum(0));
        spec.setOverlay({spectrum(0), spectrum(1)});
        spec.setPhaseVisible(true);
        const QImage before = test::renderCanvas(spec);
        const QList<QwtPlotCurve *> curves = legendCurves(spec);
        QCOMPARE(curves.size(), 4);
        QwtPlotCurve *firstCasing = curves.front();
        const QColor colour = firstCasing->pen().color();
        const QString title = firstCasing->title().text();
        QVERIFY(pixelsOf(before, colour) > 50);
        const QImage exportedBefore = FigureExporter::renderImage(spec, pngOptions());
        QVERIFY(pixelsOf(exportedBefore, colour) > 50);

        clickLegend(spec, firstCasing);
        QVERIFY(!firstCasing->isVisible());
        QCOMPARE(spec.hiddenSeries(), HiddenSeries{title});
        // Its phase (same title, no legend entry) goes with it; the others stay.
        for (QwtPlotItem *item : spec.itemList(QwtPlotItem::Rtti_PlotCurve))
            QCOMPARE(item->isVisible(), item->title().text() != title);
        QCOMPARE(pixelsOf(test::renderCanvas(spec), colour), 0);

        // The export: not drawn, not in the legend (the legend icon would have the colour).
        const QImage exported = FigureExporter::renderImage(spec, pngOptions());
        QCOMPARE(pixelsOf(exported, colour), 0);
        QVERIFY(pixelsOf(exported, curves[1]->pen().color()) > 50);
        std::unique_ptr<QWidget> copy = spec.createPrintCopy();
        auto *copySpec = static_cast<OrderSpectrumView *>(copy.get());
        QVERIFY(!curveTitled(*copySpec, title)->isVisible());

        // A rebuild (phase off) keeps it hidden; the check box shows it again.
        spec.setPhaseVisible(false);
        QwtPlotCurve *rebuilt = curveTitled(spec, title);
        QVERIFY(rebuilt && !rebuilt->isVisible());
        auto *legend = qobject_cast<QwtLegend *>(spec.legend());
        auto *label =
            qobject_cast<QwtLegendLabel *>(legend->legendWidgets(spec.itemToInfo(rebuilt)).front());
        QVERIFY(!label->isChecked());
        QTest::mouseClick(label, Qt::LeftButton);
        QVERIFY(rebuilt->isVisible());
        QVERIFY(spec.hiddenSeries().empty());
        QVERIFY(pixelsOf(test::renderCanvas(spec), colour) > 50);
    }

    void waveformLegendHidesARunInBothPlots()
    {
        WaveformView wave;
        wave.resize(800, 600);
        wave.show();
        wave.setData(waveform(0));
        wave.setOverlay({waveform(0), waveform(1), waveform(2)});
        QwtPlotCurve *ring1 = curveTitled(*wave.ringPlot(), runName(1));
        QVERIFY(ring1);
        const QColor ringColour = ring1->pen().color();
        QwtPlotCurve *casing1 = curveTitled(*wave.casingPlot(), runName(1));
        QVERIFY(casing1);
        const QColor casingColour = casing1->pen().color();
        QVERIFY(casingColour != ringColour);
        const QImage before = FigureExporter::renderImage(wave, pngOptions());
        QVERIFY(pixelsOf(before, ringColour) > 50);
        QVERIFY(pixelsOf(before, casingColour) > 50);

        clickLegend(*wave.ringPlot(), ring1);
        QVERIFY(!ring1->isVisible());
        QVERIFY(!casing1->isVisible());
        for (const QwtPlot *plot : wave.figurePlots()) // its markers too
            for (const QwtPlotItem *item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
                QCOMPARE(item->isVisible(), item->title().text() != runName(1));
        // The casing plot's legend entry of the run is unchecked too.
        auto *casingLegend = qobject_cast<QwtLegend *>(wave.casingPlot()->legend());
        QVERIFY(casingLegend);
        auto *casingLabel = qobject_cast<QwtLegendLabel *>(
            casingLegend->legendWidgets(wave.casingPlot()->itemToInfo(casing1)).value(0));
        QVERIFY(casingLabel && !casingLabel->isChecked());
        const QImage after = FigureExporter::renderImage(wave, pngOptions());
        QCOMPARE(pixelsOf(after, ringColour), 0);
        QCOMPARE(pixelsOf(after, casingColour), 0);
        QVERIFY(pixelsOf(after, curveTitled(*wave.ringPlot(), runName(2))->pen().color()) > 50);
    }

    void emptyOverlayShowsTheSingleRunAgain()
    {
        WaveformView wave;
        wave.setData(waveform(4));
        wave.setOverlay({waveform(0), waveform(1)});
        wave.setOverlay({});
        QVERIFY(!wave.isOverlaid());
        QCOMPARE(wave.casingPlot()->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 1);
        QCOMPARE(wave.ringPlot()->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 1);
        QCOMPARE(wave.casingCurve()->plot(), wave.casingPlot());
        TORSION_COMPARE_NEAR(wave.casingCurve()->boundingRect().bottom(), 5e-3, 1e-9, 0.0);
        QVERIFY(!wave.ringPlot()->legend());

        OrderSpectrumView spec;
        spec.setData(spectrum(4));
        spec.setOverlay({spectrum(0), spectrum(1), spectrum(2)});
        spec.setOverlay({spectrum(2)}); // one run is no overlay
        QCOMPARE(legendCurves(spec).size(), 2);
        QCOMPARE(spec.casingCurve()->plot(), &spec);
        TORSION_COMPARE_NEAR(spec.casingCurve()->sample(0).y(), 5e-3, 1e-12, 0.0);

        OrderTrackView track;
        track.setData(tracks(4));
        track.setOverlay({tracks(0), tracks(1)});
        track.setOverlay({});
        const QList<QwtPlotCurve *> single = legendCurves(track);
        QCOMPARE(single.size(), 3); // orders 3, 4.5, 6 of run 4
        QCOMPARE(single.front()->title().text(), QStringLiteral("Order 3"));
    }

    void waveformSharesTheLevelOfDetailBuiltWithTheData()
    {
        std::vector<WaveformData> runs;
        for (int r = 0; r < 3; ++r) {
            runs.push_back(waveform(r));
            WaveformView::buildLevelOfDetail(runs.back()); // where the data are made (a worker)
            QVERIFY(runs.back().casingPyramid && !runs.back().casingPyramid->isEmpty());
            QCOMPARE(runs.back().casingPyramid->y(), runs.back().casing_rad);
        }
        const auto pyramidOf = [](const QwtPlotCurve *curve) {
            const auto *series = dynamic_cast<const LevelOfDetailSeries *>(curve->data());
            return series ? series->pyramid() : nullptr;
        };
        WaveformView wave;
        wave.setData(runs[1]);
        QCOMPARE(pyramidOf(wave.casingCurve()), runs[1].casingPyramid);
        QCOMPARE(pyramidOf(wave.ringCurve()), runs[1].ringPyramid);
        wave.setOverlay(runs);
        for (int r = 0; r < 3; ++r) {
            QCOMPARE(pyramidOf(curveTitled(*wave.casingPlot(), runName(r))),
                     runs[size_t(r)].casingPyramid);
            QCOMPARE(pyramidOf(curveTitled(*wave.ringPlot(), runName(r))),
                     runs[size_t(r)].ringPyramid);
        }
        // The crank-angle axis draws the same samples against another x: same pyramid.
        wave.setXAxis(WaveformView::XAxis::CrankAngle);
        QCOMPARE(pyramidOf(curveTitled(*wave.casingPlot(), runName(2))), runs[2].casingPyramid);
        std::unique_ptr<QWidget> copy = wave.createPrintCopy();
        const auto *printed = static_cast<WaveformView *>(copy.get());
        QCOMPARE(pyramidOf(curveTitled(*printed->ringPlot(), runName(0))), runs[0].ringPyramid);
        // Data without one: the view builds its own, the same extremes.
        WaveformView plain;
        plain.setData(waveform(1));
        const QwtPlotCurve *own = plain.casingCurve();
        QVERIFY(pyramidOf(own) && pyramidOf(own) != runs[1].casingPyramid);
        TORSION_COMPARE_NEAR(own->boundingRect().bottom(),
                             wave.casingCurve()->boundingRect().bottom(), 0.0, 0.0);
    }

    void waveformMarkersAreSparse()
    {
        // A dense record: a marker every 50 pixels, not at every exposed sample.
        PlotView plot;
        plot.insertLegend(nullptr);
        auto *curve = new LevelOfDetailCurve(QStringLiteral("dense"));
        curve->setPen(QPen(Qt::NoPen));
        curve->setSymbol(new QwtSymbol(QwtSymbol::Rect, QBrush(QColor(0, 114, 178)),
                                       QPen(QColor(0, 114, 178)), QSize(5, 5)));
        std::vector<double> x(20000), y(20000, 0.0);
        for (size_t i = 0; i < x.size(); ++i)
            x[i] = double(i);
        curve->setData(new LevelOfDetailSeries(shared(x), shared(y)));
        curve->setSymbolSpacing(50.0, 10.0);
        curve->attach(&plot);
        plot.setAxisScale(QwtAxis::XBottom, 0.0, 19999.0);
        plot.setAxisScale(QwtAxis::YLeft, -1.0, 1.0);
        const QImage img = test::renderCanvas(plot);
        // Runs of columns holding the marker colour = markers drawn.
        int markers = 0;
        bool inMarker = false;
        const test::ColourTest blue = test::closeTo(QColor(0, 114, 178), 30);
        const int row = int(std::lround(plot.canvasMap(QwtAxis::YLeft).transform(0.0)));
        for (int px = 0; px < img.width(); ++px) {
            const bool hit = blue(img.pixel(px, row));
            markers += hit && !inMarker ? 1 : 0;
            inMarker = hit;
        }
        // Grid positions 10, 60, 110 ... inside the canvas (a sample sits in every column).
        const int expected = (plot.canvas()->width() - 1 - 10) / 50 + 1;
        QVERIFY2(std::abs(markers - expected) <= 1,
                 qPrintable(QStringLiteral("%1 markers, expected %2").arg(markers).arg(expected)));
    }
};

QTEST_MAIN(TestOverlayViews)
#include "tst_overlayviews.moc"
