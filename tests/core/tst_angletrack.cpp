// Sampled inputs -> AngleTrack (speed integration, displacement + mean speed) and the mean
// rotation over whole cycles, against closed forms.

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/TorsionalDisplacement.h>

#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace torsion::core;

class TestAngleTrack : public QObject
{
    Q_OBJECT

private slots:
    void speedIntegratesToClosedForm_data()
    {
        QTest::addColumn<bool>("rpm");
        QTest::addColumn<double>("rate_Hz");
        QTest::newRow("rad/s, 51.2 kHz") << false << 51200.0;
        QTest::newRow("rpm, 20 kHz") << true << 20000.0;
    }
    void speedIntegratesToClosedForm()
    {
        QFETCH(bool, rpm);
        QFETCH(double, rate_Hz);
        // Omega(t) = W0 + a sin(w t): theta = W0 t + a (1 - cos w t) / w. 24th order at 3000 rpm.
        const double w0 = rpmToRadPerSecond(3000.0), a = 5.0, w = 24.0 * w0;
        std::vector<double> t, v;
        for (double x = 0.0; x < 0.2; x += 1.0 / rate_Hz) {
            t.push_back(x);
            const double omega = w0 + a * std::sin(w * x);
            v.push_back(rpm ? radPerSecondToRpm(omega) : omega);
        }
        const AngleTrack track =
            angleFromSpeed(t, v, rpm ? SpeedUnit::Rpm : SpeedUnit::RadPerSecond);
        QCOMPARE(track.size(), t.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double truth = w0 * t[i] + a * (1.0 - std::cos(w * t[i])) / w;
            worst = std::max(worst, std::abs(track.angle_rad[i] - truth));
        }
        // Fourth order: the error scales as (w dt)^4 and stays far below the trapezoidal rule's
        // (computed here as the second method).
        const double dt = 1.0 / rate_Hz;
        double trapezoid = 0.0, worstTrapezoid = 0.0;
        for (std::size_t i = 1; i < t.size(); ++i) {
            const double o0 = w0 + a * std::sin(w * t[i - 1]), o1 = w0 + a * std::sin(w * t[i]);
            trapezoid += 0.5 * (o0 + o1) * (t[i] - t[i - 1]);
            const double truth = w0 * t[i] + a * (1.0 - std::cos(w * t[i])) / w;
            worstTrapezoid = std::max(worstTrapezoid, std::abs(trapezoid - truth));
        }
        qInfo("worst %.3g (trapezoidal %.3g) of amplitude %.3g, w dt %.3g", worst, worstTrapezoid,
              a / w, w * dt);
        QVERIFY(worst < 3e-5 * (a / w) * std::pow(w * dt / 0.147, 4));
        QVERIFY(worst < worstTrapezoid / 20.0);
    }

    void displacementPlusMeanSpeed()
    {
        std::vector<double> t{0.0, 0.01, 0.02, 0.03}, phi{1e-3, -2e-3, 0.5e-3, 0.0};
        const AngleTrack track = angleFromDisplacement(t, phi, 100.0, 0.5);
        for (std::size_t i = 0; i < t.size(); ++i)
            TORSION_COMPARE_NEAR(track.angle_rad[i], 0.5 + 100.0 * t[i] + phi[i], 1e-15, 0.0);
        // A displacement that would turn the part backwards is refused.
        std::vector<double> bad{0.0, -2.0, 0.0, 0.0};
        QVERIFY_THROWS_EXCEPTION(InputError, (void)angleFromDisplacement(t, bad, 100.0));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)angleFromDisplacement(t, phi, 0.0));
        QVERIFY_THROWS_EXCEPTION(
            InputError, (void)angleFromDisplacement(t, std::vector<double>{1.0, 2.0}, 100.0));
    }

    void badSpeedInput()
    {
        const std::vector<double> t{0.0, 0.1, 0.2};
        try {
            (void)angleFromSpeed(t, std::vector<double>{10.0, -1.0, 10.0}, SpeedUnit::RadPerSecond);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("speed[1]"));
        }
        QVERIFY_THROWS_EXCEPTION(
            InputError,
            (void)angleFromSpeed(t, std::vector<double>{10.0, std::nan(""), 10.0}, SpeedUnit::Rpm));
        QVERIFY_THROWS_EXCEPTION(
            InputError, (void)angleFromSpeed(std::vector<double>{0.0, 0.0, 1.0},
                                             std::vector<double>{1.0, 1.0, 1.0}, SpeedUnit::Rpm));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 (void)angleFromSpeed(t, std::vector<double>{1.0}, SpeedUnit::Rpm));
    }

    void meanRotationInverse()
    {
        // theta = W t + 2e-3 cos(1.5 W t): knots exactly one cycle (4 pi / W) apart.
        const double w = 150.0;
        AngleTrack track;
        for (double x = 0.0; x <= 1.0; x += 1e-4) {
            track.time_s.push_back(x);
            track.angle_rad.push_back(w * x + 2e-3 * std::cos(1.5 * w * x));
        }
        const MeanRotation m(track);
        const double c = 4.0 * std::numbers::pi;
        QCOMPARE(m.cycleCount(), static_cast<std::size_t>(std::floor((w - 2e-3) / c)) -
                                     static_cast<std::size_t>(std::ceil(2e-3 / c)));
        const std::vector<double> &T = m.boundaryTimes_s();
        for (std::size_t k = 1; k < T.size(); ++k)
            TORSION_COMPARE_NEAR(T[k] - T[k - 1], c / w, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(m.meanSpeed_rad_s(0, T.size() - 1), w, 0.0, 1e-10);
        for (double a = m.firstBoundary_rad(); a < m.lastBoundary_rad(); a += 0.37) {
            const double tm = m.timeAt(a);
            TORSION_COMPARE_NEAR(m.angleAt(tm), a, 1e-9, 0.0);
        }
        // The displacement is the cosine plus the constant of the knots.
        const DisplacementTrack d = torsionalDisplacement(track);
        const double offset = d.displacement_rad[0] - 2e-3 * std::cos(1.5 * w * d.time_s[0]);
        for (std::size_t i = 0; i < d.time_s.size(); i += 97)
            TORSION_COMPARE_NEAR(d.displacement_rad[i],
                                 2e-3 * std::cos(1.5 * w * d.time_s[i]) + offset, 1e-9, 0.0);
    }
};

QTEST_GUILESS_MAIN(TestAngleTrack)
#include "tst_angletrack.moc"
