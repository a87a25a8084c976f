#pragma once
// Periodic autosave of an edited document (campaign, model) beside it, and its recovery after a
// crash. QtCore only; the window wires it to its undo stack (see docs/autosave.md).

#include <QDateTime>
#include <QString>
#include <QTimer>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

class QLockFile;

namespace torsion::core {

/// What findRecovery() found beside a document.
struct AutosaveRecovery
{
    QString autosavePath;   ///< the autosave file (".<name>.autosave" beside the document)
    QDateTime autosaveTime; ///< its modification time (UTC)
    QDateTime documentTime; ///< the document's modification time; invalid when it is missing
};

/// Autosave and crash recovery for one document file.
///
/// Files beside `documentPath` = "<dir>/<name>":
///   "<dir>/.<name>.autosave"  the latest autosaved snapshot (written atomically, SafeSave.h)
///   "<dir>/.<name>.lock"      a QLockFile held while this instance edits the document
/// The lock has no time-out: it goes stale only when its process is gone (same host), so a
/// window left open for days keeps it, and a crashed instance's lock is taken over.
///
/// Typical use by the window (GUI thread):
///   DocumentAutosave autosave(path, [&] { return serializeCampaign(current); });
///   if (!autosave.lock()) -> another instance edits the file: open read-only or refuse;
///   if (auto r = autosave.recovery()) -> ask "restore unsaved changes from <time>?";
///       yes: parse autosave.readAutosave(), mark the document modified; no: discardAutosave();
///   undo stack cleanChanged(clean) -> autosave.setModified(!clean);
///   after a successful save       -> autosave.documentSaved();   (removes the autosave)
///   on close without saving (user chose to discard) -> autosave.discardAutosave();
/// Destroying the object keeps an existing autosave (only an explicit decision removes it) and
/// releases the lock. Not thread-safe: use from one thread (the timer needs its event loop).
class DocumentAutosave
{
public:
    using Snapshot = std::function<QByteArray()>;

    /// `snapshot` returns the document's current bytes (e.g. serializeCampaign); it is called
    /// on the owning thread by the timer and by autosaveNow(). `interval` = time between
    /// autosaves of a modified document (0 = no timer, autosaveNow() only).
    DocumentAutosave(QString documentPath, Snapshot snapshot,
                     std::chrono::milliseconds interval = std::chrono::seconds(60));
    ~DocumentAutosave();
    DocumentAutosave(const DocumentAutosave &) = delete;
    DocumentAutosave &operator=(const DocumentAutosave &) = delete;

    /// "<dir>/.<name>.autosave" and "<dir>/.<name>.lock" of a document path.
    [[nodiscard]] static QString autosavePathFor(const QString &documentPath);
    [[nodiscard]] static QString lockPathFor(const QString &documentPath);

    /// A recovery offer for `documentPath` when its autosave exists, is strictly newer than the
    /// document (or the document is missing) and no running instance holds the document's
    /// lock (a stale lock of a crashed process does not count). For a caller that does not edit
    /// the document itself; an instance that holds the lock uses recovery().
    [[nodiscard]] static std::optional<AutosaveRecovery> findRecovery(const QString &documentPath);

    /// Takes the document's lock (removing a stale one). False when another running instance
    /// holds it; lockOwner() then describes it. Idempotent.
    [[nodiscard]] bool lock();
    [[nodiscard]] bool isLocked() const;
    /// "pid 1234 on host x (app)" of the current holder after a failed lock(), else empty.
    [[nodiscard]] QString lockOwner() const { return m_lockOwner; }

    /// Like findRecovery(), for the document this instance has locked (its own lock ignored).
    /// Empty when lock() has not succeeded.
    [[nodiscard]] std::optional<AutosaveRecovery> recovery() const;
    /// The autosave's bytes. Throws InputError (file = autosave path) when it cannot be read.
    [[nodiscard]] QByteArray readAutosave() const;

    /// Marks the document modified (starts autosaving) or clean (stops; keeps the last autosave
    /// until documentSaved()/discardAutosave(): "clean" after undo is not "saved").
    void setModified(bool modified);
    [[nodiscard]] bool isModified() const noexcept { return m_modified; }

    /// Writes snapshot() to the autosave file now (atomically). False, with lastError(), when
    /// it cannot be written or the lock is not held; the document itself is never touched.
    bool autosaveNow();
    [[nodiscard]] QString lastError() const { return m_lastError; }

    /// The document was saved cleanly: removes the autosave, clears the modified flag.
    void documentSaved();
    /// "Save as": moves the lock (and nothing else) to `newPath`, then documentSaved().
    /// False when the new path is locked by another instance (the old lock is kept).
    [[nodiscard]] bool documentSavedAs(const QString &newPath);
    /// The user chose to drop the unsaved changes: removes the autosave.
    void discardAutosave();

    [[nodiscard]] QString documentPath() const { return m_documentPath; }
    [[nodiscard]] QString autosavePath() const { return autosavePathFor(m_documentPath); }
    [[nodiscard]] std::chrono::milliseconds interval() const { return m_interval; }

private:
    static std::optional<AutosaveRecovery> candidate(const QString &documentPath);

    QString m_documentPath;
    Snapshot m_snapshot;
    std::chrono::milliseconds m_interval;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
    bool m_modified = false;
    QString m_lastError;
    QString m_lockOwner;
};

} // namespace torsion::core
