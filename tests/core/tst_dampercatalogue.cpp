// The built-in ring/fluid catalogue: contents against DOMAIN.md Tables II and III, lookups,
// unknown ids, derived gaps and inertia, malformed catalogue documents.

#include <torsion/core/damper/DamperCatalogue.h>

#include "DamperTestSupport.h"
#include "TestCompare.h"

#include <QFile>
#include <QTest>

using namespace torsion::core;
using torsion::test::inputErrorField;

namespace {

QByteArray builtInText()
{
    QFile f(QStringLiteral(":/torsion/catalogue/damper_catalogue.json"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

} // namespace

class TestDamperCatalogue : public QObject
{
    Q_OBJECT

private slots:
    void ringsMatchTableII_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("series");
        QTest::addColumn<double>("inertia");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("ro");
        QTest::addColumn<double>("ri");
        QTest::newRow("No.01-L") << "No.01-L"
                                 << "L" << 3.256e-2 << 1.940e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.02-S") << "No.02-S"
                                 << "S" << 3.200e-2 << 1.900e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.03-L") << "No.03-L"
                                 << "L" << 3.029e-2 << 1.800e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.04-L") << "No.04-L"
                                 << "L" << 2.882e-2 << 1.700e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.05-L") << "No.05-L"
                                 << "L" << 2.723e-2 << 1.600e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.06-L") << "No.06-L"
                                 << "L" << 2.564e-2 << 1.500e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.01-P") << "No.01-P"
                                 << "P" << 3.229e-2 << 1.900e-2 << 1.207e-1 << 9.040e-2;
        QTest::newRow("No.03-P") << "No.03-P"
                                 << "P" << 3.115e-2 << 1.900e-2 << 1.200e-1 << 9.040e-2;
        QTest::newRow("No.04-P") << "No.04-P"
                                 << "P" << 3.031e-2 << 1.900e-2 << 1.195e-1 << 9.040e-2;
        QTest::newRow("No.05-P") << "No.05-P"
                                 << "P" << 2.960e-2 << 1.900e-2 << 1.190e-1 << 9.040e-2;
        QTest::newRow("No.06-P") << "No.06-P"
                                 << "P" << 2.890e-2 << 1.900e-2 << 1.185e-1 << 9.040e-2;
    }

    void ringsMatchTableII()
    {
        QFETCH(QString, id);
        QFETCH(QString, series);
        QFETCH(double, inertia);
        QFETCH(double, b);
        QFETCH(double, ro);
        QFETCH(double, ri);
        const auto &cat = DamperCatalogue::builtIn();
        const RingSpec &r = cat.ring(id.toStdString());
        QCOMPARE(QString::fromStdString(r.id), id);
        QCOMPARE(QString::fromLatin1(seriesCode(r.series).data(), 1), series);
        TORSION_COMPARE_NEAR(r.inertia_kg_m2, inertia, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(r.dimensions.width_m, b, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(r.dimensions.outerRadius_m, ro, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(r.dimensions.innerRadius_m, ri, 0.0, 1e-12);
        // Listed inertia vs. plain annulus of the catalogue's ring density: within ~1-2 %.
        TORSION_COMPARE_NEAR(ringInertia(r.dimensions, cat.ringMaterialDensity_kg_m3()), inertia,
                             0.0, 0.02);
        // Every ring fits the assumed casing, with positive gaps and a finite K_g.
        const DamperGaps g = cat.gaps(r);
        QVERIFY(g.lateralGap_m > 0.0 && g.outerPeripheralGap_m > 0.0);
        QVERIFY(cat.damperConstant_m3(r) > 0.0);
    }

    void contents()
    {
        const auto &cat = DamperCatalogue::builtIn();
        QCOMPARE(cat.rings().size(), std::size_t(11));
        QCOMPARE(cat.fluids().size(), std::size_t(3));
        TORSION_COMPARE_NEAR(cat.casing().internalWidth_m, 0.020, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(cat.casing().internalOuterRadius_m, 0.121, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(cat.casing().innerPeripheralGap_m, 0.0005, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(cat.defaultDensity_kg_m3(), 970.0, 0.0, 1e-12);
        const FluidSpec &standard = cat.fluid("No.02");
        QVERIFY(standard.standard);
        QVERIFY(standard.densityAssumed);
        TORSION_COMPARE_NEAR(standard.kinematicViscosity_m2_s, 0.1, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(standard.dynamicViscosity_Pa_s(), 97.0, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(cat.fluid("No.01").kinematicViscosity_m2_s, 0.05, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(cat.fluid("No.03").kinematicViscosity_m2_s, 0.3, 0.0, 1e-12);
        QVERIFY(!cat.fluid("No.01").standard);
        QCOMPARE(cat.ringIds().front(), std::string("No.01-L"));
        QCOMPARE(cat.fluidIds().size(), std::size_t(3));
        // Same lateral gap for all P rings (0.5 mm), same outer gap for all L rings (0.5 mm).
        for (const auto &r : cat.rings()) {
            const DamperGaps g = cat.gaps(r);
            if (r.series == RingSeries::PeripheralGap)
                TORSION_COMPARE_NEAR(g.lateralGap_m, 0.5e-3, 1e-12, 0.0);
            if (r.series == RingSeries::LateralGap)
                TORSION_COMPARE_NEAR(g.outerPeripheralGap_m, 0.5e-3, 1e-12, 0.0);
        }
    }

    void tolerantLookup()
    {
        const auto &cat = DamperCatalogue::builtIn();
        QCOMPARE(cat.ring("no.03-l").id, std::string("No.03-L"));
        QCOMPARE(cat.ring("No 03-L").id, std::string("No.03-L"));
        QCOMPARE(cat.fluid("NO.02").id, std::string("No.02"));
        QVERIFY(cat.findRing("No.07-L") == nullptr);
        QVERIFY(cat.findFluid("") == nullptr);
    }

    void unknownIdListsKnownIds()
    {
        const auto &cat = DamperCatalogue::builtIn();
        try {
            (void)cat.ring("No.09-X");
            QFAIL("no exception");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), QStringLiteral("ring"));
            const QString msg = QString::fromUtf8(e.what());
            QVERIFY2(msg.contains(QStringLiteral("No.09-X")), qPrintable(msg));
            for (const auto &id : cat.ringIds())
                QVERIFY2(msg.contains(QString::fromStdString(id)), qPrintable(msg));
        }
        QCOMPARE(inputErrorField([&] { return cat.fluid("silicone"); }), QStringLiteral("fluid"));
    }

    void malformedDocumentsAreRejected_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QString>("field");
        QTest::newRow("not JSON") << QByteArray("\"rings\": [") << QByteArray("\"rings\": [[[")
                                  << QString();
        QTest::newRow("missing inertia") << QByteArray("\"inertia_kg_m2\": 3.029e-2,")
                                         << QByteArray() << "/rings/2/inertia_kg_m2";
        QTest::newRow("negative viscosity") << QByteArray("\"kinematic_viscosity_m2_s\": 3.0e-1")
                                            << QByteArray("\"kinematic_viscosity_m2_s\": -3.0e-1")
                                            << "/fluids/2/kinematic_viscosity_m2_s";
        QTest::newRow("bad series")
            << QByteArray("\"id\": \"No.04-L\", \"series\": \"L\"")
            << QByteArray("\"id\": \"No.04-L\", \"series\": \"Q\"") << "/rings/3/series";
        QTest::newRow("duplicate id") << QByteArray("\"id\": \"No.04-L\"")
                                      << QByteArray("\"id\": \"No.03-L\"") << "/rings/3/id";
        QTest::newRow("ring too wide") << QByteArray("\"width_m\": 1.500e-2")
                                       << QByteArray("\"width_m\": 2.500e-2") << "/rings/5/width_m";
        QTest::newRow("wrong format") << QByteArray("torsionbench-damper-catalogue")
                                      << QByteArray("something-else") << "/format";
    }

    void malformedDocumentsAreRejected()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QString, field);
        QByteArray text = builtInText();
        QVERIFY(!text.isEmpty());
        QVERIFY2(text.contains(from), from.constData());
        text.replace(text.indexOf(from), from.size(), to);
        try {
            (void)DamperCatalogue::fromJson(text, "edited.json");
            QFAIL("no exception");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().file), QStringLiteral("edited.json"));
            QCOMPARE(QString::fromStdString(e.location().field), field);
        }
    }

    void missingFileIsAnInputError()
    {
        QCOMPARE(inputErrorField([] {
                     return DamperCatalogue::fromFile(
                         QStringLiteral("/nonexistent/catalogue.json"));
                 }),
                 QString());
    }
};

QTEST_GUILESS_MAIN(TestDamperCatalogue)
#include "tst_dampercatalogue.moc"
