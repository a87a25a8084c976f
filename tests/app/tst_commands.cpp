// Undo/redo: run include/exclude, notes (merged while typing), viscosity override and model
// values round-trip through the QUndoStack; the clean state follows save and undo.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "Commands.h"

#include <torsion/widgets/ShaftModelTableModel.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace torsion;
using Field = app::CampaignDocument::RunField;

class TestCommands : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")));
    }

    void runEditsRoundTrip_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<QVariant>("value");
        QTest::newRow("exclude") << int(Field::Included) << QVariant(false);
        QTest::newRow("notes") << int(Field::Notes) << QVariant(QStringLiteral("tape re-glued"));
        QTest::newRow("viscosity") << int(Field::ViscosityOverride) << QVariant(0.12);
        QTest::newRow("inertia") << int(Field::InertiaOverride) << QVariant(0.0311);
    }

    void runEditsRoundTrip()
    {
        QFETCH(int, field);
        QFETCH(QVariant, value);
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const auto f = static_cast<Field>(field);
        const QVariant before = doc.runField(1, f);
        const QVariant otherBefore = doc.runField(0, f);
        QSignalSpy changed(&doc, &app::CampaignDocument::runChanged);
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->push(new app::SetRunFieldCommand(&doc, 1, f, value));
        QCOMPARE(doc.runField(1, f), value);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.takeFirst().at(0).toInt(), 1);
        QVERIFY(!doc.undoStack()->isClean());
        doc.undoStack()->undo();
        QCOMPARE(doc.runField(1, f), before);
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->redo();
        QCOMPARE(doc.runField(1, f), value);
        QCOMPARE(doc.runField(0, f), otherBefore); // the other run is untouched
    }

    void typingNotesMergesIntoOneUndoStep()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const QString before = doc.runField(0, Field::Notes).toString();
        for (const char *text : {"t", "ta", "tap", "tape"})
            doc.undoStack()->push(
                new app::SetRunFieldCommand(&doc, 0, Field::Notes, QString::fromLatin1(text)));
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.runField(0, Field::Notes).toString(), QStringLiteral("tape"));
        doc.undoStack()->undo();
        QCOMPARE(doc.runField(0, Field::Notes).toString(), before);
    }

    void savedEditsPersistAndMarkClean()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        doc.undoStack()->push(new app::SetRunFieldCommand(&doc, 0, Field::Included, false));
        const QString copy = m_dir.filePath(QStringLiteral("c/copy.json"));
        doc.save(copy);
        QVERIFY(doc.undoStack()->isClean());
        app::CampaignDocument reopened;
        reopened.openCampaign(copy);
        QCOMPARE(reopened.run(0).included, false);
        QCOMPARE(reopened.run(1).included, true);
    }

    void modelValueRoundTrip()
    {
        widgets::ShaftModelData m;
        m.stations = {{QStringLiteral("pulley"), 0.017, 0.0}, {QStringLiteral("cyl 1"), 0.05, 2.0}};
        m.shafts = {{1.1e6, 0.0}};
        m.ringInertia_kg_m2 = 0.032;
        m.damperStiffness_Nm_per_rad = 3e4;
        m.damperDamping_Nms_per_rad = 2e3;
        widgets::ShaftModelTableModel table;
        table.setShaftModel(m);
        QUndoStack stack;
        stack.push(new app::SetModelValueCommand(
            &table, 2, widgets::ShaftModelTableModel::InertiaColumn, 0.06));
        QCOMPARE(table.shaftModel().stations[1].inertia_kg_m2, 0.06);
        stack.push(new app::SetModelValueCommand(
            &table, 0, widgets::ShaftModelTableModel::StiffnessColumn, 2.5e4));
        QCOMPARE(table.shaftModel().damperStiffness_Nm_per_rad, 2.5e4);
        stack.undo();
        stack.undo();
        QCOMPARE(table.shaftModel().stations[1].inertia_kg_m2, 0.05);
        QCOMPARE(table.shaftModel().damperStiffness_Nm_per_rad, 3e4);
        stack.redo();
        QCOMPARE(table.shaftModel().stations[1].inertia_kg_m2, 0.06);
        QVERIFY(stack.text(0).contains(QStringLiteral("cyl 1")));
    }
};

QTEST_GUILESS_MAIN(TestCommands)
#include "tst_commands.moc"
