// The window's autosave, crash recovery and lock (docs/autosave.md): a killed instance's edits
// are offered and restored, declining removes the autosave, the modified flag follows the undo
// stack, a file edited by another instance opens read-only and is never written, saving and
// "save as" remove the autosave and move the lock, closing an edited campaign asks, a failed
// autosave is reported and leaves the file alone, and the demo campaign follows the same rules.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "LogDock.h"
#include "MainWindow.h"
#include "ModelDock.h"
#include "Settings.h"
#include "TestCompare.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/project/DocumentAutosave.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftModelTableModel.h>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <map>
#include <memory>

using namespace torsion;
using Field = app::CampaignDocument::RunField;
using Topic = app::UserQuestion::Topic;
using core::DocumentAutosave;

namespace {

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Answers the window's questions by topic and records them (Cancel for unexpected topics).
struct Prompter
{
    std::map<Topic, QMessageBox::StandardButton> answers;
    QList<app::UserQuestion> asked;

    app::AskUser hook()
    {
        return [this](const app::UserQuestion &q) {
            asked.push_back(q);
            const auto it = answers.find(q.topic);
            return it != answers.end() ? it->second : QMessageBox::Cancel;
        };
    }
    [[nodiscard]] QList<app::UserQuestion> about(Topic topic) const
    {
        QList<app::UserQuestion> out;
        for (const app::UserQuestion &q : asked)
            if (q.topic == topic)
                out.push_back(q);
        return out;
    }
};

bool edit(app::MainWindow &window, int row, Field field, const QVariant &value)
{
    app::CampaignDocument *doc = window.document();
    return doc->push(std::make_unique<app::SetRunFieldCommand>(doc, row, field, value));
}

} // namespace

class TestWindowAutosave : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign; ///< the small campaign every test copies (same folder: runs resolve)
    int m_settingsCount = 0;

    /// A copy of the small campaign under a new name beside it (so its run paths resolve).
    QString freshCampaign(const QString &name)
    {
        const QString path = QFileInfo(m_campaign).dir().filePath(name + QStringLiteral(".json"));
        QFile::remove(path);
        if (!QFile::copy(m_campaign, path))
            return {};
        // File times tick coarsely (a few ms): date the copy back so that an autosave written
        // right after it is strictly newer, as one written by a real session would be.
        QFile f(path);
        if (!f.open(QIODevice::ReadWrite) ||
            !f.setFileTime(QDateTime::currentDateTimeUtc().addSecs(-60),
                           QFileDevice::FileModificationTime))
            return {};
        return path;
    }
    QString settingsFile()
    {
        return m_dir.filePath(QStringLiteral("s%1.ini").arg(++m_settingsCount));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setStyle(QStringLiteral("Fusion"));
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("small")));
        QVERIFY(!m_campaign.isEmpty());
    }

    void recoveryAfterKilledInstanceRestoresTheEdits()
    {
        const QString campaign = freshCampaign(QStringLiteral("crash"));
        QVERIFY(!campaign.isEmpty());
        const QByteArray before = readFile(campaign);
        const core::Campaign original = core::loadCampaign(campaign);
        QVERIFY(original.runs.at(1).included);

        QProcess helper; // the first instance: edits, autosaves, then is killed (the crash)
        helper.start(QStringLiteral(TORSION_WINDOW_HELPER), {settingsFile(), campaign});
        QVERIFY(helper.waitForStarted());
        QVERIFY2(helper.waitForReadyRead(120000), helper.readAllStandardError().constData());
        QCOMPARE(helper.readAllStandardOutput().trimmed(), QByteArray("ready"));
        helper.kill();
        QVERIFY(helper.waitForFinished());

        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        QCOMPARE(readFile(campaign), before); // the crashed instance never wrote the file
        QVERIFY(QFile::exists(autosavePath));
        QVERIFY(QFile::exists(DocumentAutosave::lockPathFor(campaign))); // stale lock left

        Prompter prompt;
        prompt.answers[Topic::RestoreAutosave] = QMessageBox::Yes;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QCOMPARE(prompt.about(Topic::RestoreAutosave).size(), 1);
        QVERIFY(prompt.about(Topic::RestoreAutosave)
                    .front()
                    .text.contains(QFileInfo(campaign).fileName()));
        QVERIFY(prompt.about(Topic::LockedElsewhere).isEmpty()); // the dead lock was taken over
        QVERIFY(!window.isReadOnly());

        const app::CampaignDocument *doc = window.document();
        QCOMPARE(doc->runCount(), int(original.runs.size()));
        QCOMPARE(doc->run(1).included, false);
        QCOMPARE(QString::fromStdString(doc->run(0).notes),
                 QStringLiteral("edited before the crash"));
        QVERIFY(window.isWindowModified());
        QVERIFY(!window.document()->undoStack()->isClean());
        QVERIFY(window.autosave()->isLocked());
        QVERIFY(window.autosave()->isModified());
        QCOMPARE(readFile(campaign), before); // restoring is not saving
        QVERIFY(QFile::exists(autosavePath)); // kept until saved or discarded

        // The restored edits are the document: saving writes them and removes the autosave.
        QVERIFY(window.saveCampaign());
        const core::Campaign saved = core::loadCampaign(campaign);
        QCOMPARE(saved.runs.at(1).included, false);
        QCOMPARE(saved.runs.at(0).notes, std::string("edited before the crash"));
        QVERIFY(!QFile::exists(autosavePath));
        QVERIFY(!window.isWindowModified());
    }

    void declinedRecoveryRemovesTheAutosave()
    {
        const QString campaign = freshCampaign(QStringLiteral("declined"));
        const QByteArray before = readFile(campaign);
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        {
            app::Settings settings(settingsFile());
            app::MainWindow window(settings);
            Prompter prompt;
            window.setAskUser(prompt.hook());
            QVERIFY(window.openFile(campaign));
            window.cancelAnalysis();
            QVERIFY(edit(window, 0, Field::Notes, QStringLiteral("discard me")));
            QVERIFY(window.autosaveNow());
        } // destroyed without closing: what a crash leaves behind
        QCOMPARE(core::parseCampaign(readFile(autosavePath), campaign).runs.at(0).notes,
                 std::string("discard me"));

        Prompter prompt;
        prompt.answers[Topic::RestoreAutosave] = QMessageBox::No;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QCOMPARE(prompt.about(Topic::RestoreAutosave).size(), 1);
        QVERIFY(!QFile::exists(autosavePath));
        QCOMPARE(window.document()->run(0).notes, core::loadCampaign(campaign).runs.at(0).notes);
        QCOMPARE(window.document()->serialized(),
                 core::serializeCampaign(core::loadCampaign(campaign)));
        QVERIFY(!window.isWindowModified());
        QCOMPARE(readFile(campaign), before);
    }

    void unreadableAutosaveIsKeptAndTheFileOpens()
    {
        const QString campaign = freshCampaign(QStringLiteral("damaged"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        {
            QFile f(autosavePath);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{ \"format\": \"torsionbench-campaign\", truncated");
            QVERIFY(f.flush()); // before setting the time, which a later write would change
            QVERIFY(f.setFileTime(QDateTime::currentDateTimeUtc().addSecs(5),
                                  QFileDevice::FileModificationTime));
        }
        const QByteArray damaged = readFile(autosavePath);
        Prompter prompt;
        prompt.answers[Topic::RestoreAutosave] = QMessageBox::Yes;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QCOMPARE(prompt.about(Topic::RestoreAutosave).size(), 1);
        QCOMPARE(window.document()->serialized(),
                 core::serializeCampaign(core::loadCampaign(campaign)));
        QVERIFY(!window.isWindowModified());
        QVERIFY(window.log()->text().contains(QStringLiteral("Cannot restore the autosave")));
        QVERIFY(window.close());
        QCOMPARE(readFile(autosavePath), damaged); // not this window's to delete
    }

    void modifiedFollowsUndoRedoAndTheTimerAutosaves()
    {
        const QString campaign = freshCampaign(QStringLiteral("undo"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        app::Settings settings(settingsFile());
        settings.setAutosaveInterval_s(1);
        app::MainWindow window(settings);
        Prompter prompt;
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QVERIFY(window.windowTitle().contains(QStringLiteral("[*]")));
        QVERIFY(!window.isWindowModified());
        QVERIFY(!window.autosaveTimer().isActive());

        QVERIFY(edit(window, 1, Field::Included, false));
        QVERIFY(window.isWindowModified());
        QVERIFY(window.autosave()->isModified());
        QVERIFY(window.autosaveTimer().isActive());
        QCOMPARE(window.autosaveTimer().interval(), 1000);
        // The periodic autosave writes the edited campaign beside the file.
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosavePath), 10000);
        QCOMPARE(core::parseCampaign(readFile(autosavePath), campaign).runs.at(1).included, false);

        QUndoStack *undo = window.document()->undoStack();
        undo->undo();
        QCOMPARE(window.document()->run(1).included, true);
        QVERIFY(!window.isWindowModified());
        QVERIFY(!window.autosave()->isModified());
        QVERIFY(!window.autosaveTimer().isActive());
        undo->redo();
        QCOMPARE(window.document()->run(1).included, false);
        QVERIFY(window.isWindowModified());
        QVERIFY(window.autosaveTimer().isActive());
        undo->undo();
        QVERIFY(!window.isWindowModified());

        // Clean again: closing asks nothing and drops the now obsolete autosave.
        QVERIFY(window.close());
        QVERIFY(prompt.about(Topic::UnsavedChanges).isEmpty());
        QVERIFY(!QFile::exists(autosavePath));

        // Interval 0: no periodic autosave.
        settings.setAutosaveInterval_s(0);
        app::MainWindow second(settings);
        second.setAskUser(prompt.hook());
        QVERIFY(second.openFile(campaign));
        second.cancelAnalysis();
        QVERIFY(edit(second, 0, Field::Notes, QStringLiteral("x")));
        QVERIFY(second.isWindowModified());
        QVERIFY(!second.autosaveTimer().isActive());
    }

    void fileEditedByAnotherInstanceOpensReadOnly()
    {
        const QString campaign = freshCampaign(QStringLiteral("shared"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        const QByteArray before = readFile(campaign);

        QProcess helper; // another running instance that edits the file and stays open
        helper.start(QStringLiteral(TORSION_WINDOW_HELPER), {settingsFile(), campaign});
        QVERIFY(helper.waitForStarted());
        QVERIFY2(helper.waitForReadyRead(120000), helper.readAllStandardError().constData());
        QCOMPARE(helper.readAllStandardOutput().trimmed(), QByteArray("ready"));
        const QByteArray theirAutosave = readFile(autosavePath);
        QVERIFY(!theirAutosave.isEmpty());

        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QVERIFY(window.isReadOnly());
        QVERIFY(!window.autosave()->isLocked());
        QVERIFY(prompt.about(Topic::RestoreAutosave).isEmpty()); // their work, not a crash
        QCOMPARE(prompt.about(Topic::LockedElsewhere).size(), 1);
        QVERIFY(prompt.about(Topic::LockedElsewhere)
                    .front()
                    .text.contains(QStringLiteral("pid %1").arg(helper.processId())));
        QVERIFY(window.windowTitle().contains(QStringLiteral("read-only")));
        QCOMPARE(window.document()->run(1).included, true); // the file's content

        QVERIFY(!edit(window, 1, Field::Included, false)); // edits are refused
        QCOMPARE(window.document()->run(1).included, true);
        QVERIFY(!window.isWindowModified());
        QVERIFY(!window.autosaveNow());
        QVERIFY(!window.saveCampaignAs(campaign)); // never over the other instance's file
        QVERIFY(prompt.about(Topic::Error)
                    .front()
                    .text.contains(QStringLiteral("pid %1").arg(helper.processId())));
        QCOMPARE(readFile(campaign), before);
        QCOMPARE(readFile(autosavePath), theirAutosave);

        helper.closeWriteChannel();
        QVERIFY(helper.waitForFinished());
        QCOMPARE(helper.exitCode(), 0);
    }

    void secondWindowOfThisInstanceDoesNotGetTheLock()
    {
        const QString campaign = freshCampaign(QStringLiteral("twice"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        const QByteArray before = readFile(campaign);
        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow first(settings);
        first.setAskUser(prompt.hook());
        QVERIFY(first.openFile(campaign));
        first.cancelAnalysis();
        QVERIFY(edit(first, 0, Field::Notes, QStringLiteral("first window")));
        QVERIFY(first.autosaveNow());
        const QByteArray firstAutosave = readFile(autosavePath);

        app::MainWindow second(settings);
        second.setAskUser(prompt.hook());
        QVERIFY(second.openFile(campaign));
        second.cancelAnalysis();
        QVERIFY(second.isReadOnly());
        QCOMPARE(prompt.about(Topic::LockedElsewhere).size(), 1);
        QVERIFY(
            prompt.about(Topic::LockedElsewhere)
                .front()
                .text.contains(QStringLiteral("pid %1").arg(QCoreApplication::applicationPid())));
        QVERIFY(!edit(second, 0, Field::Notes, QStringLiteral("second window")));
        QVERIFY(!second.autosaveNow());
        QCOMPARE(readFile(campaign), before);
        QCOMPARE(readFile(autosavePath), firstAutosave);
        QVERIFY(first.autosave()->isLocked()); // still the first window's
    }

    void savingRemovesTheAutosaveAndSaveAsMovesTheLock()
    {
        const QString campaign = freshCampaign(QStringLiteral("save"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QVERIFY(edit(window, 0, Field::Notes, QStringLiteral("saved note")));
        QVERIFY(window.autosaveNow());
        QVERIFY(QFile::exists(autosavePath));

        QVERIFY(window.saveCampaign());
        QVERIFY(!QFile::exists(autosavePath));
        QVERIFY(!window.isWindowModified());
        QVERIFY(!window.autosave()->isModified());
        QCOMPARE(readFile(campaign), window.document()->serialized());
        QCOMPARE(core::loadCampaign(campaign).runs.at(0).notes, std::string("saved note"));
        const QByteArray saved = readFile(campaign);

        // Save as into another folder: the copy's run paths still name the run files, the lock
        // moves with the document, the old file stays as saved.
        QVERIFY(edit(window, 1, Field::Included, false));
        QVERIFY(window.autosaveNow());
        const QString copy = m_dir.filePath(QStringLiteral("elsewhere/copy.json"));
        QVERIFY(QDir().mkpath(QFileInfo(copy).absolutePath()));
        QVERIFY(window.saveCampaignAs(copy));
        const core::Campaign reloaded = core::loadCampaign(copy); // throws if a run is missing
        QCOMPARE(reloaded.runs.at(1).included, false);
        QCOMPARE(reloaded.runs.at(0).notes, std::string("saved note"));
        QCOMPARE(window.document()->path(), QFileInfo(copy).absoluteFilePath());
        QCOMPARE(window.autosave()->documentPath(), QFileInfo(copy).absoluteFilePath());
        QVERIFY(window.autosave()->isLocked());
        QVERIFY(QFile::exists(DocumentAutosave::lockPathFor(copy)));
        QVERIFY(!QFile::exists(DocumentAutosave::lockPathFor(campaign)));
        QVERIFY(!QFile::exists(autosavePath));
        QVERIFY(!window.isWindowModified());
        QCOMPARE(readFile(campaign), saved);
        QCOMPARE(QFileInfo(window.document()->runPath(0)).absoluteFilePath(),
                 core::resolveRunPath(campaign, core::loadCampaign(campaign).runs.at(0)));
    }

    void savingKeepsAnEditedShaftLineModel()
    {
        const QString campaign = freshCampaign(QStringLiteral("model"));
        QCOMPARE(core::loadCampaign(campaign).model, std::string("default"));
        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        const double inertia = window.document()->model().stations.at(0).inertia_kg_m2 * 1.25;
        QVERIFY(window.document()->push(std::make_unique<app::SetModelValueCommand>(
            window.document(), core::ModelQuantity::StationInertia, 0, inertia)));
        TORSION_COMPARE_NEAR(window.document()->model().stations.at(0).inertia_kg_m2, inertia, 0.0,
                             1e-12);
        QVERIFY(window.isWindowModified());
        QVERIFY(window.document()->isModelEdited());

        QVERIFY(window.saveCampaign());
        const core::Campaign saved = core::loadCampaign(campaign);
        QCOMPARE(saved.model, std::string("model.model.json"));
        const QString modelFile =
            QFileInfo(campaign).dir().filePath(QStringLiteral("model.model.json"));
        TORSION_COMPARE_NEAR(core::loadModelFile(modelFile).stations.at(0).inertia_kg_m2, inertia,
                             0.0, 1e-12);
        QVERIFY(!window.document()->isModelEdited());
        QVERIFY(!window.isWindowModified());

        // Save as elsewhere without further edits: the copy still finds its model file.
        const QString copy = m_dir.filePath(QStringLiteral("model-copy/copy.json"));
        QVERIFY(QDir().mkpath(QFileInfo(copy).absolutePath()));
        QVERIFY(window.saveCampaignAs(copy));
        QVERIFY(window.close());
        app::MainWindow reopened(settings);
        reopened.setAskUser(prompt.hook());
        QVERIFY(reopened.openFile(copy));
        reopened.cancelAnalysis();
        TORSION_COMPARE_NEAR(reopened.document()->model().stations.at(0).inertia_kg_m2, inertia,
                             0.0, 1e-12);
        QCOMPARE(reopened.document()->runCount(), int(saved.runs.size()));
    }

    void recoveryRestoresAnEditedModel()
    {
        const QString campaign = freshCampaign(QStringLiteral("model-crash"));
        double inertia = 0.0;
        {
            app::Settings settings(settingsFile());
            app::MainWindow window(settings);
            Prompter prompt;
            window.setAskUser(prompt.hook());
            QVERIFY(window.openFile(campaign));
            window.cancelAnalysis();
            inertia = window.document()->model().stations.at(0).inertia_kg_m2 * 0.8;
            QVERIFY(window.document()->push(std::make_unique<app::SetModelValueCommand>(
                window.document(), core::ModelQuantity::StationInertia, 0, inertia)));
            QVERIFY(edit(window, 0, Field::Notes, QStringLiteral("with the model")));
            QVERIFY(window.autosaveNow());
        } // the crash
        const QByteArray before = readFile(campaign);

        Prompter prompt;
        prompt.answers[Topic::RestoreAutosave] = QMessageBox::Yes;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QCOMPARE(prompt.about(Topic::RestoreAutosave).size(), 1);
        TORSION_COMPARE_NEAR(window.document()->model().stations.at(0).inertia_kg_m2, inertia, 0.0,
                             1e-12);
        TORSION_COMPARE_NEAR(window.modelDock()
                                 ->modelView()
                                 ->tableModel()
                                 ->shaftModel()
                                 .stations.at(0)
                                 .inertia_kg_m2,
                             inertia, 0.0, 1e-12);
        QVERIFY(window.document()->isModelEdited());
        QCOMPARE(window.document()->run(0).notes, std::string("with the model"));
        QVERIFY(window.isWindowModified());
        QCOMPARE(readFile(campaign), before);

        QVERIFY(window.saveCampaign()); // the recovered model is saved with the campaign
        const QString modelFile =
            QFileInfo(campaign).dir().filePath(QStringLiteral("model-crash.model.json"));
        QCOMPARE(core::loadCampaign(campaign).model, std::string("model-crash.model.json"));
        TORSION_COMPARE_NEAR(core::loadModelFile(modelFile).stations.at(0).inertia_kg_m2, inertia,
                             0.0, 1e-12);
    }

    void closingAnEditedCampaignAsks_data()
    {
        QTest::addColumn<int>("answer");
        QTest::addColumn<bool>("closes");
        QTest::addColumn<bool>("fileHasTheEdit");
        QTest::addColumn<bool>("autosaveKept");
        QTest::newRow("cancel") << int(QMessageBox::Cancel) << false << false << true;
        QTest::newRow("discard") << int(QMessageBox::Discard) << true << false << false;
        QTest::newRow("save") << int(QMessageBox::Save) << true << true << false;
    }

    void closingAnEditedCampaignAsks()
    {
        QFETCH(int, answer);
        QFETCH(bool, closes);
        QFETCH(bool, fileHasTheEdit);
        QFETCH(bool, autosaveKept);
        const QString campaign =
            freshCampaign(QStringLiteral("close-%1").arg(QTest::currentDataTag()));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        const QByteArray before = readFile(campaign);
        Prompter prompt;
        prompt.answers[Topic::UnsavedChanges] = QMessageBox::StandardButton(answer);
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        window.show();
        QVERIFY(edit(window, 1, Field::Included, false));
        QVERIFY(window.autosaveNow());

        QCOMPARE(window.close(), closes);
        QCOMPARE(prompt.about(Topic::UnsavedChanges).size(), 1);
        QCOMPARE(prompt.about(Topic::UnsavedChanges).front().buttons,
                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
        QCOMPARE(window.isVisible(), !closes);
        if (answer != QMessageBox::Discard)
            QCOMPARE(window.isWindowModified(), !closes);
        QCOMPARE(window.autosave() != nullptr, !closes); // a closed window releases the lock
        QCOMPARE(QFile::exists(DocumentAutosave::lockPathFor(campaign)), !closes);
        QCOMPARE(QFile::exists(autosavePath), autosaveKept);
        if (fileHasTheEdit)
            QCOMPARE(core::loadCampaign(campaign).runs.at(1).included, false);
        else
            QCOMPARE(readFile(campaign), before);
    }

    void failedAutosaveIsReportedAndLeavesTheFile()
    {
        const QString campaign = freshCampaign(QStringLiteral("failing"));
        const QString autosavePath = DocumentAutosave::autosavePathFor(campaign);
        const QByteArray before = readFile(campaign);
        QVERIFY(QDir().mkpath(autosavePath)); // a folder in the way of the autosave file
        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow window(settings);
        window.setAskUser(prompt.hook());
        QVERIFY(window.openFile(campaign));
        window.cancelAnalysis();
        QVERIFY(prompt.about(Topic::RestoreAutosave).isEmpty());
        QVERIFY(edit(window, 1, Field::Included, false));
        QVERIFY(!window.autosaveNow());
        const QString error = window.autosave()->lastError();
        QVERIFY(!error.isEmpty());
        QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Autosave failed")));
        QVERIFY(window.statusBar()->currentMessage().contains(error));
        QVERIFY(window.log()->text().contains(QStringLiteral("Autosave failed: ") + error));
        QCOMPARE(readFile(campaign), before);
        QVERIFY(QFileInfo(autosavePath).isDir());
        QVERIFY(window.isWindowModified()); // the edit is still only in the window
    }

    void demoCampaignIsLockedAndNotRegeneratedUnderAnEditor()
    {
        const QString demoDir =
            QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                .filePath(QStringLiteral("demo"));
        QDir(demoDir).removeRecursively();
        const QString demo = QDir(demoDir).filePath(core::demoCampaignFileName());
        Prompter prompt;
        app::Settings settings(settingsFile());
        app::MainWindow first(settings);
        first.setAskUser(prompt.hook());
        first.setDemoOptions(test::smallDemoOptions());
        QSignalSpy shown(&first, &app::MainWindow::campaignShown);
        first.openDemo();
        QVERIFY(shown.wait(120000));
        first.cancelAnalysis();
        QCOMPARE(first.document()->path(), QFileInfo(demo).absoluteFilePath());
        QVERIFY(first.autosave()->isLocked());
        QVERIFY(edit(first, 0, Field::Notes, QStringLiteral("demo edit")));
        QVERIFY(first.autosaveNow());
        const QByteArray demoBytes = readFile(demo);

        // A second window asking for the (full, different) demo must not regenerate the file
        // the first one edits: it opens it as it is, read-only.
        app::MainWindow second(settings);
        second.setAskUser(prompt.hook());
        QSignalSpy secondShown(&second, &app::MainWindow::campaignShown);
        second.openDemo();
        QTRY_COMPARE_WITH_TIMEOUT(secondShown.count(), 1, 120000);
        second.cancelAnalysis();
        QVERIFY(second.isReadOnly());
        QCOMPARE(readFile(demo), demoBytes);

        // Saving into the demo (regenerated data) is refused; the edits stay in the window.
        QVERIFY(!first.saveCampaignAs(demo));
        QCOMPARE(readFile(demo), demoBytes);
        QVERIFY(first.isWindowModified());
        QCOMPARE(core::parseCampaign(readFile(DocumentAutosave::autosavePathFor(demo)), demo)
                     .runs.at(0)
                     .notes,
                 std::string("demo edit"));
    }
};

QTEST_MAIN(TestWindowAutosave)
#include "tst_windowautosave.moc"
