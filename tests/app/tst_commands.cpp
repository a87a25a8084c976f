// Undo/redo: run include/exclude, notes (merged while typing), viscosity override and every
// editable model value round-trip through the QUndoStack (undo gives back the model file's
// bytes, a fluid-law damper included); the clean state follows save and undo; read-only
// documents and invalid values change nothing.
#include "AppTestSupport.h"
#include "TestCompare.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "FigureCommands.h"
#include "ModelDock.h"

#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftModelTableModel.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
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
    QString m_fluidCampaign; ///< m_campaign with the built-in engine's damper on a fluid law

    /// Writes `json` into the campaign folder as `name`; empty on failure.
    QString writeBeside(const QString &name, const QByteArray &json)
    {
        const QString path = m_dir.filePath(QStringLiteral("c/") + name);
        QFile f(path);
        return f.open(QIODevice::WriteOnly) && f.write(json) == json.size() ? path : QString();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")));
        // The built-in engine with ring No.02-S in fluid No.02 (Maxwell, DOMAIN.md section 3)
        // instead of constant k, c.
        QJsonObject model =
            QJsonDocument::fromJson(core::modelToJson(core::defaultCrankshaftModel())).object();
        QJsonObject damper{{QStringLiteral("station"), QStringLiteral("damper casing")}};
        damper[QStringLiteral("fluid_model")] =
            QJsonObject{{QStringLiteral("ring"), QStringLiteral("No.02-S")},
                        {QStringLiteral("fluid"), QStringLiteral("No.02")},
                        {QStringLiteral("relaxation_time_s"), 1.0e-3}};
        model[QStringLiteral("damper")] = damper;
        QVERIFY(!writeBeside(QStringLiteral("fluid.model.json"), QJsonDocument(model).toJson())
                     .isEmpty());
        QFile campaign(m_campaign);
        QVERIFY(campaign.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(campaign.readAll()).object();
        root[QStringLiteral("model")] = QStringLiteral("fluid.model.json");
        m_fluidCampaign = writeBeside(QStringLiteral("fluid.json"), QJsonDocument(root).toJson());
        QVERIFY(!m_fluidCampaign.isEmpty());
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

    void stationInertiaEditKeepsTheFluidLaw()
    {
        // The GUI's path: a cell edit in the model dock's table. The damper's fluid law
        // k(omega), c(omega) must come out of a station edit as it went in, whatever the edit
        // does to the natural frequencies.
        app::CampaignDocument doc;
        app::ModelDock dock(&doc);
        doc.openCampaign(m_fluidCampaign);
        QVERIFY(doc.model().damper && doc.model().damper->law);
        const core::DamperModel before = *doc.model().damper;
        const double inertia = doc.model().stations.at(1).inertia_kg_m2;
        widgets::ShaftModelTableModel *table = dock.modelView()->tableModel();
        const QModelIndex cell = table->index(2, widgets::ShaftModelTableModel::InertiaColumn);
        QVERIFY(table->setData(cell, 3.0 * inertia, Qt::EditRole));
        TORSION_COMPARE_NEAR(doc.model().stations.at(1).inertia_kg_m2, 3.0 * inertia, 0.0, 0.0);
        const auto sameDamper = [&] {
            const std::optional<core::DamperModel> &after = doc.model().damper;
            QVERIFY(after && after->law);
            QVERIFY(after->fluidReference.has_value());
            for (double f_Hz : {20.0, 150.0, 330.0, 1000.0}) {
                const double w = 2.0 * M_PI * f_Hz;
                TORSION_COMPARE_NEAR(after->coefficients(w).stiffness_Nm_per_rad,
                                     before.coefficients(w).stiffness_Nm_per_rad, 0.0, 0.0);
                TORSION_COMPARE_NEAR(after->coefficients(w).damping_Nms_per_rad,
                                     before.coefficients(w).damping_Nms_per_rad, 0.0, 0.0);
            }
        };
        sameDamper();
        if (QTest::currentTestFailed())
            return;
        doc.undoStack()->undo();
        TORSION_COMPARE_NEAR(doc.model().stations.at(1).inertia_kg_m2, inertia, 0.0, 0.0);
        sameDamper();
    }

    void modelEditsUndoAndRedo_data()
    {
        using Q = core::ModelQuantity;
        QTest::addColumn<int>("quantity");
        QTest::addColumn<int>("index");
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("keepsLaw");
        QTest::newRow("station inertia") << int(Q::StationInertia) << 3 << 0.061 << true;
        QTest::newRow("station damping") << int(Q::StationDamping) << 2 << 4.5 << true;
        QTest::newRow("shaft stiffness") << int(Q::ShaftStiffness) << 1 << 1.9e6 << true;
        QTest::newRow("shaft damping") << int(Q::ShaftDamping) << 4 << 12.0 << true;
        QTest::newRow("ring inertia") << int(Q::RingInertia) << 0 << 0.029 << true;
        QTest::newRow("damper k") << int(Q::DamperStiffness) << 0 << 2.5e4 << false;
        QTest::newRow("damper c") << int(Q::DamperDamping) << 0 << 1.7e3 << false;
    }

    void modelEditsUndoAndRedo()
    {
        QFETCH(int, quantity);
        QFETCH(int, index);
        QFETCH(double, value);
        QFETCH(bool, keepsLaw);
        const auto q = static_cast<core::ModelQuantity>(quantity);
        app::CampaignDocument doc;
        doc.openCampaign(m_fluidCampaign);
        QVERIFY(doc.model().damper && doc.model().damper->law);
        const QByteArray before = core::modelToJson(doc.model());
        const core::DamperModel damperBefore = *doc.model().damper;
        const double shownBefore = core::modelValue(doc.model(), q, index);
        QSignalSpy changed(&doc, &app::CampaignDocument::modelChanged);

        QVERIFY(doc.push(std::make_unique<app::SetModelValueCommand>(&doc, q, index, value)));
        QCOMPARE(changed.count(), 1);
        QVERIFY(doc.isModelEdited());
        QVERIFY(!doc.undoStack()->isClean());
        if (keepsLaw) {
            TORSION_COMPARE_NEAR(core::modelValue(doc.model(), q, index), value, 0.0, 0.0);
            QVERIFY(doc.model().damper->law);
        } else {
            // k or c of the fluid law become constants: the edited one takes the value, the
            // other keeps what the table showed (the law's value at the reference frequency).
            QVERIFY(!doc.model().damper->law);
            QVERIFY(!doc.model().damper->fluidReference);
            const double w = 2.0 * M_PI * core::damperReferenceFrequency_Hz(doc.model());
            const core::DamperCoefficients law = damperBefore.coefficients(w);
            const core::DamperCoefficients now = doc.model().damper->constant;
            const bool k = q == core::ModelQuantity::DamperStiffness;
            TORSION_COMPARE_NEAR(now.stiffness_Nm_per_rad, k ? value : law.stiffness_Nm_per_rad,
                                 0.0, 1e-12);
            TORSION_COMPARE_NEAR(now.damping_Nms_per_rad, k ? law.damping_Nms_per_rad : value, 0.0,
                                 1e-12);
        }

        doc.undoStack()->undo();
        QCOMPARE(changed.count(), 2);
        QCOMPARE(core::modelToJson(doc.model()), before); // the model file would be the same
        TORSION_COMPARE_NEAR(core::modelValue(doc.model(), q, index), shownBefore, 0.0, 0.0);
        QVERIFY(doc.model().damper->law);
        for (double f_Hz : {50.0, 300.0}) {
            const double w = 2.0 * M_PI * f_Hz;
            TORSION_COMPARE_NEAR(doc.model().damper->coefficients(w).stiffness_Nm_per_rad,
                                 damperBefore.coefficients(w).stiffness_Nm_per_rad, 0.0, 0.0);
            TORSION_COMPARE_NEAR(doc.model().damper->coefficients(w).damping_Nms_per_rad,
                                 damperBefore.coefficients(w).damping_Nms_per_rad, 0.0, 0.0);
        }
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(!doc.isModelEdited());

        doc.undoStack()->redo();
        TORSION_COMPARE_NEAR(core::modelValue(doc.model(), q, index), value, 0.0, 1e-12);
        QCOMPARE(static_cast<bool>(doc.model().damper->law), keepsLaw);
    }

    void modelEditTextNamesTheStation()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const auto command = std::make_unique<app::SetModelValueCommand>(
            &doc, core::ModelQuantity::StationInertia, 2, 0.05);
        QVERIFY2(command->text().contains(QString::fromStdString(doc.model().stations[2].name)),
                 qPrintable(command->text()));
    }

    void invalidModelEditIsRefused()
    {
        app::CampaignDocument doc;
        app::ModelDock dock(&doc);
        doc.openCampaign(m_campaign);
        const QByteArray before = core::modelToJson(doc.model());
        const auto refused = [&](core::ModelQuantity q, int i, double v) {
            try {
                app::SetModelValueCommand command(&doc, q, i, v);
            } catch (const core::InputError &) {
                return true;
            }
            return false;
        };
        QVERIFY(refused(core::ModelQuantity::ShaftStiffness, 0, 0.0));
        QVERIFY(refused(core::ModelQuantity::StationInertia, 99, 1.0));
        QVERIFY(refused(core::ModelQuantity::StationDamping, 1, qQNaN()));
        // Through the table: a zero inertia is refused by core, the dock says why.
        widgets::ShaftModelTableModel *table = dock.modelView()->tableModel();
        QVERIFY(!table->setData(table->index(1, widgets::ShaftModelTableModel::InertiaColumn), 0.0,
                                Qt::EditRole));
        QVERIFY2(dock.message().contains(QStringLiteral("inertia")), qPrintable(dock.message()));
        QCOMPARE(core::modelToJson(doc.model()), before);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void readOnlyDocumentRefusesModelEdits()
    {
        app::CampaignDocument doc;
        app::ModelDock dock(&doc);
        doc.openCampaign(m_fluidCampaign);
        const QByteArray before = core::modelToJson(doc.model());
        doc.setReadOnly(true);
        QVERIFY(!doc.push(std::make_unique<app::SetModelValueCommand>(
            &doc, core::ModelQuantity::StationInertia, 1, 0.02)));
        widgets::ShaftModelTableModel *table = dock.modelView()->tableModel();
        QVERIFY(!table->setData(table->index(0, widgets::ShaftModelTableModel::StiffnessColumn),
                                2.0e4, Qt::EditRole));
        QVERIFY(!dock.message().isEmpty());
        QCOMPARE(core::modelToJson(doc.model()), before);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.isModelEdited());
        // The table still shows the document's values.
        TORSION_COMPARE_NEAR(table->value(2, widgets::ShaftModelTableModel::InertiaColumn),
                             doc.model().stations[1].inertia_kg_m2, 0.0, 0.0);
    }

    // Analysis > Use fitted fluid laws: the campaign's laws and the model damper's modes of the
    // same fluid change together, one undo step restores both.
    void useFluidLawsUndoesAsOneStep()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_fluidCampaign);
        const core::DamperModel before = *doc.model().damper;
        QVERIFY(doc.campaign().fluidLaws.empty());
        const std::vector<core::CampaignFluidLaw> laws{{"No.02", 333.0, {{50.0, 2.5e-4}}, {}},
                                                       {"No.01", 333.0, {{25.0, 1.25e-4}}, {}}};
        QSignalSpy changed(&doc, &app::CampaignDocument::fluidLawsChanged);
        QVERIFY(doc.push(std::make_unique<app::UseFluidLawsCommand>(&doc, laws)));
        QCOMPARE(changed.size(), 1);
        QVERIFY(doc.campaign().fluidLaws == laws);
        QCOMPARE(doc.model().damper->fluidReference->modes, laws[0].modes);
        const double w = 2.0 * M_PI * 300.0;
        QVERIFY(doc.model().damper->coefficients(w).damping_Nms_per_rad !=
                before.coefficients(w).damping_Nms_per_rad);
        QVERIFY(doc.serialized().contains("fluid_laws"));

        doc.undoStack()->undo();
        QCOMPARE(changed.size(), 2);
        QVERIFY(doc.campaign().fluidLaws.empty());
        QCOMPARE(doc.model().damper->fluidReference->modes, before.fluidReference->modes);
        TORSION_COMPARE_NEAR(doc.model().damper->coefficients(w).damping_Nms_per_rad,
                             before.coefficients(w).damping_Nms_per_rad, 0.0, 0.0);
        doc.undoStack()->redo();
        QVERIFY(doc.campaign().fluidLaws == laws);
        QCOMPARE(doc.model().damper->fluidReference->modes, laws[0].modes);
    }
};

QTEST_MAIN(TestCommands)
#include "tst_commands.moc"
