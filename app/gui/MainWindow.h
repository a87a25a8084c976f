#pragma once

#include "CoreAdapters.h"
#include "ImportDialog.h"
#include "UserPrompt.h"

#include <torsion/core/campaign/DemoCampaign.h>

#include <QElapsedTimer>
#include <QMainWindow>

#include <memory>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;

namespace torsion::core {
class DocumentAutosave;
}

namespace torsion::app {

class BackgroundTask;
class BrowserDock;
class CampaignDocument;
class DocumentSession;
class LogDock;
class ModelDock;
class PlotArea;
class PropertiesDock;
class Settings;
class SettingsDock;
class UnitsMenu;

/// The workbench window. It only composes: the document, the docks (browser, properties,
/// settings, model, log), the plot area and four background tasks (demo generation, campaign
/// analysis, per-run views, overlaid runs); menus and the status bar with progress and cancel.
///
/// Never losing work (lock, autosave, recovery, saving, the questions before a campaign is
/// replaced or a large file is loaded) is the DocumentSession's; the window forwards to it.
class MainWindow final : public QMainWindow
{
    Q_OBJECT

public:
    /// `settings` must outlive the window (main owns it; tests pass one on a temporary file).
    explicit MainWindow(Settings &settings, QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Shows the window where and as large as it was when last closed (maximised or not), or
    /// maximised at the first start.
    void showAsLastClosed();
    /// First start opens the demo campaign (generated once into the app data folder); later
    /// starts reopen the last campaign. Asynchronous: campaignShown() follows.
    void startUp();
    /// Opens a campaign (.json) or a run file of any registered reader (a foreign one through
    /// the import dialog, which may add it to the open campaign instead); errors go to the log
    /// and a message. The one entry of every open path (menu, recent files, drop, command line,
    /// demo). False when it failed or the user cancelled (large file, unsaved changes, the
    /// import dialog); the current campaign then stays.
    bool openFile(const QString &path);
    /// File > Import: `path` goes through the import dialog even when it is a native run file.
    bool importFile(const QString &path);
    /// Saves the campaign to its file; a run file, the demo (regenerated data) or a read-only
    /// campaign asks for a new name instead. False when nothing was saved.
    bool saveCampaign();
    /// Saves the campaign as `path` (no dialog) and moves the lock and the autosave there.
    /// Refused (false, message) when another running instance edits `path` or it is the demo.
    bool saveCampaignAs(const QString &path);
    /// Writes the autosave of the edited campaign now (the timer does it periodically). False
    /// when there is nothing to autosave or writing failed; a failure shows lastError() in the
    /// status bar and the log and never touches the campaign file.
    bool autosaveNow();
    /// File > Export report: the campaign report (CampaignReport.h) of the analysed document,
    /// with the order map and Campbell diagram of the run shown now, to `file` (empty = ask). False
    /// when there is no result or it could not be written (logged).
    bool exportReport(const QString &file = {});
    /// Replaces the function that asks the user (default: message boxes); tests answer headless.
    void setAskUser(AskUser ask);
    /// Replaces how the import dialog is shown (default: exec()); tests fill and answer it.
    void setImportPrompt(ImportPrompt prompt);
    /// The open campaign is edited by another running instance: edits and autosave are off.
    [[nodiscard]] bool isReadOnly() const;
    /// The autosave of the open campaign file, or null (a run file, nothing open).
    [[nodiscard]] const core::DocumentAutosave *autosave() const;
    /// Timer of the periodic autosave (tests read its interval and activity).
    [[nodiscard]] const QTimer &autosaveTimer() const;
    void openDemo();
    /// Options of the demo opened by openDemo()/startUp() (default: the full built-in demo);
    /// tests and slow machines use a reduced one.
    void setDemoOptions(const core::DemoOptions &options) { m_demoOptions = options; }
    /// Starts the campaign analysis in the background (progress + cancel in the status bar).
    void analyseCampaign();
    void cancelAnalysis();
    /// Selects run `row` in the browser (the views follow asynchronously: runShown()).
    void selectRun(int row);

    [[nodiscard]] CampaignDocument *document() const { return m_document; }
    [[nodiscard]] PlotArea *plotArea() const { return m_plots; }
    [[nodiscard]] BrowserDock *browser() const { return m_browser; }
    [[nodiscard]] ModelDock *modelDock() const { return m_modelDock; }
    [[nodiscard]] LogDock *log() const { return m_log; }
    /// Analysis > Use fitted fluid laws (enabled when the result holds an ok fit).
    [[nodiscard]] QAction *useFluidLawsAction() const { return m_useFluidLaws; }
    [[nodiscard]] bool isAnalysing() const;

signals:
    /// A campaign was opened and is in the browser.
    void campaignShown();
    /// The per-run views show run `row`.
    void runShown(int row);
    /// The waveform, spectrum and order-track views overlay `runs` runs (after a selection of
    /// two or more runs in the browser).
    void overlayShown(int runs);
    /// The campaign analysis finished (figures updated), failed or was cancelled.
    void analysisFinished(bool completed);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createMenus();
    void createSettingsMenu();
    void createStatusBar();
    void connectDocument();
    /// The "Measured vs computed" tab follows the document and the shown run.
    void connectComparison();
    void connectTasks();
    bool openOrImport(const QString &path, bool forceImport);
    void updateRecentMenu();
    void showRun(int row);
    /// Overlays the browser's selected runs (two or more) in the waveform, spectrum and
    /// order-track views; fewer clears the overlay.
    void showRunOverlay(const QList<int> &rows);
    void updateOverlay();
    void exportCurrentFigure();
    void exportCurrentData();
    void exportAllFigures();
    void copyCurrentFigure();
    void setBusy(bool busy, const QString &text = {});
    void updateTitle();

    Settings &m_settings;
    CampaignDocument *m_document;
    PlotArea *m_plots;
    BrowserDock *m_browser;
    PropertiesDock *m_properties;
    SettingsDock *m_settingsDock;
    ModelDock *m_modelDock;
    LogDock *m_log;
    BackgroundTask *m_demoTask;
    BackgroundTask *m_campaignTask;
    BackgroundTask *m_runTask;
    BackgroundTask *m_overlayTask; ///< the views of the runs overlaid
    QElapsedTimer m_overlayClock;  ///< since the selection changed (logged when drawn)
    QProgressBar *m_progress;
    QToolButton *m_cancel;
    QLabel *m_pointer;
    QMenu *m_recentMenu = nullptr;
    QAction *m_useFluidLaws = nullptr;
    UnitsMenu *m_unitsMenu = nullptr; ///< View > Units
    CampbellOverlay m_overlay;
    core::DemoOptions m_demoOptions;
    int m_pendingRun = -1;
    int m_shownRun = -1;                        ///< the row the per-run views show
    std::unique_ptr<DocumentSession> m_session; ///< lock, autosave, recovery, saving
};

} // namespace torsion::app
