// The plot area's cursors on an analysed demo run-up (1000 -> 3000 r/min in 6 s): a double-click
// on the order map or the Campbell diagram cuts the order there into the order-tracks tab or the
// speed slice into the spectrum tab (checked against the result's own grid cells and tracks,
// looked up here), and one speed cursor shows in every speed view and on the waveform at the
// time the known ramp passes that speed.
#include "AppTestSupport.h"
#include "TestCompare.h"

#include "CampaignDocument.h"
#include "CoreAdapters.h"
#include "PlotArea.h"
#include "SpeedCursor.h"

#include <torsion/core/io/RunFile.h>
#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/OrderMapView.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/WaveformView.h>

#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <QwtPlotCanvas>
#include <QwtPlotCurve>
#include <QwtScaleDiv>
#include <QwtScaleMap>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace torsion;

namespace {

QPoint pixelOf(const QwtPlot &plot, double x, double y)
{
    return {int(std::lround(plot.canvasMap(QwtAxis::XBottom).transform(x))),
            int(std::lround(plot.canvasMap(QwtAxis::YLeft).transform(y)))};
}

/// The pixel at x, half way up the canvas.
QPoint pixelAtX(const QwtPlot &plot, double x)
{
    const QwtScaleDiv &y = plot.axisScaleDiv(QwtAxis::YLeft);
    return pixelOf(plot, x, 0.5 * (y.lowerBound() + y.upperBound()));
}

/// The demo's ramp: 1000 r/min at 0 s to 3000 r/min at 6 s (a 3 r/min drift on top).
double rampTime_s(double speed_rpm)
{
    return (speed_rpm - 1000.0) * 6.0 / 2000.0;
}

const core::OrderTrack &casingTrack(const core::RunResult &r, double order)
{
    for (const core::OrderTrack &t : r.tracks.channels.front().tracks)
        if (t.order == order)
            return t;
    qFatal("no track of order %g", order);
}

} // namespace

class TestCursors : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::shared_ptr<const app::RunViews> m_views;

    /// A shown plot area with the run's views on the tab of `view`.
    void showOn(app::PlotArea &area, QWidget *view)
    {
        area.resize(1200, 800);
        area.show();
        area.setRunViews(m_views);
        area.setCurrentWidget(view->parentWidget());
        QApplication::processEvents();
        for (auto *p : area.findChildren<widgets::PlotView *>())
            p->replot();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        app::CampaignDocument doc;
        doc.openCampaign(test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")), 1));
        const core::Run run = core::loadRun(doc.runPath(0));
        const core::RunAnalysisSettings s;
        auto result =
            std::make_shared<const core::RunResult>(core::analyseRun(run, s, app::viewOutputs()));
        m_views = std::make_shared<const app::RunViews>(
            app::runViews(result, QStringLiteral("demo"), s.casingChannel, s.ringChannel, {}));
        QVERIFY(!result->orderMap.empty());
    }

    void orderCutFromTheOrderMap()
    {
        app::PlotArea area;
        showOn(area, area.orderMapView());
        widgets::OrderMapView *map = area.orderMapView();
        const core::AmplitudeGrid &grid = m_views->result->orderMap;
        // Double-click a little off order 5.25 (between the tracked half orders) at 2000 r/min.
        const QPoint at = pixelOf(*map, 2000.0, 5.27);
        const double clicked = map->invTransform(QwtAxis::YLeft, at.y());
        QTest::mouseDClick(map->canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(area.currentFigureName(), QStringLiteral("order_tracks"));

        // The row of the grid nearest the clicked order, found here from the grid's layout.
        const double dy = (grid.yMax - grid.yMin) / double(grid.rows - 1);
        const auto row = size_t(std::lround((clicked - grid.yMin) / dy));
        const double rowOrder = grid.yMin + dy * double(row);
        TORSION_COMPARE_NEAR(rowOrder, 5.25, 1e-9, 0.0);
        const widgets::OrderTrackData &d = area.trackView()->data();
        QCOMPARE(d.tracks.size(), size_t(1));
        const widgets::OrderTrackData::Track &t = d.tracks.front();
        TORSION_COMPARE_NEAR(t.order, rowOrder, 1e-9, 0.0);
        QCOMPARE(t.speed_rpm, grid.speed_rpm);
        for (size_t c = 0; c < grid.columns(); ++c)
            QCOMPARE(t.casingAmplitude_rad[c], grid.amplitude_rad[row * grid.columns() + c]);
        QCOMPARE(t.ringAmplitude_rad.size(), grid.columns());
        QCOMPARE(t.casingPhase_rad.size(), grid.columns());

        // Drawn: casing and ring amplitude, casing and ring phase; the title says what it is.
        const QwtPlotItemList curves = area.trackView()->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 4);
        QCOMPARE(curves.front()->title().text(), QStringLiteral("Order 5.25"));
        QVERIFY(area.trackView()->isAxisVisible(QwtAxis::YRight));
        QCOMPARE(area.trackView()->title().text(),
                 QStringLiteral("Order 5.25 cut from the order map: demo"));
        auto *orders = area.findChild<QComboBox *>(QStringLiteral("trackOrders"));
        QCOMPARE(orders->currentText(), QStringLiteral("Cut: order 5.25"));
        // Choosing orders again shows the run's tracks.
        orders->setCurrentIndex(2); // all orders
        QCOMPARE(area.trackView()->data().tracks.size(), m_views->tracks.tracks.size());
        QCOMPARE(orders->findText(QStringLiteral("Cut: order 5.25")), -1);
    }

    void cutAtATrackedOrderHasItsPhase()
    {
        app::PlotArea area;
        showOn(area, area.orderMapView());
        area.cutAt(area.orderMapView(), {2000.0, 4.5}, app::PlotArea::Cut::Order);
        const widgets::OrderTrackData::Track &t = area.trackView()->data().tracks.front();
        const core::OrderTrack &truth = casingTrack(*m_views->result, 4.5);
        QCOMPARE(t.casingAmplitude_rad.size(), truth.amplitude_rad.size());
        for (size_t b = 0; b < truth.phase_rad.size(); ++b) {
            TORSION_COMPARE_NEAR(t.casingAmplitude_rad[b], truth.amplitude_rad[b], 1e-15, 1e-9);
            TORSION_COMPARE_NEAR(
                std::remainder(t.casingPhase_rad[b] - truth.phase_rad[b], 2.0 * std::numbers::pi),
                0.0, 1e-9, 0.0);
        }
    }

    void cutsReplaceAnOverlayAndReadShownUnits()
    {
        // Speeds shown in Hz and frequencies in cpm: a click at 2000 r/min = 33.33 Hz on the
        // order map still cuts at 2000 r/min, and on the Campbell diagram the point
        // (33.33 Hz, 12000 cpm = 200 Hz) lies on order 6. With two runs overlaid, the cut
        // replaces the overlay in its view (the cut is of the current run).
        app::PlotArea area;
        showOn(area, area.orderMapView());
        widgets::DisplayUnits units;
        units.speed = widgets::DisplayUnits::Speed::Hertz;
        units.frequency = widgets::DisplayUnits::Frequency::CyclesPerMinute;
        area.setDisplayUnits(units);
        area.setOverlayRuns({m_views, m_views});
        QVERIFY(area.trackView()->isOverlaid());
        QVERIFY(area.spectrumView()->isOverlaid());

        area.cutAt(area.campbellView(), {2000.0 / 60.0, 12000.0}, app::PlotArea::Cut::Order);
        QVERIFY(!area.trackView()->isOverlaid());
        const widgets::OrderTrackData::Track &t = area.trackView()->data().tracks.front();
        TORSION_COMPARE_NEAR(t.order, 6.0, 0.0, 1e-9);
        const QwtPlotItemList curves = area.trackView()->itemList(QwtPlotItem::Rtti_PlotCurve);
        QVERIFY(!curves.empty());
        // Drawn against speed in Hz: the first sample at the track's first speed / 60.
        const auto *first = static_cast<const QwtPlotCurve *>(curves.front());
        TORSION_COMPARE_NEAR(first->sample(0).x(), t.speed_rpm.front() / 60.0, 0.0, 1e-12);

        area.cutAt(area.orderMapView(), {2000.0 / 60.0, 4.5}, app::PlotArea::Cut::Speed);
        QVERIFY(!area.spectrumView()->isOverlaid());
        const double cutSpeed_rpm = area.spectrumView()->data().meanSpeed_rpm;
        TORSION_COMPARE_NEAR(cutSpeed_rpm, 2000.0, 0.0, 0.02); // the block nearest 2000 r/min
        QVERIFY2(area.spectrumView()->title().text().contains(QStringLiteral(" Hz (cut from")),
                 qPrintable(area.spectrumView()->title().text()));
    }

    void campbellCutsOrderAndSpeed()
    {
        app::PlotArea area;
        showOn(area, area.campbellView());
        widgets::OrderMapView *campbell = area.campbellView();
        // On the line of order 6 at 2000 r/min: f = 6 x 2000 / 60 = 200 Hz.
        QTest::mouseDClick(campbell->canvas(), Qt::LeftButton, Qt::NoModifier,
                           pixelOf(*campbell, 2000.0, 200.0));
        QCOMPARE(area.currentFigureName(), QStringLiteral("order_tracks"));
        const widgets::OrderTrackData::Track &t = area.trackView()->data().tracks.front();
        TORSION_COMPARE_NEAR(t.order, 6.0, 1e-9, 0.0);
        const std::vector<double> &six = casingTrack(*m_views->result, 6.0).amplitude_rad;
        QCOMPARE(t.casingAmplitude_rad.size(), six.size());
        for (size_t b = 0; b < six.size(); ++b) // the bin's |X| and the track's |X e^{j a}|
            TORSION_COMPARE_NEAR(t.casingAmplitude_rad[b], six[b], 0.0, 1e-12);

        // The other cut: the order spectrum of the block nearest the clicked speed.
        area.setCurrentWidget(campbell->parentWidget());
        QApplication::processEvents();
        area.findChild<QComboBox *>(QStringLiteral("campbellCut"))->setCurrentIndex(1);
        const QPoint at = pixelOf(*campbell, 2300.0, 100.0);
        const double speed = campbell->invTransform(QwtAxis::XBottom, at.x());
        QTest::mouseDClick(campbell->canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(area.currentFigureName(), QStringLiteral("order_spectrum"));
        const core::OrderTrack &t3 = casingTrack(*m_views->result, 3.0);
        size_t block = 0;
        for (size_t b = 1; b < t3.speed_rpm.size(); ++b)
            if (std::abs(t3.speed_rpm[b] - speed) < std::abs(t3.speed_rpm[block] - speed))
                block = b;
        const widgets::OrderSpectrumData &s = area.spectrumView()->data();
        QCOMPARE(s.meanSpeed_rpm, t3.speed_rpm[block]);
        QVERIFY(std::abs(s.meanSpeed_rpm - 2300.0) < 20.0);
        for (size_t k = 0; k < s.order.size(); ++k)
            QCOMPARE(s.casingAmplitude_rad[k],
                     casingTrack(*m_views->result, s.order[k]).amplitude_rad[block]);
        QVERIFY(area.spectrumView()->title().text().contains(
            QStringLiteral("(cut from the Campbell diagram)")));
    }

    void oneSpeedCursorInEveryView()
    {
        app::PlotArea area;
        // A figure of amplitude against speed (Figs. 3-4) joins the cursor.
        auto result = std::make_shared<core::CampaignResult>();
        core::FigureData fig;
        fig.spec.id = "fig3";
        fig.spec.title = "Fig. 3";
        fig.spec.quantity = core::FigureQuantity::CasingAmplitudeVsSpeed;
        result->figures.push_back(fig);
        area.setCampaignResult(result);
        showOn(area, area.trackView());
        widgets::OrderTrackView *tracks = area.trackView();
        const QPoint at = pixelAtX(*tracks, 2000.0);
        const double speed = tracks->invTransform(QwtAxis::XBottom, at.x());
        QTest::mouseClick(tracks->canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(area.speedCursor()->speed());
        TORSION_COMPARE_NEAR(*area.speedCursor()->speed(), speed, 1e-9, 0.0);
        QVERIFY(std::abs(speed - 2000.0) < 10.0);
        const std::vector<double> expected{speed};
        QCOMPARE(tracks->syncCursor(), expected);
        QCOMPARE(area.orderMapView()->syncCursor(), expected);
        QCOMPARE(area.campbellView()->syncCursor(), expected);
        QCOMPARE(area.amplitudeView(QStringLiteral("fig3"))->syncCursor(), expected);

        // On the waveform once, where the ramp passes the speed (within a block's resolution).
        widgets::WaveformView *wave = area.waveformView();
        QCOMPARE(wave->timeCursor().size(), size_t(1));
        TORSION_COMPARE_NEAR(wave->timeCursor().front(), rampTime_s(speed), 0.05, 0.0);
        QCOMPARE(wave->casingPlot()->syncCursor(), wave->timeCursor());
        QCOMPARE(wave->ringPlot()->syncCursor(), wave->timeCursor());

        // Drawn on the order map at the speed: magenta over the colour map.
        area.setCurrentWidget(area.orderMapView()->parentWidget());
        QApplication::processEvents();
        area.orderMapView()->replot();
        const QImage img = area.orderMapView()->canvas()->grab().toImage();
        const auto magenta = [](QRgb c) {
            return qRed(c) > 200 && qGreen(c) < 120 && qBlue(c) > 150;
        };
        const QPoint line = pixelOf(*area.orderMapView(), speed, 3.3);
        bool found = false;
        for (int dx = -1; dx <= 1; ++dx)
            found = found || magenta(img.pixel(line.x() + dx, line.y()));
        QVERIFY(found);
        QVERIFY(!magenta(img.pixel(pixelOf(*area.orderMapView(), 1500.0, 3.3))));

        // A click on the waveform at 4.5 s sets the speed the ramp has there.
        area.setCurrentWidget(wave->parentWidget());
        QApplication::processEvents();
        wave->casingPlot()->replot();
        QTest::mouseClick(wave->casingPlot()->canvas(), Qt::LeftButton, Qt::NoModifier,
                          pixelAtX(*wave->casingPlot(), 4.5));
        QVERIFY(area.speedCursor()->speed());
        TORSION_COMPARE_NEAR(*area.speedCursor()->speed(), 1000.0 + 2000.0 * 4.5 / 6.0, 15.0, 0.0);
        QCOMPARE(tracks->syncCursor(), std::vector<double>{*area.speedCursor()->speed()});
        TORSION_COMPARE_NEAR(wave->timeCursor().front(), 4.5, 0.02, 0.0);

        // On a crank-angle axis the line sits at the crank angle of that time (the data's).
        area.findChild<QComboBox *>(QStringLiteral("waveformAxis"))->setCurrentIndex(1);
        const widgets::WaveformData &w = wave->data();
        const double t = wave->timeCursor().front();
        const auto i =
            size_t(std::lower_bound(w.time_s->begin(), w.time_s->end(), t) - w.time_s->begin());
        QCOMPARE(wave->casingPlot()->syncCursor().size(), size_t(1));
        TORSION_COMPARE_NEAR(wave->casingPlot()->syncCursor().front(), w.crankAngle_deg->at(i),
                             std::abs(w.crankAngle_deg->step), 0.0);

        // Esc in any view removes it everywhere.
        QTest::keyClick(area.orderMapView()->canvas(), Qt::Key_Escape);
        QVERIFY(!area.speedCursor()->speed());
        QVERIFY(tracks->syncCursor().empty());
        QVERIFY(wave->timeCursor().empty());
        QVERIFY(area.amplitudeView(QStringLiteral("fig3"))->syncCursor().empty());
    }
};

QTEST_MAIN(TestCursors)
#include "tst_cursors.moc"
