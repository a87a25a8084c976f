// Autosave and crash recovery (DocumentAutosave.h): offered only when newer than the document
// and not held by a running instance; a crash (SIGKILL of a helper process) loses no edits.

#include <torsion/core/Error.h>
#include <torsion/core/project/DocumentAutosave.h>

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace torsion::core;
using namespace std::chrono_literals;

namespace {

QByteArray readFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

void writePlain(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

void setModificationTime(const QString &path, const QDateTime &time)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QVERIFY(f.setFileTime(time, QFileDevice::FileModificationTime));
}

const QByteArray kSaved =
    R"({"format": "torsionbench-campaign", "version": 1, "name": "P series"})";
const QByteArray kEdited =
    R"({"format": "torsionbench-campaign", "version": 1, "name": "P series, gap 0.5 mm"})";

/// Starts the helper that locks `document`, autosaves `bytes` beside it and then waits.
bool startHolder(QProcess &helper, const QString &document, const QString &bytesFile)
{
    helper.start(QStringLiteral(TORSION_SAVE_HELPER), {"hold-autosave", document, bytesFile});
    if (!helper.waitForStarted(10000) || !helper.waitForReadyRead(20000))
        return false;
    return helper.readAllStandardOutput().trimmed() == "ready";
}

} // namespace

class TestDocumentAutosave : public QObject
{
    Q_OBJECT

private slots:
    void filesLiveBesideTheDocument();
    void periodicAutosaveWritesTheSnapshot();
    void autosaveNeedsTheLock();
    void offeredOnlyWhenNewerThanTheDocument_data();
    void offeredOnlyWhenNewerThanTheDocument();
    void cleanSaveAndDiscardRemoveTheAutosave();
    void saveAsMovesTheLock();
    void recoveryAfterACrashRestoresTheEdits();
    void liveInstancePreventsRecovery();
};

void TestDocumentAutosave::filesLiveBesideTheDocument()
{
    QCOMPARE(DocumentAutosave::autosavePathFor("/data/tests/p-series.tbcampaign"),
             QString("/data/tests/.p-series.tbcampaign.autosave"));
    QCOMPARE(DocumentAutosave::lockPathFor("/data/tests/p-series.tbcampaign"),
             QString("/data/tests/.p-series.tbcampaign.lock"));
}

void TestDocumentAutosave::periodicAutosaveWritesTheSnapshot()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    writePlain(doc, kSaved);
    QByteArray current = kSaved;
    int snapshots = 0;
    DocumentAutosave autosave(
        doc,
        [&] {
            ++snapshots;
            return current;
        },
        20ms);
    QVERIFY(autosave.lock());
    QTest::qWait(80);
    QCOMPARE(snapshots, 0); // clean document: nothing to autosave
    current = kEdited;
    autosave.setModified(true);
    QTRY_COMPARE_WITH_TIMEOUT(readFile(autosave.autosavePath()), kEdited, 5000);
    QCOMPARE(readFile(doc), kSaved); // the document itself is never touched
    autosave.setModified(false);
    const int after = snapshots;
    QTest::qWait(80);
    QCOMPARE(snapshots, after);
    QVERIFY(QFileInfo::exists(autosave.autosavePath())); // clean after undo is not saved
}

void TestDocumentAutosave::autosaveNeedsTheLock()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    DocumentAutosave first(
        doc, [] { return kEdited; }, 0ms);
    QVERIFY(first.lock());
    QVERIFY(first.lock()); // idempotent
    DocumentAutosave second(
        doc, [] { return kSaved; }, 0ms);
    QVERIFY(!second.lock());
    QVERIFY(second.lockOwner().contains(QString::number(QCoreApplication::applicationPid())));
    QVERIFY(!second.autosaveNow());
    QVERIFY(!second.lastError().isEmpty());
    QVERIFY(first.autosaveNow());
    QCOMPARE(readFile(first.autosavePath()), kEdited);
}

void TestDocumentAutosave::offeredOnlyWhenNewerThanTheDocument_data()
{
    QTest::addColumn<int>("autosaveAge_s"); // relative to the document: > 0 = older
    QTest::addColumn<bool>("documentExists");
    QTest::addColumn<bool>("offered");
    QTest::newRow("autosave newer") << -30 << true << true;
    QTest::newRow("autosave older") << 30 << true << false;
    QTest::newRow("same time") << 0 << true << false;
    QTest::newRow("document deleted") << 0 << false << true;
}

void TestDocumentAutosave::offeredOnlyWhenNewerThanTheDocument()
{
    QFETCH(int, autosaveAge_s);
    QFETCH(bool, documentExists);
    QFETCH(bool, offered);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    const QString autosavePath = DocumentAutosave::autosavePathFor(doc);
    const QDateTime t0 = QDateTime::currentDateTimeUtc().addSecs(-3600);
    writePlain(autosavePath, kEdited);
    setModificationTime(autosavePath, t0.addSecs(-autosaveAge_s));
    if (documentExists) {
        writePlain(doc, kSaved);
        setModificationTime(doc, t0);
    }
    const auto found = DocumentAutosave::findRecovery(doc);
    QCOMPARE(found.has_value(), offered);
    DocumentAutosave autosave(
        doc, [] { return kSaved; }, 0ms);
    QVERIFY(autosave.lock());
    QCOMPARE(autosave.recovery().has_value(), offered);
    if (offered) {
        QCOMPARE(found->autosavePath, QFileInfo(autosavePath).absoluteFilePath());
        QCOMPARE(found->documentTime.isValid(), documentExists);
        QCOMPARE(autosave.readAutosave(), kEdited);
    }
}

void TestDocumentAutosave::cleanSaveAndDiscardRemoveTheAutosave()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    DocumentAutosave autosave(
        doc, [] { return kEdited; }, 0ms);
    QVERIFY(autosave.lock());
    autosave.setModified(true);
    QVERIFY(autosave.autosaveNow());
    QVERIFY(QFileInfo::exists(autosave.autosavePath()));
    writePlain(doc, kEdited); // the window saved the document
    autosave.documentSaved();
    QVERIFY(!QFileInfo::exists(autosave.autosavePath()));
    QVERIFY(!autosave.isModified());

    autosave.setModified(true);
    QVERIFY(autosave.autosaveNow());
    autosave.discardAutosave(); // closed without saving, user chose to discard
    QVERIFY(!QFileInfo::exists(autosave.autosavePath()));
    QVERIFY_THROWS_EXCEPTION(InputError, (void)autosave.readAutosave());
}

void TestDocumentAutosave::saveAsMovesTheLock()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString oldDoc = dir.filePath("old.json");
    const QString newDoc = dir.filePath("new.json");
    DocumentAutosave autosave(
        oldDoc, [] { return kEdited; }, 0ms);
    QVERIFY(autosave.lock());
    QVERIFY(autosave.autosaveNow());
    writePlain(newDoc, kEdited);
    QVERIFY(autosave.documentSavedAs(newDoc));
    QCOMPARE(autosave.documentPath(), QFileInfo(newDoc).absoluteFilePath());
    QVERIFY(!QFileInfo::exists(DocumentAutosave::autosavePathFor(oldDoc)));
    DocumentAutosave other(
        oldDoc, [] { return kSaved; }, 0ms);
    QVERIFY(other.lock()); // the old name is free again
    DocumentAutosave third(
        newDoc, [] { return kSaved; }, 0ms);
    QVERIFY(!third.lock());
}

void TestDocumentAutosave::recoveryAfterACrashRestoresTheEdits()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    writePlain(doc, kSaved);
    setModificationTime(doc, QDateTime::currentDateTimeUtc().addSecs(-60));
    writePlain(dir.filePath("edited.bin"), kEdited);

    QProcess helper; // the "first instance": edits, autosaves, then crashes
    QVERIFY2(startHolder(helper, doc, dir.filePath("edited.bin")), "helper did not autosave");
    QVERIFY(!DocumentAutosave::findRecovery(doc)); // still running: not ours to recover
    helper.kill();
    QVERIFY(helper.waitForFinished(10000));
    QVERIFY(QFileInfo::exists(DocumentAutosave::lockPathFor(doc))); // its lock stays behind

    // Next start: the stale lock is taken over and the edits are offered and restored.
    const auto found = DocumentAutosave::findRecovery(doc);
    QVERIFY(found.has_value());
    DocumentAutosave autosave(
        doc, [] { return kSaved; }, 0ms);
    QVERIFY2(autosave.lock(), qPrintable(autosave.lockOwner()));
    QVERIFY(autosave.recovery().has_value());
    QCOMPARE(autosave.readAutosave(), kEdited);
    QCOMPARE(readFile(doc), kSaved); // the document was never touched by the autosave
}

void TestDocumentAutosave::liveInstancePreventsRecovery()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString doc = dir.filePath("c.json");
    writePlain(doc, kSaved);
    setModificationTime(doc, QDateTime::currentDateTimeUtc().addSecs(-60));
    writePlain(dir.filePath("edited.bin"), kEdited);

    QProcess helper;
    QVERIFY2(startHolder(helper, doc, dir.filePath("edited.bin")), "helper did not autosave");
    QVERIFY(QFileInfo::exists(DocumentAutosave::autosavePathFor(doc)));
    QVERIFY(!DocumentAutosave::findRecovery(doc).has_value());
    DocumentAutosave second(
        doc, [] { return kSaved; }, 0ms);
    QVERIFY(!second.lock());
    QVERIFY2(second.lockOwner().contains(QString::number(helper.processId())),
             qPrintable(second.lockOwner()));
    QVERIFY(!second.recovery().has_value());

    helper.closeWriteChannel(); // clean exit of the other instance: lock released
    QVERIFY(helper.waitForFinished(10000));
    QCOMPARE(helper.exitCode(), 0);
    QVERIFY(DocumentAutosave::findRecovery(doc).has_value()); // it did not save: offer now
}

QTEST_GUILESS_MAIN(TestDocumentAutosave)
#include "tst_documentautosave.moc"
