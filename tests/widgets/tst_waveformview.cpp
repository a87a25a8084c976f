// WaveformView: both channels drawn where the data says, linked x-axes, crank-angle axis,
// 10 M samples with the aggressive point filter, CSV of the data.
#include "PlotTestSupport.h"
#include "TestCompare.h"

#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>
#include <torsion/widgets/WaveformView.h>

#include <QTest>
#include <QwtPlotCurve>
#include <QwtScaleDiv>

#include <cmath>
#include <numbers>

using namespace torsion::widgets;
using torsion::test::closeTo;
using torsion::test::colourAtData;

namespace {

constexpr double casingAmp = 0.01, ringAmp = 0.02, toneHz = 3.0;

double casingAt(double t)
{
    return casingAmp * std::sin(2.0 * std::numbers::pi * toneHz * t);
}

double ringAt(double t)
{
    return ringAmp * std::cos(2.0 * std::numbers::pi * toneHz * t);
}

WaveformData makeData(size_t n)
{
    auto t = std::make_shared<std::vector<double>>(n);
    auto casing = std::make_shared<std::vector<double>>(n);
    auto ring = std::make_shared<std::vector<double>>(n);
    for (size_t i = 0; i < n; ++i) {
        const double ti = double(i) / double(n - 1); // 0 .. 1 s
        (*t)[i] = ti;
        (*casing)[i] = casingAt(ti);
        (*ring)[i] = ringAt(ti);
    }
    WaveformData d;
    d.runName = QStringLiteral("synthetic");
    d.time_s = t;
    d.crankAngle_deg = EvenlySpaced{0.0, 7200.0 / double(n - 1)}; // 20 rev/s, 1200 r/min
    d.casing_rad = casing;
    d.ring_rad = ring;
    return d;
}

} // namespace

class TestWaveformView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void channelsLieWhereTheDataSays_data()
    {
        QTest::addColumn<int>("samples");
        QTest::newRow("2k samples") << 2000;
        QTest::newRow("10M samples (aggressive filter)") << 10'000'000;
    }

    void channelsLieWhereTheDataSays()
    {
        QFETCH(int, samples);
        WaveformView view;
        view.setData(makeData(size_t(samples)));
        QVERIFY(view.casingCurve()->testPaintAttribute(QwtPlotCurve::FilterPointsAggressive));
        view.resize(700, 700);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        for (PlotView *p : {view.casingPlot(), view.ringPlot()}) {
            p->setAxisScale(QwtAxis::YLeft, -0.025, 0.025);
            p->replot();
        }
        const QImage casing = view.casingPlot()->canvas()->grab().toImage();
        const QImage ring = view.ringPlot()->canvas()->grab().toImage();
        for (double t : {0.05, 0.2, 0.37, 0.5, 0.81}) {
            QVERIFY2(colourAtData(*view.casingPlot(), casing, t, casingAt(t), 2,
                                  closeTo(style::casingColour())),
                     qPrintable(QStringLiteral("no casing at t=%1").arg(t)));
            QVERIFY2(
                colourAtData(*view.ringPlot(), ring, t, ringAt(t), 2, closeTo(style::ringColour())),
                qPrintable(QStringLiteral("no ring at t=%1").arg(t)));
            // The other channel's value is not drawn in this plot.
            QVERIFY(!colourAtData(*view.casingPlot(), casing, t, -0.022, 2,
                                  closeTo(style::casingColour())));
        }
    }

    void xAxesAreLinked()
    {
        WaveformView view;
        view.setData(makeData(1000));
        view.resize(600, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.casingPlot()->setAxisScale(QwtAxis::XBottom, 0.2, 0.4);
        view.casingPlot()->replot();
        const QwtScaleDiv &ringDiv = view.ringPlot()->axisScaleDiv(QwtAxis::XBottom);
        QCOMPARE(ringDiv.lowerBound(), 0.2);
        QCOMPARE(ringDiv.upperBound(), 0.4);
        view.ringPlot()->setAxisScale(QwtAxis::XBottom, 0.5, 0.9);
        view.ringPlot()->replot();
        QCOMPARE(view.casingPlot()->axisScaleDiv(QwtAxis::XBottom).upperBound(), 0.9);
    }

    void crankAngleAxis()
    {
        WaveformView view;
        view.setData(makeData(1000));
        view.setXAxis(WaveformView::XAxis::CrankAngle);
        QVERIFY(view.casingPlot()
                    ->axisTitle(QwtAxis::XBottom)
                    .text()
                    .contains(QStringLiteral("[deg]")));
        // x of the last sample is its crank angle (20 rev/s for 1 s).
        const QPointF last = view.casingCurve()->sample(view.casingCurve()->dataSize() - 1);
        QCOMPARE(last.x(), 7200.0);
        // Without crank angles the view falls back to time.
        WaveformData noAngle = makeData(100);
        noAngle.crankAngle_deg.reset();
        view.setData(noAngle);
        QVERIFY(
            view.casingPlot()->axisTitle(QwtAxis::XBottom).text().contains(QStringLiteral("[s]")));
    }

    void printCopyKeepsTheEnvelopeWithFewerPoints()
    {
        // 1 M samples: the print copy (for vector export, where Qwt filters nothing) holds at most
        // 4 per bucket of 4096..8192 buckets, and the extremes survive, so the envelope is kept.
        WaveformView view;
        view.setData(makeData(1'000'000));
        view.resize(600, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        auto copy = view.createPrintCopy();
        auto *printed = dynamic_cast<WaveformView *>(copy.get());
        QVERIFY(printed);
        const size_t n = printed->casingCurve()->dataSize();
        QVERIFY2(n <= 4 * (8192 + 2), qPrintable(QString::number(n)));
        QVERIFY(n > 2 * 4096);
        double lo = 1.0, hi = -1.0;
        for (size_t i = 0; i < n; ++i) {
            lo = std::min(lo, printed->casingCurve()->sample(i).y());
            hi = std::max(hi, printed->casingCurve()->sample(i).y());
        }
        TORSION_COMPARE_NEAR(hi, casingAmp, 1e-6, 0.0);
        TORSION_COMPARE_NEAR(lo, -casingAmp, 1e-6, 0.0);
        QCOMPARE(printed->casingCurve()->sample(0).x(), 0.0); // starts at the first sample
    }

    void csvHasOneRowPerSample()
    {
        WaveformView view;
        view.setData(makeData(11));
        const QStringList lines = view.dataCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 12);
        QVERIFY(lines.front().contains(QStringLiteral("casing [rad]")));
        const QStringList fields = lines[6].split(QLatin1Char(','));
        QCOMPARE(fields.size(), 4);
        QCOMPARE(fields[0].toDouble(), 0.5);
    }
};

QTEST_MAIN(TestWaveformView)
#include "tst_waveformview.moc"
