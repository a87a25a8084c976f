#include <torsion/core/Error.h>
#include <torsion/core/project/DocumentAutosave.h>
#include <torsion/core/project/SafeSave.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>

namespace torsion::core {

namespace {

QString besideDocument(const QString &documentPath, const char *suffix)
{
    const QFileInfo info(documentPath);
    return info.absoluteDir().filePath(QLatin1Char('.') + info.fileName() + QLatin1String(suffix));
}

std::unique_ptr<QLockFile> makeLock(const QString &documentPath)
{
    auto lock = std::make_unique<QLockFile>(DocumentAutosave::lockPathFor(documentPath));
    // No time-out: a lock is stale only when its process no longer runs (QLockFile checks the
    // PID on this host); an editor left open over the weekend keeps its document.
    lock->setStaleLockTime(0);
    return lock;
}

QString describeOwner(const QLockFile &lock)
{
    qint64 pid = 0;
    QString host;
    QString app;
    if (!lock.getLockInfo(&pid, &host, &app))
        return QStringLiteral("another process");
    return QStringLiteral("pid %1 on %2 (%3)")
        .arg(pid)
        .arg(host.isEmpty() ? QStringLiteral("this host") : host,
             app.isEmpty() ? QStringLiteral("unknown program") : app);
}

} // namespace

DocumentAutosave::DocumentAutosave(QString documentPath, Snapshot snapshot,
                                   std::chrono::milliseconds interval)
    : m_documentPath(QFileInfo(documentPath).absoluteFilePath()), m_snapshot(std::move(snapshot)),
      m_interval(interval)
{
    m_timer.setSingleShot(false);
    QObject::connect(&m_timer, &QTimer::timeout, [this] {
        if (m_modified)
            autosaveNow();
    });
}

DocumentAutosave::~DocumentAutosave()
{
    m_timer.stop();
    if (m_lock)
        m_lock->unlock();
}

QString DocumentAutosave::autosavePathFor(const QString &documentPath)
{
    return besideDocument(documentPath, ".autosave");
}

QString DocumentAutosave::lockPathFor(const QString &documentPath)
{
    return besideDocument(documentPath, ".lock");
}

std::optional<AutosaveRecovery> DocumentAutosave::candidate(const QString &documentPath)
{
    const QFileInfo autosave(autosavePathFor(documentPath));
    if (!autosave.isFile())
        return std::nullopt;
    const QFileInfo document(documentPath);
    AutosaveRecovery r;
    r.autosavePath = autosave.absoluteFilePath();
    r.autosaveTime = autosave.lastModified().toUTC();
    if (document.exists()) {
        r.documentTime = document.lastModified().toUTC();
        // Saved by us or by another tool after the autosave: the file wins (Qt Creator's rule).
        if (!(r.autosaveTime > r.documentTime))
            return std::nullopt;
    }
    return r;
}

std::optional<AutosaveRecovery> DocumentAutosave::findRecovery(const QString &documentPath)
{
    auto r = candidate(documentPath);
    if (!r)
        return r;
    const auto probe = makeLock(documentPath);
    // tryLock() removes a stale lock (dead process) and takes it; a live holder makes it fail.
    if (!probe->tryLock(0))
        return std::nullopt;
    probe->unlock();
    return r;
}

bool DocumentAutosave::lock()
{
    if (isLocked())
        return true;
    auto l = makeLock(m_documentPath);
    if (!l->tryLock(0)) {
        m_lockOwner =
            l->error() == QLockFile::LockFailedError
                ? describeOwner(*l)
                : QStringLiteral("cannot create the lock file %1").arg(lockPathFor(m_documentPath));
        return false;
    }
    m_lockOwner.clear();
    m_lock = std::move(l);
    return true;
}

bool DocumentAutosave::isLocked() const
{
    return m_lock && m_lock->isLocked();
}

std::optional<AutosaveRecovery> DocumentAutosave::recovery() const
{
    if (!isLocked())
        return std::nullopt;
    return candidate(m_documentPath);
}

QByteArray DocumentAutosave::readAutosave() const
{
    QFile f(autosavePath());
    if (!f.open(QIODevice::ReadOnly))
        throw InputError({autosavePath().toStdString(), 0, 0, {}},
                         "cannot read the autosave: " + f.errorString().toStdString());
    return f.readAll();
}

void DocumentAutosave::setModified(bool modified)
{
    m_modified = modified;
    if (modified && m_interval.count() > 0 && !m_timer.isActive())
        m_timer.start(m_interval);
    else if (!modified)
        m_timer.stop();
}

bool DocumentAutosave::autosaveNow()
{
    if (!isLocked()) {
        m_lastError = QStringLiteral("the document is not locked by this instance");
        return false;
    }
    try {
        writeFileAtomically(autosavePath(), m_snapshot ? m_snapshot() : QByteArray(), "autosave");
    } catch (const std::exception &e) {
        m_lastError = QString::fromStdString(e.what());
        return false;
    }
    m_lastError.clear();
    return true;
}

void DocumentAutosave::documentSaved()
{
    discardAutosave();
    setModified(false);
}

bool DocumentAutosave::documentSavedAs(const QString &newPath)
{
    const QString absolute = QFileInfo(newPath).absoluteFilePath();
    if (absolute != m_documentPath) {
        auto l = makeLock(absolute);
        if (!l->tryLock(0)) {
            m_lockOwner = describeOwner(*l);
            return false;
        }
        discardAutosave();
        if (m_lock)
            m_lock->unlock();
        m_lock = std::move(l);
        m_documentPath = absolute;
    }
    documentSaved();
    return true;
}

void DocumentAutosave::discardAutosave()
{
    QFile::remove(autosavePath());
}

} // namespace torsion::core
