// Run overlays in the window: selecting several runs in the browser overlays them in the
// waveform, order-spectrum and order-track views (two series per run, pairwise distinct in
// colour, marker and line style), drawn from the campaign analysis' own results without a new
// read; the current run stays the one of the order map; a legend entry hides its series;
// selecting one run again removes the overlay.
#include "AppTestSupport.h"
#include "LegendTestSupport.h"
#include "TestCompare.h"

#include "BrowserDock.h"
#include "CampaignDocument.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "RunCache.h"
#include "Settings.h"

#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/widgets/OrderMapView.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QwtLegend>
#include <QwtLegendLabel>
#include <QwtPlotCurve>
#include <QwtSymbol>

#include <cmath>
#include <set>
#include <tuple>

using namespace torsion;
using torsion::test::legendCurves;

namespace {

/// Number of distinct (colour, marker, pen style) combinations of `curves`.
size_t distinctStyles(const QList<QwtPlotCurve *> &curves)
{
    std::set<std::tuple<QRgb, int, int>> styles;
    for (const QwtPlotCurve *c : curves)
        styles.insert({c->pen().color().rgb(), c->symbol() ? int(c->symbol()->style()) : -1,
                       int(c->pen().style())});
    return styles.size();
}

} // namespace

class TestRunOverlay : public QObject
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
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("three")), 3);
        QVERIFY(!m_campaign.isEmpty());
    }

    void selectedRunsAreOverlaidAndDeselectingRemovesThem()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("o.ini")));
        app::MainWindow window(settings);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QSignalSpy runShown(&window, &app::MainWindow::runShown);
        QSignalSpy overlaid(&window, &app::MainWindow::overlayShown);
        QVERIFY(window.openFile(m_campaign));
        QCOMPARE(window.document()->runCount(), 3);
        QVERIFY(runShown.count() > 0 || runShown.wait(60000));
        QVERIFY(analysed.count() > 0 || analysed.wait(120000));
        QCOMPARE(analysed.takeFirst().at(0).toBool(), true);
        const std::shared_ptr<app::RunCache> cache = window.document()->runCache();
        const int reads = cache->reads();

        // The browser's extended selection: all three runs, the first current.
        window.browser()->selectRuns({0, 1, 2});
        QCOMPARE(window.browser()->selectedRuns(), (QList<int>{0, 1, 2}));
        QVERIFY(overlaid.wait(30000));
        QCOMPARE(overlaid.takeFirst().at(0).toInt(), 3);
        QCOMPARE(cache->reads(), reads); // the campaign's results, nothing read again

        app::PlotArea *area = window.plotArea();
        QCOMPARE(area->overlayRuns().size(), size_t(3));
        const widgets::WaveformView *wave = area->waveformView();
        QCOMPARE(legendCurves(*wave->casingPlot()).size(), 3);
        const QList<QwtPlotCurve *> waveCurves = legendCurves(*wave->ringPlot());
        QCOMPARE(waveCurves.size(), 3);
        const QList<QwtPlotCurve *> specCurves = legendCurves(*area->spectrumView());
        QCOMPARE(specCurves.size(), 6);
        QCOMPARE(distinctStyles(specCurves), size_t(6));
        const QList<QwtPlotCurve *> trackCurves = legendCurves(*area->trackView());
        QCOMPARE(trackCurves.size(), 6);
        QCOMPARE(distinctStyles(trackCurves), size_t(6));
        QList<QwtPlotCurve *> allWave = waveCurves;
        allWave.append(legendCurves(*wave->casingPlot()));
        QCOMPARE(distinctStyles(allWave), size_t(6));

        // Each run's series is its own campaign result: the casing spectrum of run r is the
        // casing tracks of its detail at its peak block, the waveform spans its displacement.
        for (int r = 0; r < 3; ++r) {
            const core::CampaignRunResult *result = window.document()->runResult(r);
            QVERIFY(result && result->detail);
            QCOMPARE(area->overlayRuns()[size_t(r)]->result.get(), result->detail.get());
            const std::string casingChannel =
                core::runAnalysisSettings(window.document()->campaign().analysis,
                                          &window.document()->run(r))
                    .casingChannel;
            const core::ChannelTracks *casing = nullptr;
            for (const core::ChannelTracks &c : result->detail->tracks.channels)
                if (c.channel == casingChannel)
                    casing = &c;
            QVERIFY(casing);
            const QwtPlotCurve *curve = specCurves[2 * r];
            QCOMPARE(curve->dataSize(), casing->tracks.size());
            for (size_t k = 0; k < casing->tracks.size(); ++k) {
                TORSION_COMPARE_NEAR(curve->sample(k).x(), casing->tracks[k].order, 1e-12, 1e-9);
                TORSION_COMPARE_NEAR(curve->sample(k).y(),
                                     casing->tracks[k].amplitude_rad[result->detail->peakBlock],
                                     1e-12, 1e-9);
            }
            const std::vector<double> &ring = result->detail->waveform.ring_rad;
            const auto [lo, hi] = std::minmax_element(ring.begin(), ring.end());
            TORSION_COMPARE_NEAR(waveCurves[r]->boundingRect().top(), *lo, 1e-12, 1e-9);
            TORSION_COMPARE_NEAR(waveCurves[r]->boundingRect().bottom(), *hi, 1e-12, 1e-9);
        }
        // The current run keeps the per-run views that show one run only.
        QVERIFY(area->orderMapView()->title().text().contains(QStringLiteral("No.02-S")));

        // A legend entry hides its series.
        auto *legend = qobject_cast<QwtLegend *>(area->trackView()->legend());
        QVERIFY(legend);
        auto *label = qobject_cast<QwtLegendLabel *>(
            legend->legendWidgets(area->trackView()->itemToInfo(trackCurves[2])).value(0));
        QVERIFY(label && label->isChecked());
        QTest::mouseClick(label, Qt::LeftButton);
        QVERIFY(!trackCurves[2]->isVisible());
        QVERIFY(trackCurves[0]->isVisible());

        // One run selected again: the overlay is gone, the views show that run alone.
        window.selectRun(1);
        QVERIFY(area->overlayRuns().empty());
        QVERIFY(!wave->isOverlaid());
        QCOMPARE(wave->casingPlot()->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 1);
        QCOMPARE(legendCurves(*area->spectrumView()).size(), 2);
        QVERIFY(runShown.wait(30000));
        QVERIFY(area->spectrumView()->title().text().contains(QStringLiteral("No.03-L")));
        window.cancelAnalysis();
    }
};

QTEST_MAIN(TestRunOverlay)
#include "tst_runoverlay.moc"
