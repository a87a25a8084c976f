// Engine excitation: slider-crank, gas and inertia torque harmonics, firing phases, tables.
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;

namespace {

constexpr double kPi = std::numbers::pi;

EngineData engine(double conrod = 0.21)
{
    EngineData e = *defaultCrankshaftModel().engine;
    e.conrodLength_m = conrod;
    return e;
}

/// Fourier coefficient of f over one 720-deg cycle by the midpoint rule (a second method next
/// to the FFT): c_n = (1/2pi') integral f(theta) e^{-j n theta} d theta over [0, 4 pi).
template <typename F> Complex fourier(F f, double order, int steps = 20000)
{
    Complex sum{0.0, 0.0};
    const double h = 4 * kPi / steps;
    for (int i = 0; i < steps; ++i) {
        const double th = (i + 0.5) * h;
        sum += f(th) * std::polar(1.0, -order * th);
    }
    return sum * h / (2 * kPi) * (order == 0.0 ? 0.5 : 1.0);
}

/// IMEP by our own quadrature: integral p dV / V_d with V = V_c + A x(theta).
double imepOf(const PressureTrace &t, const EngineData &e)
{
    const double a = e.pistonArea_m2(), r = e.crankRadius_m(), l = e.conrodLength_m;
    auto vol = [&](double deg) {
        const double th = deg * kPi / 180, lam = r / l;
        return a * (r * (1 - std::cos(th)) +
                    l * (1 - std::sqrt(1 - lam * lam * std::sin(th) * std::sin(th))));
    };
    double w = 0.0;
    const size_t n = t.crankAngle_deg.size();
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        const double a1 = j ? t.crankAngle_deg[j] : t.crankAngle_deg[0] + 720.0;
        w += 0.5 * (t.pressure_Pa[i] + t.pressure_Pa[j]) * (vol(a1) - vol(t.crankAngle_deg[i]));
    }
    return w / (a * e.stroke_m);
}

} // namespace

class TestEngineExcitation : public QObject
{
    Q_OBJECT

private slots:
    void sliderCrankKinematics()
    {
        const SliderCrank sc{0.0625, 0.21};
        TORSION_COMPARE_NEAR(sc.travel(0.0), 0.0, 1e-15, 0);
        TORSION_COMPARE_NEAR(sc.travel(kPi), 0.125, 1e-15, 0);
        // At 90 deg the piston speed per crank speed is exactly r.
        TORSION_COMPARE_NEAR(sc.travelRate(kPi / 2), 0.0625, 1e-15, 0);
        for (double th : {0.3, 1.1, 2.0, 2.9, 4.0, 5.5}) {
            const double h = 1e-5;
            TORSION_COMPARE_NEAR(sc.travelRate(th),
                                 (sc.travel(th + h) - sc.travel(th - h)) / (2 * h), 1e-9, 0);
            TORSION_COMPARE_NEAR(sc.travelAcceleration(th),
                                 (sc.travelRate(th + h) - sc.travelRate(th - h)) / (2 * h), 1e-9,
                                 0);
        }
    }

    void inertiaTorqueMatchesClassicalSeries_data()
    {
        QTest::addColumn<double>("conrod");
        QTest::newRow("lambda 0.298 (default)") << 0.21;
        QTest::newRow("lambda 0.1") << 0.625;
        QTest::newRow("lambda 0.05") << 1.25;
    }

    void inertiaTorqueMatchesClassicalSeries()
    {
        QFETCH(double, conrod);
        const EngineData e = engine(conrod);
        const TorqueHarmonics fft = inertiaTorqueHarmonics(e);
        const TorqueHarmonics series = inertiaTorqueSeries(e);
        const double r = e.crankRadius_m(), lam = r / conrod,
                     scale = e.reciprocatingMass_kg * r * r;
        // The series is truncated after lambda^2: the remainder is O(lambda^3) m r^2.
        for (double n : {1.0, 2.0, 3.0, 4.0})
            TORSION_COMPARE_NEAR(std::abs(fft.at(n) - series.at(n)), 0.0,
                                 0.5 * scale * lam * lam * lam, 0);
        // Exact statements: no mean torque (kinetic energy is periodic), no half orders.
        TORSION_COMPARE_NEAR(std::abs(fft.at(0.0)), 0.0, 1e-12 * scale, 0);
        for (double n : {0.5, 1.5, 2.5, 4.5})
            TORSION_COMPARE_NEAR(std::abs(fft.at(n)), 0.0, 1e-12 * scale, 0);
        // Second method: direct Fourier integral of -m x'' x'.
        const SliderCrank sc{r, conrod};
        for (double n : {1.0, 2.0, 3.0, 6.0}) {
            const Complex c = fourier(
                [&](double th) {
                    return -e.reciprocatingMass_kg * sc.travelAcceleration(th) * sc.travelRate(th);
                },
                n);
            TORSION_COMPARE_NEAR(std::abs(fft.at(n) - c), 0.0, 1e-8 * scale, 0);
        }
    }

    void syntheticTraceHitsItsImep_data()
    {
        QTest::addColumn<double>("imep");
        QTest::newRow("motored-ish 2 bar") << 2.0e5;
        QTest::newRow("part load 8 bar") << 8.0e5;
        QTest::newRow("full load 15.2 bar") << 15.2e5;
    }

    void syntheticTraceHitsItsImep()
    {
        QFETCH(double, imep);
        const EngineData e = engine();
        const PressureTrace t = syntheticPressureTrace(e, imep);
        QCOMPARE(t.crankAngle_deg.size(), size_t(1440));
        TORSION_COMPARE_NEAR(imepOf(t, e), imep, 0, 1e-9);
        // Work identity: mean gas torque = IMEP V_d / (4 pi) per cylinder (crankcase pressure
        // does no net work over a cycle).
        const TorqueHarmonics g = gasTorqueHarmonics(t, e);
        const double vd = e.pistonArea_m2() * e.stroke_m;
        TORSION_COMPARE_NEAR(g.at(0.0).real(), imep * vd / (4 * kPi), 0, 2e-3);
        // Peak pressure of a plausible full-load diesel.
        double peak = 0.0;
        for (double p : t.pressure_Pa)
            peak = std::max(peak, p);
        QVERIFY2(peak > 80e5 && peak < 220e5, qPrintable(QString::number(peak)));
    }

    void gasTorqueOfConstantPressure()
    {
        // Constant pressure p: T = (p - p_cc) A x'(theta), 360-deg periodic: no half orders, no
        // mean; the harmonics equal the direct Fourier integral.
        const EngineData e = engine();
        PressureTrace t;
        for (int i = 0; i < 720; ++i) {
            t.crankAngle_deg.push_back(i);
            t.pressure_Pa.push_back(6.0e5);
        }
        const TorqueHarmonics g = gasTorqueHarmonics(t, e);
        const double scale = 5.0e5 * e.pistonArea_m2() * e.crankRadius_m();
        TORSION_COMPARE_NEAR(std::abs(g.at(0.0)), 0.0, 1e-12 * scale, 0);
        TORSION_COMPARE_NEAR(std::abs(g.at(1.5)), 0.0, 1e-12 * scale, 0);
        const SliderCrank sc{e.crankRadius_m(), e.conrodLength_m};
        for (double n : {1.0, 2.0, 3.0}) {
            const Complex c = fourier(
                [&](double th) { return 5.0e5 * e.pistonArea_m2() * sc.travelRate(th); }, n);
            TORSION_COMPARE_NEAR(std::abs(g.at(n) - c), 0.0, 1e-8 * scale, 0);
        }
    }

    void pressureTraceCsvRoundTrip()
    {
        const EngineData e = engine();
        const PressureTrace t = syntheticPressureTrace(e, 12e5, 720);
        QTemporaryDir dir;
        const QString path = dir.filePath("trace.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# synthetic test trace\ncrank_angle_deg,pressure_Pa\n");
        // Written from -360 deg on: the reader wraps to [0, 720).
        for (size_t i = 0; i < t.crankAngle_deg.size(); ++i) {
            const size_t k = (i + 360) % t.crankAngle_deg.size();
            f.write(QByteArray::number(t.crankAngle_deg[k] - (k >= 360 ? 720.0 : 0.0), 'g', 17) +
                    "," + QByteArray::number(t.pressure_Pa[k], 'g', 17) + "\n");
        }
        f.close();
        const PressureTrace back = loadPressureTrace(path);
        QCOMPARE(back.crankAngle_deg.size(), t.crankAngle_deg.size());
        const TorqueHarmonics a = gasTorqueHarmonics(t, e), b = gasTorqueHarmonics(back, e);
        for (double n : {0.5, 3.0, 6.0, 9.0})
            TORSION_COMPARE_NEAR(std::abs(a.at(n) - b.at(n)), 0.0, 1e-9 * std::abs(a.at(n)), 0);
    }

    void badPressureTraceNamesLineAndColumn()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("angle,p\n0,1e5\n1,abc\n");
        f.close();
        try {
            (void)loadPressureTrace(path);
            QFAIL("expected an InputError");
        } catch (const InputError &err) {
            QCOMPARE(err.location().line, std::int64_t(3));
            QCOMPARE(err.location().column, std::int64_t(2));
            QCOMPARE(err.location().field, std::string("pressure_Pa"));
        }
    }

    void majorOrdersAddInPhase()
    {
        // In-line six, 4-stroke, firing 1-5-3-6-2-4 at 120-deg intervals: for n = 3, 6, 9, 12
        // every cylinder's phase n alpha_i is a multiple of 360 deg.
        const EngineExcitation ex(defaultCrankshaftModel());
        for (double n : {3.0, 6.0, 9.0, 12.0}) {
            TORSION_COMPARE_NEAR(ex.phaseSumFactor(n), 1.0, 1e-12, 0);
            for (int c = 1; c <= 6; ++c)
                TORSION_COMPARE_NEAR(std::abs(ex.phaseFactor(c, n) - 1.0), 0.0, 1e-12, 0);
        }
        // Equal weights cancel every other order completely ...
        for (double n : {0.5, 1.5, 4.5, 5.0, 7.5})
            TORSION_COMPARE_NEAR(ex.phaseSumFactor(n), 0.0, 1e-12, 0);
        // ... but weighted by the first crankshaft mode shape (amplitudes fall along the crank)
        // the minor orders only partly cancel: 0 < |sum x_i e^{-j n alpha_i}| < sum |x_i|.
        const ModalResult modes = computeModes(defaultCrankshaftModel(), RingCoupling::Locked);
        Eigen::Index crank = 1;
        while (std::abs(modes.shapes(0, crank)) < 0.5)
            ++crank;
        const std::vector<int> st = defaultCrankshaftModel().cylinderStations();
        double absSum = 0.0;
        for (int s : st)
            absSum += std::abs(modes.shapes(s, crank));
        for (double n : {1.5, 4.5, 7.5, 2.0, 4.0}) {
            Complex sum{0.0, 0.0};
            for (int c = 1; c <= 6; ++c)
                sum += modes.shapes(st[size_t(c - 1)], crank) * ex.phaseFactor(c, n);
            QVERIFY2(
                std::abs(sum) > 0.02 * absSum && std::abs(sum) < 0.9 * absSum,
                qPrintable(
                    QStringLiteral("order %1: %2 of %3").arg(n).arg(std::abs(sum)).arg(absSum)));
        }
        for (double n : {3.0, 6.0, 9.0}) {
            Complex sum{0.0, 0.0};
            for (int c = 1; c <= 6; ++c)
                sum += modes.shapes(st[size_t(c - 1)], crank) * ex.phaseFactor(c, n);
            // Major orders: all in phase, the sum of the (same-signed) shape entries.
            double signedSum = 0.0;
            for (int s : st)
                signedSum += modes.shapes(s, crank);
            TORSION_COMPARE_NEAR(std::abs(sum), std::abs(signedSum), 1e-12, 0);
        }
    }

    void stationTorquesCarryFiringPhase()
    {
        const CrankshaftModel &m = defaultCrankshaftModel();
        const EngineExcitation ex(m);
        std::vector<Complex> t(m.stations.size());
        ex.stationTorques(4.5, 2000.0, t);
        const Complex t1 = ex.cylinderTorque(4.5, 2000.0);
        // Cylinder 5 fires 120 deg after cylinder 1: lag 4.5 * 120 deg = 540 deg.
        const int s5 = m.cylinderStations()[4];
        TORSION_COMPARE_NEAR(std::abs(t[size_t(s5)] - t1 * std::polar(1.0, -4.5 * 2 * kPi / 3)),
                             0.0, 1e-12 * std::abs(t1), 0);
        TORSION_COMPARE_NEAR(std::abs(t[0]), 0.0, 0, 0); // damper casing: no cylinder
        // Inertia torque grows with the square of speed.
        TORSION_COMPARE_NEAR(std::abs(ex.inertiaTorque(2.0, 3000.0)),
                             2.25 * std::abs(ex.inertiaTorque(2.0, 2000.0)), 0, 1e-12);
    }

    void builtInTableMatchesWiebeModel()
    {
        // The table route with the built-in (synthetic) table must reproduce the Wiebe route:
        // the single-zone model is affine in the IMEP, so linear interpolation is exact up to
        // the table's 10 printed digits.
        const HarmonicCoefficientTable table = HarmonicCoefficientTable::builtIn();
        QVERIFY(table.imeps_Pa().size() >= 2);
        const EngineData e = engine();
        const TorqueHarmonics g = gasTorqueHarmonics(syntheticPressureTrace(e, 15.2e5), e);
        const double ar = e.pistonArea_m2() * e.crankRadius_m();
        for (double n : {0.5, 1.0, 4.5, 6.0, 9.0, 12.0})
            TORSION_COMPARE_NEAR(std::abs(ar * table.coefficient(n, 15.2e5) - g.at(n)), 0.0,
                                 1e-6 * std::abs(g.at(n)) + 1e-9, 0);
        // CSV round trip.
        QTemporaryDir dir;
        QFile f(dir.filePath("t.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(table.toCsv());
        f.close();
        const HarmonicCoefficientTable back = HarmonicCoefficientTable::load(f.fileName());
        TORSION_COMPARE_NEAR(std::abs(back.coefficient(6.0, 9e5) - table.coefficient(6.0, 9e5)),
                             0.0, 1e-8 * std::abs(table.coefficient(6.0, 9e5)), 0);
    }

    void incompleteTableIsRejected()
    {
        QTemporaryDir dir;
        QFile f(dir.filePath("t.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("imep_Pa,order,cos_Pa,sin_Pa\n0,1,1,2\n1e6,1,3,4\n1e6,2,5,6\n");
        f.close();
        QVERIFY_THROWS_EXCEPTION(InputError, (void)HarmonicCoefficientTable::load(f.fileName()));
    }
};

QTEST_GUILESS_MAIN(TestEngineExcitation)
#include "tst_engineexcitation.moc"
