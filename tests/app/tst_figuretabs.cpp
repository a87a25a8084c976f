// Campaign figures as data in the window: one tab per FigureData of the result (named by the
// spec id, view chosen by the quantity), a custom spec adds a tab, the ring chooser edits the
// figure's spec through an undoable command and the figure is rebuilt showing only those rings
// (checked in the drawn curves, not only in the data), and tooltips carry the core's note.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "FigureCommands.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "Settings.h"

#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/DynamicCharacteristicsView.h>
#include <torsion/widgets/FitResidualView.h>

#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QwtPlotCurve>
#include <QwtScaleMap>
#include <QwtSymbol>
#include <QwtText>

#include <set>

using namespace torsion;

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

/// Titles of the measured-value curves drawn in `plot` (one legend entry per ring).
std::set<QString> drawnCurveTitles(const QwtPlot &plot)
{
    std::set<QString> out;
    for (const QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (!item->title().text().isEmpty())
            out.insert(item->title().text().section(QLatin1Char(','), 0, 0));
    return out;
}

} // namespace

class TestFigureTabs : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

    static bool analyse(app::MainWindow &window)
    {
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        window.analyseCampaign();
        return analysed.wait(120000) && analysed.takeFirst().at(0).toBool();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setStyle(QStringLiteral("Fusion"));
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("small")), 3);
        QVERIFY(!m_campaign.isEmpty());
    }

    void tabsFollowTheResultsFigures()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("a.ini")));
        app::MainWindow window(settings);
        window.resize(1200, 800);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(analysed.wait(120000));
        const auto result = window.document()->result();
        QVERIFY(result);
        QCOMPARE(result->figures.size(), core::paperFigures().size());

        // One tab per figure after the per-run views, named and titled by its spec.
        const std::vector<app::PlotArea::FigureEntry> entries = window.plotArea()->figures();
        // ... and the fluid-law residuals last (the small campaign's fluid is fitted).
        // (six per-run views: waveform, spectrum, tracks, order map, Campbell, measured vs
        // computed)
        QCOMPARE(entries.size(), size_t(6) + result->figures.size() + 1);
        QCOMPARE(entries.back().name, QStringLiteral("fluid_law_residuals"));
        for (size_t i = 0; i < result->figures.size(); ++i) {
            const core::FigureSpec &spec = result->figures[i].spec;
            const app::PlotArea::FigureEntry &e = entries[6 + i];
            QCOMPARE(e.name, qs(spec.id));
            QCOMPARE(e.title, qs(spec.title));
            const bool curves = spec.quantity == core::FigureQuantity::CasingAmplitudeVsSpeed;
            QCOMPARE(window.plotArea()->amplitudeView(e.name) != nullptr, curves);
            QCOMPARE(window.plotArea()->pointsView(e.name) != nullptr, !curves);
        }

        // A custom figure (k vs viscosity of one ring) added to the document is one more tab.
        core::FigureSpec custom;
        custom.id = "custom_k_one_ring";
        custom.title = "k vs viscosity, one ring";
        custom.quantity = core::FigureQuantity::StiffnessVsViscosity;
        custom.rings = {"No.03-L"};
        QVERIFY(window.document()->push(
            std::make_unique<app::AddFigureCommand>(window.document(), custom)));
        widgets::DynamicCharacteristicsView *view =
            window.plotArea()->pointsView(QStringLiteral("custom_k_one_ring"));
        QVERIFY(view);
        QCOMPARE(window.plotArea()->figures().size(), entries.size() + 1);
        QVERIFY(!view->visiblePoints().empty());
        for (const widgets::DynamicPoint *p : view->visiblePoints())
            QCOMPARE(p->ring, QStringLiteral("No.03-L"));
        // Saved with the campaign.
        QVERIFY(window.saveCampaignAs(m_dir.filePath(QStringLiteral("small/saved.json"))));
        const core::Campaign saved =
            core::loadCampaign(m_dir.filePath(QStringLiteral("small/saved.json")));
        QVERIFY(std::any_of(saved.figures.begin(), saved.figures.end(),
                            [](const core::FigureSpec &s) { return s.id == "custom_k_one_ring"; }));
        window.document()->undoStack()->undo();
        QVERIFY(!window.plotArea()->pointsView(QStringLiteral("custom_k_one_ring")));
        window.cancelAnalysis();
    }

    // The result's fluid-law fit is drawn over the k, c figures (the core's lines, sample for
    // sample), and Analysis > Use fitted fluid laws re-analyses with them: Figs. 3-4's computed
    // amplitudes then come from the law; undo brings the constant pairs back.
    void fittedLawsOverTheFiguresAndInThePrediction()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("law.ini")));
        app::MainWindow window(settings);
        window.resize(1200, 800);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(analysed.wait(120000));
        const auto result = window.document()->result();
        QVERIFY(result && result->fluidFit);
        QVERIFY(window.useFluidLawsAction()->isEnabled());
        int drawn = 0;
        for (const core::FigureData &figure : result->figures) {
            widgets::DynamicCharacteristicsView *view =
                window.plotArea()->pointsView(qs(figure.spec.id));
            if (!view)
                continue;
            // One fluid: k over frequency has its law, the viscosity figures only the Newtonian
            // line of c (a law across viscosity needs two fluids).
            if (figure.spec.quantity != core::FigureQuantity::StiffnessVsViscosity)
                QVERIFY2(!figure.lawCurves.empty(), figure.spec.id.c_str());
            const std::vector<const widgets::LawLine *> lines = view->visibleLines();
            QCOMPARE(lines.size(), figure.lawCurves.size());
            for (std::size_t i = 0; i < lines.size(); ++i) {
                QVERIFY(lines[i]->x == figure.lawCurves[i].x);
                QVERIFY(lines[i]->y == figure.lawCurves[i].value);
            }
            drawn += int(lines.size());
        }
        QVERIFY(drawn >= 3);
        // The residual tab holds every fitted point.
        QVERIFY(window.plotArea()->residualView());
        std::size_t points = 0;
        for (const core::FluidLawFit &f : result->fluidFit->fluids)
            points += f.points.size();
        QCOMPARE(window.plotArea()->residualView()->data().points.size(), points);
        for (const core::CampaignRunResult &r : result->runs)
            QVERIFY(!r.computedFromFluidLaw);

        window.useFluidLawsAction()->trigger();
        QVERIFY(analysed.wait(120000));
        QCOMPARE(window.document()->campaign().fluidLaws.size(), std::size_t(1));
        for (const core::CampaignRunResult &r : window.document()->result()->runs)
            QVERIFY(r.computedFromFluidLaw);
        window.document()->undoStack()->undo();
        QVERIFY(analysed.wait(120000));
        QVERIFY(window.document()->campaign().fluidLaws.empty());
        for (const core::CampaignRunResult &r : window.document()->result()->runs)
            QVERIFY(!r.computedFromFluidLaw);
        window.cancelAnalysis();
    }

    void ringChooserLimitsTheDrawnCurves()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("b.ini")));
        app::MainWindow window(settings);
        window.resize(1200, 800);
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(m_campaign));
        QVERIFY(analysed.wait(120000));
        // The first amplitude figure and the rings it shows now.
        const core::FigureData *figure = nullptr;
        for (const core::FigureData &f : window.document()->result()->figures)
            if (f.spec.quantity == core::FigureQuantity::CasingAmplitudeVsSpeed && !figure)
                figure = &f;
        QVERIFY(figure);
        const QString id = qs(figure->spec.id);
        widgets::AmplitudeCurveView *view = window.plotArea()->amplitudeView(id);
        QVERIFY(view);
        std::set<QString> before;
        for (const widgets::AmplitudeCurve *c : view->visibleCurves())
            before.insert(c->ring);
        QVERIFY2(before.size() >= 2, qPrintable(QString::number(before.size())));
        QCOMPARE(drawnCurveTitles(*view), before);

        // Uncheck every ring but one in the figure's chooser.
        QToolButton *chooser = window.plotArea()->ringChooser(id);
        QVERIFY(chooser && chooser->menu());
        const QString kept = *before.begin();
        for (QAction *a : chooser->menu()->actions())
            if (a->text() != kept && a->isChecked())
                a->trigger();
        // The document's spec says so (an undoable edit) and the figure was rebuilt.
        const std::vector<std::string> one{kept.toStdString()};
        QTRY_VERIFY(window.document()->figureSpec(id.toStdString())->rings == one);
        QApplication::processEvents();
        view = window.plotArea()->amplitudeView(id);
        std::set<QString> after;
        for (const widgets::AmplitudeCurve *c : view->visibleCurves())
            after.insert(c->ring);
        QCOMPARE(after, std::set<QString>{kept});
        QCOMPARE(drawnCurveTitles(*view), after);
        QVERIFY(!window.document()->undoStack()->isClean());

        // Undo shows every ring again.
        while (window.document()->undoStack()->canUndo())
            window.document()->undoStack()->undo();
        QVERIFY(window.document()->figureSpec(id.toStdString())->rings.empty());
        view = window.plotArea()->amplitudeView(id);
        QCOMPARE(drawnCurveTitles(*view), before);
        window.cancelAnalysis();
    }

    void tooltipShowsTheCoresConditioningNote()
    {
        // Every block counts as near the natural frequency: the k vs frequency figure then holds
        // the low-speed blocks too, where the ring is nearly locked to the casing.
        core::Campaign wide = core::loadCampaign(m_campaign);
        wide.analysis.nearNaturalBand_Hz = 1000.0;
        const QString path = m_dir.filePath(QStringLiteral("small/wide.json"));
        core::saveCampaign(wide, path);
        app::Settings settings(m_dir.filePath(QStringLiteral("c.ini")));
        app::MainWindow window(settings);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy analysed(&window, &app::MainWindow::analysisFinished);
        QVERIFY(window.openFile(path));
        QVERIFY(analysed.wait(120000));
        const core::FigureData *figure = nullptr;
        for (const core::FigureData &f : window.document()->result()->figures)
            if (f.spec.quantity == core::FigureQuantity::StiffnessVsFrequency)
                figure = &f;
        QVERIFY(figure);
        widgets::DynamicCharacteristicsView *view =
            window.plotArea()->pointsView(qs(figure->spec.id));
        QVERIFY(view);
        window.plotArea()->setCurrentWidget(view->parentWidget());
        QApplication::processEvents();
        view->replot();

        // The ill-conditioned point farthest from every other point on screen, so that the
        // tooltip is surely its own.
        const QwtScaleMap xMap = view->canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = view->canvasMap(QwtAxis::YLeft);
        const auto pixel = [&](const widgets::DynamicPoint &p) {
            const QPointF at = view->position(p);
            return QPointF(xMap.transform(at.x()), yMap.transform(at.y()));
        };
        const std::vector<const widgets::DynamicPoint *> points = view->visiblePoints();
        const widgets::DynamicPoint *chosen = nullptr;
        double isolation = 0.0;
        for (const widgets::DynamicPoint *p : points) {
            if (!p->illConditioned)
                continue;
            double nearest = 1e9;
            for (const widgets::DynamicPoint *q : points)
                if (q != p)
                    nearest = std::min(nearest, QLineF(pixel(*p), pixel(*q)).length());
            if (nearest > isolation) {
                isolation = nearest;
                chosen = p;
            }
        }
        if (!chosen)
            QSKIP("the small campaign has no ill-conditioned block in the figure");
        QVERIFY2(isolation > 2.0, qPrintable(QString::number(isolation)));
        // The note is the core's (a FigurePoint of the figure), not a text of the GUI.
        const auto source = std::find_if(
            figure->points.begin(), figure->points.end(), [&](const core::FigurePoint &f) {
                return f.illConditioned && f.x == chosen->frequency_Hz &&
                       f.value == chosen->k_Nm_per_rad;
            });
        QVERIFY(source != figure->points.end());
        QVERIFY(!source->conditioningNote.empty());
        const QString tip = view->toolTipAt(pixel(*chosen).toPoint());
        QVERIFY2(tip.contains(qs(source->conditioningNote).toHtmlEscaped()), qPrintable(tip));
        window.cancelAnalysis();
    }
};

QTEST_MAIN(TestFigureTabs)
#include "tst_figuretabs.moc"
