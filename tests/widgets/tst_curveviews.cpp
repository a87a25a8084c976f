// OrderTrackView and AmplitudeCurveView (Figs. 3/4): curves and markers where the data says,
// series and viscosity filters.
#include "PlotTestSupport.h"
#include "TestCompare.h"

#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>
#include <QwtPlotCurve>

#include <cmath>
#include <numbers>

using namespace torsion::widgets;
using torsion::test::closeTo;
using torsion::test::colourAtData;

namespace {

/// A single-degree-of-freedom resonance curve, closed form: a / sqrt((1 - r^2)^2 + (2 z r)^2).
double resonance(double speed, double peak_rpm, double scale)
{
    const double r = speed / peak_rpm, z = 0.1;
    return scale / std::sqrt((1 - r * r) * (1 - r * r) + 4 * z * z * r * r);
}

AmplitudeCurve makeCurve(const QString &ring, const QString &series, double viscosity,
                         double peak_rpm, double scale)
{
    AmplitudeCurve c;
    c.ring = ring;
    c.series = series;
    c.viscosity_m2_per_s = viscosity;
    for (double n = 1000.0; n <= 3000.0; n += 200.0) {
        c.measuredSpeed_rpm.push_back(n);
        c.measuredAmplitude_rad.push_back(resonance(n, peak_rpm, scale) * 1.02);
    }
    for (double n = 1000.0; n <= 3000.0; n += 10.0) {
        c.computedSpeed_rpm.push_back(n);
        c.computedAmplitude_rad.push_back(resonance(n, peak_rpm, scale));
    }
    return c;
}

} // namespace

class TestCurveViews : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void orderTracksFollowData()
    {
        OrderTrackData d;
        for (double order : {6.0, 9.0}) {
            OrderTrackData::Track t;
            t.order = order;
            for (double n = 1000.0; n <= 3000.0; n += 50.0) {
                t.speed_rpm.push_back(n);
                t.casingAmplitude_rad.push_back(resonance(n, 2200.0 * 6.0 / order, 1e-4));
                t.ringAmplitude_rad.push_back(2.0 * resonance(n, 2200.0 * 6.0 / order, 1e-4));
            }
            d.tracks.push_back(t);
        }
        OrderTrackView view;
        view.setData(d);
        view.setVisibleOrders({6.0});
        view.setAxisScale(QwtAxis::YLeft, 0.0, 1.2e-3);
        const QImage img = torsion::test::renderCanvas(view);
        const QColor first = style::seriesColour(0);
        for (double n : {1100.0, 1800.0, 2200.0, 2650.0}) {
            QVERIFY(colourAtData(view, img, n, resonance(n, 2200.0, 1e-4), 2, closeTo(first)));
            QVERIFY(
                colourAtData(view, img, n, 2.0 * resonance(n, 2200.0, 1e-4), 3, closeTo(first)));
        }
        // Order 9 (peak at 1467 r/min) is filtered out: its casing peak is not drawn.
        QVERIFY(!colourAtData(view, img, 1467.0, resonance(1467.0, 1467.0, 1e-4), 3,
                              closeTo(style::seriesColour(1))));
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotCurve).size(), 2); // casing + ring, order 6
    }

    void orderTrackPhasesOnTheRightAxis()
    {
        // Phase rising linearly from -90 to +90 deg over the run-up.
        OrderTrackData d;
        OrderTrackData::Track t;
        t.order = 5.25;
        for (double n = 1000.0; n <= 3000.0; n += 100.0) {
            t.speed_rpm.push_back(n);
            t.casingAmplitude_rad.push_back(1e-4);
            t.ringAmplitude_rad.push_back(2e-4);
            const double deg = -90.0 + 180.0 * (n - 1000.0) / 2000.0;
            t.casingPhase_rad.push_back(deg * std::numbers::pi / 180.0);
            t.ringPhase_rad.push_back(-deg * std::numbers::pi / 180.0);
        }
        d.tracks.push_back(t);
        OrderTrackView view;
        view.setData(d);
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotCurve).size(), 2);
        QVERIFY(!view.isAxisVisible(QwtAxis::YRight));
        view.setPhaseVisible(true);
        QVERIFY(view.isAxisVisible(QwtAxis::YRight));
        QCOMPARE(view.axisTitle(QwtAxis::YRight).text(), QStringLiteral("Phase [deg]"));
        const QwtPlotItemList curves = view.itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 4);
        const auto *phase = static_cast<const QwtPlotCurve *>(curves[2]);
        QCOMPARE(phase->title().text(), QStringLiteral("Order 5.25 phase [deg]"));
        QCOMPARE(phase->yAxis(), QwtAxisId(QwtAxis::YRight));
        QCOMPARE(phase->dataSize(), t.speed_rpm.size());
        for (size_t i : {size_t(0), size_t(10), size_t(20)}) {
            const double deg = -90.0 + 180.0 * (t.speed_rpm[i] - 1000.0) / 2000.0;
            TORSION_COMPARE_NEAR(phase->sample(i).y(), deg, 1e-9, 0.0);
        }
        view.setAxisScale(QwtAxis::YLeft, 0.0, 1e-3);
        const QImage img = torsion::test::renderCanvas(view);
        QVERIFY(colourAtData(view, img, 2000.0, 0.0, 4, closeTo(style::seriesColour(0)),
                             QwtAxis::YRight));
        QVERIFY(colourAtData(view, img, 3000.0, -90.0, 4, closeTo(style::seriesColour(0)),
                             QwtAxis::YRight));
    }

    void amplitudeCurvesFilteredBySeriesAndViscosity()
    {
        AmplitudeCurveData d;
        d.order = 6.0;
        d.curves.push_back(
            makeCurve(QStringLiteral("No.01-P"), QStringLiteral("P"), 0.1, 2000.0, 1e-4));
        d.curves.push_back(
            makeCurve(QStringLiteral("No.02-S"), QStringLiteral("S"), 0.1, 2300.0, 1e-4));
        d.curves.push_back(
            makeCurve(QStringLiteral("No.03-L"), QStringLiteral("L"), 0.1, 2600.0, 1e-4));
        d.curves.push_back(
            makeCurve(QStringLiteral("No.01-P"), QStringLiteral("P"), 0.3, 2000.0, 0.5e-4));
        AmplitudeCurveView view;
        view.setData(d);
        QCOMPARE(view.viscosities(), (std::vector<double>{0.1, 0.3}));
        view.setSeriesFilter(QStringLiteral("P"));
        view.setViscosityFilter(0.1);
        const auto visible = view.visibleCurves();
        QCOMPARE(visible.size(), size_t(2)); // No.01-P and the standard ring
        QCOMPARE(visible[0]->ring, QStringLiteral("No.01-P"));
        QCOMPARE(visible[1]->ring, QStringLiteral("No.02-S"));
        QVERIFY(view.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("[rad]")));

        view.setAxisScale(QwtAxis::YLeft, 0.0, 6e-4);
        const QImage img = torsion::test::renderCanvas(view);
        const QColor p = style::seriesColour(0), s = style::seriesColour(1);
        // Measured markers (every 200 r/min) and computed line between them.
        for (double n : {1400.0, 2000.0, 2600.0})
            QVERIFY(colourAtData(view, img, n, resonance(n, 2000.0, 1e-4) * 1.02, 2, closeTo(p)));
        for (double n : {1530.0, 2110.0})
            QVERIFY(colourAtData(view, img, n, resonance(n, 2000.0, 1e-4), 2, closeTo(p)));
        QVERIFY(colourAtData(view, img, 2300.0, resonance(2300.0, 2300.0, 1e-4), 2, closeTo(s)));
        // The L ring (peak 2600 r/min) is not drawn in the P series.
        QVERIFY(!colourAtData(view, img, 2600.0, resonance(2600.0, 2600.0, 1e-4), 3,
                              closeTo(style::seriesColour(2))));
        // CSV: only the visible curves, measured and computed rows.
        const QString csv = view.dataCsv();
        QVERIFY(!csv.contains(QStringLiteral("No.03-L")));
        QCOMPARE(csv.count(QStringLiteral("measured")), 2 * 11);
        QCOMPARE(csv.count(QStringLiteral("computed")), 2 * 201);
    }

    // The computed line's 1- and 2-sigma bands: shaded in the ring's colour, 1 sigma darker,
    // nothing outside 2 sigma.
    void computedCurveCarriesItsBands()
    {
        AmplitudeCurveData d;
        d.order = 6.0;
        AmplitudeCurve c =
            makeCurve(QStringLiteral("No.01-P"), QStringLiteral("P"), 0.1, 2000.0, 1e-4);
        c.measuredSpeed_rpm.clear();
        c.measuredAmplitude_rad.clear();
        for (double a : c.computedAmplitude_rad)
            c.computedStdErr_rad.push_back(0.1 * a);
        d.curves.push_back(c);
        AmplitudeCurveView view;
        view.setData(d);
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotIntervalCurve).size(), 2);
        view.setAxisScale(QwtAxis::XBottom, 1000.0, 3000.0);
        view.setAxisScale(QwtAxis::YLeft, 0.0, 3e-4);
        const QImage img = torsion::test::renderCanvas(view);
        const QColor p = style::seriesColour(0);
        const auto blend = [&](double alpha) {
            const auto mix = [alpha](int v) {
                return int(std::lround(alpha * v + (1 - alpha) * 255));
            };
            return QColor(mix(p.red()), mix(p.green()), mix(p.blue()));
        };
        const double n = 1400.0, a = resonance(n, 2000.0, 1e-4);
        // Inside 1 sigma: both bands over white (0.30 over 0.15); between 1 and 2 sigma: 0.15.
        const double both = 1.0 - (1.0 - 0.30) * (1.0 - 0.15);
        QVERIFY(colourAtData(view, img, n, a * 1.05, 1, closeTo(blend(both), 20)));
        QVERIFY(colourAtData(view, img, n, a * 1.15, 1, closeTo(blend(0.15), 20)));
        QVERIFY(colourAtData(view, img, n, a * 0.85, 1, closeTo(blend(0.15), 20)));
        QVERIFY(!colourAtData(view, img, n, a * 1.30, 1, closeTo(blend(0.15), 20)));
    }

    // A run-up's measured points (one every few r/min) are thinned to at most 40 markers, the
    // first and the last kept, so that the computed line stays visible; the CSV keeps them all.
    void measuredMarkersThinned()
    {
        AmplitudeCurveData d;
        d.order = 4.5;
        AmplitudeCurve c =
            makeCurve(QStringLiteral("No.01-P"), QStringLiteral("P"), 0.1, 2000.0, 1e-4);
        c.measuredSpeed_rpm.clear();
        c.measuredAmplitude_rad.clear();
        for (double n = 1000.0; n <= 2995.0; n += 5.0) {
            c.measuredSpeed_rpm.push_back(n);
            c.measuredAmplitude_rad.push_back(resonance(n, 2000.0, 1e-4));
        }
        d.curves.push_back(c);
        AmplitudeCurveView view;
        view.setData(d);
        const QwtPlotCurve *markers = nullptr;
        for (QwtPlotItem *item : view.itemList(QwtPlotItem::Rtti_PlotCurve)) {
            auto *curve = static_cast<const QwtPlotCurve *>(item);
            if (curve->symbol())
                markers = curve;
        }
        QVERIFY(markers);
        QVERIFY(markers->dataSize() >= 30 && markers->dataSize() <= 41);
        QCOMPARE(markers->sample(0).x(), 1000.0);
        QCOMPARE(markers->sample(markers->dataSize() - 1).x(), c.measuredSpeed_rpm.back());
        QCOMPARE(view.dataCsv().count(QStringLiteral("measured")),
                 qsizetype(c.measuredSpeed_rpm.size()));
    }
};

QTEST_MAIN(TestCurveViews)
#include "tst_curveviews.moc"
