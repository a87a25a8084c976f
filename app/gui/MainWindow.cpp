#include "MainWindow.h"

#include "BackgroundTask.h"
#include "BrowserDock.h"
#include "CampaignDocument.h"
#include "LogDock.h"
#include "ModelDock.h"
#include "PlotArea.h"
#include "PropertiesDock.h"
#include "Settings.h"
#include "SettingsDock.h"

#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/Error.h>
#include <torsion/core/project/DocumentAutosave.h>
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
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace torsion::app {

namespace {

/// Per-run view settings from the campaign's: every half order up to 12 for spectra and maps.
core::RunAnalysisSettings runViewSettings(const core::CampaignAnalysisSettings &c)
{
    core::RunAnalysisSettings s;
    for (int i = 1; i <= 24; ++i)
        s.orders.push_back(0.5 * i);
    s.blockRevolutions = c.blockRevolutions;
    s.overlap = c.overlap;
    s.computeOrderMap = true;
    return s;
}

QString demoDirectory()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("demo"));
}

QString demoCampaignPath()
{
    return QFileInfo(QDir(demoDirectory()).filePath(core::demoCampaignFileName()))
        .absoluteFilePath();
}

double toMiB(qint64 bytes)
{
    return double(bytes) / (1024.0 * 1024.0);
}

} // namespace

MainWindow::MainWindow(Settings &settings, QWidget *parent)
    : QMainWindow(parent), m_settings(settings), m_ask(messageBoxAskUser(this))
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
    connect(m_settingsDock, &SettingsDock::analyseRequested, this, &MainWindow::analyseCampaign);

    connect(m_browser, &BrowserDock::runSelected, this, &MainWindow::showRun);
    connect(m_document, &CampaignDocument::modelChanged, this, &MainWindow::updateOverlay);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::onCleanChanged);
    connect(m_document, &CampaignDocument::campaignOpened, this, &MainWindow::updateTitle);
    connect(m_document, &CampaignDocument::readOnlyChanged, this, &MainWindow::updateTitle);
    m_document->setLoadGuard([this](const QStringList &files) { return confirmLoad(files); });
    m_autosaveTimer.setSingleShot(false);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosaveNow);

    // --- background tasks report on the GUI thread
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
        m_document->setResult(r);
        m_plots->setCampaignResult(r);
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
        m_plots->setRunViews(views);
        emit runShown(m_pendingRun);
    });
    connect(m_runTask, &BackgroundTask::failed, this, [this](const QString &message) {
        m_log->append(LogDock::Level::Error, message);
        statusBar()->showMessage(message, 8000);
    });

    resize(1500, 950);
    restoreGeometry(m_settings.windowGeometry());
    restoreState(m_settings.windowState());
    m_plots->setCurrentIndex(std::clamp(m_settings.plotTab(), 0, m_plots->count() - 1));
    updateTitle();
}

// Destroying the window without closing it (a crash, a test) keeps the autosave: only an
// explicit decision of the user (save, discard) removes it.
MainWindow::~MainWindow()
{
    // The undo stack (a grandchild) emits cleanChanged while it is cleared in its destructor,
    // after this window's members are gone: it must not reach onCleanChanged then.
    disconnect(m_document->undoStack(), nullptr, this, nullptr);
    m_document->setLoadGuard({});
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open campaign or run..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open campaign or run"), QFileInfo(m_document->path()).absolutePath(),
            tr("Campaigns and runs (*.json *.csv *.mat);;Campaign files (*.json);;"
               "Run files (*.csv *.mat);;All files (*)"));
        if (!path.isEmpty())
            openFile(path);
    });
    file->addAction(tr("Open &demo campaign"), this, &MainWindow::openDemo);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    updateRecentMenu();
    file->addAction(tr("&Save campaign"), QKeySequence::Save, this, &MainWindow::saveCampaign);
    file->addAction(tr("Save campaign &as..."), QKeySequence::SaveAs, this,
                    &MainWindow::saveCampaignAsDialog);
    file->addSeparator();
    file->addAction(tr("&Export figure..."), QKeySequence(tr("Ctrl+E")), this,
                    &MainWindow::exportCurrentFigure);
    file->addAction(tr("Export figure &data (CSV)..."), this, &MainWindow::exportCurrentData);
    file->addAction(tr("Export &all figures..."), this, &MainWindow::exportAllFigures);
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

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *d :
         {static_cast<QDockWidget *>(m_browser), static_cast<QDockWidget *>(m_properties),
          static_cast<QDockWidget *>(m_settingsDock), static_cast<QDockWidget *>(m_modelDock),
          static_cast<QDockWidget *>(m_log)})
        view->addAction(d->toggleViewAction());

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
            QMessageBox::information(this, tr("Language"),
                                     tr("The language changes when TorsionBench is restarted."));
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
            updateAutosaveTimer();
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

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = m_settings.recentFiles();
    for (const QString &f : files)
        m_recentMenu->addAction(QDir::toNativeSeparators(f), this, [this, f] { openFile(f); });
    m_recentMenu->setEnabled(!files.isEmpty());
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
    const QString demo = demoCampaignPath();
    if (QFileInfo::exists(demo)) {
        // ensureDemoCampaign may rewrite the demo; never under an instance that edits it (this
        // window or another one): open the file as it is and let openFile apply the lock rules.
        bool editedHere = m_autosave && m_autosave->documentPath() == demo;
        if (!editedHere) {
            core::DocumentAutosave probe(demo, {}, std::chrono::milliseconds(0));
            editedHere = !probe.lock();
        }
        if (editedHere) {
            openFile(demo);
            return;
        }
    }
    const QString dir = demoDirectory();
    setBusy(true, tr("Preparing the demo campaign..."));
    m_log->append(LogDock::Level::Info, tr("Opening the demo campaign in %1").arg(dir));
    const core::DemoOptions options = m_demoOptions;
    m_demoTask->start(
        [dir, options](std::stop_token stop, const BackgroundTask::Progress &progress) {
            std::atomic<bool> cancel{false};
            const std::stop_callback onStop(stop, [&cancel] { cancel = true; });
            const QString path = core::ensureDemoCampaign(
                dir, options,
                [&progress](int done, int total, const std::string &) {
                    progress(total > 0 ? double(done) / total : 0.0,
                             QCoreApplication::translate("torsion::app::MainWindow",
                                                         "Generating demo %1/%2")
                                 .arg(done)
                                 .arg(total));
                },
                &cancel);
            if (path.isEmpty())
                return std::any();
            return std::any(path);
        });
}

bool MainWindow::openFile(const QString &path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool isCampaign = QFileInfo(path).suffix().toLower() == QLatin1String("json");
    // The file itself first; the campaign's model and run files are asked about through the
    // document's load guard once the campaign is parsed.
    if (!confirmLoad({absolute})) {
        m_log->append(LogDock::Level::Info, tr("Loading %1 cancelled").arg(absolute));
        return false;
    }
    if (!maybeSave()) {
        m_log->append(LogDock::Level::Info, tr("Opening %1 cancelled").arg(absolute));
        return false;
    }

    // The lock and the recovery offer come before the campaign replaces the current one; the
    // old document keeps its lock until the new one is open. Reopening the same file reuses it.
    std::unique_ptr<core::DocumentAutosave> autosave;
    const bool reused = m_autosave && m_autosave->documentPath() == absolute;
    if (isCampaign)
        autosave = reused ? std::move(m_autosave) : makeAutosave(absolute);
    const auto keepOld = [&] {
        if (reused)
            m_autosave = std::move(autosave);
    };
    bool locked = false;
    bool restored = false;
    try {
        if (isCampaign) {
            locked = autosave->lock();
            std::optional<core::AutosaveRecovery> recovery;
            if (locked)
                recovery = autosave->recovery();
            if (recovery) {
                const QString when =
                    QLocale().toString(recovery->autosaveTime.toLocalTime(), QLocale::LongFormat);
                const auto answer =
                    ask(UserQuestion::Topic::RestoreAutosave, tr("Recover unsaved changes"),
                        tr("%1 has unsaved changes autosaved on %2 (TorsionBench was not closed "
                           "normally). Restore them?")
                            .arg(QDir::toNativeSeparators(absolute), when),
                        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
                if (answer == QMessageBox::Yes) {
                    try {
                        m_document->openCampaign(absolute, autosave->readAutosave());
                        restored = true;
                    } catch (const core::InputError &e) {
                        // Keep the autosave: it may still be recovered by hand.
                        m_log->append(
                            LogDock::Level::Error,
                            tr("Cannot restore the autosave %1: %2. The saved file is "
                               "opened instead.")
                                .arg(autosave->autosavePath(), QString::fromUtf8(e.what())));
                    }
                } else {
                    autosave->discardAutosave();
                    m_log->append(LogDock::Level::Info,
                                  tr("Autosaved changes of %1 discarded").arg(absolute));
                }
            }
            if (!restored)
                m_document->openCampaign(absolute);
        } else {
            m_document->openRun(absolute);
        }
    } catch (const LoadCancelled &) {
        keepOld();
        m_log->append(LogDock::Level::Info, tr("Loading %1 cancelled").arg(absolute));
        return false;
    } catch (const std::exception &e) {
        keepOld();
        m_log->append(LogDock::Level::Error, QString::fromUtf8(e.what()));
        (void)ask(UserQuestion::Topic::Error, tr("Cannot open file"), QString::fromUtf8(e.what()),
                  QMessageBox::Ok, QMessageBox::Ok);
        return false;
    }
    // The previous document's lock is released here (its autosave was saved or discarded by
    // maybeSave()).
    if (!reused)
        m_autosaveWritten = false;
    m_autosave = std::move(autosave);
    m_document->setReadOnly(isCampaign && !locked);
    if (restored) {
        m_document->undoStack()->resetClean(); // restored edits are unsaved edits
        m_log->append(LogDock::Level::Warning,
                      tr("Unsaved changes of %1 restored from its autosave; save to keep them")
                          .arg(absolute));
    }
    updateAutosaveTimer();

    m_settings.addRecentFile(absolute);
    if (isCampaign)
        m_settings.setLastCampaign(absolute);
    updateRecentMenu();
    m_settingsDock->setSettings(m_document->campaign().analysis);
    m_plots->setCampaignResult(nullptr);
    m_log->append(LogDock::Level::Info,
                  tr("Opened %1 (%2 runs)").arg(path).arg(m_document->runCount()));
    if (m_document->isReadOnly()) {
        // No lock: another instance holds it, or the folder cannot hold a lock file at all (a
        // read-only share); either way nothing may be written beside the file.
        const bool folderWritable = QFileInfo(QFileInfo(absolute).absolutePath()).isWritable();
        const QString text =
            folderWritable
                ? tr("%1 is being edited by another running TorsionBench (%2). It is opened "
                     "read-only: edits are disabled and nothing is autosaved. Use \"Save campaign "
                     "as\" to keep a copy under another name.")
                      .arg(QDir::toNativeSeparators(absolute), m_autosave->lockOwner())
                : tr("The folder of %1 is not writable (%2). The campaign is opened read-only: "
                     "edits are disabled and nothing is autosaved. Use \"Save campaign as\" to "
                     "keep a copy elsewhere.")
                      .arg(QDir::toNativeSeparators(absolute), m_autosave->lockOwner());
        m_log->append(LogDock::Level::Warning, text);
        (void)ask(UserQuestion::Topic::LockedElsewhere, tr("Campaign opened read-only"), text,
                  QMessageBox::Ok, QMessageBox::Ok);
    }
    emit campaignShown();
    if (m_document->runCount() > 0)
        selectRun(0);
    if (isCampaign)
        analyseCampaign();
    return true;
}

QMessageBox::StandardButton MainWindow::ask(UserQuestion::Topic topic, const QString &title,
                                            const QString &text,
                                            QMessageBox::StandardButtons buttons,
                                            QMessageBox::StandardButton defaultButton)
{
    UserQuestion q;
    q.topic = topic;
    q.title = title;
    q.text = text;
    q.buttons = buttons;
    q.defaultButton = defaultButton;
    return m_ask ? m_ask(q) : defaultButton;
}

bool MainWindow::confirmLoad(const QStringList &files)
{
    const qint64 limit_MiB = m_settings.largeFileThreshold_MiB();
    if (limit_MiB <= 0)
        return true;
    QStringList large;
    qint64 total = 0;
    for (const QString &f : files) {
        const QFileInfo info(f);
        if (info.isFile() && info.size() > limit_MiB * 1024 * 1024) {
            large.push_back(tr("%1 (%2 MiB)")
                                .arg(QDir::toNativeSeparators(info.absoluteFilePath()))
                                .arg(toMiB(info.size()), 0, 'f', 1));
            total += info.size();
        }
    }
    if (large.isEmpty())
        return true;
    const auto answer =
        ask(UserQuestion::Topic::LargeFile, tr("Large file"),
            tr("Files larger than %1 MiB (%2 MiB in all):\n%3\n\nLoading them can take long "
               "and use much memory. Load anyway?")
                .arg(limit_MiB)
                .arg(toMiB(total), 0, 'f', 1)
                .arg(large.join(QLatin1Char('\n'))),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    return answer == QMessageBox::Yes;
}

std::unique_ptr<core::DocumentAutosave> MainWindow::makeAutosave(const QString &path) const
{
    // The window owns the timer (m_autosaveTimer) so that a failed periodic autosave is shown;
    // the core object is used with interval 0 (autosaveNow() only).
    return std::make_unique<core::DocumentAutosave>(
        path, [document = m_document] { return document->serialized(); },
        std::chrono::milliseconds(0));
}

void MainWindow::onCleanChanged(bool clean)
{
    setWindowModified(!clean);
    if (m_autosave && m_autosave->isLocked())
        m_autosave->setModified(!clean);
    updateAutosaveTimer();
}

void MainWindow::updateAutosaveTimer()
{
    const int interval_s = m_settings.autosaveInterval_s();
    const bool run = interval_s > 0 && m_autosave && m_autosave->isLocked() &&
                     !m_document->undoStack()->isClean();
    if (!run) {
        m_autosaveTimer.stop();
        return;
    }
    const auto interval = std::chrono::milliseconds(std::chrono::seconds(interval_s));
    if (!m_autosaveTimer.isActive() || m_autosaveTimer.intervalAsDuration() != interval)
        m_autosaveTimer.start(interval);
}

bool MainWindow::autosaveNow()
{
    if (!m_autosave || !m_autosave->isLocked())
        return false;
    if (!m_autosave->autosaveNow()) {
        const QString message = tr("Autosave failed: %1").arg(m_autosave->lastError());
        statusBar()->showMessage(message, 15000);
        m_log->append(LogDock::Level::Error, message);
        return false;
    }
    m_autosaveWritten = true;
    statusBar()->showMessage(tr("Unsaved changes autosaved to %1")
                                 .arg(QDir::toNativeSeparators(m_autosave->autosavePath())),
                             4000);
    return true;
}

bool MainWindow::isReadOnly() const
{
    return m_document->isReadOnly();
}

bool MainWindow::isDemoPath(const QString &path) const
{
    return QFileInfo(path).absoluteFilePath() == demoCampaignPath();
}

bool MainWindow::maybeSave()
{
    if (!isWindowModified()) {
        // Clean again after undo: the file holds what the window shows, an autosave is obsolete.
        // (Only this window's own: an autosave that could not be restored stays for the user.)
        if (m_autosaveWritten && m_autosave && m_autosave->isLocked() &&
            m_document->undoStack()->isClean())
            m_autosave->discardAutosave();
        return true;
    }
    const auto answer =
        ask(UserQuestion::Topic::UnsavedChanges, tr("Unsaved changes"),
            tr("The campaign \"%1\" has unsaved changes. Save them before closing it?")
                .arg(QString::fromStdString(m_document->campaign().name)),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    switch (answer) {
    case QMessageBox::Save:
        return saveCampaign();
    case QMessageBox::Discard:
        if (m_autosave && m_autosave->isLocked())
            m_autosave->discardAutosave();
        m_log->append(LogDock::Level::Info, tr("Unsaved changes of %1 discarded")
                                                .arg(QDir::toNativeSeparators(m_document->path())));
        return true;
    default:
        return false;
    }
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
    const QString path = m_document->runPath(row);
    const core::RunAnalysisSettings settings = runViewSettings(m_document->campaign().analysis);
    const CampbellOverlay overlay = m_overlay;
    m_runTask->start([path, settings, overlay](std::stop_token stop,
                                               const BackgroundTask::Progress &) {
        core::AnalysisControl control;
        control.stop = stop;
        return std::any(
            std::make_shared<const RunViews>(analyseRunForViews(path, settings, overlay, control)));
    });
}

void MainWindow::analyseCampaign()
{
    if (!m_document->isOpen() ||
        QFileInfo(m_document->path()).suffix().toLower() != QLatin1String("json")) {
        statusBar()->showMessage(tr("Open a campaign to analyse it"), 5000);
        return;
    }
    m_document->setAnalysisSettings(m_settingsDock->settings());
    const core::Campaign campaign = m_document->campaign();
    const QString path = m_document->path();
    setBusy(true, tr("Analysing..."));
    m_settingsDock->setAnalysisRunning(true);
    m_campaignTask->start([campaign, path](std::stop_token stop,
                                           const BackgroundTask::Progress &progress) {
        std::atomic<bool> cancel{false};
        const std::stop_callback onStop(stop, [&cancel] { cancel = true; });
        core::CampaignAnalysisControl control;
        control.cancel = &cancel;
        control.progress = [&progress](int done, int total, const std::string &item) {
            progress(total > 0 ? double(done) / total : 0.0, QString::fromStdString(item));
        };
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

void MainWindow::exportCurrentFigure()
{
    widgets::Figure *figure = m_plots->currentFigure();
    if (!figure)
        return;
    widgets::ExportOptions options = m_settings.lastExportOptions();
    const QString suggested =
        QDir(m_settings.lastExportDirectory())
            .filePath(m_plots->currentFigureName() + QLatin1Char('.') + options.format);
    QString selected;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export figure"), suggested,
        tr("PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)"), &selected);
    if (path.isEmpty())
        return;
    const QString suffix = QFileInfo(path).suffix().toLower();
    options.format = widgets::ExportOptions::supportedFormats().contains(suffix)
                         ? suffix
                         : (selected.contains(QLatin1String("svg"))   ? QStringLiteral("svg")
                            : selected.contains(QLatin1String("pdf")) ? QStringLiteral("pdf")
                                                                      : QStringLiteral("png"));
    try {
        widgets::FigureExporter::exportFigure(*figure, path, options);
        m_settings.setLastExportOptions(options);
        m_settings.setLastExportDirectory(QFileInfo(path).absolutePath());
        m_log->append(LogDock::Level::Info, tr("Exported %1").arg(path));
    } catch (const std::exception &e) {
        QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::exportCurrentData()
{
    widgets::Figure *figure = m_plots->currentFigure();
    if (!figure)
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export figure data"),
        QDir(m_settings.lastExportDirectory()).filePath(m_plots->currentFigureName() + ".csv"),
        tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    try {
        widgets::FigureExporter::exportCsv(*figure, path);
        m_log->append(LogDock::Level::Info, tr("Exported %1").arg(path));
    } catch (const std::exception &e) {
        QMessageBox::warning(this, tr("Export failed"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::exportAllFigures()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export all figures to"),
                                                          m_settings.lastExportDirectory());
    if (dir.isEmpty())
        return;
    const widgets::ExportOptions options = m_settings.lastExportOptions();
    int written = 0;
    for (const PlotArea::FigureEntry &e : m_plots->figures()) {
        try {
            widgets::FigureExporter::exportFigure(*e.figure, QDir(dir).filePath(e.name), options);
            ++written;
        } catch (const std::exception &ex) {
            m_log->append(LogDock::Level::Error, QString::fromUtf8(ex.what()));
        }
    }
    m_settings.setLastExportDirectory(dir);
    m_log->append(LogDock::Level::Info, tr("Exported %1 figures to %2").arg(written).arg(dir));
}

void MainWindow::copyCurrentFigure()
{
    if (widgets::Figure *figure = m_plots->currentFigure()) {
        widgets::FigureExporter::copyToClipboard(*figure, m_settings.lastExportOptions());
        statusBar()->showMessage(tr("Figure copied to the clipboard (image and CSV data)"), 4000);
    }
}

bool MainWindow::saveCampaign()
{
    if (!m_document->isOpen())
        return false;
    if (m_document->isReadOnly() || !m_document->isCampaignFile() || isDemoPath(m_document->path()))
        return saveCampaignAsDialog();
    return saveCampaignAs(m_document->path());
}

bool MainWindow::saveCampaignAsDialog()
{
    if (!m_document->isOpen())
        return false;
    QString suggested = m_document->path();
    if (!m_document->isCampaignFile() || isDemoPath(suggested))
        suggested =
            QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                .filePath(QFileInfo(suggested).completeBaseName() + QStringLiteral(".json"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Save campaign"), suggested,
                                                      tr("Campaign files (*.json)"));
    if (path.isEmpty())
        return false;
    return saveCampaignAs(path);
}

bool MainWindow::saveCampaignAs(const QString &path)
{
    if (!m_document->isOpen())
        return false;
    const QString target = QFileInfo(path).absoluteFilePath();
    const auto refuse = [this](const QString &text) {
        m_log->append(LogDock::Level::Error, text);
        (void)ask(UserQuestion::Topic::Error, tr("Cannot save"), text, QMessageBox::Ok,
                  QMessageBox::Ok);
        return false;
    };
    if (isDemoPath(target))
        return refuse(tr("The demo campaign is regenerated data and may be replaced when "
                         "TorsionBench is updated. Save your changes under another name."));

    // Another file: take its lock BEFORE writing, so that a file another running instance edits
    // is never overwritten (the lock then moves there with the document).
    std::unique_ptr<core::DocumentAutosave> moved;
    const bool samePath =
        m_autosave && m_autosave->isLocked() && m_autosave->documentPath() == target;
    if (!samePath) {
        moved = makeAutosave(target);
        if (!moved->lock())
            return refuse(tr("Cannot save to %1: it is being edited by another running "
                             "TorsionBench (%2).")
                              .arg(QDir::toNativeSeparators(target), moved->lockOwner()));
    }
    try {
        m_document->save(target);
    } catch (const std::exception &e) {
        // The file on disk is unchanged (atomic save); the autosave and the edits stay.
        return refuse(QString::fromUtf8(e.what()));
    }
    if (samePath) {
        m_autosave->documentSaved();
    } else {
        // The old file is unchanged; its autosave held the edits that now live in `target`.
        if (m_autosave && m_autosave->isLocked())
            m_autosave->discardAutosave();
        m_autosave = std::move(moved);
        m_autosave->documentSaved();
    }
    m_document->setReadOnly(false);
    updateAutosaveTimer();
    updateTitle();
    m_settings.addRecentFile(target);
    m_settings.setLastCampaign(target);
    updateRecentMenu();
    m_log->append(LogDock::Level::Info, tr("Saved %1").arg(QDir::toNativeSeparators(target)));
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(target)), 4000);
    return true;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_campaignTask->cancel();
    m_demoTask->cancel();
    m_settings.setWindowGeometry(saveGeometry());
    m_settings.setWindowState(saveState());
    m_settings.setPlotTab(m_plots->currentIndex());
    // The user is done with the campaign: release its lock (the autosave, if one is left after
    // "discard" or a clean close, was removed by maybeSave()).
    m_autosaveTimer.stop();
    m_autosave.reset();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile()) {
            openFile(url.toLocalFile());
            break; // one document at a time
        }
    event->acceptProposedAction();
}

} // namespace torsion::app
