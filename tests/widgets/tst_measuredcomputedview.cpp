// MeasuredComputedView draws what its data say where they say it: measured markers and the
// computed line in the amplitude plot, residual markers about a zero line, the shaft loads; the
// residual plot goes when the place is not measured; display units scale axes, samples and CSV.

#include "PlotTestSupport.h"

#include <torsion/widgets/MeasuredComputedView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>
#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtText>

#include <cmath>
#include <numbers>

using namespace torsion;
using namespace torsion::widgets;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Blocks every 200 r/min from 1000 to 3000; a response with a peak at 2400 r/min; the measured
// values 10 % above it below 2000 r/min and at it above, so the residual has two levels.
MeasuredComputedData sample(bool measured = true)
{
    MeasuredComputedData d;
    d.runName = QStringLiteral("run A");
    d.order = 4.5;
    d.place = QStringLiteral("damper casing");
    d.computedFrom = QStringLiteral("k = 1, c = 2");
    const auto response = [](double n) { return 1e-3 / (1.0 + std::pow((n - 2400.0) / 300.0, 2)); };
    for (double n = 1000.0; n <= 3000.0; n += 200.0) {
        d.speed_rpm.push_back(n);
        d.computed_rad.push_back(response(n));
        d.computedStdErr_rad.push_back(1e-5);
        if (measured) {
            const double m = response(n) * (n < 2000.0 ? 1.1 : 1.0);
            d.measured_rad.push_back(m);
            d.measuredStdErr_rad.push_back(2e-5);
            d.residual_rad.push_back(m - response(n));
            d.residualStdErr_rad.push_back(std::hypot(2e-5, 1e-5));
        }
    }
    if (measured) {
        d.measuredChannel = QStringLiteral("casing");
        d.residualRms_rad = 3e-5;
        d.residualRmsRelative = 0.05;
    }
    for (double n = 1000.0; n <= 3000.0; n += 10.0) {
        d.curveSpeed_rpm.push_back(n);
        d.curve_rad.push_back(response(n));
        d.curveStdErr_rad.push_back(1e-5);
    }
    d.loads.speed_rpm = d.curveSpeed_rpm;
    d.loads.shafts.push_back({QStringLiteral("a - b"),
                              std::vector<double>(d.curve_rad.size(), 500.0),
                              std::vector<double>(d.curve_rad.size(), 12.0)});
    return d;
}

QImage shown(MeasuredComputedView &view, PlotView &plot)
{
    view.resize(700, 1000);
    view.show();
    QApplication::processEvents();
    plot.replot();
    QApplication::processEvents();
    return plot.canvas()->grab().toImage();
}

const QwtPlotCurve *curveNamed(const QwtPlot &plot, const QString &title)
{
    for (const QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == title)
            return static_cast<const QwtPlotCurve *>(item);
    return nullptr;
}

} // namespace

class TestMeasuredComputedView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { test::setUpDeterministicRendering(); }

    void drawsMeasuredComputedAndResidualWhereTheDataSay()
    {
        MeasuredComputedView view;
        const MeasuredComputedData d = sample();
        view.setData(d);
        PlotView &response = *view.responsePlot();
        const QImage img = shown(view, response);
        const QColor measured = style::seriesStyle(0).colour;
        const QColor computed = style::seriesStyle(1).colour;
        for (std::size_t i = 0; i < d.speed_rpm.size(); ++i)
            QVERIFY2(test::colourAtData(response, img, d.speed_rpm[i], d.measured_rad[i], 2,
                                        test::closeTo(measured)),
                     qPrintable(QStringLiteral("measured marker at %1 r/min").arg(d.speed_rpm[i])));
        // The computed line between the blocks (2500 r/min: no marker there).
        const double n = 2500.0, y = 1e-3 / (1.0 + std::pow(100.0 / 300.0, 2));
        QVERIFY(test::colourAtData(response, img, n, y, 2, test::closeTo(computed)));
        // Nothing drawn far from every series: above the peak, at low speed.
        QVERIFY(!test::colourAtData(response, img, 1100.0, 0.9e-3, 3, test::closeTo(measured)));
        QVERIFY(response.title().text().contains(QStringLiteral("order 4.5 at damper casing")));

        PlotView &residual = *view.residualPlot();
        QVERIFY(residual.isVisible());
        const QImage r = shown(view, residual);
        for (std::size_t i = 0; i < d.speed_rpm.size(); ++i)
            QVERIFY(test::colourAtData(residual, r, d.speed_rpm[i], d.residual_rad[i], 2,
                                       test::closeTo(measured)));
        // The dashed zero line between two markers.
        QVERIFY(test::colourAtData(residual, r, 2100.0, 0.0, 4, test::closeTo(Qt::black, 60)));
        QCOMPARE(view.figurePlots().size(), 2);

        QVERIFY(!view.loadPlot()->isVisible());
        view.setLoadsVisible(true);
        QCOMPARE(view.figurePlots().size(), 3);
        PlotView &loads = *view.loadPlot();
        const QImage l = shown(view, loads);
        // A 1.5 px antialiased line: its pixels are the colour blended with white.
        QVERIFY(test::colourAtData(loads, l, 2000.0, 500.0, 2,
                                   test::closeTo(style::seriesColour(0), 70)));
        QVERIFY(!test::colourAtData(loads, l, 2000.0, 650.0, 2,
                                    test::closeTo(style::seriesColour(0), 70)));
        view.setLoadQuantity(ShaftLoadView::Quantity::ShearStress);
        QVERIFY(loads.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("MPa")));
    }

    void computedOnlyHasNoResidualPlot()
    {
        MeasuredComputedView view;
        view.setData(sample(false));
        shown(view, *view.responsePlot());
        QVERIFY(!view.residualPlot()->isVisible());
        QCOMPARE(view.figurePlots().size(), 1);
        QVERIFY(!curveNamed(*view.responsePlot(), QStringLiteral("measured")));
        QVERIFY(curveNamed(*view.responsePlot(), QStringLiteral("computed")));
        QVERIFY(view.responsePlot()->footer().text().contains(QStringLiteral("not measured")));
        const QStringList rows = view.dataCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 1 + 11);
        QVERIFY(rows[1].startsWith(QStringLiteral("1000,,,")));
    }

    void displayUnitsScaleAxesSamplesAndCsv()
    {
        MeasuredComputedView view;
        const MeasuredComputedData d = sample();
        view.setDisplayUnits(DisplayUnits{DisplayUnits::Angle::Degree, DisplayUnits::Speed::Hertz,
                                          DisplayUnits::Frequency::Hertz});
        view.setData(d);
        view.setLoadsVisible(true);
        PlotView &response = *view.responsePlot();
        QVERIFY(response.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("[deg]")));
        QVERIFY(response.axisTitle(QwtAxis::XBottom).text().contains(QStringLiteral("[Hz]")));
        const QwtPlotCurve *m = curveNamed(response, QStringLiteral("measured"));
        QVERIFY(m);
        QCOMPARE(m->dataSize(), d.speed_rpm.size());
        QVERIFY(std::abs(m->sample(3).x() - d.speed_rpm[3] / 60.0) < 1e-12);
        QVERIFY(std::abs(m->sample(3).y() - d.measured_rad[3] * kDeg) < 1e-15);
        const QStringList rows = view.dataCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(rows[0].startsWith(QStringLiteral("speed [Hz],measured [deg]")));
        const QStringList cells = rows[1].split(QLatin1Char(','));
        QCOMPARE(cells.size(), 7);
        QVERIFY(std::abs(cells[0].toDouble() - 1000.0 / 60.0) < 1e-6);
        QVERIFY(std::abs(cells[1].toDouble() - d.measured_rad[0] * kDeg) < 1e-9);
        QVERIFY(std::abs(cells[5].toDouble() - d.residual_rad[0] * kDeg) < 1e-9);
        auto copy = view.createPrintCopy();
        QCOMPARE(dynamic_cast<Figure *>(copy.get())->figurePlots().size(), 3);
    }

    void emptyDataShowsTheNote()
    {
        MeasuredComputedView view;
        MeasuredComputedData d;
        d.note = QStringLiteral("Analyse the campaign first");
        view.setData(d);
        QCOMPARE(view.responsePlot()->footer().text(), d.note);
        QVERIFY(!view.residualPlot()->isVisibleTo(&view));
    }
};

QTEST_MAIN(TestMeasuredComputedView)
#include "tst_measuredcomputedview.moc"
