// Crash-safe saving (SafeSave.h): a failed or killed save never damages the previous file.

#include <torsion/core/Error.h>
#include <torsion/core/project/SafeSave.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

using namespace torsion::core;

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

/// A recognisable payload: every line says which version and line it is, so that a torn file
/// (half old, half new, or cut short) cannot look like either version.
QByteArray payload(char version, int lines)
{
    QByteArray out;
    out.reserve(lines * 40);
    for (int i = 0; i < lines; ++i)
        out += QByteArray("version ") + version + " line " + QByteArray::number(i) +
               " ....................\n";
    return out;
}

/// Lowers this process's file size limit for one scope: writes beyond it fail with EFBIG,
/// a real mid-file write failure that works even for root (unlike a read-only folder).
class FileSizeLimit
{
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        m_ok = getrlimit(RLIMIT_FSIZE, &m_old) == 0;
        m_oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = m_old;
        limit.rlim_cur = bytes;
        m_ok = m_ok && setrlimit(RLIMIT_FSIZE, &limit) == 0;
    }
    ~FileSizeLimit()
    {
        setrlimit(RLIMIT_FSIZE, &m_old);
        std::signal(SIGXFSZ, m_oldHandler);
    }
    FileSizeLimit(const FileSizeLimit &) = delete;
    FileSizeLimit &operator=(const FileSizeLimit &) = delete;
    [[nodiscard]] bool ok() const { return m_ok; }

private:
    rlimit m_old{};
    void (*m_oldHandler)(int) = nullptr;
    bool m_ok = false;
};

QStringList strayFiles(const QDir &dir, const QString &keep)
{
    QStringList names = dir.entryList(QDir::Files | QDir::Hidden);
    names.removeAll(keep);
    return names;
}

} // namespace

class TestSafeSave : public QObject
{
    Q_OBJECT

private slots:
    void replacesTheWholeFile_data();
    void replacesTheWholeFile();
    void failedWriteLeavesPreviousFileByteIdentical();
    void readOnlyFolderLeavesPreviousFile();
    void folderInTheWayIsRefused();
    void killedSaveLeavesOldOrNewFileWhole();
};

void TestSafeSave::replacesTheWholeFile_data()
{
    QTest::addColumn<int>("oldLines");
    QTest::addColumn<int>("newLines");
    QTest::newRow("longer") << 10 << 1000;
    QTest::newRow("shorter") << 1000 << 10;
    QTest::newRow("new file") << 0 << 50;
    QTest::newRow("empty") << 20 << 0;
}

void TestSafeSave::replacesTheWholeFile()
{
    QFETCH(int, oldLines);
    QFETCH(int, newLines);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("campaign.json");
    if (oldLines > 0)
        writePlain(path, payload('A', oldLines));
    const QByteArray next = payload('B', newLines);
    writeFileAtomically(path, next, "campaign file");
    QCOMPARE(readFile(path), next);
    QCOMPARE(strayFiles(QDir(dir.path()), "campaign.json"), QStringList());
}

void TestSafeSave::failedWriteLeavesPreviousFileByteIdentical()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("campaign.json");
    const QByteArray old = payload('A', 100); // ~4 kB: below the limit
    writePlain(path, old);
    const QByteArray big = payload('B', 20000); // ~800 kB: the write fails part-way
    bool threw = false;
    {
        FileSizeLimit limit(64 * 1024);
        QVERIFY2(limit.ok(), "cannot lower RLIMIT_FSIZE");
        try {
            writeFileAtomically(path, big, "campaign file");
        } catch (const InputError &e) {
            threw = true;
            QCOMPARE(e.location().file, path.toStdString());
            QVERIFY2(std::string(e.what()).find("campaign file") != std::string::npos, e.what());
            QVERIFY2(std::string(e.what()).find("previous file is unchanged") != std::string::npos,
                     e.what());
        }
    }
    QVERIFY2(threw, "a write beyond the file size limit must fail");
    QCOMPARE(readFile(path), old);
    QCOMPARE(strayFiles(QDir(dir.path()), "campaign.json"), QStringList());
}

void TestSafeSave::readOnlyFolderLeavesPreviousFile()
{
    if (::geteuid() == 0)
        QSKIP("running as root: permissions do not stop root (the file-size-limit test covers "
              "the failure path)");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("model.json");
    const QByteArray old = payload('A', 10);
    writePlain(path, old);
    QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
    QVERIFY_THROWS_EXCEPTION(InputError, writeFileAtomically(path, payload('B', 10), "model"));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QCOMPARE(readFile(path), old);
}

void TestSafeSave::folderInTheWayIsRefused()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("run.csv");
    QVERIFY(QDir(dir.path()).mkdir("run.csv"));
    writePlain(path + "/inside.txt", "keep me");
    QVERIFY_THROWS_EXCEPTION(InputError, writeFileAtomically(path, "x", "run file"));
    QVERIFY(QFileInfo(path).isDir());
    QCOMPARE(readFile(path + "/inside.txt"), QByteArray("keep me"));
}

void TestSafeSave::killedSaveLeavesOldOrNewFileWhole()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString target = dir.filePath("campaign.json");
    const QByteArray a = payload('A', 60000); // ~2.4 MB each: a save takes milliseconds
    const QByteArray b = payload('B', 50000);
    writePlain(dir.filePath("a.bin"), a);
    writePlain(dir.filePath("b.bin"), b);
    writePlain(target, a);

    QRandomGenerator random(20261213); // fixed seed: same kill delays every run
    int sawA = 0;
    int sawB = 0;
    constexpr int kills = 12;
    for (int i = 0; i < kills; ++i) {
        QProcess helper;
        helper.start(QStringLiteral(TORSION_SAVE_HELPER),
                     {"save-loop", target, dir.filePath("a.bin"), dir.filePath("b.bin")});
        QVERIFY2(helper.waitForStarted(10000), qPrintable(helper.errorString()));
        QVERIFY2(helper.waitForReadyRead(20000), "helper did not start saving");
        QThread::msleep(random.bounded(1, 120));
        helper.kill(); // SIGKILL: no cleanup, no destructors
        QVERIFY(helper.waitForFinished(10000));
        QCOMPARE(helper.exitStatus(), QProcess::CrashExit);

        const QByteArray now = readFile(target);
        const bool isA = now == a;
        const bool isB = now == b;
        QVERIFY2(isA || isB, qPrintable(QStringLiteral("kill %1: the file is neither the old "
                                                       "nor the new version (%2 bytes)")
                                            .arg(i)
                                            .arg(now.size())));
        sawA += isA ? 1 : 0;
        sawB += isB ? 1 : 0;
        // A kill between create and rename may leave QSaveFile's temporary: remove it so the
        // next round starts clean (the user would see "campaign.json.XXXXXX").
        for (const QString &stray :
             QDir(dir.path()).entryList({"campaign.json.*"}, QDir::Files | QDir::Hidden))
            QFile::remove(dir.filePath(stray));
    }
    qInfo("after %d kills: old version %d times, new version %d times, never torn", kills, sawA,
          sawB);
}

QTEST_GUILESS_MAIN(TestSafeSave)
#include "tst_safesave.moc"
