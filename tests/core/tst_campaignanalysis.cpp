// End to end on a reduced synthetic campaign: generator -> run CSV -> campaign analysis, checked
// against the generator truth (never against the analysis' own earlier output).

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace torsion::core;

namespace {

DemoOptions reduced()
{
    DemoOptions o;
    o.duration_s = 8.0;
    o.rings = {"No.02-S", "No.03-L", "No.04-P"};
    o.fluids = {"No.01", "No.02", "No.03"};
    return o;
}

const CampaignRunResult *find(const CampaignResult &r, const std::string &ring,
                              const std::string &fluid)
{
    for (const CampaignRunResult &x : r.runs)
        if (x.run.ring == ring && x.run.fluid == fluid)
            return &x;
    return nullptr;
}

} // namespace

class TestCampaignAnalysis : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    Campaign m_campaign;
    CampaignResult m_result;
    std::atomic<int> m_progressCalls{0};

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_path = writeDemoCampaign(m_dir.path(), reduced());
        m_campaign = loadCampaign(m_path);
        CampaignAnalysisControl control;
        control.progress = [this](int, int, const std::string &) { ++m_progressCalls; };
        m_result = analyseCampaign(m_campaign, m_path, control);
    }

    void everyRunAnalysed()
    {
        QCOMPARE(m_result.runs.size(), std::size_t(9));
        QCOMPARE(m_progressCalls.load(), 9);
        QVERIFY(!m_result.cancelled);
        QVERIFY(m_result.synthetic);
        for (const CampaignRunResult &r : m_result.runs) {
            QVERIFY2(r.ok, r.error.c_str());
            QVERIFY(!r.orders.empty());
            QVERIFY(r.wellConditionedPoints > 0);
        }
    }

    /// Well-conditioned half-order points: the truth lies within the stated uncertainty as often as
    /// a first-order 1-sigma error bar promises (allowing for finite samples).
    void identifiedWithinStatedUncertainty()
    {
        int n = 0, k1 = 0, c1 = 0, k3 = 0, c3 = 0;
        for (const CampaignRunResult &r : m_result.runs) {
            for (const CampaignOrderPoint &p : r.orders) {
                QVERIFY(std::isfinite(p.truthStiffness_Nm_per_rad));
                if (p.illConditioned || p.tapeLimited)
                    continue;
                ++n;
                const double zk = std::abs(p.stiffness_Nm_per_rad - p.truthStiffness_Nm_per_rad) /
                                  p.stiffnessStdErr_Nm_per_rad;
                const double zc = std::abs(p.damping_Nms_per_rad - p.truthDamping_Nms_per_rad) /
                                  p.dampingStdErr_Nms_per_rad;
                k1 += zk <= 1.0;
                c1 += zc <= 1.0;
                k3 += zk <= 3.0;
                c3 += zc <= 3.0;
            }
        }
        QVERIFY(n > 100);
        const QString counts = QStringLiteral("n %1, |z_k|<=1 %2, |z_c|<=1 %3, <=3: %4 %5")
                                   .arg(n)
                                   .arg(k1)
                                   .arg(c1)
                                   .arg(k3)
                                   .arg(c3);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(k1 >= 0.55 * n && c1 >= 0.55 * n, qPrintable(counts));
        QVERIFY2(k3 >= 0.95 * n && c3 >= 0.95 * n, qPrintable(counts));
    }

    /// Integer orders: the analysis adds the tapes' estimated systematic stripe error to their
    /// standard errors, so their error bars must hold too (more loosely: the systematic part is
    /// an estimate from the stripe-geometry scatter, not a known quantity).
    void integerOrdersWithinWidenedUncertainty()
    {
        int n = 0, k3 = 0, c3 = 0;
        for (const CampaignRunResult &r : m_result.runs)
            for (const CampaignOrderPoint &p : r.orders) {
                if (p.illConditioned || !p.tapeLimited)
                    continue;
                ++n;
                k3 += std::abs(p.stiffness_Nm_per_rad - p.truthStiffness_Nm_per_rad) <=
                      3.0 * p.stiffnessStdErr_Nm_per_rad;
                c3 += std::abs(p.damping_Nms_per_rad - p.truthDamping_Nms_per_rad) <=
                      3.0 * p.dampingStdErr_Nms_per_rad;
            }
        qInfo("integer orders: n %d, within 3 sigma k %d c %d", n, k3, c3);
        QVERIFY(n > 50);
        QVERIFY(k3 >= 0.9 * n && c3 >= 0.9 * n);
    }

    /// A point that is not flagged must have a usable error bar (the damper area's threshold).
    void flaggedPointsAreTheUncertainOnes()
    {
        for (const CampaignRunResult &r : m_result.runs)
            for (const CampaignOrderPoint &p : r.orders)
                if (!p.illConditioned) {
                    QVERIFY(p.stiffnessStdErr_Nm_per_rad <=
                            0.25 * std::abs(p.stiffness_Nm_per_rad) + 1e-9);
                    QVERIFY(p.dampingStdErr_Nms_per_rad <=
                            0.25 * std::abs(p.damping_Nms_per_rad) + 1e-9);
                }
    }

    void recoveryReported()
    {
        for (const CampaignRunResult &r : m_result.runs) {
            QVERIFY(std::isfinite(r.recoveryStiffnessMedianRelError));
            QVERIFY(std::isfinite(r.recoveryDampingMedianRelError));
            QVERIFY(r.recoveryStiffnessMedianRelError < 0.05);
            QVERIFY(r.recoveryDampingMedianRelError < 0.05);
            QVERIFY(r.recoveryWithin2Sigma > 0.8);
            // Integer orders: the tapes' low-order stripe error is not in the stated sigma; the
            // recovery check shows its size (documented in docs/demo-campaign.md).
            QVERIFY(std::isfinite(r.recoveryTapeLimitedStiffnessMedianRelError));
            qInfo("%s %s: half orders k %.3f c %.3f, integer orders k %.3f c %.3f",
                  r.run.ring.c_str(), r.run.fluid.c_str(), r.recoveryStiffnessMedianRelError,
                  r.recoveryDampingMedianRelError, r.recoveryTapeLimitedStiffnessMedianRelError,
                  r.recoveryTapeLimitedDampingMedianRelError);
            QVERIFY(r.recoveryTapeLimitedStiffnessMedianRelError < 0.5);
            QVERIFY(r.recoveryTapeLimitedDampingMedianRelError < 0.5);
        }
    }

    /// Exactly the integer orders of the tapes are marked tape-limited.
    void integerOrdersAreTapeLimited()
    {
        for (const CampaignRunResult &r : m_result.runs)
            for (const CampaignOrderPoint &p : r.orders)
                QCOMPARE(p.tapeLimited, p.order == std::round(p.order));
    }

    /// The model with the run's identified k, c reproduces the measured casing amplitude near
    /// resonance (the paper's Figs. 3-4 agreement); the fit quality is reported per run.
    void fitQualityReported()
    {
        for (const CampaignRunResult &r : m_result.runs) {
            QVERIFY(r.fitRms_rad > 0.0);
            QVERIFY2(r.fitRmsRelative < 0.5, qPrintable(QString::number(r.fitRmsRelative)));
        }
    }

    /// Paper observation reproduced by the truth: c rises with viscosity for every ring.
    void dampingRisesWithViscosity()
    {
        for (const char *ring : {"No.02-S", "No.03-L", "No.04-P"}) {
            const CampaignRunResult *lo = find(m_result, ring, "No.01");
            const CampaignRunResult *mid = find(m_result, ring, "No.02");
            const CampaignRunResult *hi = find(m_result, ring, "No.03");
            QVERIFY(lo && mid && hi);
            QVERIFY(lo->damping_Nms_per_rad + 2 * lo->dampingStdErr_Nms_per_rad <
                    mid->damping_Nms_per_rad - 2 * mid->dampingStdErr_Nms_per_rad);
            QVERIFY(mid->damping_Nms_per_rad + 2 * mid->dampingStdErr_Nms_per_rad <
                    hi->damping_Nms_per_rad - 2 * hi->dampingStdErr_Nms_per_rad);
            QVERIFY(lo->stiffness_Nm_per_rad < mid->stiffness_Nm_per_rad);
            QVERIFY(mid->stiffness_Nm_per_rad < hi->stiffness_Nm_per_rad);
        }
    }

    void figureSeriesPresent()
    {
        const CampaignFigures &f = m_result.figures;
        const std::size_t orders = m_campaign.analysis.orders.size();
        // Fig. 3: P series + S at No.02; Fig. 4: L series + S at No.02.
        QCOMPARE(f.fig3PeripheralSeries.size(), 2 * orders);
        QCOMPARE(f.fig4LateralSeries.size(), 2 * orders);
        for (const AmplitudeCurve &c : f.fig3PeripheralSeries) {
            QCOMPARE(c.fluid, std::string("No.02"));
            QVERIFY(c.ring == "No.02-S" || c.ring == "No.04-P");
            QVERIFY(!c.speed_rpm.empty());
            QCOMPARE(c.measured_rad.size(), c.speed_rpm.size());
            QCOMPARE(c.computed_rad.size(), c.speed_rpm.size());
        }
        bool fluids[3] = {false, false, false};
        for (const FigurePoint &p : f.fig5StiffnessVsFrequency) {
            QCOMPARE(p.ring, std::string("No.03-L"));
            QCOMPARE(p.tapeLimited, p.order == std::round(p.order));
            fluids[p.fluid.back() - '1'] = true;
        }
        QVERIFY(fluids[0] && fluids[1] && fluids[2]);
        QCOMPARE(f.fig6DampingVsViscosityP.size(), std::size_t(6)); // 2 rings x 3 fluids
        QCOMPARE(f.fig7StiffnessVsViscosity.size(), std::size_t(9));
        QCOMPARE(f.fig8DampingVsViscosity.size(), std::size_t(9));
        for (const FigurePoint &p : f.fig8DampingVsViscosity)
            QVERIFY(p.x > 0.0 && p.value > 0.0 && p.uncertainty > 0.0);
    }

    void jsonLayout()
    {
        const QJsonObject j = campaignResultToJson(m_result);
        QVERIFY(j.value("synthetic").toBool());
        const QJsonArray runs = j.value("runs").toArray();
        QCOMPARE(runs.size(), 9);
        const QJsonObject run = runs.at(0).toObject();
        for (const char *key :
             {"ring", "fluid", "kinematic_viscosity_m2_s", "density_kg_m3", "ring_inertia_kg_m2",
              "temperature_K", "orders", "recovery", "fit_rms_rad"})
            QVERIFY2(run.contains(key), key);
        for (const char *key :
             {"stiffness_median_relative_error", "damping_median_relative_error",
              "fraction_within_2_sigma", "tape_limited_stiffness_median_relative_error"})
            QVERIFY2(run.value("recovery").toObject().contains(key), key);
        const QJsonObject point = run.value("orders").toArray().at(0).toObject();
        for (const char *key :
             {"order", "speed_rpm", "frequency_hz", "casing_amplitude_rad", "ring_amplitude_rad",
              "amplitude_ratio", "phase_lag_rad", "stiffness_Nm_per_rad", "damping_Nms_per_rad",
              "stiffness_uncertainty_Nm_per_rad", "damping_uncertainty_Nms_per_rad",
              "ill_conditioned", "tape_limited", "truth_stiffness_Nm_per_rad",
              "truth_damping_Nms_per_rad"})
            QVERIFY2(point.contains(key), key);
        const QJsonObject figures = j.value("figures").toObject();
        QCOMPARE(figures.size(), 6);
    }

    void cancelledBeforeStart()
    {
        std::atomic<bool> cancel{true};
        CampaignAnalysisControl control;
        control.cancel = &cancel;
        const CampaignResult r = analyseCampaign(m_campaign, m_path, control);
        QVERIFY(r.cancelled);
        QVERIFY(r.runs.empty());
    }

    void missingRunIsReportedNotFatal()
    {
        Campaign c = m_campaign;
        c.runs.resize(2);
        c.runs[1].path = "runs/missing.csv";
        const CampaignResult r = analyseCampaign(c, m_path);
        QCOMPARE(r.runs.size(), std::size_t(2));
        QVERIFY(r.runs[0].ok);
        QVERIFY(!r.runs[1].ok);
        QVERIFY(!r.runs[1].error.empty());
    }

    /// The paper's magnitudes (c of 1e3 and more) lock the ring to its casing: the analysis
    /// must flag those points instead of printing confident numbers, and whatever it does not
    /// flag must still contain the truth.
    void nearlyLockedRingIsFlagged()
    {
        DemoOptions o;
        o.duration_s = 8.0;
        o.rings = {"No.02-S"};
        o.fluids = {"No.02"};
        Campaign c = makeDemoCampaign(o);
        // A fluid 20x more viscous at 1/20 of the relaxation time: c = K_g mu0 ~ 1.5e3 N m s/rad.
        for (MaxwellMode &m : c.truth->fluids[0].modes) {
            m.viscosity_Pa_s *= 20.0;
            m.relaxationTime_s /= 20.0;
        }
        QTemporaryDir dir;
        QDir(dir.path()).mkpath("runs");
        const QString path = QDir(dir.path()).filePath("locked.json");
        {
            QFile f(resolveRunPath(path, c.runs[0]));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(generateSyntheticRun(c, c.runs[0]));
        }
        saveCampaign(c, path);
        const CampaignResult r = analyseCampaign(loadCampaign(path), path);
        QCOMPARE(r.runs.size(), std::size_t(1));
        QVERIFY2(r.runs[0].ok, r.runs[0].error.c_str());
        int flagged = 0, total = 0;
        for (const CampaignOrderPoint &p : r.runs[0].orders) {
            ++total;
            if (p.illConditioned) {
                ++flagged;
                continue;
            }
            if (p.tapeLimited)
                continue;
            QVERIFY(std::abs(p.phaseLag_rad) < 0.1); // a few degrees at most: nearly locked
            QVERIFY(std::abs(p.damping_Nms_per_rad - p.truthDamping_Nms_per_rad) <=
                    4.0 * p.dampingStdErr_Nms_per_rad);
        }
        qInfo("locked ring: %d of %d points flagged", flagged, total);
        QVERIFY(flagged > total / 2);
    }
};

QTEST_GUILESS_MAIN(TestCampaignAnalysis)
#include "tst_campaignanalysis.moc"
