#include "MainWindow.h"

#include "BackgroundTask.h"
#include "BrowserDock.h"
#include "CampaignDocument.h"
#include "ComparisonTab.h"
#include "DocumentSession.h"
#include "FigureCommands.h"
#include "LogDock.h"
#include "ModelDock.h"
#include "PlotArea.h"
#include "PropertiesDock.h"
#include "RunCache.h"
#include "RunFileTypes.h"
#include "RunViewsLoader.h"
#include "Settings.h"
#include "SettingsDock.h"
#include "UnitsMenu.h"

#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/Error.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/ModelView.h>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScreen>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>

#include <algorithm>

namespace torsion::app {

namespace {

QString demoDirectory()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("demo"));
}

} // namespace

MainWindow::MainWindow(Settings &settings, QWidget *parent)
    : QMainWindow(parent), m_settings(settings)
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    m_document = new CampaignDocument(this);
    m_plots = new PlotArea(this);
    setCentralWidget(m_plots);

    m_browser = new BrowserDock(m_document, this);
    m_properties = new PropertiesDock(m_document, this);
    m_settingsDock = new SettingsDock(this);
    m_modelDock = new ModelDock(m_document, this);
    m_log = new LogDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_browser);
    addDockWidget(Qt::LeftDockWidgetArea, m_properties);
    addDockWidget(Qt::RightDockWidgetArea, m_settingsDock);
    addDockWidget(Qt::RightDockWidgetArea, m_modelDock);
    addDockWidget(Qt::BottomDockWidgetArea, m_log);
    tabifyDockWidget(m_settingsDock, m_modelDock);
    m_settingsDock->raise();

    m_demoTask = new BackgroundTask(this);
    m_campaignTask = new BackgroundTask(this);
    m_runTask = new BackgroundTask(this);
    m_overlayTask = new BackgroundTask(this);

    createStatusBar();
    m_session = std::make_unique<DocumentSession>(m_document, m_settings, m_log, statusBar(), this);
    connect(m_cancel, &QToolButton::clicked, this, &MainWindow::cancelAnalysis);
    connect(m_plots, &PlotArea::pointerTextChanged, m_pointer, &QLabel::setText);
    connect(m_modelDock->modelView(), &widgets::ModelView::pointerTextChanged, m_pointer,
            &QLabel::setText);

    createMenus();
    m_settingsDock->setLogColourScale(m_settings.logColourScale());
    m_plots->setLogColourScale(m_settings.logColourScale());
    connect(m_settingsDock, &SettingsDock::logColourScaleChanged, this, [this](bool log) {
        m_settings.setLogColourScale(log);
        m_plots->setLogColourScale(log);
    });
    // Display units are chosen in the settings dock or in View > Units; both follow.
    const auto showUnits = [this](const widgets::DisplayUnits &units) {
        m_settingsDock->setDisplayUnits(units);
        m_unitsMenu->setDisplayUnits(units);
        m_plots->setDisplayUnits(units);
        m_modelDock->setDisplayUnits(units);
    };
    showUnits(m_settings.displayUnits());
    const auto chooseUnits = [this, showUnits](const widgets::DisplayUnits &units) {
        m_settings.setDisplayUnits(units);
        showUnits(units);
    };
    connect(m_settingsDock, &SettingsDock::displayUnitsChanged, this, chooseUnits);
    connect(m_unitsMenu, &UnitsMenu::displayUnitsChosen, this, chooseUnits);
    connect(m_settingsDock, &SettingsDock::analyseRequested, this, &MainWindow::analyseCampaign);

    connectDocument();
    connectComparison();
    connectTasks();

    resize(1500, 950);
    restoreGeometry(m_settings.windowGeometry());
    restoreState(m_settings.windowState());
    m_plots->setCurrentIndex(std::clamp(m_settings.plotTab(), 0, m_plots->count() - 1));
    updateTitle();
}

void MainWindow::connectComparison()
{
    ComparisonTab *tab = m_plots->comparisonTab();
    tab->setDocument(m_document, [this] { return m_shownRun; });
    for (auto signal : {&CampaignDocument::modelChanged, &CampaignDocument::campaignOpened,
                        &CampaignDocument::resultChanged})
        connect(m_document, signal, tab, &ComparisonTab::documentChanged);
}

void MainWindow::createStatusBar()
{
    m_pointer = new QLabel;
    m_progress = new QProgressBar;
    m_progress->setRange(0, 1000);
    m_progress->setMinimumWidth(260);
    m_progress->setMaximumWidth(360);
    m_progress->setTextVisible(true);
    m_cancel = new QToolButton;
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop the running analysis"));
    statusBar()->addWidget(m_pointer, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
    setBusy(false);
}

/// The document's signals: selection, results, figure edits, model, title.
void MainWindow::connectDocument()
{
    connect(m_browser, &BrowserDock::runSelected, this, &MainWindow::showRun);
    connect(m_browser, &BrowserDock::runsSelected, this, &MainWindow::showRunOverlay);
    connect(m_document, &CampaignDocument::resultChanged, this, [this] {
        const auto result = m_document->result();
        m_plots->setCampaignResult(result);
        if (const QList<int> rows = m_browser->selectedRuns(); rows.size() >= 2)
            showRunOverlay(rows); // from the new analysis
        m_useFluidLaws->setEnabled(result && result->fluidFit && result->fluidFit->anyFitted());
    });
    // New fluid laws change the predictions of Figs. 3-4: analyse again (runs are cached).
    connect(m_document, &CampaignDocument::fluidLawsChanged, this, [this] {
        if (m_document->isOpen() && m_document->isCampaignFile())
            analyseCampaign();
    });
    connect(m_plots, &PlotArea::figureRingsChosen, this,
            [this](const QString &id, const std::vector<std::string> &rings) {
                const core::FigureSpec *spec = m_document->figureSpec(id.toStdString());
                if (!spec || spec->rings == rings)
                    return;
                if (!m_document->push(std::make_unique<SetFigureRingsCommand>(
                        m_document, id.toStdString(), rings)))
                    m_plots->setCampaignResult(m_document->result()); // read-only: undo the ticks
            });
    connect(m_document, &CampaignDocument::modelChanged, this, &MainWindow::updateOverlay);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this,
            [this](bool clean) { setWindowModified(!clean); });
    connect(m_document, &CampaignDocument::campaignOpened, this, &MainWindow::updateTitle);
    connect(m_document, &CampaignDocument::readOnlyChanged, this, &MainWindow::updateTitle);
    connect(m_session.get(), &DocumentSession::saved, this, [this] {
        updateRecentMenu();
        updateTitle();
    });
}

/// The background tasks report on the GUI thread.
void MainWindow::connectTasks()
{
    connect(m_demoTask, &BackgroundTask::progressChanged, this,
            [this](double f, const QString &text) {
                m_progress->setValue(int(1000 * f));
                m_progress->setFormat(text);
            });
    connect(m_demoTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        setBusy(false);
        const QString path = std::any_cast<QString>(result);
        m_log->append(LogDock::Level::Info, tr("Demo campaign ready: %1").arg(path));
        openFile(path);
    });
    connect(m_demoTask, &BackgroundTask::failed, this, [this](const QString &message) {
        setBusy(false);
        m_log->append(LogDock::Level::Error,
                      tr("Cannot create the demo campaign: %1").arg(message));
    });
    connect(m_demoTask, &BackgroundTask::cancelled, this, [this] {
        setBusy(false);
        m_log->append(LogDock::Level::Warning, tr("Demo generation cancelled"));
    });

    connect(m_campaignTask, &BackgroundTask::progressChanged, this,
            [this](double f, const QString &item) {
                m_progress->setValue(int(1000 * f));
                m_progress->setFormat(tr("Analysing %p %"));
                if (!item.isEmpty())
                    m_browser->setRunStatus(item, tr("analysed"));
            });
    connect(m_campaignTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        setBusy(false);
        m_settingsDock->setAnalysisRunning(false);
        auto r = std::any_cast<std::shared_ptr<const core::CampaignResult>>(result);
        int failed = 0;
        for (const core::CampaignRunResult &run : r->runs)
            if (!run.ok) {
                ++failed;
                m_log->append(LogDock::Level::Error,
                              tr("%1: %2").arg(QString::fromStdString(run.run.path),
                                               QString::fromStdString(run.error)));
            }
        m_log->append(LogDock::Level::Info, tr("Campaign analysed: %1 runs in %2 s, %3 failed")
                                                .arg(r->runs.size())
                                                .arg(r->elapsed_s, 0, 'f', 1)
                                                .arg(failed));
        m_document->setResult(r); // the plot area follows resultChanged
        emit analysisFinished(true);
    });
    connect(m_campaignTask, &BackgroundTask::failed, this, [this](const QString &message) {
        setBusy(false);
        m_settingsDock->setAnalysisRunning(false);
        m_log->append(LogDock::Level::Error, tr("Campaign analysis failed: %1").arg(message));
        emit analysisFinished(false);
    });
    connect(m_campaignTask, &BackgroundTask::cancelled, this, [this] {
        setBusy(false);
        m_settingsDock->setAnalysisRunning(false);
        m_log->append(LogDock::Level::Warning, tr("Campaign analysis cancelled"));
        emit analysisFinished(false);
    });

    connect(m_runTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        auto views = std::any_cast<std::shared_ptr<const RunViews>>(result);
        for (const QString &w : views->warnings)
            m_log->append(LogDock::Level::Warning, w);
        m_properties->setRunWarnings(m_pendingRun, views->warnings);
        m_shownRun = m_pendingRun;
        m_plots->setRunViews(views);
        emit runShown(m_pendingRun);
    });
    connect(m_overlayTask, &BackgroundTask::finished, this, [this](const std::any &result) {
        const auto views = std::any_cast<std::vector<std::shared_ptr<const RunViews>>>(result);
        const qint64 mapped_ms = m_overlayClock.elapsed();
        m_plots->setOverlayRuns(views);
        const qint64 total_ms = m_overlayClock.elapsed();
        m_log->append(LogDock::Level::Info,
                      tr("%1 runs overlaid in %2 ms (drawing on the GUI thread: %3 ms)")
                          .arg(views.size())
                          .arg(total_ms)
                          .arg(total_ms - mapped_ms));
        emit overlayShown(static_cast<int>(views.size()));
    });
    connect(m_overlayTask, &BackgroundTask::failed, this, [this](const QString &message) {
        m_log->append(LogDock::Level::Error, tr("Overlay: %1").arg(message));
        statusBar()->showMessage(message, 8000);
    });
    connect(m_runTask, &BackgroundTask::failed, this, [this](const QString &message) {
        m_log->append(LogDock::Level::Error, message);
        statusBar()->showMessage(message, 8000);
    });
}

// Destroying the window without closing it (a crash, a test) keeps the autosave: only an
// explicit decision of the user (save, discard) removes it.
MainWindow::~MainWindow()
{
    // The undo stack (a grandchild) emits cleanChanged while it is cleared in its destructor,
    // after this window's members are gone; the session goes first (its autosave stays).
    disconnect(m_document->undoStack(), nullptr, this, nullptr);
    m_session.reset();
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open campaign or run..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open campaign or run"), QFileInfo(m_document->path()).absolutePath(),
            runFileDialogFilter(true));
        if (!path.isEmpty())
            openFile(path);
    });
    QAction *import = file->addAction(tr("&Import measurement..."), this, [this] {
        const QString dir = m_settings.lastImportDirectory().isEmpty()
                                ? QFileInfo(m_document->path()).absolutePath()
                                : m_settings.lastImportDirectory();
        const QString path = QFileDialog::getOpenFileName(this, tr("Import measurement"), dir,
                                                          runFileDialogFilter(false));
        if (!path.isEmpty())
            importFile(path);
    });
    import->setObjectName(QStringLiteral("importAction"));
    import->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    file->addAction(tr("Open &demo campaign"), this, &MainWindow::openDemo);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    updateRecentMenu();
    file->addAction(tr("&Save campaign"), QKeySequence::Save, this, &MainWindow::saveCampaign);
    file->addAction(tr("Save campaign &as..."), QKeySequence::SaveAs, this,
                    [this] { m_session->saveAsDialog(); });
    file->addSeparator();
    file->addAction(tr("&Export figure..."), QKeySequence(tr("Ctrl+E")), this,
                    &MainWindow::exportCurrentFigure);
    file->addAction(tr("Export figure &data (CSV)..."), this, &MainWindow::exportCurrentData);
    file->addAction(tr("Export &all figures..."), this, &MainWindow::exportAllFigures);
    file->addAction(tr("Export &report (PDF)..."), this, [this] { exportReport(); });
    file->addAction(tr("&Copy figure"), QKeySequence::Copy, this, &MainWindow::copyCurrentFigure);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu *analysis = menuBar()->addMenu(tr("&Analysis"));
    analysis->addAction(tr("&Analyse campaign"), QKeySequence(tr("F5")), this,
                        &MainWindow::analyseCampaign);
    analysis->addAction(tr("&Cancel"), QKeySequence(tr("Esc")), this, &MainWindow::cancelAnalysis);
    analysis->addSeparator();
    m_useFluidLaws = analysis->addAction(tr("&Use fitted fluid laws in the model"), this, [this] {
        const auto result = m_document->result();
        if (!result || !result->fluidFit)
            return;
        m_document->push(std::make_unique<UseFluidLawsCommand>(
            m_document, core::campaignFluidLaws(*result->fluidFit)));
    });
    m_useFluidLaws->setToolTip(tr("Figs. 3-4 then compute the casing amplitude from the fitted "
                                  "k(f), c(f) of each run's fluid instead of one constant pair"));
    m_useFluidLaws->setEnabled(false);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *d :
         {static_cast<QDockWidget *>(m_browser), static_cast<QDockWidget *>(m_properties),
          static_cast<QDockWidget *>(m_settingsDock), static_cast<QDockWidget *>(m_modelDock),
          static_cast<QDockWidget *>(m_log)})
        view->addAction(d->toggleViewAction());
    view->addSeparator();
    m_unitsMenu = new UnitsMenu(view);
    view->addMenu(m_unitsMenu);

    createSettingsMenu();

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About TorsionBench"), this, [this] {
        QMessageBox::about(
            this, tr("About TorsionBench"),
            tr("<b>TorsionBench %1</b><p>Torsional-vibration workbench for viscous crankshaft "
               "dampers measured by the two-point method.</p><p>The demo campaign is synthetic "
               "data generated from the paper's test matrix (Kodama &amp; Honda 2018).</p>")
                .arg(QApplication::applicationVersion()));
    });
}

/// Language, figure size and resolution, autosave interval, large-file threshold.
void MainWindow::createSettingsMenu()
{
    QMenu *settings = menuBar()->addMenu(tr("&Settings"));
    QMenu *language = settings->addMenu(tr("&Language"));
    auto *group = new QActionGroup(this);
    for (const auto &[code, name] : {std::pair{QString(), tr("System default")},
                                     std::pair{QStringLiteral("en"), QStringLiteral("English")},
                                     std::pair{QStringLiteral("ja"), QStringLiteral("日本語")}}) {
        QAction *a = language->addAction(name);
        a->setCheckable(true);
        a->setChecked(m_settings.language() == code);
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, c = code] {
            m_settings.setLanguage(c);
            (void)m_session->ask(UserQuestion::Topic::Information, tr("Language"),
                                 tr("The language changes when TorsionBench is restarted."),
                                 QMessageBox::Ok, QMessageBox::Ok);
        });
    }
    QMenu *exportSize = settings->addMenu(tr("Figure &size"));
    auto *sizes = new QActionGroup(this);
    for (const auto &[preset, name] :
         {std::pair{widgets::ExportOptions::SizePreset::SingleColumn, tr("Single column (90 mm)")},
          std::pair{widgets::ExportOptions::SizePreset::DoubleColumn,
                    tr("Double column (190 mm)")}}) {
        QAction *a = exportSize->addAction(name);
        a->setCheckable(true);
        const widgets::ExportOptions p =
            widgets::ExportOptions::preset(preset, QStringLiteral("png"));
        a->setChecked(std::abs(m_settings.lastExportOptions().size_mm.width() - p.size_mm.width()) <
                      0.5);
        sizes->addAction(a);
        connect(a, &QAction::triggered, this, [this, preset] {
            widgets::ExportOptions o = m_settings.lastExportOptions();
            const widgets::ExportOptions sized =
                widgets::ExportOptions::preset(preset, o.format, o.dpi);
            o.size_mm = sized.size_mm;
            o.fontSize_pt = sized.fontSize_pt;
            m_settings.setLastExportOptions(o);
        });
    }
    settings->addAction(tr("Figure &resolution..."), this, [this] {
        widgets::ExportOptions o = m_settings.lastExportOptions();
        bool ok = false;
        const int dpi = QInputDialog::getInt(this, tr("Figure resolution"),
                                             tr("PNG resolution [dpi]:"), o.dpi, 72, 1200, 1, &ok);
        if (ok) {
            o.dpi = dpi;
            m_settings.setLastExportOptions(o);
        }
    });

    settings->addSeparator();
    settings->addAction(tr("&Autosave interval..."), this, [this] {
        bool ok = false;
        const int seconds = QInputDialog::getInt(
            this, tr("Autosave"), tr("Autosave edited campaigns every [s] (0 = off):"),
            m_settings.autosaveInterval_s(), 0, 24 * 3600, 10, &ok);
        if (ok) {
            m_settings.setAutosaveInterval_s(seconds);
            m_session->updateAutosaveTimer();
        }
    });
    settings->addAction(tr("Ask before loading &large files..."), this, [this] {
        bool ok = false;
        const int mib = QInputDialog::getInt(
            this, tr("Large files"), tr("Ask before loading files larger than [MiB] (0 = never):"),
            int(std::min<qint64>(m_settings.largeFileThreshold_MiB(), 1 << 30)), 0, 1 << 30, 64,
            &ok);
        if (ok)
            m_settings.setLargeFileThreshold_MiB(mib);
    });
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    int shown = 0;
    for (const QString &f : m_settings.recentFiles()) {
        if (!isOpenableFileName(f))
            continue; // a format no longer registered
        m_recentMenu->addAction(QDir::toNativeSeparators(f), this, [this, f] { openFile(f); });
        ++shown;
    }
    m_recentMenu->setEnabled(shown > 0);
}

void MainWindow::updateTitle()
{
    const QString name = m_document->isOpen() ? QString::fromStdString(m_document->campaign().name)
                                              : tr("no campaign");
    QString synthetic;
    if (m_document->campaign().synthetic)
        synthetic = tr(" (synthetic demo data)");
    const QString readOnly = m_document->isReadOnly() ? tr(" (read-only)") : QString();
    setWindowTitle(tr("%1%2%3[*] - TorsionBench").arg(name, synthetic, readOnly));
}

void MainWindow::startUp()
{
    const QString last = m_settings.lastCampaign();
    if (!last.isEmpty() && QFileInfo::exists(last) && openFile(last))
        return;
    openDemo();
}

void MainWindow::openDemo()
{
    // ensureDemoCampaign may rewrite the demo: never under an instance that edits it (this
    // window or another one); open the file as it is and let the lock rules apply.
    const QString demo = DocumentSession::demoCampaignPath();
    if (QFileInfo::exists(demo) && m_session->isEditedSomewhere(demo)) {
        openFile(demo);
        return;
    }
    const QString dir = demoDirectory();
    setBusy(true, tr("Preparing the demo campaign..."));
    m_log->append(LogDock::Level::Info, tr("Opening the demo campaign in %1").arg(dir));
    const core::DemoOptions options = m_demoOptions;
    m_demoTask->start(
        [dir, options](std::stop_token stop, const BackgroundTask::Progress &progress) {
            const QString path = core::ensureDemoCampaign(
                dir, options,
                [&progress](int done, int total, const std::string &) {
                    progress(total > 0 ? double(done) / total : 0.0,
                             QCoreApplication::translate("torsion::app::MainWindow",
                                                         "Generating demo %1/%2")
                                 .arg(done)
                                 .arg(total));
                },
                stop);
            if (path.isEmpty())
                return std::any();
            return std::any(path);
        });
}

bool MainWindow::openFile(const QString &path)
{
    return openOrImport(path, false);
}

bool MainWindow::importFile(const QString &path)
{
    return openOrImport(path, true);
}

bool MainWindow::openOrImport(const QString &path, bool forceImport)
{
    const DocumentSession::OpenOutcome outcome = m_session->openOrImport(path, forceImport);
    if (outcome == DocumentSession::OpenOutcome::Failed)
        return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (outcome == DocumentSession::OpenOutcome::RunAdded) {
        m_settings.addRecentFile(absolute);
        updateRecentMenu();
        selectRun(m_document->runCount() - 1);
        return true;
    }
    const bool isCampaign = m_document->isCampaignFile();
    m_settings.addRecentFile(absolute);
    if (isCampaign)
        m_settings.setLastCampaign(absolute);
    updateRecentMenu();
    m_settingsDock->setSettings(m_document->campaign().analysis);
    m_log->append(LogDock::Level::Info,
                  tr("Opened %1 (%2 runs)").arg(path).arg(m_document->runCount()));
    emit campaignShown();
    if (m_document->runCount() > 0)
        selectRun(0);
    if (isCampaign)
        analyseCampaign();
    return true;
}

bool MainWindow::saveCampaign()
{
    return m_session->save();
}

bool MainWindow::saveCampaignAs(const QString &path)
{
    return m_session->saveAs(path);
}

bool MainWindow::autosaveNow()
{
    return m_session->autosaveNow();
}

void MainWindow::setAskUser(AskUser ask)
{
    m_session->setAskUser(std::move(ask));
}

void MainWindow::setImportPrompt(ImportPrompt prompt)
{
    m_session->setImportPrompt(std::move(prompt));
}

bool MainWindow::isReadOnly() const
{
    return m_document->isReadOnly();
}

const core::DocumentAutosave *MainWindow::autosave() const
{
    return m_session->autosave();
}

const QTimer &MainWindow::autosaveTimer() const
{
    return m_session->autosaveTimer();
}

void MainWindow::updateOverlay()
{
    try {
        const std::vector<double> orders{3.0, 4.5, 6.0, 7.5, 9.0, 12.0};
        m_overlay = campbellOverlay(m_document->model(), orders, 1000.0, 3000.0);
    } catch (const std::exception &e) {
        m_overlay = {};
        m_log->append(LogDock::Level::Warning,
                      tr("No model lines in the Campbell diagram: %1").arg(e.what()));
    }
}

void MainWindow::selectRun(int row)
{
    m_browser->selectRun(row);
}

void MainWindow::showRun(int row)
{
    m_properties->setRun(row);
    if (row < 0 || row >= m_document->runCount())
        return;
    m_pendingRun = row;
    RunViewsRequest request;
    try {
        request = runViewsRequest(*m_document, row);
    } catch (const std::exception &e) {
        const QString message = QString::fromUtf8(e.what());
        m_log->append(LogDock::Level::Error, message);
        statusBar()->showMessage(message, 8000);
        return;
    }
    // The campaign analysis' result of the run (or the one the views made before): drawn as it
    // is, no new analysis. Else the run is read through the cache and analysed once.
    const CampbellOverlay overlay = m_overlay;
    const std::shared_ptr<RunCache> cache = m_document->runCache();
    m_runTask->start(
        [request, overlay, cache](std::stop_token stop, const BackgroundTask::Progress &) {
            return std::any(
                std::make_shared<const RunViews>(loadRunViews(request, *cache, overlay, stop)));
        });
}

void MainWindow::showRunOverlay(const QList<int> &rows)
{
    m_overlayClock.start();
    if (rows.size() < 2) {
        m_overlayTask->cancel();
        m_plots->setOverlayRuns({});
        return;
    }
    std::vector<RunViewsRequest> requests;
    for (int row : rows) {
        try {
            requests.push_back(runViewsRequest(*m_document, row));
        } catch (const std::exception &e) {
            m_log->append(LogDock::Level::Error, QString::fromUtf8(e.what()));
        }
    }
    // Analysed runs are only mapped (the campaign kept their results); others are read and
    // analysed once, off the GUI thread, like a run shown alone.
    const CampbellOverlay overlay = m_overlay;
    const std::shared_ptr<RunCache> cache = m_document->runCache();
    m_overlayTask->start(
        [requests, overlay, cache](std::stop_token stop, const BackgroundTask::Progress &) {
            std::vector<std::shared_ptr<const RunViews>> views;
            for (const RunViewsRequest &r : requests)
                views.push_back(
                    std::make_shared<const RunViews>(loadRunViews(r, *cache, overlay, stop)));
            return std::any(std::move(views));
        });
}

void MainWindow::analyseCampaign()
{
    if (!m_document->isOpen() || !m_document->isCampaignFile()) {
        statusBar()->showMessage(tr("Open a campaign to analyse it"), 5000);
        return;
    }
    m_document->setAnalysisSettings(m_settingsDock->settings());
    const core::Campaign campaign = m_document->campaign();
    const QString path = m_document->path();
    setBusy(true, tr("Analysing..."));
    m_settingsDock->setAnalysisRunning(true);
    const std::shared_ptr<RunCache> cache = m_document->runCache();
    m_campaignTask->start([campaign, path, cache](std::stop_token stop,
                                                  const BackgroundTask::Progress &progress) {
        core::CampaignAnalysisControl control;
        control.stop = stop;
        control.progress = [&progress](int done, int total, const std::string &item) {
            progress(total > 0 ? double(done) / total : 0.0, QString::fromStdString(item));
        };
        // Runs come from the document's cache (read once) and keep what the views draw.
        control.loadRun = RunCache::campaignLoader(cache, path, stop);
        control.viewOutputs = viewOutputs();
        control.fitFluidLaws = true;
        auto result =
            std::make_shared<core::CampaignResult>(core::analyseCampaign(campaign, path, control));
        if (result->cancelled)
            return std::any();
        return std::any(std::shared_ptr<const core::CampaignResult>(std::move(result)));
    });
}

void MainWindow::cancelAnalysis()
{
    m_campaignTask->cancel();
    m_demoTask->cancel();
}

bool MainWindow::isAnalysing() const
{
    return m_campaignTask->isRunning();
}

void MainWindow::setBusy(bool busy, const QString &text)
{
    m_progress->setVisible(busy);
    m_cancel->setVisible(busy);
    m_progress->setValue(0);
    m_progress->setFormat(text.isEmpty() ? QStringLiteral("%p %") : text);
}

void MainWindow::showAsLastClosed()
{
    // restoreGeometry() in the constructor brought back the size, position and maximised state.
    if (m_settings.windowGeometry().isEmpty()) {
        // The whole screen, also where no window manager maximises; the docks take about a
        // fifth (left) and a third (right) of it, the plots the rest.
        if (const QScreen *s = screen()) {
            const QRect available = s->availableGeometry();
            setGeometry(available);
            resizeDocks({m_browser, m_settingsDock}, {available.width() / 5, available.width() / 3},
                        Qt::Horizontal);
        }
        showMaximized();
    } else {
        show();
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_session->maybeSave()) {
        event->ignore();
        return;
    }
    m_campaignTask->cancel();
    m_demoTask->cancel();
    m_settings.setWindowGeometry(saveGeometry());
    m_settings.setWindowState(saveState());
    m_settings.setPlotTab(m_plots->currentIndex());
    // The user is done with the campaign: release its lock (its autosave was saved or
    // discarded by maybeSave()).
    m_session->release();
    event->accept();
}

namespace {

/// The first local file of a drop that the window opens (a campaign or a registered reader's
/// extension), empty when none.
QString droppedFile(const QMimeData *mime)
{
    for (const QUrl &url : mime->urls())
        if (url.isLocalFile() && isOpenableFileName(url.toLocalFile()))
            return url.toLocalFile();
    return {};
}

} // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls() && !droppedFile(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString file = droppedFile(event->mimeData());
    if (file.isEmpty())
        return;
    event->acceptProposedAction();
    openFile(file); // one document at a time; a foreign run opens the import dialog
}

} // namespace torsion::app
