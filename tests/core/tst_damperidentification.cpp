// Identification of k and c (DOMAIN.md Eqs. 5-6): recovery from phasors synthesised by the inverse
// relation, a time-domain check of the sign conventions, uncertainty propagation against Monte
// Carlo and a closed form, partial derivatives against finite differences, conditioning flags.

#include <torsion/core/damper/DamperIdentification.h>

#include "DamperTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

using namespace torsion::core;
using torsion::test::inputErrorField;
using torsion::test::throwsComputationError;
using cd = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
const cd kCasing = std::polar(1.0e-3, 0.7); // arbitrary casing phasor [rad]

double sampleStd(const std::vector<double> &v)
{
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v)
        s += (x - mean) * (x - mean);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double sampleCov(const std::vector<double> &a, const std::vector<double> &b)
{
    double ma = 0.0, mb = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ma += a[i];
        mb += b[i];
    }
    ma /= static_cast<double>(a.size());
    mb /= static_cast<double>(b.size());
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - ma) * (b[i] - mb);
    return s / static_cast<double>(a.size() - 1);
}

// Steady-state ring response by direct time integration of I phi_d'' + c (phi_d' - phi_p') +
// k (phi_d - phi_p) = 0 with phi_p = Re(Phi_p e^{j w t}) (RK4), projected onto e^{j w t} over whole
// periods after the transient has died away. Independent of the phasor algebra under test.
cd simulatedRingPhasor(double k, double c, double inertia, double w, cd casing)
{
    const double period = 2.0 * kPi / w;
    const int stepsPerPeriod = 2000;
    const double dt = period / stepsPerPeriod;
    auto casingAngle = [&](double t) { return std::real(casing * std::exp(cd(0.0, w * t))); };
    auto casingSpeed = [&](double t) {
        return std::real(cd(0.0, w) * casing * std::exp(cd(0.0, w * t)));
    };
    auto accel = [&](double t, double x, double v) {
        return -(c * (v - casingSpeed(t)) + k * (x - casingAngle(t))) / inertia;
    };
    double x = 0.0, v = 0.0, t = 0.0;
    const int settle = 60; // periods; transient decays with c / (2 I) per second
    const int measure = 4;
    cd acc = 0.0;
    for (int p = 0; p < settle + measure; ++p) {
        for (int s = 0; s < stepsPerPeriod; ++s) {
            if (p >= settle) // rectangle rule over whole periods is spectrally exact here
                acc += x * std::exp(cd(0.0, -w * t));
            const double k1x = v, k1v = accel(t, x, v);
            const double k2x = v + 0.5 * dt * k1v,
                         k2v = accel(t + 0.5 * dt, x + 0.5 * dt * k1x, k2x);
            const double k3x = v + 0.5 * dt * k2v,
                         k3v = accel(t + 0.5 * dt, x + 0.5 * dt * k2x, k3x);
            const double k4x = v + dt * k3v, k4v = accel(t + dt, x + dt * k3x, k4x);
            x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += dt;
        }
    }
    return 2.0 * acc / static_cast<double>(measure * stepsPerPeriod);
}

} // namespace

class TestDamperIdentification : public QObject
{
    Q_OBJECT

private slots:
    void recoversStiffnessAndDamping_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("c");
        QTest::addColumn<double>("inertia");
        QTest::addColumn<double>("frequencyHz");
        QTest::newRow("paper magnitudes") << 3.0e4 << 2.0e3 << 0.03 << 300.0;
        QTest::newRow("paper, low viscosity") << 2.0e4 << 1.0e3 << 0.032 << 150.0;
        QTest::newRow("Den Hartog optimum-ish") << 5.0e3 << 40.0 << 0.03 << 150.0;
        QTest::newRow("stiff oil above ring") << 2.0e6 << 300.0 << 0.0289 << 120.0;
        QTest::newRow("soft, light damping") << 100.0 << 5.0 << 0.0256 << 400.0;
    }

    void recoversStiffnessAndDamping()
    {
        QFETCH(double, k);
        QFETCH(double, c);
        QFETCH(double, inertia);
        QFETCH(double, frequencyHz);
        const double w = 2.0 * kPi * frequencyHz;
        const cd r = ringToCasingRatio(k, c, w, inertia);
        // The inverse relation must itself satisfy the equation of motion:
        // -I w^2 r + (k + j w c)(r - 1) = 0.
        const cd z(k, w * c);
        const cd eom = -inertia * w * w * r + z * (r - 1.0);
        TORSION_COMPARE_NEAR(std::abs(eom), 0.0, 1e-9 * std::abs(z), 0.0);

        const auto id =
            identifyDamper(PhasorEstimate{kCasing}, PhasorEstimate{r * kCasing}, w, inertia);
        TORSION_COMPARE_NEAR(id.ratio.amplitudeRatio, std::abs(r), 0.0, 1e-12);
        TORSION_COMPARE_NEAR(id.ratio.phaseLag_rad, -std::arg(r), 1e-15, 1e-12);
        QVERIFY(id.ratio.phaseLag_rad > 0.0); // c > 0: the ring lags
        TORSION_COMPARE_NEAR(id.stiffness_Nm_per_rad, k, 0.0, 1e-8);
        TORSION_COMPARE_NEAR(id.damping_Nms_per_rad, c, 0.0, 1e-9);
        // D = |r - 1|^2 = (I w^2)^2 / |Z - I w^2|^2 (from the inverse relation).
        const double dExpected = std::pow(inertia * w * w / std::abs(z - inertia * w * w), 2);
        TORSION_COMPARE_NEAR(id.denominator, dExpected, 0.0, 1e-9);
        QVERIFY(!id.uncertaintySupplied);

        // Second method: complex-ratio form agrees with Eqs. 5-6.
        const cd zRatio = complexStiffnessFromRatio(
            std::polar(id.ratio.amplitudeRatio, -id.ratio.phaseLag_rad), w, inertia);
        TORSION_COMPARE_NEAR(zRatio.real(), id.stiffness_Nm_per_rad, 0.0, 1e-8);
        TORSION_COMPARE_NEAR(zRatio.imag() / w, id.damping_Nms_per_rad, 0.0, 1e-9);
    }

    void signConventionMatchesTimeDomain_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("c");
        QTest::addColumn<double>("frequencyHz");
        QTest::newRow("moderate") << 5.0e3 << 40.0 << 150.0;
        QTest::newRow("heavy damping") << 3.0e4 << 400.0 << 100.0;
    }

    void signConventionMatchesTimeDomain()
    {
        QFETCH(double, k);
        QFETCH(double, c);
        QFETCH(double, frequencyHz);
        const double inertia = 0.03;
        const double w = 2.0 * kPi * frequencyHz;
        const cd ring = simulatedRingPhasor(k, c, inertia, w, kCasing);
        const cd expected = ringToCasingRatio(k, c, w, inertia) * kCasing;
        TORSION_COMPARE_NEAR(std::abs(ring - expected), 0.0, 1e-6 * std::abs(kCasing), 0.0);
        const auto id = identifyDamper(PhasorEstimate{kCasing}, PhasorEstimate{ring}, w, inertia);
        QVERIFY(id.ratio.phaseLag_rad > 0.0);
        TORSION_COMPARE_NEAR(id.stiffness_Nm_per_rad, k, 0.0, 1e-3);
        TORSION_COMPARE_NEAR(id.damping_Nms_per_rad, c, 0.0, 1e-3);
    }

    void paperMagnitudesAreIllConditioned()
    {
        // k ~ 3e4, c ~ 2e3, I ~ 0.03, f ~ 300 Hz (DOMAIN.md section 3): lag only ~2 degrees.
        const double w = 2.0 * kPi * 300.0;
        const double inertia = 0.03;
        const cd r = ringToCasingRatio(3.0e4, 2.0e3, w, inertia);
        // Harmonic estimates with an excellent signal-to-noise ratio of 1000 in each channel.
        const double sigma = 1e-3 * std::abs(kCasing);
        const auto id =
            identifyDamper(PhasorEstimate::fromComponentStdErr(kCasing, sigma),
                           PhasorEstimate::fromComponentStdErr(r * kCasing, sigma), w, inertia);
        const double lagDeg = id.ratio.phaseLag_rad * 180.0 / kPi;
        QVERIFY2(lagDeg > 1.0 && lagDeg < 3.0, qPrintable(QString::number(lagDeg)));
        QVERIFY(id.denominator < 1e-3);
        QVERIFY(id.uncertaintySupplied);
        QVERIFY(id.illConditioned);
        QVERIFY(id.flags.uncertaintyExceeded);
        QVERIFY(id.flags.stiffnessUncertaintyExceeded);
        QVERIFY(!id.flags.dampingUncertaintyExceeded);
        // k is hopeless (its relative error >> 1) while c is still determined to a few percent:
        // near lock, k rests on the tiny excess of M over cos(theta).
        QVERIFY(id.stiffnessStdErr_Nm_per_rad > 1.0 * id.stiffness_Nm_per_rad);
        QVERIFY(id.dampingStdErr_Nms_per_rad < 0.1 * id.damping_Nms_per_rad);
        QVERIFY(!id.conditioningNote.empty());
    }

    void defaultRingInertiaUncertaintyIsOnePercent()
    {
        // DOMAIN.md section 6: an inertia from dimensions and the listed Table II values agree to
        // about 1 %, the default. k and c are proportional to I, so the 1 % adds in quadrature to
        // the error propagated from M and theta: sigma^2 = sigma_0^2 + (0.01 k)^2.
        QCOMPARE(IdentificationOptions{}.ringInertiaRelStdErr, 0.01);
        const double w = 2.0 * kPi * 150.0;
        const cd r = ringToCasingRatio(5.0e3, 40.0, w, 0.03);
        IdentificationOptions exact;
        exact.ringInertiaRelStdErr = 0.0;
        const double sigma = 1e-3 * std::abs(kCasing);
        const PhasorEstimate casing = PhasorEstimate::fromComponentStdErr(kCasing, sigma);
        const PhasorEstimate ring = PhasorEstimate::fromComponentStdErr(r * kCasing, sigma);
        const auto id0 = identifyDamper(casing, ring, w, 0.03, exact);
        const auto id = identifyDamper(casing, ring, w, 0.03);
        TORSION_COMPARE_NEAR(id.stiffnessStdErr_Nm_per_rad,
                             std::hypot(id0.stiffnessStdErr_Nm_per_rad, 0.01 * 5.0e3), 0.0, 1e-9);
        TORSION_COMPARE_NEAR(id.dampingStdErr_Nms_per_rad,
                             std::hypot(id0.dampingStdErr_Nms_per_rad, 0.01 * 40.0), 0.0, 1e-9);
        // Exact phasors: only the inertia's 1 % is left.
        const auto idExact =
            identifyDamper(PhasorEstimate{kCasing}, PhasorEstimate{r * kCasing}, w, 0.03);
        TORSION_COMPARE_NEAR(idExact.stiffnessStdErr_Nm_per_rad, 0.01 * 5.0e3, 0.0, 1e-9);
        TORSION_COMPARE_NEAR(idExact.dampingStdErr_Nms_per_rad, 0.01 * 40.0, 0.0, 1e-9);
    }

    void wellConditionedPointIsNotFlagged()
    {
        const double w = 2.0 * kPi * 150.0;
        const cd r = ringToCasingRatio(5.0e3, 40.0, w, 0.03);
        const double sigma = 1e-3 * std::abs(kCasing);
        const auto id =
            identifyDamper(PhasorEstimate::fromComponentStdErr(kCasing, sigma),
                           PhasorEstimate::fromComponentStdErr(r * kCasing, sigma), w, 0.03);
        QVERIFY2(!id.illConditioned, id.conditioningNote.c_str());
        QVERIFY(id.conditioningNote.empty());
        QVERIFY(id.stiffnessStdErr_Nm_per_rad > 0.0);
        QVERIFY(id.stiffnessStdErr_Nm_per_rad < 0.25 * id.stiffness_Nm_per_rad);
    }

    void nearLockedRingIsFlagged_data()
    {
        QTest::addColumn<bool>("withErrors");
        QTest::newRow("no standard errors") << false;
        QTest::newRow("with standard errors") << true;
    }

    void nearLockedRingIsFlagged()
    {
        QFETCH(bool, withErrors);
        const double w = 2.0 * kPi * 300.0;
        const cd r = ringToCasingRatio(3.0e4, 1.0e5, w, 0.03); // very viscous: |r - 1| ~ 6e-4
        const double sigma = withErrors ? 1e-3 * std::abs(kCasing) : 0.0;
        const auto id =
            identifyDamper(PhasorEstimate::fromComponentStdErr(kCasing, sigma),
                           PhasorEstimate::fromComponentStdErr(r * kCasing, sigma), w, 0.03);
        QVERIFY(id.illConditioned);
        QVERIFY(id.flags.relativeMotionTooSmall);
        QCOMPARE(id.flags.relativeMotionNotSignificant, withErrors);
        QCOMPARE(id.flags.uncertaintyExceeded, withErrors);
        // The numbers themselves are still the exact inverse of the synthesis.
        TORSION_COMPARE_NEAR(id.damping_Nms_per_rad, 1.0e5, 0.0, 1e-7);
    }

    void ringBuriedInNoiseIsFlagged()
    {
        const double w = 2.0 * kPi * 150.0;
        const cd r = ringToCasingRatio(5.0e3, 40.0, w, 0.03);
        const double sigma = 0.5 * std::abs(r * kCasing); // SNR 2 in the ring channel
        const auto id =
            identifyDamper(PhasorEstimate::fromComponentStdErr(kCasing, 1e-9),
                           PhasorEstimate::fromComponentStdErr(r * kCasing, sigma), w, 0.03);
        QVERIFY(id.illConditioned);
        QVERIFY(id.flags.ratioNotSignificant);
    }

    void exactlyLockedRingIsRefused()
    {
        QVERIFY(throwsComputationError([] {
            return identifyDamper(PhasorEstimate{kCasing}, PhasorEstimate{kCasing}, 100.0, 0.03);
        }));
        QVERIFY(throwsComputationError([] { return complexStiffnessFromRatio(1.0, 100.0, 0.03); }));
        // Undamped ring resonance: k = I w^2, c = 0.
        QVERIFY(throwsComputationError(
            [] { return ringToCasingRatio(0.03 * 1.0e4, 0.0, 100.0, 0.03); }));
    }

    void partialDerivativesMatchFiniteDifferences_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("c");
        QTest::addColumn<double>("frequencyHz");
        QTest::newRow("moderate") << 5.0e3 << 40.0 << 150.0;
        QTest::newRow("paper") << 3.0e4 << 2.0e3 << 300.0;
        QTest::newRow("stiff") << 2.0e6 << 300.0 << 120.0;
    }

    void partialDerivativesMatchFiniteDifferences()
    {
        QFETCH(double, k);
        QFETCH(double, c);
        QFETCH(double, frequencyHz);
        const double w = 2.0 * kPi * frequencyHz;
        const double inertia = 0.03;
        const cd r = ringToCasingRatio(k, c, w, inertia);
        RatioEstimate base{std::abs(r), -std::arg(r)};
        const auto id = identifyDamper(base, w, inertia);
        // Central differences with steps small against |r - 1| (the scale of the curvature).
        const double h = 1e-4 * id.relativeMotion;
        auto at = [&](double dm, double dt) {
            RatioEstimate e = base;
            e.amplitudeRatio += dm;
            e.phaseLag_rad += dt;
            return identifyDamper(e, w, inertia);
        };
        const auto mp = at(h, 0.0), mm = at(-h, 0.0), tp = at(0.0, h), tm = at(0.0, -h);
        const double dkdM = (mp.stiffness_Nm_per_rad - mm.stiffness_Nm_per_rad) / (2.0 * h);
        const double dcdM = (mp.damping_Nms_per_rad - mm.damping_Nms_per_rad) / (2.0 * h);
        const double dkdT = (tp.stiffness_Nm_per_rad - tm.stiffness_Nm_per_rad) / (2.0 * h);
        const double dcdT = (tp.damping_Nms_per_rad - tm.damping_Nms_per_rad) / (2.0 * h);
        const double scaleK = std::abs(id.dk_dM) + std::abs(id.dk_dtheta);
        const double scaleC = std::abs(id.dc_dM) + std::abs(id.dc_dtheta);
        TORSION_COMPARE_NEAR(id.dk_dM, dkdM, 1e-6 * scaleK, 1e-6);
        TORSION_COMPARE_NEAR(id.dk_dtheta, dkdT, 1e-6 * scaleK, 1e-6);
        TORSION_COMPARE_NEAR(id.dc_dM, dcdM, 1e-6 * scaleC, 1e-6);
        TORSION_COMPARE_NEAR(id.dc_dtheta, dcdT, 1e-6 * scaleC, 1e-6);
    }

    void uncertaintyMatchesMonteCarlo_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("c");
        QTest::addColumn<double>("frequencyHz");
        QTest::addColumn<double>("snr");
        QTest::addColumn<double>("inertiaRelStderr");
        QTest::newRow("moderate, SNR 300") << 5.0e3 << 40.0 << 150.0 << 300.0 << 0.0;
        QTest::newRow("moderate, SNR 300, I 1%") << 5.0e3 << 40.0 << 150.0 << 300.0 << 0.01;
        QTest::newRow("heavy damping, SNR 3000") << 3.0e4 << 400.0 << 200.0 << 3000.0 << 0.01;
        QTest::newRow("paper, SNR 1e5") << 3.0e4 << 2.0e3 << 300.0 << 1.0e5 << 0.0;
    }

    void uncertaintyMatchesMonteCarlo()
    {
        QFETCH(double, k);
        QFETCH(double, c);
        QFETCH(double, frequencyHz);
        QFETCH(double, snr);
        QFETCH(double, inertiaRelStderr);
        const double w = 2.0 * kPi * frequencyHz;
        const double inertia = 0.03;
        const cd ring = ringToCasingRatio(k, c, w, inertia) * kCasing;
        const double sigmaP = std::abs(kCasing) / snr;
        const double sigmaD = std::abs(ring) / snr;
        IdentificationOptions options;
        options.ringInertiaRelStdErr = inertiaRelStderr;
        const auto id =
            identifyDamper(PhasorEstimate::fromComponentStdErr(kCasing, sigmaP),
                           PhasorEstimate::fromComponentStdErr(ring, sigmaD), w, inertia, options);

        // Closed form for circular errors (Z is holomorphic in both phasors):
        // sigma_Z per component = I w^2 / (D |Phi_p|) sqrt(sigma_d^2 + M^2 sigma_p^2).
        const double m = std::abs(ring) / std::abs(kCasing);
        const double sz =
            inertia * w * w / (id.denominator * std::abs(kCasing)) * std::hypot(sigmaD, m * sigmaP);
        TORSION_COMPARE_NEAR(id.stiffnessStdErr_Nm_per_rad, std::hypot(sz, inertiaRelStderr * k),
                             0.0, 1e-6);
        TORSION_COMPARE_NEAR(id.dampingStdErr_Nms_per_rad, std::hypot(sz / w, inertiaRelStderr * c),
                             0.0, 1e-6);

        std::mt19937_64 rng(20261213);
        std::normal_distribution<double> gauss(0.0, 1.0);
        const int n = 20000;
        std::vector<double> ks, cs;
        ks.reserve(n);
        cs.reserve(n);
        for (int i = 0; i < n; ++i) {
            const cd p = kCasing + sigmaP * cd(gauss(rng), gauss(rng));
            const cd d = ring + sigmaD * cd(gauss(rng), gauss(rng));
            const double in = inertia * (1.0 + inertiaRelStderr * gauss(rng));
            const cd z = complexStiffnessFromRatio(d / p, w, in);
            ks.push_back(z.real());
            cs.push_back(z.imag() / w);
        }
        // 20000 draws: the sample std is good to ~0.5 %; allow 4 % for residual nonlinearity.
        TORSION_COMPARE_NEAR(id.stiffnessStdErr_Nm_per_rad, sampleStd(ks), 0.0, 0.04);
        TORSION_COMPARE_NEAR(id.dampingStdErr_Nms_per_rad, sampleStd(cs), 0.0, 0.04);
        const double covScale = id.stiffnessStdErr_Nm_per_rad * id.dampingStdErr_Nms_per_rad;
        TORSION_COMPARE_NEAR(id.stiffnessDampingCovariance, sampleCov(ks, cs), 0.03 * covScale,
                             0.0);
    }

    void blockScatterEstimate()
    {
        const double w = 2.0 * kPi * 150.0;
        const cd r = ringToCasingRatio(5.0e3, 40.0, w, 0.03);
        std::mt19937_64 rng(7);
        std::normal_distribution<double> gauss(0.0, 1.0);
        std::uniform_real_distribution<double> uni(-1.0, 1.0);
        const int n = 400;
        const double sigma = 2e-3 * std::abs(kCasing);
        std::vector<cd> casing, ring, casingCommon, ringCommon;
        for (int i = 0; i < n; ++i) {
            casing.push_back(kCasing + sigma * cd(gauss(rng), gauss(rng)));
            ring.push_back(r * kCasing + sigma * cd(gauss(rng), gauss(rng)));
            // Common-mode variation (excitation level and phase changing cycle to cycle).
            const cd common = std::polar(1.0 + 0.2 * uni(rng), 0.3 * uni(rng));
            casingCommon.push_back(common * kCasing);
            ringCommon.push_back(common * r * kCasing);
        }
        const auto e = ratioEstimateFromBlocks(casing, ring);
        // Per block r_i has circular error sigma_r = sigma sqrt(1 + M^2) / |Phi_p|.
        const double m = std::abs(r);
        const double sr = sigma * std::sqrt(1.0 + m * m) / std::abs(kCasing);
        const double sM = sr / std::sqrt(double(n));
        TORSION_COMPARE_NEAR(e.amplitudeRatioStdErr, sM, 0.0, 0.15);
        TORSION_COMPARE_NEAR(e.phaseLagStdErr_rad, sM / m, 0.0, 0.15);
        TORSION_COMPARE_NEAR(e.amplitudeRatio, m, 4.0 * sM, 0.0);
        TORSION_COMPARE_NEAR(e.phaseLag_rad, -std::arg(r), 4.0 * sM / m, 0.0);

        const auto ec = ratioEstimateFromBlocks(casingCommon, ringCommon);
        TORSION_COMPARE_NEAR(ec.amplitudeRatio, m, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(ec.amplitudeRatioStdErr, 0.0, 1e-12, 0.0);
        const auto id = identifyDamper(e, w, 0.03);
        TORSION_COMPARE_NEAR(id.stiffness_Nm_per_rad, 5.0e3, 4.0 * id.stiffnessStdErr_Nm_per_rad,
                             0.0);
        TORSION_COMPARE_NEAR(id.damping_Nms_per_rad, 40.0, 4.0 * id.dampingStdErr_Nms_per_rad, 0.0);
    }

    void badInputIsRejected_data()
    {
        QTest::addColumn<double>("omega");
        QTest::addColumn<double>("inertia");
        QTest::addColumn<double>("ratio");
        QTest::addColumn<double>("lag");
        QTest::addColumn<double>("ratioStderr");
        QTest::addColumn<QString>("field");
        const double nan = std::nan("");
        const double inf = std::numeric_limits<double>::infinity();
        QTest::newRow("zero omega") << 0.0 << 0.03 << 0.9 << 0.1 << 0.0 << "omega_rad_s";
        QTest::newRow("negative omega") << -5.0 << 0.03 << 0.9 << 0.1 << 0.0 << "omega_rad_s";
        QTest::newRow("NaN omega") << nan << 0.03 << 0.9 << 0.1 << 0.0 << "omega_rad_s";
        QTest::newRow("negative inertia")
            << 100.0 << -0.03 << 0.9 << 0.1 << 0.0 << "ring_inertia_kg_m2";
        QTest::newRow("zero inertia") << 100.0 << 0.0 << 0.9 << 0.1 << 0.0 << "ring_inertia_kg_m2";
        QTest::newRow("Inf inertia") << 100.0 << inf << 0.9 << 0.1 << 0.0 << "ring_inertia_kg_m2";
        QTest::newRow("zero ratio") << 100.0 << 0.03 << 0.0 << 0.1 << 0.0 << "amplitude_ratio";
        QTest::newRow("NaN ratio") << 100.0 << 0.03 << nan << 0.1 << 0.0 << "amplitude_ratio";
        QTest::newRow("NaN lag") << 100.0 << 0.03 << 0.9 << nan << 0.0 << "phase_lag_rad";
        QTest::newRow("negative stderr")
            << 100.0 << 0.03 << 0.9 << 0.1 << -1e-3 << "amplitude_ratio_stderr";
    }

    void badInputIsRejected()
    {
        QFETCH(double, omega);
        QFETCH(double, inertia);
        QFETCH(double, ratio);
        QFETCH(double, lag);
        QFETCH(double, ratioStderr);
        QFETCH(QString, field);
        RatioEstimate e{ratio, lag, ratioStderr, 0.0, 0.0};
        QCOMPARE(inputErrorField([&] { return identifyDamper(e, omega, inertia); }), field);
    }

    void badPhasorsAreRejected()
    {
        const double nan = std::nan("");
        QCOMPARE(inputErrorField([] {
                     return identifyDamper(PhasorEstimate{cd(std::nan(""), 0.0)},
                                           PhasorEstimate{kCasing}, 100.0, 0.03);
                 }),
                 QStringLiteral("casing.phasor_rad"));
        QCOMPARE(inputErrorField([&] { return PhasorEstimate::fromComponentStdErr(kCasing, nan); }),
                 QStringLiteral("component_stderr_rad"));
        QCOMPARE(inputErrorField([] { return ringToCasingRatio(1.0, 1.0, 0.0, 0.03); }),
                 QStringLiteral("omega_rad_s"));
        QCOMPARE(inputErrorField([] { return ringToCasingRatio(1.0, 1.0, 10.0, -1.0); }),
                 QStringLiteral("ring_inertia_kg_m2"));
        QVERIFY(throwsComputationError([] {
            return identifyDamper(PhasorEstimate{0.0}, PhasorEstimate{kCasing}, 100.0, 0.03);
        }));
        QVERIFY(throwsComputationError([] {
            return identifyDamper(PhasorEstimate{kCasing}, PhasorEstimate{0.0}, 100.0, 0.03);
        }));
        const std::vector<cd> two{kCasing, kCasing};
        QCOMPARE(inputErrorField([&] { return ratioEstimateFromBlocks(two, two); }),
                 QStringLiteral("casing"));
    }
};

QTEST_GUILESS_MAIN(TestDamperIdentification)
#include "tst_damperidentification.moc"
