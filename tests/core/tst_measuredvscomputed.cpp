// Measured against computed (core/campaign/MeasuredVsComputed.h): the computed amplitudes against
// an independent dynamic-stiffness solve of the same shaft line (the ring its own degree of
// freedom there), their 1-sigma against central differences of that solve, the residual against
// its definition, the shaft loads against the solve's shaft torques and 16 T / (pi d^3), the run's
// damper (constant k, c or a fluid law shifted to the run's temperature) and the errors.

#include <torsion/core/crankshaft/ForcedResponse.h>

#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/damper/MaxwellFluid.h>
#include <torsion/core/Error.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

using namespace torsion::core;

namespace {

constexpr double kOrder = 4.5;
constexpr double kRingInertia = 0.0613;
constexpr double kStiffness = 2.1e4, kDamping = 52.0;
constexpr double kStiffnessErr = 900.0, kDampingErr = 2.5;

// The built-in engine with the run's ring inertia and constant k, c: the truth's model.
CrankshaftModel truthModel(DamperCoefficients kc = {kStiffness, kDamping})
{
    CrankshaftModel m = defaultCrankshaftModel();
    m.damper->ringInertia_kg_m2 = kRingInertia;
    m.damper->law = {};
    m.damper->constant = kc;
    return m;
}

// The solve the comparison is checked against.
ForcedSolution truth(const EngineExcitation &excitation, double speed_rpm,
                     DamperCoefficients kc = {kStiffness, kDamping})
{
    const CrankshaftModel m = truthModel(kc);
    std::vector<Complex> torques(m.stations.size());
    excitation.stationTorques(kOrder, speed_rpm, torques);
    const double omega = 2.0 * std::numbers::pi * kOrder * speed_rpm / 60.0;
    return solveDynamicStiffness(m, omega, torques, &kc);
}

RunDamperModel constantDamper()
{
    return {DamperUncertainty::constant({kStiffness, kDamping}, kStiffnessErr, kDampingErr), false,
            true, kRingInertia};
}

// A run-up result with order 4.5 on both channels: blocks in falling speed (a run-down), the
// measurement the truth times a known factor per block, so that the residual is known.
RunResult runDown(const EngineExcitation &excitation, std::vector<double> speeds)
{
    RunResult r;
    r.file = "rundown.csv";
    for (const char *name : {"casing", "ring"}) {
        ChannelTracks c;
        c.channel = name;
        OrderTrack t;
        t.order = kOrder;
        for (std::size_t b = 0; b < speeds.size(); ++b) {
            const ForcedSolution s = truth(excitation, speeds[b]);
            const Complex value = std::string(name) == "ring"
                                      ? s.ring_rad
                                      : s.stations_rad[std::size_t(truthModel().damperStation())];
            t.speed_rpm.push_back(speeds[b]);
            t.amplitude_rad.push_back(std::abs(value) * (1.0 + 0.01 * double(b % 3)));
            t.phase_rad.push_back(std::arg(value));
            t.amplitudeStdErr_rad.push_back(1e-6 * double(b + 1));
        }
        c.tracks.push_back(t);
        OrderTrack other = t;
        other.order = 6.0;
        c.tracks.push_back(other);
        r.tracks.channels.push_back(std::move(c));
    }
    return r;
}

std::vector<double> falling()
{
    std::vector<double> s;
    for (double v = 2600.0; v >= 1400.0; v -= 100.0)
        s.push_back(v);
    return s;
}

// The 1-sigma of |x(k, c)| for the errors above by central differences of the truth.
double centralSigma(const std::function<double(DamperCoefficients)> &amplitude)
{
    const double hk = 1e-5 * kStiffness, hc = 1e-5 * kDamping;
    const double dk =
        (amplitude({kStiffness + hk, kDamping}) - amplitude({kStiffness - hk, kDamping})) /
        (2.0 * hk);
    const double dc =
        (amplitude({kStiffness, kDamping + hc}) - amplitude({kStiffness, kDamping - hc})) /
        (2.0 * hc);
    return std::hypot(dk * kStiffnessErr, dc * kDampingErr);
}

bool near(double a, double b, double relative)
{
    return std::abs(a - b) <= relative * std::abs(b);
}

template <typename F> QString fieldOf(F &&f)
{
    try {
        f();
    } catch (const InputError &e) {
        return QString::fromStdString(e.location().field);
    }
    return QStringLiteral("<no error>");
}

} // namespace

class TestMeasuredVsComputed : public QObject
{
    Q_OBJECT

    const CrankshaftModel m_model = defaultCrankshaftModel();
    const EngineExcitation m_excitation{defaultCrankshaftModel()};

private slots:
    void casingAgainstDynamicStiffness()
    {
        const RunResult run = runDown(m_excitation, falling());
        const MeasuredVsComputed c = measuredVsComputed(m_model, m_excitation, constantDamper(),
                                                        run, "casing", "ring", {kOrder});
        const int casing = truthModel().damperStation();
        QCOMPARE(c.station, casing);
        QCOMPARE(c.place, m_model.stations[std::size_t(casing)].name);
        QCOMPARE(c.measuredChannel, std::string("casing"));
        QVERIFY(!c.fromFluidLaw);
        QCOMPARE(c.speed_rpm.size(), falling().size());
        QVERIFY(std::is_sorted(c.speed_rpm.begin(), c.speed_rpm.end()));
        double sumSq = 0.0, sumMeasSq = 0.0;
        for (std::size_t i = 0; i < c.speed_rpm.size(); ++i) {
            const double speed = c.speed_rpm[i];
            const double expected =
                std::abs(truth(m_excitation, speed).stations_rad[std::size_t(casing)]);
            QVERIFY2(near(c.computed_rad[i], expected, 1e-9), qPrintable(QString::number(speed)));
            const double sigma = centralSigma([&](DamperCoefficients kc) {
                return std::abs(truth(m_excitation, speed, kc).stations_rad[std::size_t(casing)]);
            });
            QVERIFY2(near(c.computedStdErr_rad[i], sigma, 1e-4),
                     qPrintable(QStringLiteral("%1: %2 vs %3")
                                    .arg(speed)
                                    .arg(c.computedStdErr_rad[i])
                                    .arg(sigma)));
            // Block b of the run-down was measured at 2600 - 100 b r/min.
            const auto b = std::size_t(std::lround((2600.0 - speed) / 100.0));
            const double measured = expected * (1.0 + 0.01 * double(b % 3));
            QVERIFY(near(c.measured_rad[i], measured, 1e-9));
            QCOMPARE(c.measuredStdErr_rad[i], 1e-6 * double(b + 1));
            QCOMPARE(c.residual_rad[i], c.measured_rad[i] - c.computed_rad[i]);
            QCOMPARE(c.residualStdErr_rad[i],
                     std::hypot(c.measuredStdErr_rad[i], c.computedStdErr_rad[i]));
            sumSq += c.residual_rad[i] * c.residual_rad[i];
            sumMeasSq += c.measured_rad[i] * c.measured_rad[i];
        }
        QVERIFY(near(c.residualRms_rad, std::sqrt(sumSq / double(c.speed_rpm.size())), 1e-12));
        QVERIFY(near(c.residualRmsRelative, std::sqrt(sumSq / sumMeasSq), 1e-12));
        // The curve spans the measured range evenly and agrees with the truth there too.
        QCOMPARE(c.curveSpeed_rpm.size(), std::size_t(201));
        QCOMPARE(c.curveSpeed_rpm.front(), 1400.0);
        QCOMPARE(c.curveSpeed_rpm.back(), 2600.0);
        for (std::size_t i = 0; i < c.curveSpeed_rpm.size(); i += 25)
            QVERIFY(near(
                c.curve_rad[i],
                std::abs(
                    truth(m_excitation, c.curveSpeed_rpm[i]).stations_rad[std::size_t(casing)]),
                1e-9));
    }

    void ringAgainstDynamicStiffness()
    {
        const RunResult run = runDown(m_excitation, falling());
        MeasuredVsComputedRequest request{kOrder};
        request.ring = true;
        const MeasuredVsComputed c = measuredVsComputed(m_model, m_excitation, constantDamper(),
                                                        run, "casing", "ring", request);
        QCOMPARE(c.station, -1);
        QCOMPARE(c.place, std::string("inertia ring"));
        QCOMPARE(c.measuredChannel, std::string("ring"));
        for (std::size_t i = 0; i < c.speed_rpm.size(); ++i) {
            const double speed = c.speed_rpm[i];
            QVERIFY(near(c.computed_rad[i], std::abs(truth(m_excitation, speed).ring_rad), 1e-9));
            const double sigma = centralSigma([&](DamperCoefficients kc) {
                return std::abs(truth(m_excitation, speed, kc).ring_rad);
            });
            QVERIFY(near(c.computedStdErr_rad[i], sigma, 1e-4));
            QCOMPARE(c.residual_rad[i], c.measured_rad[i] - c.computed_rad[i]);
        }
    }

    // A station nobody measured: computed only, no residual, no invented measurement.
    void unmeasuredStationIsComputedOnly()
    {
        const RunResult run = runDown(m_excitation, falling());
        MeasuredVsComputedRequest request{kOrder};
        request.station = 4;
        const MeasuredVsComputed c = measuredVsComputed(m_model, m_excitation, constantDamper(),
                                                        run, "casing", "ring", request);
        QCOMPARE(c.station, 4);
        QVERIFY(c.measuredChannel.empty());
        QVERIFY(c.measured_rad.empty());
        QVERIFY(c.residual_rad.empty());
        QVERIFY(std::isnan(c.residualRms_rad));
        QCOMPARE(c.computed_rad.size(), falling().size());
        for (std::size_t i = 0; i < c.speed_rpm.size(); ++i)
            QVERIFY(near(c.computed_rad[i],
                         std::abs(truth(m_excitation, c.speed_rpm[i]).stations_rad[4]), 1e-9));
    }

    void shaftLoadsAgainstDynamicStiffness()
    {
        const RunResult run = runDown(m_excitation, falling());
        const MeasuredVsComputed c = measuredVsComputed(m_model, m_excitation, constantDamper(),
                                                        run, "casing", "ring", {kOrder});
        QCOMPARE(c.shafts.size(), m_model.shafts.size());
        for (std::size_t s = 0; s < c.curveSpeed_rpm.size(); s += 40) {
            const ForcedSolution t = truth(m_excitation, c.curveSpeed_rpm[s]);
            for (std::size_t i = 0; i < c.shafts.size(); ++i) {
                const ShaftOrderLoad &load = c.shafts[i];
                const double torque = std::abs(t.shaftTorques_Nm[i]);
                QVERIFY2(near(load.torque_Nm[s], torque, 1e-6),
                         qPrintable(QString::fromStdString(load.name)));
                QVERIFY(std::isfinite(load.torqueStdErr_Nm[s]) && load.torqueStdErr_Nm[s] > 0.0);
                const double d = m_model.shafts[i].diameter_m;
                QCOMPARE(load.shearStress_Pa.empty(), !(d > 0.0));
                if (d > 0.0)
                    QVERIFY(near(load.shearStress_Pa[s],
                                 16.0 * torque / (std::numbers::pi * d * d * d), 1e-6));
            }
        }
    }

    // All blocks at one speed: the curve shows +-5 % around it.
    void steadyRunWidensTheCurve()
    {
        const RunResult run = runDown(m_excitation, {1800.0, 1800.2, 1799.9});
        const MeasuredVsComputed c = measuredVsComputed(m_model, m_excitation, constantDamper(),
                                                        run, "casing", "ring", {kOrder});
        const double mean = 0.5 * (1799.9 + 1800.2);
        QVERIFY(near(c.curveSpeed_rpm.front(), 0.95 * mean, 1e-12));
        QVERIFY(near(c.curveSpeed_rpm.back(), 1.05 * mean, 1e-12));
    }

    // The run's damper: its constant k, c, or its fluid's law at the run's temperature.
    void runDamperFromTheCampaign()
    {
        Campaign campaign;
        CampaignRunResult r;
        r.ok = true;
        r.run.ring = "No.02-S";
        r.run.fluid = "No.02";
        r.temperature_K = 343.15;
        r.ringInertia_kg_m2 = kRingInertia;
        r.stiffness_Nm_per_rad = kStiffness;
        r.damping_Nms_per_rad = kDamping;
        r.stiffnessStdErr_Nm_per_rad = kStiffnessErr;
        r.dampingStdErr_Nms_per_rad = kDampingErr;
        r.wellConditionedPoints = 3;
        const double omega = 2.0 * std::numbers::pi * 150.0;

        std::optional<RunDamperModel> d = runDamperModel(campaign, r);
        QVERIFY(d && !d->fromFluidLaw && d->uncertaintyKnown);
        QCOMPARE(d->ringInertia_kg_m2, kRingInertia);
        QCOMPARE(d->damper.coefficients(omega).stiffness_Nm_per_rad, kStiffness);
        QCOMPARE(d->damper.coefficients(omega).damping_Nms_per_rad, kDamping);
        QCOMPARE(d->damper.covariance(), (std::vector<double>{kStiffnessErr * kStiffnessErr, 0.0,
                                                              0.0, kDampingErr * kDampingErr}));

        const MaxwellFluid fluid({{0.9, 2e-4}, {0.3, 1e-5}});
        std::vector<double> covariance(16, 0.0);
        for (std::size_t i = 0; i < 4; ++i)
            covariance[i * 5] = 1e-4 * double(i + 1);
        campaign.fluidLaws.push_back({"No.02", 333.15, fluid.modes(), covariance});
        d = runDamperModel(campaign, r);
        QVERIFY(d && d->fromFluidLaw && d->uncertaintyKnown);
        // Arrhenius, 15 kJ/mol, from the run's 343.15 K to the law's 333.15 K.
        const double a = std::exp(15.0e3 / 8.314462618 * (1.0 / 343.15 - 1.0 / 333.15));
        const DamperCoefficients expected = damperCoefficients(
            fluid.shifted(a), *ringDamperConstant_m3(campaign, r.run.ring), omega);
        QVERIFY(near(d->damper.coefficients(omega).stiffness_Nm_per_rad,
                     expected.stiffness_Nm_per_rad, 1e-12));
        QVERIFY(near(d->damper.coefficients(omega).damping_Nms_per_rad,
                     expected.damping_Nms_per_rad, 1e-12));
        QVERIFY(near(d->damper.covariance()[5], 2e-4 * a * a, 1e-12));

        // A law stored without its covariance: no stated uncertainty, never a zero one.
        campaign.fluidLaws.back().covariance.clear();
        d = runDamperModel(campaign, r);
        QVERIFY(d && d->fromFluidLaw && !d->uncertaintyKnown);
        const MeasuredVsComputed c =
            measuredVsComputed(m_model, m_excitation, *d, runDown(m_excitation, falling()),
                               "casing", "ring", {kOrder});
        QVERIFY(c.fromFluidLaw);
        QVERIFY(std::all_of(c.computedStdErr_rad.begin(), c.computedStdErr_rad.end(),
                            [](double v) { return std::isnan(v); }));
        QVERIFY(std::isnan(c.shafts.front().torqueStdErr_Nm.front()));
        QVERIFY(std::isfinite(c.computed_rad.front()));

        r.ok = false;
        QVERIFY(!runDamperModel(campaign, r));
        r.ok = true;
        campaign.fluidLaws.clear();
        r.wellConditionedPoints = 0;
        QVERIFY(!runDamperModel(campaign, r));
    }

    void errorsNameTheField()
    {
        const RunResult run = runDown(m_excitation, falling());
        const RunDamperModel d = constantDamper();
        QCOMPARE(fieldOf([&] {
                     (void)measuredVsComputed(m_model, m_excitation, d, run, "casing", "ring",
                                              {5.0});
                 }),
                 QStringLiteral("order"));
        try {
            (void)measuredVsComputed(m_model, m_excitation, d, run, "casing", "ring", {5.0});
        } catch (const InputError &e) {
            QVERIFY2(e.message().find("tracked orders: 4.5, 6") != std::string::npos, e.what());
        }
        MeasuredVsComputedRequest far{kOrder};
        far.station = 99;
        QCOMPARE(fieldOf([&] {
                     (void)measuredVsComputed(m_model, m_excitation, d, run, "casing", "ring", far);
                 }),
                 QStringLiteral("station"));
        CrankshaftModel noEngine = m_model;
        noEngine.engine.reset();
        QCOMPARE(fieldOf([&] {
                     (void)measuredVsComputed(noEngine, m_excitation, d, run, "casing", "ring",
                                              {kOrder});
                 }),
                 QStringLiteral("/engine"));
        QCOMPARE(fieldOf([&] {
                     (void)measuredVsComputed(m_model, m_excitation, d, run, "other", "ring",
                                              {kOrder});
                 }),
                 QStringLiteral("order"));
    }
};

QTEST_GUILESS_MAIN(TestMeasuredVsComputed)
#include "tst_measuredvscomputed.moc"
