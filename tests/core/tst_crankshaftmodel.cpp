// Model file v1: loading, saving, validation errors naming the JSON pointer, the default
// engine and the damper's ring-and-fluid reference.
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;

namespace {

QJsonObject minimalModel()
{
    return QJsonDocument::fromJson(R"({
      "format": "torsionbench-model", "version": 1,
      "stations": [
        {"name": "casing", "inertia_kg_m2": 0.02},
        {"name": "cylinder 1", "inertia_kg_m2": 0.04, "cylinder": 1},
        {"name": "cylinder 2", "inertia_kg_m2": 0.04, "cylinder": 2},
        {"name": "flywheel", "inertia_kg_m2": 1.5}
      ],
      "shafts": [
        {"stiffness_Nm_per_rad": 1.0e6},
        {"stiffness_Nm_per_rad": 1.2e6, "damping_Nms_per_rad": 1.0},
        {"stiffness_Nm_per_rad": 2.0e6, "diameter_m": 0.07}
      ],
      "damper": {"station": "casing", "ring_inertia_kg_m2": 0.03,
                 "stiffness_Nm_per_rad": 3e4, "damping_Nms_per_rad": 2e3},
      "engine": {"cylinders": 2, "bore_m": 0.1, "stroke_m": 0.12, "conrod_length_m": 0.2,
                 "compression_ratio": 17, "reciprocating_mass_kg": 2.0,
                 "firing_order": [1, 2],
                 "excitation": {"source": "wiebe", "imep_Pa": 1.2e6}}
    })")
        .object();
}

/// Sets the value at a JSON pointer of the form /a/1/b (creating nothing else).
QJsonValue setAt(QJsonValue node, QStringList path, const QJsonValue &value, bool remove)
{
    if (path.isEmpty())
        return value;
    const QString key = path.takeFirst();
    if (node.isArray()) {
        QJsonArray a = node.toArray();
        const int i = key.toInt();
        if (path.isEmpty() && remove)
            a.removeAt(i);
        else
            a[i] = setAt(a.at(i), path, value, remove);
        return a;
    }
    QJsonObject o = node.toObject();
    if (path.isEmpty() && remove)
        o.remove(key);
    else
        o[key] = setAt(o.value(key), path, value, remove);
    return o;
}

QByteArray edited(const QString &pointer, const QJsonValue &value, bool remove = false)
{
    const QJsonValue root =
        setAt(minimalModel(), pointer.split('/', Qt::SkipEmptyParts), value, remove);
    return QJsonDocument(root.toObject()).toJson();
}

} // namespace

class TestCrankshaftModel : public QObject
{
    Q_OBJECT

private slots:
    void minimalModelLoads()
    {
        const CrankshaftModel m = parseModelJson(QJsonDocument(minimalModel()).toJson(), "m.json");
        QCOMPARE(m.stations.size(), size_t(4));
        QCOMPARE(m.shafts.size(), size_t(3));
        QCOMPARE(m.damperStation(), 0);
        QCOMPARE(m.cylinderStations(), (std::vector<int>{1, 2}));
        TORSION_COMPARE_NEAR(m.shafts[1].damping_Nms_per_rad, 1.0, 0, 0);
        TORSION_COMPARE_NEAR(m.shafts[2].diameter_m, 0.07, 0, 0);
        QVERIFY(m.engine.has_value());
        QCOMPARE(m.engine->source, ExcitationSource::Wiebe);
        // Even firing of a 2-cylinder 4-stroke: 0 and 360 deg.
        const std::vector<double> a = m.engine->firingAngles_rad();
        TORSION_COMPARE_NEAR(a[1], std::numbers::pi * 2.0, 1e-12, 0);
    }

    void badFieldsNameTheirPointer_data()
    {
        QTest::addColumn<QString>("pointer");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<bool>("remove");
        QTest::addColumn<QString>("expectedField");
        const QJsonValue none;
        QTest::newRow("negative inertia") << "/stations/3/inertia_kg_m2" << QJsonValue(-1.0)
                                          << false << "/stations/3/inertia_kg_m2";
        QTest::newRow("zero inertia") << "/stations/1/inertia_kg_m2" << QJsonValue(0.0) << false
                                      << "/stations/1/inertia_kg_m2";
        QTest::newRow("missing inertia")
            << "/stations/2/inertia_kg_m2" << none << true << "/stations/2/inertia_kg_m2";
        QTest::newRow("inertia is text") << "/stations/0/inertia_kg_m2" << QJsonValue("heavy")
                                         << false << "/stations/0/inertia_kg_m2";
        QTest::newRow("zero stiffness") << "/shafts/1/stiffness_Nm_per_rad" << QJsonValue(0.0)
                                        << false << "/shafts/1/stiffness_Nm_per_rad";
        QTest::newRow("negative stiffness") << "/shafts/0/stiffness_Nm_per_rad" << QJsonValue(-5.0)
                                            << false << "/shafts/0/stiffness_Nm_per_rad";
        QTest::newRow("negative shaft damping")
            << "/shafts/2/damping_Nms_per_rad" << QJsonValue(-1.0) << false
            << "/shafts/2/damping_Nms_per_rad";
        QTest::newRow("shaft count") << "/shafts/2" << none << true << "/shafts";
        QTest::newRow("unknown damper station")
            << "/damper/station" << QJsonValue("pulley") << false << "/damper/station";
        QTest::newRow("damper ring inertia") << "/damper/ring_inertia_kg_m2" << QJsonValue(0.0)
                                             << false << "/damper/ring_inertia_kg_m2";
        QTest::newRow("damper k missing")
            << "/damper/stiffness_Nm_per_rad" << none << true << "/damper/stiffness_Nm_per_rad";
        QTest::newRow("cylinder beyond engine")
            << "/stations/2/cylinder" << QJsonValue(3) << false << "/stations/2/cylinder";
        QTest::newRow("cylinder twice")
            << "/stations/2/cylinder" << QJsonValue(1) << false << "/stations/2/cylinder";
        QTest::newRow("firing order repeats")
            << "/engine/firing_order/1" << QJsonValue(1) << false << "/engine/firing_order/1";
        QTest::newRow("firing order out of range")
            << "/engine/firing_order/1" << QJsonValue(7) << false << "/engine/firing_order/1";
        QTest::newRow("firing order short") << "/engine/firing_order" << QJsonValue(QJsonArray{1})
                                            << false << "/engine/firing_order";
        QTest::newRow("conrod shorter than crank")
            << "/engine/conrod_length_m" << QJsonValue(0.05) << false << "/engine/conrod_length_m";
        QTest::newRow("bore missing") << "/engine/bore_m" << none << true << "/engine/bore_m";
        QTest::newRow("unknown source") << "/engine/excitation/source" << QJsonValue("magic")
                                        << false << "/engine/excitation/source";
        QTest::newRow("imep missing")
            << "/engine/excitation/imep_Pa" << none << true << "/engine/excitation/imep_Pa";
        QTest::newRow("duplicate name")
            << "/stations/1/name" << QJsonValue("casing") << false << "/stations/1/name";
        QTest::newRow("wrong format") << "/format" << QJsonValue("other") << false << "/format";
        QTest::newRow("future version") << "/version" << QJsonValue(2) << false << "/version";
        QTest::newRow("stations not array")
            << "/stations" << QJsonValue("x") << false << "/stations";
        QTest::newRow("unknown ring")
            << "/damper/fluid_model"
            << QJsonValue(QJsonObject{{"ring", "No.99"}, {"fluid", "No.02"}}) << false
            << "/damper/fluid_model/ring";
        QTest::newRow("unknown fluid")
            << "/damper/fluid_model"
            << QJsonValue(QJsonObject{{"ring", "No.02-S"}, {"fluid", "No.9"}}) << false
            << "/damper/fluid_model/fluid";
    }

    void badFieldsNameTheirPointer()
    {
        QFETCH(QString, pointer);
        QFETCH(QJsonValue, value);
        QFETCH(bool, remove);
        QFETCH(QString, expectedField);
        try {
            (void)parseModelJson(edited(pointer, value, remove), "bad.json");
            QFAIL("expected an InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), expectedField);
            QCOMPARE(QString::fromStdString(e.location().file), QStringLiteral("bad.json"));
            QVERIFY2(!e.message().empty(), e.what());
        }
    }

    void syntaxErrorGivesLineAndColumn()
    {
        try {
            (void)parseModelJson("{\n  \"format\": \"torsionbench-model\",\n  oops\n}", "s.json");
            QFAIL("expected an InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().line, std::int64_t(3));
            QVERIFY(e.location().column > 0);
        }
    }

    void saveAndLoadRoundTrip()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const CrankshaftModel a = defaultCrankshaftModel();
        const QString path = dir.filePath("model.json");
        saveModelFile(a, path);
        const CrankshaftModel b = loadModelFile(path);
        QCOMPARE(b.stations.size(), a.stations.size());
        for (size_t i = 0; i < a.stations.size(); ++i) {
            QCOMPARE(b.stations[i].name, a.stations[i].name);
            TORSION_COMPARE_NEAR(b.stations[i].inertia_kg_m2, a.stations[i].inertia_kg_m2, 0, 0);
            QCOMPARE(b.stations[i].cylinder, a.stations[i].cylinder);
        }
        for (size_t i = 0; i < a.shafts.size(); ++i) {
            TORSION_COMPARE_NEAR(b.shafts[i].stiffness_Nm_per_rad, a.shafts[i].stiffness_Nm_per_rad,
                                 0, 0);
            TORSION_COMPARE_NEAR(b.shafts[i].lossFactor, a.shafts[i].lossFactor, 0, 0);
        }
        QCOMPARE(b.assumptions, a.assumptions);
        QCOMPARE(b.engine->firingOrder, a.engine->firingOrder);
        TORSION_COMPARE_NEAR(b.damper->constant.damping_Nms_per_rad,
                             a.damper->constant.damping_Nms_per_rad, 0, 0);
        QCOMPARE(modelToJson(b), modelToJson(a));
    }

    void saveRefusesInvalidModelAndKeepsOldFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("model.json");
        saveModelFile(defaultCrankshaftModel(), path);
        CrankshaftModel bad = defaultCrankshaftModel();
        bad.stations[2].inertia_kg_m2 = -1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, saveModelFile(bad, path));
        QCOMPARE(loadModelFile(path).stations[2].inertia_kg_m2,
                 defaultCrankshaftModel().stations[2].inertia_kg_m2);
    }

    void pressureTraceFileIsRelativeToTheModel()
    {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("traces"));
        QFile trace(dir.filePath("traces/p.csv"));
        QVERIFY(trace.open(QIODevice::WriteOnly));
        for (int a = 0; a < 720; a += 2)
            trace.write(QByteArray::number(a) + "," + QByteArray::number(1e5 + 1e3 * a) + "\n");
        trace.close();
        QJsonObject root = minimalModel();
        QJsonObject engine = root["engine"].toObject();
        engine["excitation"] = QJsonObject{{"source", "pressure_trace"}, {"file", "traces/p.csv"}};
        root["engine"] = engine;
        QFile f(dir.filePath("m.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(root).toJson());
        f.close();
        const CrankshaftModel m = loadModelFile(f.fileName());
        QCOMPARE(QString::fromStdString(m.engine->pressureTraceFile),
                 QFileInfo(dir.filePath("traces/p.csv")).absoluteFilePath());
        // Saved next to the trace folder, the file keeps the relative name and reloads.
        saveModelFile(m, dir.filePath("copy.json"));
        QFile c(dir.filePath("copy.json"));
        QVERIFY(c.open(QIODevice::ReadOnly));
        QVERIFY(c.readAll().contains("\"traces/p.csv\""));
        QCOMPARE(loadModelFile(dir.filePath("copy.json")).engine->pressureTraceFile,
                 m.engine->pressureTraceFile);
    }

    void missingFileIsInputError()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, (void)loadModelFile("/nonexistent/model.json"));
    }

    void defaultEngineIsThePapersEngine()
    {
        const CrankshaftModel &m = defaultCrankshaftModel();
        QVERIFY(m.engine.has_value());
        QCOMPARE(m.engine->cylinders, 6);
        TORSION_COMPARE_NEAR(m.engine->bore_m, 0.105, 0, 0);
        TORSION_COMPARE_NEAR(m.engine->stroke_m, 0.125, 0, 0);
        TORSION_COMPARE_NEAR(m.engine->compressionRatio, 17.0, 0, 0);
        QCOMPARE(m.engine->firingOrder, (std::vector<int>{1, 5, 3, 6, 2, 4}));
        QVERIFY(m.damper.has_value());
        QCOMPARE(m.damperStation(), 0);
        TORSION_COMPARE_NEAR(m.damper->ringInertia_kg_m2, 0.032, 0, 0);
        QVERIFY(m.stationIndex("flywheel") > 0);
        QVERIFY(m.stationIndex("universal joint") > 0);
        QVERIFY(m.stationIndex("dynamometer") == int(m.stations.size()) - 1);
        QVERIFY(m.assumptions.size() >= 5);
        // Displacement of Table I: 6 pi/4 B^2 S = 6.49e-3 m^3 (paper: 6.469e-3).
        TORSION_COMPARE_NEAR(6 * m.engine->pistonArea_m2() * m.engine->stroke_m, 6.469e-3, 0,
                             0.005);
    }

    void defaultEngineFirstCrankModeInMeasuredBand()
    {
        // Orders 4.5..9 must cross the first crankshaft mode between 1000 and 3000 r/min
        // with the ring locked (c = 2e3 N m s/rad locks it, see DOMAIN.md section 6), i.e.
        // f between 9 * 1000/60 = 150 Hz and 4.5 * 3000/60 = 225 Hz.
        const ModalResult locked = computeModes(defaultCrankshaftModel(), RingCoupling::Locked);
        // The first mode with a large casing amplitude is the crankshaft mode.
        double crank = 0.0;
        for (size_t m = 1; m < locked.naturalFrequencies_Hz.size(); ++m)
            if (std::abs(locked.shapes(0, Eigen::Index(m))) > 0.5) {
                crank = locked.naturalFrequencies_Hz[m];
                break;
            }
        QVERIFY2(crank > 150.0 && crank < 225.0, qPrintable(QString::number(crank)));
    }

    void fluidModelReferenceGivesMaxwellLaw()
    {
        QJsonObject root = minimalModel();
        QJsonObject damper{
            {"station", "casing"},
            {"fluid_model",
             QJsonObject{{"ring", "No.02-S"}, {"fluid", "No.02"}, {"relaxation_time_s", 2.0e-4}}}};
        root["damper"] = damper;
        const CrankshaftModel m = parseModelJson(QJsonDocument(root).toJson(), "f.json");
        QVERIFY(m.damper->law);
        TORSION_COMPARE_NEAR(m.damper->ringInertia_kg_m2, 3.2e-2, 0, 0);
        // K_g from Eq. 3 with the assumed casing (20 mm wide, 121 mm outer radius, 0.5 mm inner
        // gap): h_s = (0.020 - 0.019)/2, h_o = 0.121 - 0.1205, h_i = 0.0005.
        const double ro = 0.1205, ri = 0.0904, b = 0.019, hs = 0.0005, ho = 0.0005, hi = 0.0005;
        const double kg =
            std::numbers::pi * ((std::pow(ro, 4) - std::pow(ri, 4)) / hs +
                                2 * b * (std::pow(ro, 3) / ho + std::pow(ri, 3) / hi));
        const double mu0 = 970.0 * 0.1, lambda = 2.0e-4, w = 2 * std::numbers::pi * 200.0;
        const double wl2 = (w * lambda) * (w * lambda);
        const DamperCoefficients c = m.damper->coefficients(w);
        TORSION_COMPARE_NEAR(c.damping_Nms_per_rad, kg * mu0 / (1 + wl2), 0, 1e-9);
        TORSION_COMPARE_NEAR(c.stiffness_Nm_per_rad, kg * mu0 * w * w * lambda / (1 + wl2), 0,
                             1e-9);
        // The wetted area comes from the catalogue ring.
        TORSION_COMPARE_NEAR(m.damper->wettedArea_m2(),
                             2 * std::numbers::pi * (ro * ro - ri * ri) +
                                 2 * std::numbers::pi * b * (ro + ri),
                             0, 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestCrankshaftModel)
#include "tst_crankshaftmodel.moc"
