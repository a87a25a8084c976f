// Damper geometry: ring inertia against Table II and a numerical integral, K_g (Eq. 3) against a
// numerical integration of the Couette shear stress, gaps in the assumed casing, bad input.

#include <torsion/core/damper/DamperGeometry.h>

#include "DamperTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>

using namespace torsion::core;
using torsion::test::inputErrorField;

namespace {

constexpr double kPi = std::numbers::pi;

// Composite Simpson rule with n (even) intervals.
double simpson(const std::function<double(double)> &f, double a, double b, int n)
{
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i)
        s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return s * h / 3.0;
}

// Torque per unit viscosity and unit relative angular speed, integrated over the wetted surfaces:
// the film at radius r shears at r * Omega / h, so dT = mu (Omega r / h) r dA.
double shearTorquePerMuOmega(const RingDimensions &ring, const DamperGaps &gaps)
{
    const int n = 2000;
    // Each annular face: dA = 2 pi r dr.
    const double face =
        simpson([&](double r) { return (r / gaps.lateralGap_m) * r * 2.0 * kPi * r; },
                ring.innerRadius_m, ring.outerRadius_m, n);
    // Cylindrical faces: integrate along the axial width (constant integrand, done the same way).
    auto cylinder = [&](double radius, double gap) {
        return simpson([&](double) { return (radius / gap) * radius * 2.0 * kPi * radius; }, 0.0,
                       ring.width_m, 2);
    };
    double t = 2.0 * face + cylinder(ring.outerRadius_m, gaps.outerPeripheralGap_m);
    if (ring.innerRadius_m > 0.0)
        t += cylinder(ring.innerRadius_m, gaps.innerPeripheralGap_m);
    return t;
}

} // namespace

class TestDamperGeometry : public QObject
{
    Q_OBJECT

private slots:
    void ringInertiaMatchesTableII_data()
    {
        // DOMAIN.md section 5, Table II: I [kg m^2], b, R_o, R_i [m].
        QTest::addColumn<double>("listed");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("ro");
        QTest::addColumn<double>("ri");
        QTest::newRow("No.01-L") << 3.256e-2 << 1.940e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.02-S") << 3.200e-2 << 1.900e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.03-L") << 3.029e-2 << 1.800e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.04-L") << 2.882e-2 << 1.700e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.05-L") << 2.723e-2 << 1.600e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.06-L") << 2.564e-2 << 1.500e-2 << 1.205e-1 << 9.040e-2;
        QTest::newRow("No.01-P") << 3.229e-2 << 1.900e-2 << 1.207e-1 << 9.040e-2;
        QTest::newRow("No.03-P") << 3.115e-2 << 1.900e-2 << 1.200e-1 << 9.040e-2;
        QTest::newRow("No.04-P") << 3.031e-2 << 1.900e-2 << 1.195e-1 << 9.040e-2;
        QTest::newRow("No.05-P") << 2.960e-2 << 1.900e-2 << 1.190e-1 << 9.040e-2;
        QTest::newRow("No.06-P") << 2.890e-2 << 1.900e-2 << 1.185e-1 << 9.040e-2;
    }

    void ringInertiaMatchesTableII()
    {
        QFETCH(double, listed);
        QFETCH(double, b);
        QFETCH(double, ro);
        QFETCH(double, ri);
        const RingDimensions ring{b, ro, ri};
        const double rho = 7.44e3;
        const double inertia = ringInertia(ring, rho);
        // Within ~1-2 % of the listed value (DOMAIN.md section 6).
        TORSION_COMPARE_NEAR(inertia, listed, 0.0, 0.02);
        // Independent: I = integral of r^2 dm, dm = rho b 2 pi r dr.
        const double numeric =
            simpson([&](double r) { return rho * b * 2.0 * kPi * r * r * r; }, ri, ro, 200);
        TORSION_COMPARE_NEAR(inertia, numeric, 0.0, 1e-12);
    }

    void damperConstantMatchesShearIntegral_data()
    {
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("ro");
        QTest::addColumn<double>("ri");
        QTest::addColumn<double>("hs");
        QTest::addColumn<double>("ho");
        QTest::addColumn<double>("hi");
        QTest::newRow("standard ring, 0.5 mm gaps")
            << 0.019 << 0.1205 << 0.0904 << 5e-4 << 5e-4 << 5e-4;
        QTest::newRow("unequal gaps") << 0.015 << 0.1185 << 0.0904 << 2.5e-3 << 1e-3 << 3e-4;
        QTest::newRow("solid disc") << 0.01 << 0.05 << 0.0 << 1e-3 << 1e-3 << 0.0;
    }

    void damperConstantMatchesShearIntegral()
    {
        QFETCH(double, b);
        QFETCH(double, ro);
        QFETCH(double, ri);
        QFETCH(double, hs);
        QFETCH(double, ho);
        QFETCH(double, hi);
        const RingDimensions ring{b, ro, ri};
        const DamperGaps gaps{hs, ho, hi};
        TORSION_COMPARE_NEAR(damperConstant(ring, gaps), shearTorquePerMuOmega(ring, gaps), 0.0,
                             1e-10);
    }

    void newtonianEstimateMatchesDomainRange()
    {
        // DOMAIN.md section 6: K_g rho nu with 0.5 mm gaps gives about 70-440 N m s/rad for the
        // three fluids (0.05, 0.1, 0.3 m^2/s, rho 970 kg/m^3) in the standard ring.
        const RingDimensions ring{0.019, 0.1205, 0.0904};
        const double kg = damperConstant(ring, gapsInCasing(ring, CasingDimensions{}));
        const double low = newtonianDamping(kg, 970.0, 0.05);
        const double high = newtonianDamping(kg, 970.0, 0.3);
        QVERIFY2(low > 65.0 && low < 80.0, qPrintable(QString::number(low)));
        QVERIFY2(high > 400.0 && high < 480.0, qPrintable(QString::number(high)));
        TORSION_COMPARE_NEAR(newtonianDamping(kg, 970.0, 0.1), kg * 97.0, 0.0, 1e-14);
    }

    void gapsInAssumedCasing_data()
    {
        // The assumed casing (20.0 mm wide, 121.0 mm outer radius) makes both series step
        // 0.3, 0.5, 1.0, 1.5, 2.0, 2.5 mm (DOMAIN.md section 5).
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("ro");
        QTest::addColumn<double>("lateral");
        QTest::addColumn<double>("outer");
        QTest::newRow("No.01-L") << 1.940e-2 << 1.205e-1 << 0.3e-3 << 0.5e-3;
        QTest::newRow("No.06-L") << 1.500e-2 << 1.205e-1 << 2.5e-3 << 0.5e-3;
        QTest::newRow("No.02-S") << 1.900e-2 << 1.205e-1 << 0.5e-3 << 0.5e-3;
        QTest::newRow("No.01-P") << 1.900e-2 << 1.207e-1 << 0.5e-3 << 0.3e-3;
        QTest::newRow("No.04-P") << 1.900e-2 << 1.195e-1 << 0.5e-3 << 1.5e-3;
        QTest::newRow("No.06-P") << 1.900e-2 << 1.185e-1 << 0.5e-3 << 2.5e-3;
    }

    void gapsInAssumedCasing()
    {
        QFETCH(double, b);
        QFETCH(double, ro);
        QFETCH(double, lateral);
        QFETCH(double, outer);
        const DamperGaps g = gapsInCasing(RingDimensions{b, ro, 0.0904}, CasingDimensions{});
        TORSION_COMPARE_NEAR(g.lateralGap_m, lateral, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(g.outerPeripheralGap_m, outer, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(g.innerPeripheralGap_m, 0.5e-3, 1e-15, 0.0);
    }

    void badGeometryIsRejected()
    {
        const double nan = std::nan("");
        const RingDimensions ok{0.019, 0.1205, 0.0904};
        QCOMPARE(inputErrorField([&] { return ringInertia(ok, -7440.0); }),
                 QStringLiteral("density_kg_m3"));
        QCOMPARE(inputErrorField([] {
                     return ringInertia({0.019, 0.09, 0.1}, 7440.0);
                 }),
                 QStringLiteral("inner_radius_m"));
        QCOMPARE(inputErrorField([&] {
                     return ringInertia({nan, 0.12, 0.09}, 7440.0);
                 }),
                 QStringLiteral("width_m"));
        QCOMPARE(inputErrorField([] {
                     return ringInertia({0.019, -0.12, 0.0}, 7440.0);
                 }),
                 QStringLiteral("outer_radius_m"));
        QCOMPARE(inputErrorField([&] {
                     return damperConstant(ok, {0.0, 5e-4, 5e-4});
                 }),
                 QStringLiteral("lateral_gap_m"));
        QCOMPARE(inputErrorField([&] {
                     return damperConstant(ok, {5e-4, 5e-4, -1.0});
                 }),
                 QStringLiteral("inner_peripheral_gap_m"));
        QCOMPARE(inputErrorField([] {
                     return gapsInCasing({0.021, 0.1205, 0.0904}, CasingDimensions{});
                 }),
                 QStringLiteral("width_m"));
        QCOMPARE(inputErrorField([] {
                     return gapsInCasing({0.019, 0.122, 0.0904}, CasingDimensions{});
                 }),
                 QStringLiteral("outer_radius_m"));
        QCOMPARE(inputErrorField([&] { return newtonianDamping(1.5, 970.0, nan); }),
                 QStringLiteral("kinematic_viscosity_m2_s"));
    }
};

QTEST_GUILESS_MAIN(TestDamperGeometry)
#include "tst_dampergeometry.moc"
