#pragma once

#include "CoreAdapters.h"

#include <torsion/core/campaign/DemoCampaign.h>

#include <QMainWindow>

#include <memory>

class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;

namespace torsion::app {

class BackgroundTask;
class BrowserDock;
class CampaignDocument;
class LogDock;
class ModelDock;
class PlotArea;
class PropertiesDock;
class Settings;
class SettingsDock;

/// The workbench window. It only composes: the document, the docks (browser, properties,
/// settings, model, log), the plot area and three background tasks (demo generation, campaign
/// analysis, per-run views); menus and the status bar with progress and cancel.
class MainWindow final : public QMainWindow
{
    Q_OBJECT

public:
    /// `settings` must outlive the window (main owns it; tests pass one on a temporary file).
    explicit MainWindow(Settings &settings, QWidget *parent = nullptr);
    ~MainWindow() override;

    /// First start opens the demo campaign (generated once into the app data folder); later
    /// starts reopen the last campaign. Asynchronous: campaignShown() follows.
    void startUp();
    /// Opens a campaign (.json) or a run file (.csv, .mat); errors go to the log and a message.
    bool openFile(const QString &path);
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
    [[nodiscard]] bool isAnalysing() const;

signals:
    /// A campaign was opened and is in the browser.
    void campaignShown();
    /// The per-run views show run `row`.
    void runShown(int row);
    /// The campaign analysis finished (figures updated), failed or was cancelled.
    void analysisFinished(bool completed);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createMenus();
    void updateRecentMenu();
    void showRun(int row);
    void updateOverlay();
    void exportCurrentFigure();
    void exportCurrentData();
    void exportAllFigures();
    void copyCurrentFigure();
    void saveCampaignAs();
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
    QProgressBar *m_progress;
    QToolButton *m_cancel;
    QLabel *m_pointer;
    QMenu *m_recentMenu = nullptr;
    CampbellOverlay m_overlay;
    core::DemoOptions m_demoOptions;
    int m_pendingRun = -1;
};

} // namespace torsion::app
