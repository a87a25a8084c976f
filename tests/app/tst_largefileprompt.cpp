// The window asks before loading a file above Settings::largeFileThreshold_MiB(): the question
// names the file and its size in MiB, "no" keeps the current campaign and logs, "yes" loads it;
// it applies to openFile (menu, command line), the recent-files menu, drag and drop and the run
// files a campaign refers to; 0 never asks.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "LogDock.h"
#include "MainWindow.h"
#include "Settings.h"

#include <QAction>
#include <QDir>
#include <QDragEnterEvent>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

using namespace torsion;
using Topic = app::UserQuestion::Topic;

class TestLargeFilePrompt : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_small; ///< the current campaign (loaded without asking)
    QString m_large; ///< a campaign with one run file above 1 MiB
    QString m_largeRun;
    int m_settingsCount = 0;

    struct Prompter
    {
        QMessageBox::StandardButton answer = QMessageBox::No;
        QList<app::UserQuestion> asked;
        app::AskUser hook()
        {
            return [this](const app::UserQuestion &q) {
                asked.push_back(q);
                return q.topic == Topic::LargeFile ? answer : QMessageBox::Ok;
            };
        }
    };

    QString settingsFile()
    {
        return m_dir.filePath(QStringLiteral("s%1.ini").arg(++m_settingsCount));
    }

    static QString mib(const QString &path)
    {
        return QString::number(double(QFileInfo(path).size()) / (1024.0 * 1024.0), 'f', 1);
    }

    enum class Path { OpenFile, Drop };

    static void open(app::MainWindow &window, Path how, const QString &file)
    {
        switch (how) {
        case Path::OpenFile:
            window.openFile(file);
            break;
        case Path::Drop: {
            // As a real drag: the enter event makes the window the drop target, then the drop.
            QMimeData mime;
            mime.setUrls({QUrl::fromLocalFile(file)});
            QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton,
                                  Qt::NoModifier);
            QApplication::sendEvent(&window, &enter);
            QVERIFY(enter.isAccepted());
            QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&window, &drop);
            break;
        }
        }
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_small = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("small")), 1);
        core::DemoOptions big = test::smallDemoOptions(1);
        big.duration_s = 12.0; // one run-up of 12 s: about 2 MiB of pulse CSV
        m_large = core::writeDemoCampaign(m_dir.filePath(QStringLiteral("large")), big);
        QVERIFY(!m_small.isEmpty() && !m_large.isEmpty());
        m_largeRun = core::resolveRunPath(m_large, core::loadCampaign(m_large).runs.at(0));
        QVERIFY2(QFileInfo(m_largeRun).size() > 1024 * 1024,
                 qPrintable(QStringLiteral("%1 MiB").arg(mib(m_largeRun))));
        for (const core::CampaignRun &r : core::loadCampaign(m_small).runs)
            QVERIFY(QFileInfo(core::resolveRunPath(m_small, r)).size() <= 64 * 1024 * 1024);
    }

    void largeRunFileAsks_data()
    {
        QTest::addColumn<int>("how");
        QTest::addColumn<bool>("yes");
        QTest::newRow("open-no") << int(Path::OpenFile) << false;
        QTest::newRow("open-yes") << int(Path::OpenFile) << true;
        QTest::newRow("drop-no") << int(Path::Drop) << false;
        QTest::newRow("drop-yes") << int(Path::Drop) << true;
    }

    void largeRunFileAsks()
    {
        QFETCH(int, how);
        QFETCH(bool, yes);
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        Prompter prompt;
        prompt.answer = yes ? QMessageBox::Yes : QMessageBox::No;
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(m_small)); // the default limit (512 MiB) does not ask
        window.cancelAnalysis();
        QVERIFY(prompt.asked.isEmpty());
        const QByteArray current = window.document()->serialized();

        settings.setLargeFileThreshold_MiB(1);
        open(window, Path(how), m_largeRun);
        QCOMPARE(prompt.asked.size(), 1);
        const app::UserQuestion &q = prompt.asked.front();
        QCOMPARE(q.topic, Topic::LargeFile);
        QVERIFY(q.text.contains(QDir::toNativeSeparators(m_largeRun)));
        QVERIFY2(q.text.contains(mib(m_largeRun) + QStringLiteral(" MiB")), qPrintable(q.text));
        if (yes) {
            QCOMPARE(window.document()->path(), QFileInfo(m_largeRun).absoluteFilePath());
            QCOMPARE(window.document()->runCount(), 1);
        } else {
            QCOMPARE(window.document()->path(), QFileInfo(m_small).absoluteFilePath());
            QCOMPARE(window.document()->serialized(), current);
            QVERIFY(
                window.log()->text().contains(QStringLiteral("Loading %1 cancelled")
                                                  .arg(QFileInfo(m_largeRun).absoluteFilePath())));
        }
        window.cancelAnalysis();
    }

    void recentFilesMenuAsks()
    {
        app::Settings settings(settingsFile());
        settings.setRecentFiles({m_largeRun});
        settings.setLargeFileThreshold_MiB(1);
        app::MainWindow window(settings);
        Prompter prompt;
        window.setAskUser(prompt.hook());
        QAction *recent = nullptr;
        for (QAction *a : window.findChildren<QAction *>())
            if (a->text() == QDir::toNativeSeparators(m_largeRun))
                recent = a;
        QVERIFY(recent);
        recent->trigger();
        QCOMPARE(prompt.asked.size(), 1);
        QCOMPARE(prompt.asked.front().topic, Topic::LargeFile);
        QVERIFY(!window.document()->isOpen());
    }

    void campaignWithLargeRunsAsksBeforeReplacingTheCurrentOne()
    {
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        Prompter prompt;
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(m_small));
        window.cancelAnalysis();
        settings.setLargeFileThreshold_MiB(1);
        QVERIFY(!window.openFile(m_large)); // the campaign file is small, its run is not
        QCOMPARE(prompt.asked.size(), 1);
        QVERIFY(prompt.asked.front().text.contains(QDir::toNativeSeparators(m_largeRun)));
        QCOMPARE(window.document()->path(), QFileInfo(m_small).absoluteFilePath());
        QVERIFY(window.log()->text().contains(QStringLiteral("cancelled")));

        prompt.answer = QMessageBox::Yes;
        QVERIFY(window.openFile(m_large));
        window.cancelAnalysis();
        QCOMPARE(window.document()->path(), QFileInfo(m_large).absoluteFilePath());
        QCOMPARE(window.document()->runCount(), 1);
    }

    void zeroNeverAsks()
    {
        app::Settings settings(settingsFile());
        settings.setLargeFileThreshold_MiB(0);
        app::MainWindow window(settings);
        Prompter prompt;
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(m_largeRun));
        QVERIFY(prompt.asked.isEmpty());
        QCOMPARE(window.document()->path(), QFileInfo(m_largeRun).absoluteFilePath());
    }
};

QTEST_MAIN(TestLargeFilePrompt)
#include "tst_largefileprompt.moc"
