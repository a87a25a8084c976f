// OrderSpectrumView: sticks of both channels at their orders and heights, phase on demand.
#include "PlotTestSupport.h"

#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>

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
};

QTEST_MAIN(TestOrderSpectrumView)
#include "tst_orderspectrumview.moc"
