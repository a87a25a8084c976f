// First-order uncertainty of the predicted response (core/crankshaft/ResponseUncertainty.h) and
// of whole predictions (PredictionUncertainty.h): the exact derivatives against central
// differences, and the propagated standard deviation against the spread of 1000 Monte-Carlo
// solutions (identified k, c and a fitted law's parameter covariance).

#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/OrderSweep.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/crankshaft/PredictionUncertainty.h>
#include <torsion/core/crankshaft/ResponseUncertainty.h>
#include <torsion/core/damper/MaxwellFluid.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QTest>

#include <Eigen/Cholesky>
#include <Eigen/Core>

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

// Empty when the first-order sigma is within 5 % of the samples' standard deviation, else why
// (at `where`).
QString withinFivePercent(double firstOrder, const std::vector<double> &samples,
                          const QString &where)
{
    const double mc = stdDev(samples);
    if (std::abs(firstOrder - mc) <= 0.05 * mc)
        return {};
    return QStringLiteral("%1: first order %2, Monte Carlo %3").arg(where).arg(firstOrder).arg(mc);
}

// --- whole predictions ------------------------------------------------------------------------

// The built-in engine (shaft diameters and ring geometry given, so every quantity exists) on a
// few orders and speeds around the first crankshaft mode.
struct PredictionCase
{
    CrankshaftModel model = defaultCrankshaftModel();
    EngineExcitation excitation{model};
    PredictionRequest request;
    PredictionCase()
    {
        request.orders = {3.0, 4.5, 6.0, 7.5, 9.0};
        request.speeds_rpm = {1300.0, 1750.0, 1950.0, 2400.0};
    }
    [[nodiscard]] Prediction predict(const DamperUncertainty &damper) const
    {
        PredictionRequest r = request;
        r.damperLaw = damper.law();
        return predictResponse(model, excitation, r);
    }
};

// The two dampers of the tests: demo-like constant k, c with 2 % errors, and a two-mode law with
// correlated parameter errors (a covariance as MaxwellFitResult gives it).
const MaxwellFluid kTwoModes({{30.0, 3.0e-4}, {8.0, 2.0e-5}});
constexpr double kKg = 0.6; // m^3, of the order of the paper rings (K_g, Eq. 3)

std::vector<double> lawCovariance()
{
    const std::vector<double> sigma{0.3, 3.0e-6, 0.16, 4.0e-7};
    std::vector<double> cov(16, 0.0);
    for (std::size_t i = 0; i < 4; ++i)
        cov[i * 4 + i] = sigma[i] * sigma[i];
    cov[0 * 4 + 1] = cov[1 * 4 + 0] = 0.6 * sigma[0] * sigma[1];
    cov[2 * 4 + 3] = cov[3 * 4 + 2] = -0.4 * sigma[2] * sigma[3];
    return cov;
}

DamperUncertainty testDamper(bool law)
{
    if (law)
        return DamperUncertainty::fluidLaw(kTwoModes, kKg, lawCovariance());
    return DamperUncertainty::constant({1.8e4, 48.0}, 0.02 * 1.8e4, 0.02 * 48.0);
}

// The damper's parameters as one vector ([k, c] or [mu_0, lambda_0, ...]) and back.
std::vector<double> parametersOf(const DamperUncertainty &d)
{
    if (!d.isFluidLaw()) {
        const DamperCoefficients kc = d.coefficients(1.0);
        return {kc.stiffness_Nm_per_rad, kc.damping_Nms_per_rad};
    }
    std::vector<double> p;
    for (const MaxwellMode &m : d.fluid()->modes()) {
        p.push_back(m.viscosity_Pa_s);
        p.push_back(m.relaxationTime_s);
    }
    return p;
}

DamperUncertainty withParameters(const DamperUncertainty &d, const std::vector<double> &p)
{
    if (!d.isFluidLaw())
        return DamperUncertainty::constant({p[0], p[1]}, 0.0, 0.0);
    std::vector<MaxwellMode> modes;
    for (std::size_t i = 0; i < p.size(); i += 2)
        modes.push_back({p[i], p[i + 1]});
    return DamperUncertainty::fluidLaw(MaxwellFluid(modes), d.damperConstant_m3(),
                                       std::vector<double>(p.size() * p.size(), 0.0));
}

// Every predicted quantity per speed, named, and the matching propagated series (same order).
struct Quantity
{
    QString name;
    std::vector<double> values;
    const PropagatedSeries *propagated = nullptr;
};

std::vector<Quantity> quantities(const Prediction &p, const PredictionUncertainty *u = nullptr)
{
    std::vector<Quantity> q;
    auto add = [&](QString name, std::vector<double> values, const PropagatedSeries *s) {
        q.push_back({std::move(name), std::move(values), u ? s : nullptr});
    };
    add("synthesised amplitude", p.total.synthesisedAmplitude_rad,
        u ? &u->synthesisedAmplitude_rad : nullptr);
    add("amplitude sum", p.total.amplitudeSum_rad, u ? &u->amplitudeSum_rad : nullptr);
    for (std::size_t o = 0; o < p.sweep.orders.size(); ++o) {
        std::vector<double> a;
        for (std::size_t s = 0; s < p.sweep.speeds_rpm.size(); ++s)
            a.push_back(std::abs(p.sweep.angle(o, s)));
        add(QStringLiteral("order %1 amplitude").arg(p.sweep.orders[o]), a,
            u ? &u->orderAmplitude_rad[o] : nullptr);
    }
    for (std::size_t i = 0; i < p.shafts.size(); ++i) {
        const QString shaft = QString::fromStdString(p.shafts[i].name);
        add("torque " + shaft, p.shafts[i].vibratoryTorque_Nm,
            u ? &u->shafts[i].vibratoryTorque_Nm : nullptr);
        add("shear stress " + shaft, p.shafts[i].shearStress_Pa,
            u ? &u->shafts[i].shearStress_Pa : nullptr);
    }
    add("damper power", p.damperPower_W, u ? &u->damperPower_W : nullptr);
    add("heat load", p.heatLoad_W_per_m2, u ? &u->heatLoad_W_per_m2 : nullptr);
    return q;
}

// The quantities of the Monte Carlo straight from the forced sweep, with the definitions of
// Prediction.h but without the natural frequencies and for a few shafts, so that 1000 draws stay
// fast (checked against predictResponse at the nominal damper).
constexpr std::size_t kSampledShafts[] = {0, 2, 5, 7};

std::vector<Quantity> sweptQuantities(const PredictionCase &c, const DamperUncertainty &d)
{
    SweepRequest r;
    r.orders = c.request.orders;
    r.speeds_rpm = c.request.speeds_rpm;
    r.shaftTorques = true;
    r.damperLaw = d.law();
    const SweepResult sweep = sweepForcedResponse(c.model, c.excitation, r);
    const SynthesisedTotal total = synthesiseTotal(sweep);
    std::vector<Quantity> q;
    q.push_back({"synthesised amplitude", total.synthesisedAmplitude_rad});
    q.push_back({"amplitude sum", total.amplitudeSum_rad});
    const std::size_t no = sweep.orders.size(), ns = sweep.speeds_rpm.size();
    for (std::size_t o = 0; o < no; ++o) {
        std::vector<double> a;
        for (std::size_t s = 0; s < ns; ++s)
            a.push_back(std::abs(sweep.angle(o, s)));
        q.push_back({QStringLiteral("order %1 amplitude").arg(sweep.orders[o]), a});
    }
    std::vector<Complex> t(no);
    for (std::size_t i : kSampledShafts) {
        const QString shaft =
            QString::fromStdString(c.model.stations[i].name + " - " + c.model.stations[i + 1].name);
        std::vector<double> torque, stress;
        for (std::size_t s = 0; s < ns; ++s) {
            for (std::size_t o = 0; o < no; ++o)
                t[o] = sweep.shaftTorque(o, s, i);
            torque.push_back(synthesisedAmplitude(sweep.orders, t));
            stress.push_back(nominalShearStress_Pa(torque.back(), c.model.shafts[i].diameter_m));
        }
        q.push_back({"torque " + shaft, torque});
        q.push_back({"shear stress " + shaft, stress});
    }
    const std::vector<double> power = totalDamperPower_W(sweep);
    std::vector<double> heat;
    for (double w : power)
        heat.push_back(w / c.model.damper->wettedArea_m2());
    q.push_back({"damper power", power});
    q.push_back({"heat load", heat});
    return q;
}

const Quantity *byName(const std::vector<Quantity> &q, const QString &name)
{
    for (const Quantity &x : q)
        if (x.name == name)
            return &x;
    return nullptr;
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

    // The ring's angle and its derivatives against the dynamic-stiffness solve (the ring its own
    // degree of freedom there) and central differences of it.
    void ringDerivativesMatchCentralDifferences()
    {
        const Case c;
        const TransferMatrixSolver solver(c.model);
        const DamperCoefficients kc = c.model.damper->constant;
        const auto ring = [&](double w, DamperCoefficients d) {
            return solveDynamicStiffness(c.model, w, c.torques, &d).ring_rad;
        };
        for (double f : {80.0, 190.0, 230.0, 320.0}) {
            const double w = 2.0 * std::numbers::pi * f;
            ResponseSensitivity s;
            QVERIFY(ringResponseSensitivity(solver, w, kc, c.torques, s));
            const Complex direct = ring(w, kc);
            const QString what = QStringLiteral("f %1 Hz").arg(f);
            QVERIFY2(std::abs(s.angle_rad - direct) <= 1e-9 * std::abs(direct), qPrintable(what));
            const double hk = 1e-5 * kc.stiffness_Nm_per_rad;
            const double hc = 1e-5 * kc.damping_Nms_per_rad;
            const double k = kc.stiffness_Nm_per_rad, cc = kc.damping_Nms_per_rad;
            const Complex fdk = (ring(w, {k + hk, cc}) - ring(w, {k - hk, cc})) / (2.0 * hk);
            const Complex fdc = (ring(w, {k, cc + hc}) - ring(w, {k, cc - hc})) / (2.0 * hc);
            QVERIFY2(std::abs(s.dAngle_dStiffness - fdk) <= 1e-6 * std::abs(fdk), qPrintable(what));
            QVERIFY2(std::abs(s.dAngle_dDamping - fdc) <= 1e-6 * std::abs(fdc), qPrintable(what));
            const double fdAk =
                (std::abs(ring(w, {k + hk, cc})) - std::abs(ring(w, {k - hk, cc}))) / (2.0 * hk);
            QVERIFY2(std::abs(s.dAmplitude_dStiffness - fdAk) <= 1e-6 * std::abs(fdAk),
                     qPrintable(what));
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
            const QString failure =
                withinFivePercent(firstOrder, samples, QStringLiteral("f %1 Hz").arg(f));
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
            const QString failure =
                withinFivePercent(firstOrder, samples, QStringLiteral("f %1 Hz").arg(f));
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
        }
        // The covariance must fit the law.
        ResponseSensitivity s;
        QVERIFY(responseSensitivity(solver, 1000.0, damperCoefficients(fluid, kg, 1000.0),
                                    c.torques, c.casing, s));
        QVERIFY_THROWS_EXCEPTION(
            InputError, (void)amplitudeStdErr(s, fluid, kg, 1000.0, std::vector<double>(4)));
    }

    void predictionDerivativesMatchCentralDifferences_data()
    {
        QTest::addColumn<bool>("law");
        QTest::newRow("constant k, c") << false;
        QTest::newRow("two-mode law") << true;
    }

    // Every quantity's gradient against central differences of predictResponse with one damper
    // parameter perturbed by +-1e-4 of itself.
    void predictionDerivativesMatchCentralDifferences()
    {
        QFETCH(bool, law);
        const PredictionCase c;
        const DamperUncertainty damper = testDamper(law);
        const Prediction p = c.predict(damper);
        const PredictionUncertainty u = predictionUncertainty(c.model, c.excitation, p, damper);
        QCOMPARE(u.parameters, damper.parameterCount());
        const std::vector<Quantity> q = quantities(p, &u);
        const std::vector<double> p0 = parametersOf(damper);
        const std::size_t m = p0.size(), ns = c.request.speeds_rpm.size();
        QVERIFY(q.size() > 20);
        for (std::size_t j = 0; j < m; ++j) {
            const double h = 1e-4 * std::abs(p0[j]);
            std::vector<double> plus = p0, minus = p0;
            plus[j] += h;
            minus[j] -= h;
            const std::vector<Quantity> qp = quantities(c.predict(withParameters(damper, plus)));
            const std::vector<Quantity> qm = quantities(c.predict(withParameters(damper, minus)));
            for (std::size_t k = 0; k < q.size(); ++k) {
                QCOMPARE(q[k].propagated->gradient.size(), q[k].values.size() * m);
                double scale = 0.0; // of a derivative: value per parameter
                for (double v : q[k].values)
                    scale = std::max(scale, std::abs(v) / std::abs(p0[j]));
                for (std::size_t s = 0; s < q[k].values.size(); ++s) {
                    const double fd = (qp[k].values[s] - qm[k].values[s]) / (2.0 * h);
                    const double exact = q[k].propagated->gradient[s * m + j];
                    if (!torsion::test::closeTo(exact, fd, 1e-8 * scale, 1e-5))
                        QFAIL(qPrintable(QStringLiteral("%1 at %2 r/min, parameter %3: exact %4, "
                                                        "central difference %5")
                                             .arg(q[k].name)
                                             .arg(c.request.speeds_rpm[s])
                                             .arg(j)
                                             .arg(exact, 0, 'g', 10)
                                             .arg(fd, 0, 'g', 10)));
                }
            }
        }
        // The shear stress of a shaft is its torque over pi d^3 / 16, and so are the errors.
        for (std::size_t i = 0; i < p.shafts.size(); ++i)
            for (std::size_t s = 0; s < ns; ++s)
                TORSION_COMPARE_NEAR(u.shafts[i].shearStress_Pa.stdErr[s] * std::numbers::pi *
                                         std::pow(p.shafts[i].diameter_m, 3) / 16.0,
                                     u.shafts[i].vibratoryTorque_Nm.stdErr[s], 0, 1e-12);
    }

    void predictionMonteCarloMatchesFirstOrder_data()
    {
        QTest::addColumn<bool>("law");
        QTest::newRow("constant k, c") << false;
        QTest::newRow("two-mode law") << true;
    }

    // 1000 predictions with the damper parameters drawn from their covariance (fixed seed): the
    // spread of every quantity at every speed against its first-order 1-sigma, within 5 %.
    void predictionMonteCarloMatchesFirstOrder()
    {
        QFETCH(bool, law);
        const PredictionCase c;
        const DamperUncertainty damper = testDamper(law);
        const Prediction p = c.predict(damper);
        const PredictionUncertainty u = predictionUncertainty(c.model, c.excitation, p, damper);
        const std::vector<Quantity> predicted = quantities(p, &u);
        // The sampled quantities are the prediction's.
        const std::vector<Quantity> nominal = sweptQuantities(c, damper);
        for (const Quantity &x : nominal) {
            const Quantity *y = byName(predicted, x.name);
            QVERIFY2(y, qPrintable(x.name));
            for (std::size_t s = 0; s < x.values.size(); ++s)
                TORSION_COMPARE_NEAR(x.values[s], y->values[s], 0, 1e-12);
        }
        const std::vector<double> p0 = parametersOf(damper);
        const std::size_t m = p0.size();
        Eigen::MatrixXd cov(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
        for (std::size_t a = 0; a < m; ++a)
            for (std::size_t b = 0; b < m; ++b)
                cov(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
                    damper.covariance()[a * m + b];
        const Eigen::MatrixXd l = cov.llt().matrixL();
        std::mt19937_64 rng(law ? 7 : 42);
        std::normal_distribution<double> gauss;
        // samples[k][s]: quantity k at speed s, one entry per draw.
        std::vector<std::vector<std::vector<double>>> samples(nominal.size());
        for (std::size_t k = 0; k < nominal.size(); ++k)
            samples[k].resize(nominal[k].values.size());
        Eigen::VectorXd z(static_cast<Eigen::Index>(m));
        for (int draw = 0; draw < 1000; ++draw) {
            for (Eigen::Index j = 0; j < z.size(); ++j)
                z[j] = gauss(rng);
            const Eigen::VectorXd dp = l * z;
            std::vector<double> drawn = p0;
            for (std::size_t j = 0; j < m; ++j)
                drawn[j] += dp[static_cast<Eigen::Index>(j)];
            const std::vector<Quantity> q = sweptQuantities(c, withParameters(damper, drawn));
            for (std::size_t k = 0; k < q.size(); ++k)
                for (std::size_t s = 0; s < q[k].values.size(); ++s)
                    samples[k][s].push_back(q[k].values[s]);
        }
        QStringList failures;
        for (std::size_t k = 0; k < nominal.size(); ++k) {
            const PropagatedSeries &firstOrder = *byName(predicted, nominal[k].name)->propagated;
            for (std::size_t s = 0; s < nominal[k].values.size(); ++s) {
                const QString f = withinFivePercent(firstOrder.stdErr[s], samples[k][s],
                                                    QStringLiteral("%1 at %2 r/min")
                                                        .arg(nominal[k].name)
                                                        .arg(c.request.speeds_rpm[s]));
                if (!f.isEmpty())
                    failures << f;
            }
        }
        QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
    }

    // The prediction must have been made with the damper whose uncertainty is asked for; a model
    // without damper has none; a law's covariance must fit it.
    void predictionUncertaintyRefusesMismatches()
    {
        const PredictionCase c;
        const DamperUncertainty damper = testDamper(false);
        const Prediction withModelDamper = predictResponse(c.model, c.excitation, c.request);
        try {
            (void)predictionUncertainty(c.model, c.excitation, withModelDamper, damper);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), QStringLiteral("damperLaw"));
        }
        CrankshaftModel noDamper = c.model;
        noDamper.damper.reset();
        try {
            (void)predictionUncertainty(noDamper, c.excitation, c.predict(damper), damper);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), QStringLiteral("/damper"));
        }
        try {
            (void)DamperUncertainty::fluidLaw(kTwoModes, kKg, std::vector<double>(4, 0.0));
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), QStringLiteral("covariance"));
        }
        QVERIFY_THROWS_EXCEPTION(InputError, (void)DamperUncertainty::constant({1.0, 1.0}, -1, 0));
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
