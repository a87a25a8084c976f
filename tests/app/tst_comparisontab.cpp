// The "Measured vs computed" tab of the real window on an analysed small demo campaign: the
// campaign's first order is chosen, its blocks are the campaign analysis' points of that run and
// order (measured casing amplitude, computed casing amplitude: the campaign is the second path
// to them), the markers are drawn at them, the ring and an unmeasured station can be chosen, the
// units and the shaft-load quantity follow, and without an analysis the tab says what to do.

#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "ComparisonTab.h"
#include "CoreAdapters.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "Settings.h"

#include <torsion/core/io/RunFile.h>
#include <torsion/widgets/MeasuredComputedView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QApplication>
#include <QComboBox>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QwtPlotCanvas>
#include <QwtScaleMap>
#include <QwtText>

#include <algorithm>
#include <cmath>

using namespace torsion;

namespace {

/// True when a pixel within 2 px of the data point (x, y) of `plot` is within 40 of `colour`.
bool drawnAt(const QwtPlot &plot, const QImage &img, double x, double y, const QColor &colour)
{
    const int cx = int(std::lround(plot.canvasMap(QwtAxis::XBottom).transform(x)));
    const int cy = int(std::lround(plot.canvasMap(QwtAxis::YLeft).transform(y)));
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            if (!img.valid(cx + dx, cy + dy))
                continue;
            const QColor c = img.pixelColor(cx + dx, cy + dy);
            if (std::abs(c.red() - colour.red()) <= 40 &&
                std::abs(c.green() - colour.green()) <= 40 &&
                std::abs(c.blue() - colour.blue()) <= 40)
                return true;
        }
    return false;
}

} // namespace

class TestComparisonTab : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setStyle(QStringLiteral("Fusion"));
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("small")));
    }

    void comparesTheShownRunWithTheModel()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("a.ini")));
        app::MainWindow window(settings);
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy runShown(&window, &app::MainWindow::runShown);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(runShown.count() > 0 || runShown.wait(30000));
        QVERIFY(analysed.count() > 0 || analysed.wait(120000));
        QCOMPARE(analysed.first().at(0).toBool(), true);

        app::ComparisonTab *tab = window.plotArea()->comparisonTab();
        window.plotArea()->setCurrentWidget(tab);
        QApplication::processEvents();
        widgets::MeasuredComputedView *view = tab->view();
        const core::Campaign &campaign = window.document()->campaign();
        const double order = campaign.analysis.orders.front();
        QCOMPARE(tab->orderChooser()->currentData().toDouble(), order);
        const widgets::MeasuredComputedData &d = view->data();
        QVERIFY2(d.note.isEmpty(), qPrintable(d.note));
        QCOMPARE(d.measuredChannel, QStringLiteral("casing"));
        QCOMPARE(d.place, QStringLiteral("damper casing"));

        // Every campaign point of this run and order is a block, with its measured and computed
        // casing amplitude.
        const core::CampaignRunResult *run = window.document()->runResult(0);
        QVERIFY(run && run->ok);
        int matched = 0;
        for (const core::CampaignOrderPoint &p : run->orders) {
            if (p.order != order)
                continue;
            const auto at = std::find(d.speed_rpm.begin(), d.speed_rpm.end(), p.speed_rpm);
            QVERIFY2(at != d.speed_rpm.end(), "a campaign point is not among the blocks");
            const auto i = std::size_t(at - d.speed_rpm.begin());
            QCOMPARE(d.measured_rad[i], p.casingAmplitude_rad);
            QVERIFY(std::abs(d.computed_rad[i] - p.computedCasingAmplitude_rad) <=
                    1e-9 * p.computedCasingAmplitude_rad);
            QCOMPARE(d.residual_rad[i], d.measured_rad[i] - d.computed_rad[i]);
            ++matched;
        }
        QCOMPARE(matched, int(d.speed_rpm.size()));

        // The markers are drawn at the measured points.
        widgets::PlotView &response = *view->responsePlot();
        response.replot();
        const QImage img = response.canvas()->grab().toImage();
        const QColor marker = widgets::style::seriesStyle(0).colour;
        for (std::size_t i = 0; i < d.speed_rpm.size(); i += 5)
            QVERIFY2(drawnAt(response, img, d.speed_rpm[i], d.measured_rad[i], marker),
                     qPrintable(QStringLiteral("no marker at %1 r/min").arg(d.speed_rpm[i])));
        QVERIFY(view->residualPlot()->isVisible());

        // The inertia ring: measured by the ring channel.
        QComboBox *place = tab->placeChooser();
        place->setCurrentIndex(place->count() - 1);
        QCOMPARE(view->data().measuredChannel, QStringLiteral("ring"));
        QCOMPARE(view->data().measured_rad.size(), d.speed_rpm.size());
        // The flywheel: computed only, no residual plot.
        place->setCurrentIndex(place->findText(QStringLiteral("flywheel")));
        QVERIFY(view->data().measuredChannel.isEmpty());
        QVERIFY(view->data().residual_rad.empty());
        QVERIFY(!view->residualPlot()->isVisible());
        QVERIFY(!view->data().computed_rad.empty());

        // Shaft loads at the order: one curve per shaft of the model, torque or stress.
        QCOMPARE(view->data().loads.shafts.size(), window.document()->model().shafts.size());
        QVERIFY(!view->loadPlot()->isVisible());
        tab->loadChooser()->setCurrentIndex(1);
        QVERIFY(view->loadPlot()->isVisible());
        QVERIFY(view->loadPlot()->axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("N m")));
        tab->loadChooser()->setCurrentIndex(2);
        QVERIFY(view->loadPlot()->axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("MPa")));
        QCOMPARE(view->figurePlots().size(), 2); // the flywheel: amplitude and loads

        // Another order of the run.
        tab->orderChooser()->setCurrentIndex(tab->orderChooser()->findData(6.0));
        QCOMPARE(view->data().order, 6.0);
    }

    // Not analysed yet: the tab says what to do instead of drawing a curve without k, c.
    void withoutAnAnalysisTheTabSaysWhatToDo()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const core::Run data = core::loadRun(doc.runPath(0));
        const core::RunAnalysisSettings s;
        auto result =
            std::make_shared<const core::RunResult>(core::analyseRun(data, s, app::viewOutputs()));
        const app::RunViews views =
            app::runViews(result, QStringLiteral("demo"), s.casingChannel, s.ringChannel, {});
        core::MeasuredVsComputedRequest request;
        request.order = 4.5;
        const widgets::MeasuredComputedData d =
            app::measuredComputedData(doc.campaign(), doc.model(), {}, nullptr, &views, request);
        QVERIFY(d.speed_rpm.empty());
        QVERIFY2(d.note.contains(QStringLiteral("Analyse the campaign")), qPrintable(d.note));
        const widgets::MeasuredComputedData none =
            app::measuredComputedData(doc.campaign(), doc.model(), {}, nullptr, nullptr, request);
        QVERIFY(!none.note.isEmpty());
    }
};

QTEST_MAIN(TestComparisonTab)
#include "tst_comparisontab.moc"
