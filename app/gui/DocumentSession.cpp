#include "DocumentSession.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "LogDock.h"
#include "RunFileTypes.h"
#include "Settings.h"

#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/project/DocumentAutosave.h>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>

#include <chrono>
#include <optional>

namespace torsion::app {

namespace {

double toMiB(qint64 bytes)
{
    return double(bytes) / (1024.0 * 1024.0);
}

} // namespace

DocumentSession::DocumentSession(CampaignDocument *document, Settings &settings, LogDock *log,
                                 QStatusBar *statusBar, QWidget *dialogParent)
    : m_document(document), m_settings(settings), m_log(log), m_statusBar(statusBar),
      m_dialogParent(dialogParent), m_ask(messageBoxAskUser(dialogParent)),
      m_importPrompt([](ImportDialog &dialog) { return dialog.exec(); })
{
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this,
            &DocumentSession::onCleanChanged);
    m_document->setLoadGuard([this](const QStringList &files) { return confirmLoad(files); });
    m_timer.setSingleShot(false);
    connect(&m_timer, &QTimer::timeout, this, &DocumentSession::autosaveNow);
}

// Destroying the session without release() (a crash, a test) keeps the autosave: only an
// explicit decision of the user (save, discard) removes it.
DocumentSession::~DocumentSession()
{
    m_document->setLoadGuard({});
}

QString DocumentSession::demoCampaignPath()
{
    const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                            .filePath(QStringLiteral("demo"));
    return QFileInfo(QDir(dir).filePath(core::demoCampaignFileName())).absoluteFilePath();
}

QMessageBox::StandardButton DocumentSession::ask(UserQuestion::Topic topic, const QString &title,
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

void DocumentSession::reportError(const QString &title, const QString &text)
{
    m_log->append(LogDock::Level::Error, text);
    (void)ask(UserQuestion::Topic::Error, title, text, QMessageBox::Ok, QMessageBox::Ok);
}

bool DocumentSession::open(const QString &path)
{
    return openOrImport(path) != OpenOutcome::Failed;
}

/// Offers the autosave of a locked campaign newer than its file; true when it was opened.
bool DocumentSession::restoreAutosave(core::DocumentAutosave &autosave, const QString &absolute)
{
    const std::optional<core::AutosaveRecovery> recovery = autosave.recovery();
    if (!recovery)
        return false;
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
            m_document->openCampaign(absolute, autosave.readAutosave());
            return true;
        } catch (const core::InputError &e) {
            // Keep the autosave: it may still be recovered by hand.
            m_log->append(LogDock::Level::Error,
                          tr("Cannot restore the autosave %1: %2. The saved file is "
                             "opened instead.")
                              .arg(autosave.autosavePath(), QString::fromUtf8(e.what())));
        }
    } else {
        autosave.discardAutosave();
        m_log->append(LogDock::Level::Info, tr("Autosaved changes of %1 discarded").arg(absolute));
    }
    return false;
}

DocumentSession::OpenOutcome DocumentSession::openOrImport(const QString &path, bool forceImport)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool isCampaign = !forceImport && isCampaignFileName(path);
    // The file itself first; the campaign's model and run files are asked about through the
    // document's load guard once the campaign is parsed.
    if (!confirmLoad({absolute})) {
        m_log->append(LogDock::Level::Info, tr("Loading %1 cancelled").arg(absolute));
        return OpenOutcome::Failed;
    }

    // A foreign run file is imported first (the dialog can be cancelled without touching the
    // open campaign); the run then opens alone or joins the open campaign.
    std::unique_ptr<ImportDialog> import;
    if (!isCampaign) {
        try {
            const core::RunReader &reader = core::ReaderRegistry::instance().detect(absolute);
            if (forceImport || !reader.isNative() || !reader.nativeApplies(absolute))
                import =
                    std::make_unique<ImportDialog>(absolute, m_settings, m_dialogParent, &reader);
        } catch (const std::exception &e) {
            reportError(tr("Cannot open file"), QString::fromUtf8(e.what()));
            return OpenOutcome::Failed;
        }
    }
    std::shared_ptr<const core::Run> importedRun;
    if (import) {
        import->setAskUser(m_ask);
        // Measured data never join a synthetic (demo) campaign: its truth tables know only the
        // generated rings, and the demo is regenerated data.
        if (m_document->isOpen() && m_document->isCampaignFile() && !m_document->isReadOnly() &&
            !m_document->campaign().synthetic)
            import->offerAddToCampaign(QString::fromStdString(m_document->campaign().name));
        if (m_importPrompt(*import) != QDialog::Accepted || !import->imported()) {
            m_log->append(LogDock::Level::Info, tr("Import of %1 cancelled").arg(absolute));
            return OpenOutcome::Failed;
        }
        for (const std::string &w : import->imported()->warnings)
            m_log->append(LogDock::Level::Warning, tr("%1: %2").arg(QFileInfo(absolute).fileName(),
                                                                    QString::fromStdString(w)));
        importedRun = std::make_shared<const core::Run>(import->imported()->run);
        if (import->addToCampaign()) {
            core::CampaignRun entry =
                m_document->importedRunEntry(absolute, import->importedProfile(), *importedRun);
            if (!m_document->push(
                    std::make_unique<AddRunCommand>(m_document, std::move(entry), importedRun))) {
                reportError(tr("Cannot add the run"), tr("The campaign is read-only."));
                return OpenOutcome::Failed;
            }
            m_log->append(LogDock::Level::Info,
                          tr("Added %1 to the campaign (imported with the %2 reader)")
                              .arg(QDir::toNativeSeparators(absolute),
                                   QString::fromStdString(import->reader().name())));
            return OpenOutcome::RunAdded;
        }
    }
    if (!maybeSave()) {
        m_log->append(LogDock::Level::Info, tr("Opening %1 cancelled").arg(absolute));
        return OpenOutcome::Failed;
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
            restored = locked && restoreAutosave(*autosave, absolute);
            if (!restored)
                m_document->openCampaign(absolute);
        } else if (import) {
            m_document->openImportedRun(absolute, import->importedProfile(), importedRun);
        } else {
            m_document->openRun(absolute);
        }
    } catch (const LoadCancelled &) {
        keepOld();
        m_log->append(LogDock::Level::Info, tr("Loading %1 cancelled").arg(absolute));
        return OpenOutcome::Failed;
    } catch (const std::exception &e) {
        keepOld();
        reportError(tr("Cannot open file"), QString::fromUtf8(e.what()));
        return OpenOutcome::Failed;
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

    if (m_document->isReadOnly())
        warnReadOnly(absolute);
    return OpenOutcome::Opened;
}

/// Says why a campaign opened read-only (another instance holds its lock, or its folder is
/// not writable).
void DocumentSession::warnReadOnly(const QString &absolute)
{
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

bool DocumentSession::confirmLoad(const QStringList &files)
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

std::unique_ptr<core::DocumentAutosave> DocumentSession::makeAutosave(const QString &path) const
{
    // The session owns the timer (m_timer) so that a failed periodic autosave is shown; the
    // core object is used with interval 0 (autosaveNow() only).
    return std::make_unique<core::DocumentAutosave>(
        path, [document = m_document] { return document->autosaveSnapshot(); },
        std::chrono::milliseconds(0));
}

void DocumentSession::onCleanChanged(bool clean)
{
    if (m_autosave && m_autosave->isLocked())
        m_autosave->setModified(!clean);
    updateAutosaveTimer();
}

void DocumentSession::updateAutosaveTimer()
{
    const int interval_s = m_settings.autosaveInterval_s();
    const bool run = interval_s > 0 && m_autosave && m_autosave->isLocked() &&
                     !m_document->undoStack()->isClean();
    if (!run) {
        m_timer.stop();
        return;
    }
    const auto interval = std::chrono::milliseconds(std::chrono::seconds(interval_s));
    if (!m_timer.isActive() || m_timer.intervalAsDuration() != interval)
        m_timer.start(interval);
}

bool DocumentSession::autosaveNow()
{
    if (!m_autosave || !m_autosave->isLocked())
        return false;
    if (!m_autosave->autosaveNow()) {
        const QString message = tr("Autosave failed: %1").arg(m_autosave->lastError());
        m_statusBar->showMessage(message, 15000);
        m_log->append(LogDock::Level::Error, message);
        return false;
    }
    m_autosaveWritten = true;
    m_statusBar->showMessage(tr("Unsaved changes autosaved to %1")
                                 .arg(QDir::toNativeSeparators(m_autosave->autosavePath())),
                             4000);
    return true;
}

bool DocumentSession::isEditedSomewhere(const QString &path) const
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (m_autosave && m_autosave->isLocked() && m_autosave->documentPath() == absolute)
        return true;
    core::DocumentAutosave probe(absolute, {}, std::chrono::milliseconds(0));
    return !probe.lock(); // the probe's lock is released when it goes
}

bool DocumentSession::maybeSave()
{
    const bool clean = m_document->undoStack()->isClean();
    if (clean) {
        // Clean again after undo: the file holds what the window shows, an autosave is obsolete.
        // (Only this session's own: an autosave that could not be restored stays for the user.)
        if (m_autosaveWritten && m_autosave && m_autosave->isLocked())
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
        return save();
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

bool DocumentSession::save()
{
    if (!m_document->isOpen())
        return false;
    if (m_document->isReadOnly() || !m_document->isCampaignFile() ||
        m_document->path() == demoCampaignPath())
        return saveAsDialog();
    return saveAs(m_document->path());
}

bool DocumentSession::saveAsDialog()
{
    if (!m_document->isOpen())
        return false;
    QString suggested = m_document->path();
    if (!m_document->isCampaignFile() || suggested == demoCampaignPath())
        suggested =
            QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                .filePath(QFileInfo(suggested).completeBaseName() + QStringLiteral(".json"));
    const QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Save campaign"),
                                                      suggested, tr("Campaign files (*.json)"));
    if (path.isEmpty())
        return false;
    return saveAs(path);
}

bool DocumentSession::saveAs(const QString &path)
{
    if (!m_document->isOpen())
        return false;
    const QString target = QFileInfo(path).absoluteFilePath();
    if (target == demoCampaignPath()) {
        reportError(tr("Cannot save"),
                    tr("The demo campaign is regenerated data and may be replaced when "
                       "TorsionBench is updated. Save your changes under another name."));
        return false;
    }

    // Another file: take its lock BEFORE writing, so that a file another running instance edits
    // is never overwritten (DocumentAutosave::documentSavedAs would lock it only after the
    // write); the lock then moves there with the document.
    std::unique_ptr<core::DocumentAutosave> moved;
    const bool samePath =
        m_autosave && m_autosave->isLocked() && m_autosave->documentPath() == target;
    if (!samePath) {
        moved = makeAutosave(target);
        if (!moved->lock()) {
            reportError(tr("Cannot save"),
                        tr("Cannot save to %1: it is being edited by another running "
                           "TorsionBench (%2).")
                            .arg(QDir::toNativeSeparators(target), moved->lockOwner()));
            return false;
        }
    }
    try {
        m_document->save(target);
    } catch (const std::exception &e) {
        // The file on disk is unchanged (atomic save); the autosave and the edits stay.
        reportError(tr("Cannot save"), QString::fromUtf8(e.what()));
        return false;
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
    m_settings.addRecentFile(target);
    m_settings.setLastCampaign(target);
    m_log->append(LogDock::Level::Info, tr("Saved %1").arg(QDir::toNativeSeparators(target)));
    m_statusBar->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(target)), 4000);
    emit saved(target);
    return true;
}

void DocumentSession::release()
{
    m_timer.stop();
    m_autosave.reset();
}

} // namespace torsion::app
