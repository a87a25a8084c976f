// First-order uncertainty of the predicted response (core/crankshaft/ResponseUncertainty.h):
// the exact derivatives against central differences, and the propagated standard deviation
// against the spread of 1000 Monte-Carlo solutions (identified k, c and a fitted law's
// parameter covariance).

#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/ResponseUncertainty.h>
#include <torsion/core/damper/MaxwellFluid.h>
#include <torsion/core/Error.h>

#include <QTest>

#include <Eigen/Cholesky>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace torsion::core;

namespace {

// The built-in engine with a demo-like damper (k, c well away from a locked ring), a unit torque
// on cylinder 1, the casing's response.
struct Case
{
    CrankshaftModel model = defaultCrankshaftModel();
    std::vector<Complex> torques;
    int casing = 0;
    Case()
    {
        model.damper->constant = {1.8e4, 48.0};
        model.damper->law = {};
        torques.assign(model.stations.size(), Complex{0.0, 0.0});
        torques[2] = 100.0; // cylinder 1
        casing = model.damperStation();
    }
};

double amplitude(const TransferMatrixSolver &solver, double omega, const DamperCoefficients &kc,
                 const std::vector<Complex> &torques, int station)
{
    Complex a;
    if (!solver.solveAt(omega, kc, torques, station, a, nullptr))
        return std::nan("");
    return std::abs(a);
}

double stdDev(const std::vector<double> &v)
{
    double m = 0.0, s = 0.0;
    for (double x : v)
        m += x;
    m /= double(v.size());
    for (double x : v)
        s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size() - 1));
}

// Empty when the first-order sigma is within 5 % of the samples' standard deviation, else why.
QString withinFivePercent(double firstOrder, const std::vector<double> &samples, double f_Hz)
{
    const double mc = stdDev(samples);
    if (std::abs(firstOrder - mc) <= 0.05 * mc)
        return {};
    return QStringLiteral("f %1 Hz: first order %2, Monte Carlo %3")
        .arg(f_Hz)
        .arg(firstOrder)
        .arg(mc);
}

} // namespace

class TestResponseUncertainty : public QObject
{
    Q_OBJECT

private slots:
    void derivativesMatchCentralDifferences()
    {
        const Case c;
        const TransferMatrixSolver solver(c.model);
        const DamperCoefficients kc = c.model.damper->constant;
        for (double f : {80.0, 190.0, 230.0, 320.0}) {
            const double w = 2.0 * std::numbers::pi * f;
            for (int station : {c.casing, 2, 8}) {
                ResponseSensitivity s;
                QVERIFY(responseSensitivity(solver, w, kc, c.torques, station, s));
                const double hk = 1e-5 * kc.stiffness_Nm_per_rad;
                const double hc = 1e-5 * kc.damping_Nms_per_rad;
                Complex plus, minus;
                QVERIFY(solver.solveAt(w, {kc.stiffness_Nm_per_rad + hk, kc.damping_Nms_per_rad},
                                       c.torques, station, plus, nullptr));
                QVERIFY(solver.solveAt(w, {kc.stiffness_Nm_per_rad - hk, kc.damping_Nms_per_rad},
                                       c.torques, station, minus, nullptr));
                const Complex fdk = (plus - minus) / (2.0 * hk);
                QVERIFY(solver.solveAt(w, {kc.stiffness_Nm_per_rad, kc.damping_Nms_per_rad + hc},
                                       c.torques, station, plus, nullptr));
                QVERIFY(solver.solveAt(w, {kc.stiffness_Nm_per_rad, kc.damping_Nms_per_rad - hc},
                                       c.torques, station, minus, nullptr));
                const Complex fdc = (plus - minus) / (2.0 * hc);
                const QString what = QStringLiteral("f %1 Hz, station %2").arg(f).arg(station);
                QVERIFY2(std::abs(s.dAngle_dStiffness - fdk) <= 1e-6 * std::abs(fdk),
                         qPrintable(what));
                QVERIFY2(std::abs(s.dAngle_dDamping - fdc) <= 1e-6 * std::abs(fdc),
                         qPrintable(what));
                QVERIFY(std::abs(s.amplitude_rad - std::abs(s.angle_rad)) == 0.0);
            }
        }
    }

    // Independent 2 % errors of k and c: the first-order sigma of the casing amplitude against
    // the spread of 1000 solutions with k, c drawn from them.
    void monteCarloMatchesFirstOrderForKc()
    {
        const Case c;
        const TransferMatrixSolver solver(c.model);
        const DamperCoefficients kc = c.model.damper->constant;
        const double sk = 0.02 * kc.stiffness_Nm_per_rad, sc = 0.02 * kc.damping_Nms_per_rad;
        std::mt19937_64 rng(42);
        std::normal_distribution<double> gauss;
        for (double f : {150.0, 215.0, 260.0}) {
            const double w = 2.0 * std::numbers::pi * f;
            ResponseSensitivity s;
            QVERIFY(responseSensitivity(solver, w, kc, c.torques, c.casing, s));
            const double firstOrder = amplitudeStdErr(s, sk, sc);
            std::vector<double> samples;
            for (int i = 0; i < 1000; ++i)
                samples.push_back(amplitude(solver, w,
                                            {kc.stiffness_Nm_per_rad + sk * gauss(rng),
                                             kc.damping_Nms_per_rad + sc * gauss(rng)},
                                            c.torques, c.casing));
            const QString failure = withinFivePercent(firstOrder, samples, f);
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
        }
    }

    // A two-mode law with correlated parameter errors (covariance as MaxwellFitResult gives it).
    void monteCarloMatchesFirstOrderForALaw()
    {
        const Case c;
        const TransferMatrixSolver solver(c.model);
        const MaxwellFluid fluid({{30.0, 3.0e-4}, {8.0, 2.0e-5}});
        const double kg = 0.6; // m^3, of the order of the paper rings (K_g, Eq. 3)
        const std::vector<double> sigma{0.3, 3.0e-6, 0.16, 4.0e-7};
        Eigen::Matrix4d cov = Eigen::Matrix4d::Zero();
        for (int i = 0; i < 4; ++i)
            cov(i, i) = sigma[std::size_t(i)] * sigma[std::size_t(i)];
        cov(0, 1) = cov(1, 0) = 0.6 * sigma[0] * sigma[1];
        cov(2, 3) = cov(3, 2) = -0.4 * sigma[2] * sigma[3];
        std::vector<double> flat(16);
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                flat[std::size_t(a * 4 + b)] = cov(a, b);
        const Eigen::Matrix4d l = cov.llt().matrixL();
        std::mt19937_64 rng(7);
        std::normal_distribution<double> gauss;
        for (double f : {170.0, 240.0}) {
            const double w = 2.0 * std::numbers::pi * f;
            ResponseSensitivity s;
            QVERIFY(responseSensitivity(solver, w, damperCoefficients(fluid, kg, w), c.torques,
                                        c.casing, s));
            const double firstOrder = amplitudeStdErr(s, fluid, kg, w, flat);
            std::vector<double> samples;
            for (int i = 0; i < 1000; ++i) {
                Eigen::Vector4d z;
                for (int j = 0; j < 4; ++j)
                    z[j] = gauss(rng);
                const Eigen::Vector4d p = l * z;
                const MaxwellFluid drawn(
                    {{30.0 + p[0], 3.0e-4 + p[1]}, {8.0 + p[2], 2.0e-5 + p[3]}});
                samples.push_back(
                    amplitude(solver, w, damperCoefficients(drawn, kg, w), c.torques, c.casing));
            }
            const QString failure = withinFivePercent(firstOrder, samples, f);
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
        }
        // The covariance must fit the law.
        ResponseSensitivity s;
        QVERIFY(responseSensitivity(solver, 1000.0, damperCoefficients(fluid, kg, 1000.0),
                                    c.torques, c.casing, s));
        QVERIFY_THROWS_EXCEPTION(
            InputError, (void)amplitudeStdErr(s, fluid, kg, 1000.0, std::vector<double>(4)));
    }

    void noDamperNoDerivative()
    {
        CrankshaftModel m = defaultCrankshaftModel();
        m.damper.reset();
        const TransferMatrixSolver solver(m);
        std::vector<Complex> torques(m.stations.size(), Complex{0.0, 0.0});
        torques[2] = 1.0;
        ResponseSensitivity s;
        QVERIFY(!responseSensitivity(solver, 1000.0, {1.0, 1.0}, torques, 0, s));
    }
};

QTEST_GUILESS_MAIN(TestResponseUncertainty)
#include "tst_responseuncertainty.moc"
