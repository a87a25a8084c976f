// OrderSpectrumView: sticks of both channels at their orders and heights, phase on demand; the
// harmonic cursor set by double-click draws its lines at the multiples of the fundamental in the
// visible range and reads out the data's amplitudes there.
#include "PlotTestSupport.h"

#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>
#include <QwtScaleMap>

#include <QwtPlotZoomer>

#include <cmath>
#include <numbers>

using namespace torsion::widgets;
using torsion::test::closeTo;
using torsion::test::colourAtData;

class TestOrderSpectrumView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void sticksStandAtOrdersWithTheirAmplitude()
    {
        OrderSpectrumData d;
        d.order = {3.0, 6.0, 9.0};
        d.casingAmplitude_rad = {2e-3, 4e-3, 1e-3};
        d.ringAmplitude_rad = {3e-3, 1e-3, 0.5e-3};
        OrderSpectrumView view;
        view.setData(d);
        view.setAxisScale(QwtAxis::YLeft, 0.0, 5e-3);
        const QImage img = torsion::test::renderCanvas(view);
        const double off = OrderSpectrumView::stickOffset;
        for (size_t i = 0; i < d.order.size(); ++i) {
            const double xc = d.order[i] - off, xr = d.order[i] + off;
            // Half way up the stick and at its top.
            QVERIFY(colourAtData(view, img, xc, 0.5 * d.casingAmplitude_rad[i], 1,
                                 closeTo(style::casingColour())));
            QVERIFY(colourAtData(view, img, xc, d.casingAmplitude_rad[i], 2,
                                 closeTo(style::casingColour())));
            QVERIFY(colourAtData(view, img, xr, 0.5 * d.ringAmplitude_rad[i], 1,
                                 closeTo(style::ringColour())));
            // Nothing above the top of the stick.
            QVERIFY(!colourAtData(view, img, xc, d.casingAmplitude_rad[i] + 0.6e-3, 2,
                                  closeTo(style::casingColour())));
        }
        // No stick at an order without data.
        QVERIFY(!colourAtData(view, img, 4.5 - off, 0.5e-3, 2, closeTo(style::casingColour())));
    }

    void phaseOnDemand()
    {
        OrderSpectrumData d;
        d.order = {6.0};
        d.casingAmplitude_rad = {1e-3};
        d.ringAmplitude_rad = {1e-3};
        d.casingPhase_rad = {std::numbers::pi / 2.0}; // 90 deg
        d.ringPhase_rad = {-std::numbers::pi / 4.0};  // -45 deg
        OrderSpectrumView view;
        view.setData(d);
        QVERIFY(!view.isAxisVisible(QwtAxis::YRight));
        view.setPhaseVisible(true);
        QVERIFY(view.isAxisVisible(QwtAxis::YRight));
        view.setAxisScale(QwtAxis::YLeft, 0.0, 10e-3); // sticks stay low, out of the way
        const QImage img = torsion::test::renderCanvas(view);
        QVERIFY(colourAtData(view, img, 6.0 - OrderSpectrumView::stickOffset, 90.0, 4,
                             closeTo(style::casingColour()), QwtAxis::YRight));
        QVERIFY(colourAtData(view, img, 6.0 + OrderSpectrumView::stickOffset, -45.0, 4,
                             closeTo(style::ringColour()), QwtAxis::YRight));
        QVERIFY(view.dataCsv().startsWith(QStringLiteral("order [-]")));
    }

    void harmonicCursorMarksTheOrderFamily()
    {
        // Half orders 0.5 .. 12 without order 6; casing 1e-4 x order, ring 2e-5 x order.
        OrderSpectrumData d;
        for (int i = 1; i <= 24; ++i) {
            if (i == 12)
                continue;
            d.order.push_back(0.5 * i);
            d.casingAmplitude_rad.push_back(1e-4 * 0.5 * i);
            d.ringAmplitude_rad.push_back(2e-5 * 0.5 * i);
        }
        OrderSpectrumView view;
        view.setData(d);
        torsion::test::renderCanvas(view);
        QVERIFY(view.harmonicText().isEmpty());
        // A double-click at order 1.43 snaps to the analysed order 1.5.
        const QwtScaleMap xMap = view.canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = view.canvasMap(QwtAxis::YLeft);
        const QPoint at(int(std::lround(xMap.transform(1.43))),
                        int(std::lround(yMap.transform(0.5e-3))));
        QTest::mouseDClick(view.canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(view.harmonicFundamental());
        QCOMPARE(*view.harmonicFundamental(), 1.5);
        QVERIFY(view.zoomer()->zoomRectIndex() == 0); // no zoom from the clicks

        // The x-axis runs 0 .. 12.5: lines at 1.5, 3, ..., 12.
        const QwtScaleDiv &div = view.axisScaleDiv(QwtAxis::XBottom);
        QCOMPARE(div.upperBound(), 12.5);
        std::vector<double> expected;
        for (int n = 1; n <= 8; ++n)
            expected.push_back(1.5 * n);
        QCOMPARE(view.harmonicLineOrders(), expected);
        const QImage img = torsion::test::renderCanvas(view);
        const auto green = [](QRgb c) { return qGreen(c) > 100 && qRed(c) < 90 && qBlue(c) < 110; };
        const auto lineAt = [&](double order) {
            // Dashed: look along the line, in its lower half (the read-out is at the top).
            for (double y = 0.02e-3; y < 0.6e-3; y += 0.02e-3)
                if (colourAtData(view, img, order, y, 1, green))
                    return true;
            return false;
        };
        for (double o : {1.5, 4.5, 7.5, 10.5})
            QVERIFY2(lineAt(o), qPrintable(QStringLiteral("no harmonic line at %1").arg(o)));
        for (double o : {2.25, 5.25, 8.25})
            QVERIFY2(!lineAt(o), qPrintable(QStringLiteral("stray line at %1").arg(o)));

        // The read-out: the fundamental and both amplitudes of each harmonic, "-" at order 6.
        const QString text = view.harmonicText();
        QVERIFY2(text.startsWith(QStringLiteral("Harmonic cursor: fundamental order 1.5")),
                 qPrintable(text));
        QVERIFY(
            text.contains(QStringLiteral("3× (order 4.5): casing 0.00045 rad, ring 9e-05 rad")));
        QVERIFY(
            text.contains(QStringLiteral("8× (order 12): casing 0.0012 rad, ring 0.00024 rad")));
        QVERIFY(text.contains(QStringLiteral("4× (order 6): casing -, ring -")));
        QVERIFY(!text.contains(QStringLiteral("9×")));

        // Zoomed to 4 .. 10 the lines follow the visible range; new data keeps the cursor.
        view.setAxisScale(QwtAxis::XBottom, 4.0, 10.0);
        view.replot();
        QCOMPARE(view.harmonicLineOrders(), (std::vector<double>{4.5, 6.0, 7.5, 9.0}));
        OrderSpectrumData doubled = d;
        for (double &a : doubled.casingAmplitude_rad)
            a *= 2.0;
        view.setData(doubled);
        QVERIFY(view.harmonicText().contains(QStringLiteral("3× (order 4.5): casing 0.0009 rad")));

        // Esc clears it, lines and read-out.
        QTest::keyClick(view.canvas(), Qt::Key_Escape);
        QVERIFY(!view.harmonicFundamental());
        QVERIFY(view.harmonicLineOrders().empty());
        QVERIFY(view.harmonicText().isEmpty());
    }
};

QTEST_MAIN(TestOrderSpectrumView)
#include "tst_orderspectrumview.moc"
