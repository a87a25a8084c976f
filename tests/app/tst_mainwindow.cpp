// MainWindow: first start opens the demo campaign, selecting a run updates the views, the
// campaign analysis fills Figs. 3-8 and can be cancelled, files open from the recent list; the
// first start is maximised and later starts restore the window as it was closed; display units
// chosen in the settings dock redraw the open views and come back on the next start; View > Units
// and the dock's choosers follow each other.
#include "AppTestSupport.h"

#include "BrowserDock.h"
#include "CampaignDocument.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "RunCache.h"
#include "Settings.h"
#include "UnitsMenu.h"

#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/WaveformView.h>

#include <QAction>
#include <QComboBox>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <torsion/widgets/PlotView.h>

#include <QTest>
#include <QTreeView>
#include <QwtPlotCurve>
#include <QwtText>

#include <cmath>
#include <numbers>

using namespace torsion;

class TestMainWindow : public QObject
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
        QVERIFY(!m_campaign.isEmpty());
    }

    void openingSelectsARunAndFillsTheViews()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("a.ini")));
        app::MainWindow window(settings);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy shown(&window, &app::MainWindow::campaignShown);
        QSignalSpy runShown(&window, &app::MainWindow::runShown);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign));
        QCOMPARE(shown.count(), 1);
        QCOMPARE(window.document()->runCount(), 2);
        QVERIFY(runShown.wait(30000));
        QCOMPARE(runShown.takeFirst().at(0).toInt(), 0);
        const auto *wave = window.plotArea()->waveformView();
        QVERIFY(wave->casingCurve()->dataSize() > 1000);

        // Selecting the other run in the browser updates the views to that run.
        QSignalSpy viewsShown(window.plotArea(), &app::PlotArea::runViewsShown);
        window.selectRun(1);
        QVERIFY(runShown.wait(30000));
        QCOMPARE(runShown.takeFirst().at(0).toInt(), 1);
        QVERIFY(!viewsShown.isEmpty());
        QVERIFY(viewsShown.last().at(0).toString().contains(QStringLiteral("No.03-L")));

        // The analysis started on opening fills the amplitude figures.
        QVERIFY(analysed.count() > 0 || analysed.wait(120000));
        QCOMPARE(analysed.takeFirst().at(0).toBool(), true);
        QVERIFY(window.document()->result());
        const QString fig3 = QString::fromStdString(core::paperFigures().front().id);
        QVERIFY(window.plotArea()->amplitudeView(fig3));
        QVERIFY(!window.plotArea()->amplitudeView(fig3)->visibleCurves().empty());
        QCOMPARE(settings.recentFiles().value(0), QFileInfo(m_campaign).absoluteFilePath());

        // At rest the plots stay at rest: no layout request after layout request (wrapping
        // axis titles once kept Figs. 5-8 and the order maps re-laying out, a core at idle).
        struct LayoutRequests : QObject
        {
            int count = 0;
            bool eventFilter(QObject *, QEvent *e) override
            {
                count += e->type() == QEvent::LayoutRequest;
                return false;
            }
        } requests;
        window.resize(1600, 1000);
        QTest::qWait(300);
        const QList<widgets::PlotView *> plots = window.findChildren<widgets::PlotView *>();
        QVERIFY(plots.size() > 8);
        for (widgets::PlotView *p : plots)
            p->installEventFilter(&requests);
        QTest::qWait(500);
        QVERIFY2(requests.count < 5 * plots.size(),
                 qPrintable(QStringLiteral("%1 layout requests in 0.5 s of %2 idle plots")
                                .arg(requests.count)
                                .arg(plots.size())));
    }

    void displayUnitsChosenInTheSettingsDockRedrawAndSurviveARestart()
    {
        const QString file = m_dir.filePath(QStringLiteral("units.ini"));
        const auto titleOf = [](app::MainWindow &w, const QString &name, QwtAxisId axis) {
            for (const app::PlotArea::FigureEntry &e : w.plotArea()->figures())
                if (e.name == name)
                    return e.figure->figurePlots().front()->axisTitle(axis).text();
            return QString();
        };
        {
            app::Settings settings(file);
            app::MainWindow window(settings);
            window.show();
            QSignalSpy runShown(&window, &app::MainWindow::runShown);
            QVERIFY(window.openFile(m_campaign));
            QVERIFY(runShown.wait(30000));
            const auto *wave = window.plotArea()->waveformView();
            const double peak_rad = wave->casingCurve()->boundingRect().bottom();
            QCOMPARE(titleOf(window, QStringLiteral("waveform"), QwtAxis::YLeft),
                     QStringLiteral("φ casing [rad]"));
            const auto choose = [&window](const QString &name, const QString &unit) {
                auto *box = window.findChild<QComboBox *>(name);
                QVERIFY(box);
                box->setCurrentIndex(box->findData(unit));
                QVERIFY(box->currentIndex() >= 0);
                emit box->activated(box->currentIndex());
            };
            choose(QStringLiteral("angleUnit"), QStringLiteral("deg"));
            choose(QStringLiteral("speedUnit"), QStringLiteral("Hz"));
            // The open views are redrawn at once: titles and the plotted values.
            QCOMPARE(titleOf(window, QStringLiteral("waveform"), QwtAxis::YLeft),
                     QStringLiteral("φ casing [deg]"));
            QCOMPARE(titleOf(window, QStringLiteral("order_tracks"), QwtAxis::XBottom),
                     QStringLiteral("Engine speed [Hz]"));
            QCOMPARE(titleOf(window, QStringLiteral("campbell"), QwtAxis::XBottom),
                     QStringLiteral("Engine speed [Hz]"));
            QVERIFY(std::abs(wave->casingCurve()->boundingRect().bottom() -
                             peak_rad * 180.0 / std::numbers::pi) <=
                    1e-9 * std::abs(peak_rad * 180.0 / std::numbers::pi));
            QCOMPARE(settings.displayUnits().angle, widgets::DisplayUnits::Angle::Degree);
            QCOMPARE(settings.displayUnits().speed, widgets::DisplayUnits::Speed::Hertz);
        }
        // A new start shows the chosen units before any data arrive.
        app::Settings settings(file);
        app::MainWindow window(settings);
        QCOMPARE(titleOf(window, QStringLiteral("waveform"), QwtAxis::YLeft),
                 QStringLiteral("φ casing [deg]"));
        QCOMPARE(titleOf(window, QStringLiteral("order_tracks"), QwtAxis::XBottom),
                 QStringLiteral("Engine speed [Hz]"));
        QCOMPARE(window.findChild<QComboBox *>(QStringLiteral("angleUnit"))->currentData(),
                 QVariant(QStringLiteral("deg")));
    }

    void unitsMenuAndSettingsDockFollowEachOther()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("units-menu.ini")));
        app::MainWindow window(settings);
        const auto titleOf = [&window](const QString &name, QwtAxisId axis) {
            for (const app::PlotArea::FigureEntry &e : window.plotArea()->figures())
                if (e.name == name)
                    return e.figure->figurePlots().front()->axisTitle(axis).text();
            return QString();
        };
        auto *menu = window.findChild<app::UnitsMenu *>(QStringLiteral("unitsMenu"));
        QVERIFY(menu);
        // View > Units, one section per quantity, exclusive checkable choices.
        bool inView = false;
        for (const QAction *top : window.menuBar()->actions())
            if (top->menu() && top->menu()->actions().contains(menu->menuAction()))
                inView = top->text() == QStringLiteral("&View");
        QVERIFY(inView);
        const auto action = [menu](const char *quantity, const char *unit) {
            return menu->unitAction(QLatin1String(quantity), QLatin1String(unit));
        };
        for (const auto &[quantity, unit] :
             {std::pair{"angleUnit", "rad"}, std::pair{"angleUnit", "mrad"},
              std::pair{"angleUnit", "deg"}, std::pair{"speedUnit", "r/min"},
              std::pair{"speedUnit", "Hz"}, std::pair{"frequencyUnit", "Hz"},
              std::pair{"frequencyUnit", "cpm"}}) {
            QVERIFY2(action(quantity, unit), unit);
            QVERIFY(action(quantity, unit)->isCheckable());
        }
        QVERIFY(action("angleUnit", "rad")->isChecked()); // SI at first
        QVERIFY(action("speedUnit", "r/min")->isChecked());
        QVERIFY(action("frequencyUnit", "Hz")->isChecked());
        auto *angleBox = window.findChild<QComboBox *>(QStringLiteral("angleUnit"));
        auto *speedBox = window.findChild<QComboBox *>(QStringLiteral("speedUnit"));
        auto *frequencyBox = window.findChild<QComboBox *>(QStringLiteral("frequencyUnit"));
        QVERIFY(angleBox && speedBox && frequencyBox);

        // The menu: the views redraw, the dock's chooser follows, the settings keep it.
        action("angleUnit", "mrad")->trigger();
        QVERIFY(action("angleUnit", "mrad")->isChecked());
        QVERIFY(!action("angleUnit", "rad")->isChecked());
        QCOMPARE(titleOf(QStringLiteral("waveform"), QwtAxis::YLeft),
                 QStringLiteral("φ casing [mrad]"));
        QCOMPARE(angleBox->currentData(), QVariant(QStringLiteral("mrad")));
        QCOMPARE(settings.displayUnits().angle, widgets::DisplayUnits::Angle::Milliradian);
        action("speedUnit", "Hz")->trigger();
        QCOMPARE(titleOf(QStringLiteral("order_tracks"), QwtAxis::XBottom),
                 QStringLiteral("Engine speed [Hz]"));
        QCOMPARE(speedBox->currentData(), QVariant(QStringLiteral("Hz")));
        QCOMPARE(titleOf(QStringLiteral("waveform"), QwtAxis::YLeft),
                 QStringLiteral("φ casing [mrad]")); // the angle stays

        // The dock: the menu's check follows.
        frequencyBox->setCurrentIndex(frequencyBox->findData(QStringLiteral("cpm")));
        emit frequencyBox->activated(frequencyBox->currentIndex());
        QVERIFY(action("frequencyUnit", "cpm")->isChecked());
        QVERIFY(!action("frequencyUnit", "Hz")->isChecked());
        angleBox->setCurrentIndex(angleBox->findData(QStringLiteral("deg")));
        emit angleBox->activated(angleBox->currentIndex());
        QVERIFY(action("angleUnit", "deg")->isChecked());
        QVERIFY(!action("angleUnit", "mrad")->isChecked());
        QVERIFY(action("speedUnit", "Hz")->isChecked());
        QCOMPARE(titleOf(QStringLiteral("waveform"), QwtAxis::YLeft),
                 QStringLiteral("φ casing [deg]"));
        QCOMPARE(settings.displayUnits(),
                 (widgets::DisplayUnits{widgets::DisplayUnits::Angle::Degree,
                                        widgets::DisplayUnits::Speed::Hertz,
                                        widgets::DisplayUnits::Frequency::CyclesPerMinute}));

        // A new window starts with the menu checked as the settings say.
        app::MainWindow again(settings);
        auto *againMenu = again.findChild<app::UnitsMenu *>(QStringLiteral("unitsMenu"));
        QVERIFY(againMenu);
        QVERIFY(
            againMenu->unitAction(QStringLiteral("angleUnit"), QStringLiteral("deg"))->isChecked());
        QVERIFY(againMenu->unitAction(QStringLiteral("frequencyUnit"), QStringLiteral("cpm"))
                    ->isChecked());
    }

    void analysedRunsAreDrawnFromTheirResultWithoutANewRead()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("d.ini")));
        app::MainWindow window(settings);
        window.resize(1200, 800);
        window.show();
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QSignalSpy runShown(&window, &app::MainWindow::runShown);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(runShown.count() > 0 || runShown.wait(60000)); // the first run, shown on opening
        QVERIFY(analysed.count() > 0 || analysed.wait(120000));
        QCOMPARE(analysed.takeFirst().at(0).toBool(), true);
        // Each run was read once, by the first view or the campaign analysis, into the cache.
        const std::shared_ptr<app::RunCache> cache = window.document()->runCache();
        QCOMPARE(cache->reads(), window.document()->runCount());

        for (int row : {1, 0, 1}) {
            runShown.clear();
            window.selectRun(row);
            QVERIFY(runShown.wait(30000));
            QCOMPARE(runShown.takeFirst().at(0).toInt(), row);
            QCOMPARE(cache->reads(), window.document()->runCount()); // nothing read again
            // The views map the campaign analysis' own result of the run (no new analysis).
            const core::CampaignRunResult *r = window.document()->runResult(row);
            QVERIFY(r && r->detail);
            const auto views = window.plotArea()->runViews();
            QCOMPARE(views->result.get(), r->detail.get());
            // What is drawn is that result: the casing curve spans its casing displacement.
            const std::vector<double> &casing = r->detail->waveform.casing_rad;
            QVERIFY(casing.size() > 1000);
            const auto [lo, hi] = std::minmax_element(casing.begin(), casing.end());
            const QRectF drawn = window.plotArea()->waveformView()->casingCurve()->boundingRect();
            QCOMPARE(drawn.top(), *lo);
            QCOMPARE(drawn.bottom(), *hi);
            // The spectrum bars are the result's tracks at its peak block.
            const widgets::OrderSpectrumData &spectrum = views->spectrum;
            QVERIFY(!spectrum.order.empty());
            const core::ChannelTracks &tracks = r->detail->tracks.channels.front();
            QCOMPARE(spectrum.casingAmplitude_rad.front(),
                     tracks.tracks.front().amplitude_rad[r->detail->peakBlock]);
        }
        window.cancelAnalysis();
    }

    void longAnalysisCanBeCancelled()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("b.ini")));
        app::MainWindow window(settings);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign)); // starts the analysis
        QVERIFY(window.isAnalysing());
        window.cancelAnalysis();
        QVERIFY(analysed.wait(60000));
        QCOMPARE(analysed.takeFirst().at(0).toBool(), false);
        QVERIFY(!window.isAnalysing());
        QVERIFY(!window.document()->result());
    }

    void firstStartOpensTheDemo()
    {
        // The demo lives in the (test-mode) app data folder; a reduced demo keeps the test fast.
        const QString demoDir =
            QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                .filePath(QStringLiteral("demo"));
        QDir(demoDir).removeRecursively();
        app::Settings settings(m_dir.filePath(QStringLiteral("c.ini")));
        QVERIFY(settings.lastCampaign().isEmpty());
        app::MainWindow window(settings);
        window.setDemoOptions(test::smallDemoOptions());
        QSignalSpy shown(&window, &app::MainWindow::campaignShown);
        window.startUp();
        QVERIFY(shown.wait(120000));
        QVERIFY(window.document()->path().startsWith(demoDir));
        QVERIFY(QFile::exists(QDir(demoDir).filePath(core::demoCampaignFileName())));
        QVERIFY(window.document()->campaign().synthetic);
        QVERIFY(window.windowTitle().contains(QStringLiteral("synthetic")));
        window.cancelAnalysis();
    }

    void firstStartIsMaximisedLaterStartsComeBackAsClosed()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("geometry.ini")));
        QSize closedSize;
        {
            app::MainWindow window(settings);
            window.showAsLastClosed();
            QVERIFY(window.isMaximized());
            window.showNormal();
            window.setGeometry(120, 80, 1100, 800);
            closedSize = window.size(); // at least the window's minimum size
            QVERIFY(closedSize.width() < 1600);
            QVERIFY(window.close());
        }
        QVERIFY(!settings.windowGeometry().isEmpty());
        {
            app::MainWindow window(settings);
            window.showAsLastClosed();
            QVERIFY(!window.isMaximized());
            QCOMPARE(window.size(), closedSize);
            window.showMaximized();
            QVERIFY(window.close());
        }
        app::MainWindow window(settings);
        window.showAsLastClosed();
        QVERIFY(window.isMaximized());
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
