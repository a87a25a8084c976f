#pragma once

#include "ImportDialog.h"
#include "UserPrompt.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>

class QStatusBar;
class QWidget;

namespace torsion::core {
class DocumentAutosave;
}

namespace torsion::app {

class CampaignDocument;
class LogDock;
class Settings;

/// The window's part of "never lose work" (docs/autosave.md), for the open campaign's file:
/// its lock, the periodic autosave and crash recovery, saving, and the questions before a file
/// is replaced or a large file is loaded. GUI thread only.
///
/// - an open campaign file (.json) is locked (QLockFile ".<name>.lock" beside it); held by
///   another running instance (or the folder is not writable) -> the document is read-only
///   (CampaignDocument::setReadOnly), nothing is autosaved or saved over it, a notice names the
///   holder;
/// - while the undo stack is not clean it is autosaved every Settings::autosaveInterval_s() (0 =
///   never) to ".<name>.autosave"; a failure goes to the status bar and the log;
/// - opening a file whose autosave is newer (and not held by a live instance) asks to restore
///   it: yes -> the document is the autosave, modified; no -> the autosave is removed;
/// - replacing or closing an edited campaign asks Save / Discard / Cancel;
/// - before reading a file above Settings::largeFileThreshold_MiB() (the file opened, and the
///   model and run files of a campaign) it asks; "no" cancels and logs.
/// - a run file that is not native (ReaderRegistry: `!isNative() || !nativeApplies()`) opens
///   the import dialog (through the ImportPrompt hook); the imported run opens alone or, when
///   the user chooses so, is added to the open campaign (an undoable edit).
/// Every question goes through the AskUser hook (tests answer them headless).
class DocumentSession final : public QObject
{
    Q_OBJECT

public:
    /// All must outlive the session; `dialogParent` parents the message boxes and file dialogs.
    DocumentSession(CampaignDocument *document, Settings &settings, LogDock *log,
                    QStatusBar *statusBar, QWidget *dialogParent);
    ~DocumentSession() override;

    void setAskUser(AskUser ask) { m_ask = std::move(ask); }
    /// Replaces how the import dialog is shown (default: exec()); tests answer it headless.
    void setImportPrompt(ImportPrompt prompt) { m_importPrompt = std::move(prompt); }

    /// What open() did.
    enum class OpenOutcome {
        Failed,   ///< failed (reported) or cancelled (logged); the document is unchanged
        Opened,   ///< the file is the document now
        RunAdded, ///< an imported run was added to the open campaign (the last row)
    };
    /// Opens `path` under the rules above; with `forceImport` a native run file goes through
    /// the import dialog too (File > Import).
    OpenOutcome openOrImport(const QString &path, bool forceImport = false);
    /// Puts one question to the user through the hook.
    QMessageBox::StandardButton ask(UserQuestion::Topic topic, const QString &title,
                                    const QString &text, QMessageBox::StandardButtons buttons,
                                    QMessageBox::StandardButton defaultButton);

    /// Loads `path` (campaign .json or run file) into the document under the rules above.
    /// False when it failed (logged and reported) or the user cancelled (logged); the current
    /// campaign then stays, with its lock. (openOrImport(path) != Failed.)
    bool open(const QString &path);
    /// Asks Save / Discard / Cancel when the campaign has unsaved edits; true when it may be
    /// replaced or closed (saved, or the edits and their autosave dropped). A clean campaign
    /// drops this session's own, now obsolete autosave.
    bool maybeSave();
    /// Saves to the campaign's file; a run file, the demo or a read-only campaign asks for a
    /// new name instead (file dialog). False when nothing was saved.
    bool save();
    /// File dialog, then saveAs().
    bool saveAsDialog();
    /// Saves as `path`, taking its lock before writing (refused when another running instance
    /// edits it, or it is the demo, which is regenerated data); the lock and autosave move there.
    bool saveAs(const QString &path);
    /// Writes the autosave now; false when not locked or on failure (status bar and log).
    bool autosaveNow();
    /// The campaign is closed: releases the lock (a remaining autosave stays on disk).
    void release();
    /// Re-reads the autosave interval (after the setting changed).
    void updateAutosaveTimer();

    /// True when this session holds the lock of `path`, or another running instance does.
    [[nodiscard]] bool isEditedSomewhere(const QString &path) const;
    [[nodiscard]] const core::DocumentAutosave *autosave() const { return m_autosave.get(); }
    [[nodiscard]] const QTimer &autosaveTimer() const { return m_timer; }

    /// The demo campaign's file (AppDataLocation/demo/demo-campaign.json).
    [[nodiscard]] static QString demoCampaignPath();

signals:
    /// The campaign was saved as `path` (recent files, title).
    void saved(const QString &path);

private:
    [[nodiscard]] bool confirmLoad(const QStringList &files);
    bool restoreAutosave(core::DocumentAutosave &autosave, const QString &absolute);
    void warnReadOnly(const QString &absolute);
    [[nodiscard]] std::unique_ptr<core::DocumentAutosave> makeAutosave(const QString &path) const;
    void onCleanChanged(bool clean);
    void reportError(const QString &title, const QString &text);

    CampaignDocument *m_document;
    Settings &m_settings;
    LogDock *m_log;
    QStatusBar *m_statusBar;
    QWidget *m_dialogParent;
    AskUser m_ask;
    ImportPrompt m_importPrompt;
    std::unique_ptr<core::DocumentAutosave> m_autosave;
    bool m_autosaveWritten = false; ///< the autosave beside the file is this session's own
    QTimer m_timer;
};

} // namespace torsion::app
