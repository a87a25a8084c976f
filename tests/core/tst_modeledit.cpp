// Editing one value of a shaft-line model (ModelEdit.h): read-back, the damper left as it is,
// k/c edits of a fluid-law damper, and bad edits rejected with the quantity and index named.
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace torsion::core;

Q_DECLARE_METATYPE(torsion::core::ModelQuantity)

namespace {

constexpr double kPi = std::numbers::pi;

// Casing and flywheel on one shaft; damper ring No.02-S with fluid No.02 (Maxwell, lambda).
constexpr double kCasing = 0.025, kFlywheel = 0.4, kShaft = 1.2e6, kLambda = 2.0e-4;
constexpr double kRing = 3.2e-2; // No.02-S of the catalogue (DOMAIN.md Table II)

CrankshaftModel fluidModel()
{
    const QJsonObject root{
        {"format", "torsionbench-model"},
        {"version", 1},
        {"stations", QJsonArray{QJsonObject{{"name", "casing"}, {"inertia_kg_m2", kCasing}},
                                QJsonObject{{"name", "flywheel"}, {"inertia_kg_m2", kFlywheel}}}},
        {"shafts", QJsonArray{QJsonObject{{"stiffness_Nm_per_rad", kShaft}}}},
        {"damper", QJsonObject{{"station", "casing"},
                               {"fluid_model", QJsonObject{{"ring", "No.02-S"},
                                                           {"fluid", "No.02"},
                                                           {"relaxation_time_s", kLambda}}}}}};
    return parseModelJson(QJsonDocument(root).toJson(), "fluid.json");
}

/// Single Maxwell mode (DOMAIN.md section 3) of ring No.02-S in the assumed casing (all gaps
/// 0.5 mm, Eq. 3) with fluid No.02 (nu = 0.1 m^2/s, rho = 970 kg/m^3).
DamperCoefficients maxwell(double omega)
{
    const double ro = 0.1205, ri = 0.0904, b = 0.019, h = 0.0005;
    const double kg = kPi * ((std::pow(ro, 4) - std::pow(ri, 4)) / h +
                             2 * b * (std::pow(ro, 3) / h + std::pow(ri, 3) / h));
    const double mu0 = 970.0 * 0.1, wl2 = (omega * kLambda) * (omega * kLambda);
    return {kg * mu0 * omega * omega * kLambda / (1 + wl2), kg * mu0 / (1 + wl2)};
}

/// Two discs with the ring locked to the first: f = sqrt(k (J1 + J2) / (J1 J2)) / 2 pi.
double lockedFrequency_Hz(double casing, double ring, double flywheel, double shaft)
{
    const double j1 = casing + ring;
    return std::sqrt(shaft * (j1 + flywheel) / (j1 * flywheel)) / (2 * kPi);
}

void verifyMaxwellLaw(const CrankshaftModel &m)
{
    QVERIFY(m.damper);
    QVERIFY(m.damper->law);
    QVERIFY(m.damper->fluidReference);
    QCOMPARE(m.damper->fluidReference->ring, std::string("No.02-S"));
    QCOMPARE(m.damper->fluidReference->fluid, std::string("No.02"));
    for (double f : {20.0, 150.0, 400.0, 1200.0, 5000.0}) {
        const DamperCoefficients got = m.damper->coefficients(2 * kPi * f);
        const DamperCoefficients want = maxwell(2 * kPi * f);
        TORSION_COMPARE_NEAR(got.stiffness_Nm_per_rad, want.stiffness_Nm_per_rad, 0, 1e-9);
        TORSION_COMPARE_NEAR(got.damping_Nms_per_rad, want.damping_Nms_per_rad, 0, 1e-9);
    }
}

} // namespace

class TestModelEdit : public QObject
{
    Q_OBJECT

private slots:
    void editsReadBack_data()
    {
        QTest::addColumn<ModelQuantity>("quantity");
        QTest::addColumn<int>("index");
        QTest::addColumn<double>("value");
        QTest::newRow("station inertia") << ModelQuantity::StationInertia << 3 << 0.0512;
        QTest::newRow("station damping") << ModelQuantity::StationDamping << 0 << 3.5;
        QTest::newRow("shaft stiffness") << ModelQuantity::ShaftStiffness << 9 << 7.5e4;
        QTest::newRow("shaft damping") << ModelQuantity::ShaftDamping << 2 << 12.0;
        QTest::newRow("ring inertia") << ModelQuantity::RingInertia << 0 << 0.029;
        QTest::newRow("damper k") << ModelQuantity::DamperStiffness << 0 << 2.5e4;
        QTest::newRow("damper c") << ModelQuantity::DamperDamping << 0 << 150.0;
        QTest::newRow("damper k zero (Newtonian)") << ModelQuantity::DamperStiffness << 0 << 0.0;
    }

    void editsReadBack()
    {
        QFETCH(ModelQuantity, quantity);
        QFETCH(int, index);
        QFETCH(double, value);
        CrankshaftModel m = defaultCrankshaftModel();
        const CrankshaftModel before = m;
        setModelValue(m, quantity, index, value);
        QCOMPARE(modelValue(m, quantity, index), value);
        // Nothing else changed: restoring the old value gives the original file back.
        setModelValue(m, quantity, index, modelValue(before, quantity, index));
        QCOMPARE(modelToJson(m), modelToJson(before));
    }

    void editsOtherThanKcKeepTheFluidLaw_data()
    {
        QTest::addColumn<ModelQuantity>("quantity");
        QTest::addColumn<int>("index");
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("movesFrequency");
        QTest::newRow("casing inertia") << ModelQuantity::StationInertia << 0 << 0.05 << true;
        QTest::newRow("flywheel inertia") << ModelQuantity::StationInertia << 1 << 0.9 << true;
        QTest::newRow("station damping") << ModelQuantity::StationDamping << 1 << 4.0 << false;
        QTest::newRow("shaft stiffness") << ModelQuantity::ShaftStiffness << 0 << 2.0e6 << true;
        QTest::newRow("shaft damping") << ModelQuantity::ShaftDamping << 0 << 3.0 << false;
        QTest::newRow("ring inertia") << ModelQuantity::RingInertia << 0 << 0.028 << true;
    }

    void editsOtherThanKcKeepTheFluidLaw()
    {
        // The GUI's old round trip compared k, c at the recomputed first natural frequency and
        // so replaced the fluid law by constants whenever an edit moved that frequency.
        QFETCH(ModelQuantity, quantity);
        QFETCH(int, index);
        QFETCH(double, value);
        QFETCH(bool, movesFrequency);
        CrankshaftModel m = fluidModel();
        verifyMaxwellLaw(m);
        const double f0 = damperReferenceFrequency_Hz(m);
        setModelValue(m, quantity, index, value);
        QCOMPARE(modelValue(m, quantity, index), value);
        if (movesFrequency)
            QVERIFY2(std::abs(damperReferenceFrequency_Hz(m) / f0 - 1.0) > 0.01,
                     "the edit must move the reference frequency for this test to mean anything");
        verifyMaxwellLaw(m);
        // And the model file still names the ring and fluid instead of constants.
        const QJsonObject damper =
            QJsonDocument::fromJson(modelToJson(m)).object().value("damper").toObject();
        QVERIFY(damper.contains("fluid_model"));
        QVERIFY(!damper.contains("stiffness_Nm_per_rad"));
    }

    void referenceFrequencyIsTheLockedFundamental()
    {
        const CrankshaftModel m = fluidModel();
        TORSION_COMPARE_NEAR(damperReferenceFrequency_Hz(m),
                             lockedFrequency_Hz(kCasing, kRing, kFlywheel, kShaft), 0, 1e-10);
        // The table's k, c of a law are the law at that frequency.
        const DamperCoefficients at =
            maxwell(2 * kPi * lockedFrequency_Hz(kCasing, kRing, kFlywheel, kShaft));
        TORSION_COMPARE_NEAR(modelValue(m, ModelQuantity::DamperStiffness, 0),
                             at.stiffness_Nm_per_rad, 0, 1e-9);
        TORSION_COMPARE_NEAR(modelValue(m, ModelQuantity::DamperDamping, 0), at.damping_Nms_per_rad,
                             0, 1e-9);
    }

    void kcEditOfFluidLawGivesConstants_data()
    {
        QTest::addColumn<bool>("editStiffness");
        QTest::newRow("k") << true;
        QTest::newRow("c") << false;
    }

    void kcEditOfFluidLawGivesConstants()
    {
        QFETCH(bool, editStiffness);
        CrankshaftModel m = fluidModel();
        const double f = lockedFrequency_Hz(kCasing, kRing, kFlywheel, kShaft);
        const DamperCoefficients shown = maxwell(2 * kPi * f);
        const double value = editStiffness ? 2.75e4 : 310.0;
        setModelValue(m,
                      editStiffness ? ModelQuantity::DamperStiffness : ModelQuantity::DamperDamping,
                      0, value);
        QVERIFY(!m.damper->law);
        QVERIFY(!m.damper->fluidReference);
        const double k = editStiffness ? value : shown.stiffness_Nm_per_rad;
        const double c = editStiffness ? shown.damping_Nms_per_rad : value;
        for (double w : {10.0, 1000.0, 30000.0}) { // constants: the same at every frequency
            TORSION_COMPARE_NEAR(m.damper->coefficients(w).stiffness_Nm_per_rad, k, 0, 1e-9);
            TORSION_COMPARE_NEAR(m.damper->coefficients(w).damping_Nms_per_rad, c, 0, 1e-9);
        }
        TORSION_COMPARE_NEAR(modelValue(m, ModelQuantity::DamperStiffness, 0), k, 0, 1e-9);
        TORSION_COMPARE_NEAR(modelValue(m, ModelQuantity::DamperDamping, 0), c, 0, 1e-9);
        // The ring is untouched and the file stores the constants.
        QCOMPARE(m.damper->ringInertia_kg_m2, kRing);
        const QJsonObject damper =
            QJsonDocument::fromJson(modelToJson(m)).object().value("damper").toObject();
        QVERIFY(!damper.contains("fluid_model"));
        TORSION_COMPARE_NEAR(damper.value("stiffness_Nm_per_rad").toDouble(), k, 0, 1e-12);
    }

    void constantDamperKeepsTheOtherCoefficient()
    {
        CrankshaftModel m = defaultCrankshaftModel();
        const DamperCoefficients before = m.damper->constant;
        setModelValue(m, ModelQuantity::DamperDamping, 0, 40.0);
        QCOMPARE(m.damper->constant.stiffness_Nm_per_rad, before.stiffness_Nm_per_rad);
        QCOMPARE(m.damper->constant.damping_Nms_per_rad, 40.0);
    }

    void badEditsNameQuantityAndIndex_data()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QTest::addColumn<ModelQuantity>("quantity");
        QTest::addColumn<int>("index");
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("withDamper");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        QTest::newRow("station index -1")
            << ModelQuantity::StationInertia << -1 << 0.1 << true << "/stations/-1/inertia_kg_m2"
            << "station inertia [kg m^2] of station -1: index out";
        QTest::newRow("station index past end") << ModelQuantity::StationDamping << 11 << 1.0
                                                << true << "/stations/11/damping_Nms_per_rad"
                                                << "of station 11: index out of range";
        QTest::newRow("shaft index past end") << ModelQuantity::ShaftStiffness << 10 << 1e6 << true
                                              << "/shafts/10/stiffness_Nm_per_rad"
                                              << "shaft stiffness [N m/rad] of shaft 10";
        QTest::newRow("negative inertia")
            << ModelQuantity::StationInertia << 2 << -0.01 << true << "/stations/2/inertia_kg_m2"
            << "station 2 ('cylinder 1'): expected a value > 0, found -0.01";
        QTest::newRow("zero inertia")
            << ModelQuantity::StationInertia << 0 << 0.0 << true << "/stations/0/inertia_kg_m2"
            << "expected a value > 0";
        QTest::newRow("negative stiffness") << ModelQuantity::ShaftStiffness << 1 << -5.0 << true
                                            << "/shafts/1/stiffness_Nm_per_rad"
                                            << "shaft 1: expected a value > 0, found -5";
        QTest::newRow("infinite stiffness")
            << ModelQuantity::ShaftStiffness << 1 << inf << true << "/shafts/1/stiffness_Nm_per_rad"
            << "expected a finite number";
        QTest::newRow("nan damping")
            << ModelQuantity::ShaftDamping << 0 << nan << true << "/shafts/0/damping_Nms_per_rad"
            << "expected a finite number";
        QTest::newRow("negative station damping") << ModelQuantity::StationDamping << 4 << -1.0
                                                  << true << "/stations/4/damping_Nms_per_rad"
                                                  << "expected a value >= 0, found -1";
        QTest::newRow("negative ring inertia")
            << ModelQuantity::RingInertia << 0 << -0.03 << true << "/damper/ring_inertia_kg_m2"
            << "damper ring inertia [kg m^2] of damper 0: expected a value > 0";
        QTest::newRow("negative damper k")
            << ModelQuantity::DamperStiffness << 0 << -1.0 << true << "/damper/stiffness_Nm_per_rad"
            << "damper stiffness k [N m/rad] of damper 0: expected a value >= 0";
        QTest::newRow("damper index 1")
            << ModelQuantity::DamperDamping << 1 << 10.0 << true << "/damper/damping_Nms_per_rad"
            << "of damper 1: index out of range";
        QTest::newRow("no damper")
            << ModelQuantity::DamperDamping << 0 << 10.0 << false << "/damper/damping_Nms_per_rad"
            << "the model has no damper";
    }

    void badEditsNameQuantityAndIndex()
    {
        QFETCH(ModelQuantity, quantity);
        QFETCH(int, index);
        QFETCH(double, value);
        QFETCH(bool, withDamper);
        QFETCH(QString, field);
        QFETCH(QString, message);
        CrankshaftModel m = defaultCrankshaftModel();
        if (!withDamper)
            m.damper.reset();
        const QByteArray before = modelToJson(m);
        try {
            setModelValue(m, quantity, index, value);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), field);
            QVERIFY2(QString::fromStdString(e.message()).contains(message), e.what());
        }
        QCOMPARE(modelToJson(m), before);        // strong guarantee
        if (std::isfinite(value) && value > 0.0) // the index (or the damper) is what is wrong
            QVERIFY_THROWS_EXCEPTION(InputError, (void)modelValue(m, quantity, index));
    }

    // A fitted law replaces the referenced fluid's modes: k(omega), c(omega) then follow the new
    // modes in closed form (Eq. 2 with Eq. 3's K_g); other fluids and constant dampers are left.
    void fittedModesReplaceTheFluidLaw()
    {
        CrankshaftModel m = fluidModel();
        const std::vector<MaxwellMode> fitted{{60.0, 5.0e-4}, {10.0, 2.0e-5}};
        QVERIFY(!setDamperFluidModes(m, "No.03", fitted));
        QVERIFY(setDamperFluidModes(m, "No.02", fitted));
        QCOMPARE(m.damper->fluidReference->modes, fitted);
        const double ro = 0.1205, ri = 0.0904, b = 0.019, h = 0.0005;
        const double kg = kPi * ((std::pow(ro, 4) - std::pow(ri, 4)) / h +
                                 2 * b * (std::pow(ro, 3) / h + std::pow(ri, 3) / h));
        for (double f : {50.0, 300.0, 900.0}) {
            const double w = 2 * kPi * f;
            double k = 0.0, c = 0.0;
            for (const MaxwellMode &mode : fitted) {
                const double x = w * mode.relaxationTime_s;
                c += kg * mode.viscosity_Pa_s / (1 + x * x);
                k += kg * mode.viscosity_Pa_s * w * x / (1 + x * x);
            }
            const DamperCoefficients kc = m.damper->coefficients(w);
            QVERIFY(std::abs(kc.stiffness_Nm_per_rad - k) <= 1e-9 * k);
            QVERIFY(std::abs(kc.damping_Nms_per_rad - c) <= 1e-9 * c);
        }
        // Invalid modes: InputError, model unchanged.
        const CrankshaftModel before = m;
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 setDamperFluidModes(m, "No.02", {MaxwellMode{-1.0, 1e-4}}));
        QCOMPARE(m.damper->fluidReference->modes, before.damper->fluidReference->modes);
        CrankshaftModel constant = defaultCrankshaftModel();
        QVERIFY(!setDamperFluidModes(constant, "No.02", fitted));
    }
};

QTEST_GUILESS_MAIN(TestModelEdit)
#include "tst_modeledit.moc"
