// Maxwell fit: recovery of known parameters from noise-free and noisy synthetic (k, c) data, honest
// parameter errors (scatter over repeated noisy fits), under-determined problems refused.

#include <torsion/core/damper/MaxwellFit.h>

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

namespace {

constexpr double kKg = 1.5; // m^3, about the standard ring with 0.5 mm gaps

// Synthetic observations from the closed-form single/multi-mode Maxwell sums (written out here,
// independent of MaxwellFluid).
std::vector<DamperObservation> synthesise(const std::vector<MaxwellMode> &modes,
                                          const std::vector<double> &omegas, double relNoise,
                                          std::mt19937_64 *rng)
{
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<DamperObservation> out;
    for (double w : omegas) {
        double k = 0.0, c = 0.0;
        for (const auto &m : modes) {
            const double x = w * m.relaxationTime_s;
            c += kKg * m.viscosity_Pa_s / (1.0 + x * x);
            k += kKg * m.viscosity_Pa_s * w * w * m.relaxationTime_s / (1.0 + x * x);
        }
        DamperObservation o;
        o.omega_rad_s = w;
        o.stiffnessStdErr_Nm_per_rad = relNoise > 0.0 ? relNoise * k : 0.0;
        o.dampingStdErr_Nms_per_rad = relNoise > 0.0 ? relNoise * c : 0.0;
        o.stiffness_Nm_per_rad = k + (rng ? o.stiffnessStdErr_Nm_per_rad * gauss(*rng) : 0.0);
        o.damping_Nms_per_rad = c + (rng ? o.dampingStdErr_Nms_per_rad * gauss(*rng) : 0.0);
        out.push_back(o);
    }
    return out;
}

std::vector<double> logSpaced(double lo, double hi, int n)
{
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(lo * std::pow(hi / lo, double(i) / (n - 1)));
    return v;
}

// Orders 3..12 of an engine at 1000-3000 r/min: 2 pi f with f = order * rpm / 60.
std::vector<double> engineBand()
{
    return logSpaced(2.0 * std::numbers::pi * 50.0, 2.0 * std::numbers::pi * 600.0, 10);
}

} // namespace

class TestMaxwellFit : public QObject
{
    Q_OBJECT

private slots:
    void recoversSingleModeNoiseFree_data()
    {
        QTest::addColumn<double>("mu0");
        QTest::addColumn<double>("lambda");
        QTest::addColumn<int>("weighting");
        QTest::newRow("97 Pa s, 0.2 ms, uniform") << 97.0 << 2e-4 << int(FitWeighting::Uniform);
        QTest::newRow("291 Pa s, 1 ms, stderr")
            << 291.0 << 1e-3 << int(FitWeighting::FromStandardErrors);
        QTest::newRow("48 Pa s, 20 us, auto") << 48.5 << 2e-5 << int(FitWeighting::Automatic);
    }

    void recoversSingleModeNoiseFree()
    {
        QFETCH(double, mu0);
        QFETCH(double, lambda);
        QFETCH(int, weighting);
        const auto obs = synthesise({{mu0, lambda}}, engineBand(),
                                    weighting == int(FitWeighting::Uniform) ? 0.0 : 0.01, nullptr);
        MaxwellFitOptions options;
        options.weighting = FitWeighting(weighting);
        const auto fit = fitMaxwell(obs, kKg, options);
        QVERIFY(fit.converged);
        QCOMPARE(fit.fluid.modes().size(), std::size_t(1));
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].viscosity_Pa_s, mu0, 0.0, 1e-9);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].relaxationTime_s, lambda, 0.0, 1e-9);
        TORSION_COMPARE_NEAR(fit.rmsRelativeResidual, 0.0, 1e-9, 0.0);
        QCOMPARE(fit.degreesOfFreedom, 2 * 10 - 2);
        QCOMPARE(fit.residuals.size(), obs.size());
    }

    void recoversSingleModeFromBadStart()
    {
        const auto obs = synthesise({{97.0, 2e-4}}, engineBand(), 0.0, nullptr);
        MaxwellFitOptions options;
        options.initialGuess = {{5.0, 1e-1}}; // factors 20 and 500 off
        const auto fit = fitMaxwell(obs, kKg, options);
        QVERIFY(fit.converged);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].viscosity_Pa_s, 97.0, 0.0, 1e-8);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].relaxationTime_s, 2e-4, 0.0, 1e-8);
    }

    void noisyFitHasHonestErrors()
    {
        // 200 repeated fits with 3 % noise: the reported parameter stderr must match the scatter
        // of the fitted parameters, and the reduced chi-square must be about 1.
        const double mu0 = 97.0, lambda = 2e-4;
        std::mt19937_64 rng(42);
        const int reps = 200;
        std::vector<double> mus, lambdas;
        double meanSigmaMu = 0.0, meanSigmaLambda = 0.0, meanChi2 = 0.0;
        for (int i = 0; i < reps; ++i) {
            const auto obs = synthesise({{mu0, lambda}}, engineBand(), 0.03, &rng);
            const auto fit = fitMaxwell(obs, kKg);
            QCOMPARE(fit.weightingUsed, FitWeighting::FromStandardErrors);
            mus.push_back(fit.fluid.modes()[0].viscosity_Pa_s);
            lambdas.push_back(fit.fluid.modes()[0].relaxationTime_s);
            meanSigmaMu += fit.viscosityStdErr_Pa_s[0] / reps;
            meanSigmaLambda += fit.relaxationTimeStdErr_s[0] / reps;
            meanChi2 += fit.reducedChiSquare / reps;
        }
        auto stats = [](const std::vector<double> &v, double &mean, double &sd) {
            mean = 0.0;
            for (double x : v)
                mean += x / v.size();
            sd = 0.0;
            for (double x : v)
                sd += (x - mean) * (x - mean) / (v.size() - 1);
            sd = std::sqrt(sd);
        };
        double mMu, sMu, mL, sL;
        stats(mus, mMu, sMu);
        stats(lambdas, mL, sL);
        TORSION_COMPARE_NEAR(mMu, mu0, 4.0 * sMu / std::sqrt(double(reps)), 0.0);
        TORSION_COMPARE_NEAR(mL, lambda, 4.0 * sL / std::sqrt(double(reps)), 0.0);
        // 200 repetitions: the scatter is known to ~5 %; allow 20 %.
        TORSION_COMPARE_NEAR(meanSigmaMu, sMu, 0.0, 0.2);
        TORSION_COMPARE_NEAR(meanSigmaLambda, sL, 0.0, 0.2);
        TORSION_COMPARE_NEAR(meanChi2, 1.0, 0.0, 0.15);
    }

    void recoversTwoModesNoiseFree()
    {
        const std::vector<MaxwellMode> truth{{60.0, 1e-3}, {30.0, 3e-5}};
        const auto obs = synthesise(truth, logSpaced(100.0, 1e6, 16), 0.0, nullptr);
        MaxwellFitOptions options;
        options.modes = 2;
        options.maxIterations = 500;
        const auto fit = fitMaxwell(obs, kKg, options);
        QVERIFY(fit.converged);
        QCOMPARE(fit.fluid.modes().size(), std::size_t(2));
        // Sorted longest relaxation time first.
        for (std::size_t i = 0; i < 2; ++i) {
            TORSION_COMPARE_NEAR(fit.fluid.modes()[i].viscosity_Pa_s, truth[i].viscosity_Pa_s, 0.0,
                                 1e-6);
            TORSION_COMPARE_NEAR(fit.fluid.modes()[i].relaxationTime_s, truth[i].relaxationTime_s,
                                 0.0, 1e-6);
        }
    }

    void fitsIdentifiedPoints()
    {
        // End to end: synthesise casing/ring phasors of a damper filled with a Maxwell fluid at
        // orders 3..12 of 2000 r/min, identify each order with noise-level errors, fit.
        const double mu0 = 97.0, lambda = 2e-4, inertia = 0.03;
        const double sigma = 1e-4 * 1e-3; // SNR 1e4 on a 1 mrad casing amplitude
        std::vector<DamperObservation> obs;
        for (double order : {3.0, 4.5, 6.0, 7.5, 9.0, 10.5, 12.0}) {
            const double w = order * 2000.0 / 60.0 * 2.0 * std::numbers::pi;
            const double x = w * lambda;
            const double c = kKg * mu0 / (1.0 + x * x);
            const double k = kKg * mu0 * w * x / (1.0 + x * x);
            const std::complex<double> casing = std::polar(1e-3, 0.3);
            const std::complex<double> ring = ringToCasingRatio(k, c, w, inertia) * casing;
            const auto id =
                identifyDamper(PhasorEstimate::fromComponentStdErr(casing, sigma),
                               PhasorEstimate::fromComponentStdErr(ring, sigma), w, inertia);
            obs.push_back(toObservation(id));
            QCOMPARE(obs.back().omega_rad_s, w);
            QVERIFY(obs.back().stiffnessStdErr_Nm_per_rad > 0.0);
        }
        const auto fit = fitMaxwell(obs, kKg);
        QCOMPARE(fit.weightingUsed, FitWeighting::FromStandardErrors);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].viscosity_Pa_s, mu0, 0.0, 1e-6);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].relaxationTime_s, lambda, 0.0, 1e-6);
    }

    void singlePointWithErrorsIsExact()
    {
        const auto obs = synthesise({{97.0, 2e-4}}, {1500.0}, 0.05, nullptr);
        const auto fit = fitMaxwell(obs, kKg);
        QCOMPARE(fit.degreesOfFreedom, 0);
        const MaxwellMode direct = maxwellModeFromPoint(
            {obs[0].stiffness_Nm_per_rad, obs[0].damping_Nms_per_rad}, 1500.0, kKg);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].viscosity_Pa_s, direct.viscosity_Pa_s, 0.0, 1e-9);
        TORSION_COMPARE_NEAR(fit.fluid.modes()[0].relaxationTime_s, direct.relaxationTime_s, 0.0,
                             1e-9);
        QVERIFY(fit.viscosityStdErr_Pa_s[0] > 0.0);
    }

    void underDeterminedIsRefused()
    {
        const auto one = synthesise({{97.0, 2e-4}}, {1500.0}, 0.05, nullptr);
        MaxwellFitOptions two;
        two.modes = 2;
        QVERIFY(throwsComputationError([&] { return fitMaxwell(one, kKg, two); }));
        MaxwellFitOptions uniform;
        uniform.weighting = FitWeighting::Uniform;
        QVERIFY(throwsComputationError([&] { return fitMaxwell(one, kKg, uniform); }));
        // Three points at the same frequency are still one frequency.
        auto same = synthesise({{97.0, 2e-4}}, {1500.0, 1500.0, 1500.0}, 0.05, nullptr);
        QVERIFY(throwsComputationError([&] { return fitMaxwell(same, kKg, two); }));
        QVERIFY(throwsComputationError(
            [&] { return fitMaxwell(std::vector<DamperObservation>{}, kKg); }));
    }

    void badInputIsRejected()
    {
        auto obs = synthesise({{97.0, 2e-4}}, engineBand(), 0.02, nullptr);
        auto nanK = obs;
        nanK[3].stiffness_Nm_per_rad = std::nan("");
        QCOMPARE(inputErrorField([&] { return fitMaxwell(nanK, kKg); }),
                 QStringLiteral("/observations/3/stiffness_Nm_per_rad"));
        auto zeroOmega = obs;
        zeroOmega[0].omega_rad_s = 0.0;
        QCOMPARE(inputErrorField([&] { return fitMaxwell(zeroOmega, kKg); }),
                 QStringLiteral("/observations/0/omega_rad_s"));
        auto noSigma = obs;
        noSigma[2].dampingStdErr_Nms_per_rad = 0.0;
        MaxwellFitOptions strict;
        strict.weighting = FitWeighting::FromStandardErrors;
        QCOMPARE(inputErrorField([&] { return fitMaxwell(noSigma, kKg, strict); }),
                 QStringLiteral("/observations/2/damping_stderr_Nms_per_rad"));
        // Automatic weighting falls back to relative when some stderr is missing.
        QCOMPARE(fitMaxwell(noSigma, kKg).weightingUsed, FitWeighting::Relative);
        MaxwellFitOptions zeroModes;
        zeroModes.modes = 0;
        QCOMPARE(inputErrorField([&] { return fitMaxwell(obs, kKg, zeroModes); }),
                 QStringLiteral("modes"));
        QCOMPARE(inputErrorField([&] { return fitMaxwell(obs, -1.0); }),
                 QStringLiteral("damper_constant_m3"));
    }
};

QTEST_GUILESS_MAIN(TestMaxwellFit)
#include "tst_maxwellfit.moc"
