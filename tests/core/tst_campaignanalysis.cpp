// End to end on a reduced synthetic campaign: generator -> run CSV -> campaign analysis, checked
// against the generator truth (never against the analysis' own earlier output).

#include <torsion/core/analysis/RunFileAnalysis.h>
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

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <stop_token>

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
        QCOMPARE(m_result.figures.size(), paperFigures().size());
        const std::size_t orders = m_campaign.analysis.orders.size();
        const FigureData *fig3 = m_result.figure("fig3_casing_amplitude_peripheral_series");
        const FigureData *fig4 = m_result.figure("fig4_casing_amplitude_lateral_series");
        const FigureData *fig5 = m_result.figure("fig5_stiffness_vs_frequency_No03L");
        const FigureData *fig6 = m_result.figure("fig6_damping_vs_viscosity_peripheral_series");
        const FigureData *fig7 = m_result.figure("fig7_stiffness_vs_viscosity");
        const FigureData *fig8 = m_result.figure("fig8_damping_vs_viscosity");
        QVERIFY(fig3 && fig4 && fig5 && fig6 && fig7 && fig8);
        // Fig. 3: P series + S at No.02; Fig. 4: L series + S at No.02.
        QCOMPARE(fig3->curves.size(), 2 * orders);
        QCOMPARE(fig4->curves.size(), 2 * orders);
        for (const AmplitudeCurve &c : fig3->curves) {
            QCOMPARE(c.fluid, std::string("No.02"));
            QVERIFY(c.ring == "No.02-S" || c.ring == "No.04-P");
            QVERIFY(c.series != RingSeries::LateralGap);
            TORSION_COMPARE_NEAR(c.kinematicViscosity_m2_s, 0.1, 0, 1e-12);
            QVERIFY(!c.speed_rpm.empty());
            QCOMPARE(c.measured_rad.size(), c.speed_rpm.size());
            QCOMPARE(c.computed_rad.size(), c.speed_rpm.size());
        }
        bool fluids[3] = {false, false, false};
        for (const FigurePoint &p : fig5->points) {
            QCOMPARE(p.ring, std::string("No.03-L"));
            QCOMPARE(p.tapeLimited, p.order == std::round(p.order));
            QCOMPARE(p.illConditioned, !p.conditioningNote.empty());
            fluids[p.fluid.back() - '1'] = true;
        }
        QVERIFY(fluids[0] && fluids[1] && fluids[2]);
        QCOMPARE(fig6->points.size(), std::size_t(6)); // 2 rings x 3 fluids
        QCOMPARE(fig7->points.size(), std::size_t(9));
        QCOMPARE(fig8->points.size(), std::size_t(9));
        for (const FigurePoint &p : fig8->points) {
            QVERIFY(p.x > 0.0 && p.value > 0.0 && p.stdErr > 0.0);
            const CampaignRunResult *r = find(m_result, p.ring, p.fluid);
            QVERIFY(r);
            TORSION_COMPARE_NEAR(p.ringInertia_kg_m2, r->ringInertia_kg_m2, 0, 0);
            TORSION_COMPARE_NEAR(p.value, r->damping_Nms_per_rad, 0, 0);
        }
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
              "temperature_K", "orders", "recovery", "fit_rms_rad", "warnings"})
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
              "ill_conditioned", "conditioning_note", "tape_limited",
              "computed_casing_amplitude_rad", "truth_stiffness_Nm_per_rad",
              "truth_damping_Nms_per_rad"})
            QVERIFY2(point.contains(key), key);
        const QJsonObject figures = j.value("figures").toObject();
        QCOMPARE(figures.size(), 6);
        for (const FigureSpec &spec : paperFigures())
            QVERIFY2(figures.contains(QString::fromStdString(spec.id)), spec.id.c_str());
        const QJsonObject fig5 =
            figures.value("fig5_stiffness_vs_frequency_No03L").toArray().at(0).toObject();
        for (const char *key :
             {"ring", "fluid", "frequency_hz", "stiffness_Nm_per_rad",
              "stiffness_uncertainty_Nm_per_rad", "ill_conditioned", "order", "tape_limited"})
            QVERIFY2(fig5.contains(key), key);
    }

    void cancelledBeforeStart()
    {
        std::stop_source stop;
        stop.request_stop();
        CampaignAnalysisControl control;
        control.stop = stop.get_token();
        const CampaignResult r = analyseCampaign(m_campaign, m_path, control);
        QVERIFY(r.cancelled);
        QVERIFY(r.runs.empty());
    }

    /// The one mapping of campaign settings to run settings (the GUI's copies dropped the
    /// window and the overrides).
    void runAnalysisSettingsMapping()
    {
        CampaignAnalysisSettings a;
        a.orders = {9.0, 4.25, 13.0, 4.5};
        a.blockRevolutions = 12.0;
        a.overlap = 0.25;
        a.window = "rectangular";
        const RunAnalysisSettings s = runAnalysisSettings(a);
        std::vector<double> expected = defaultOrders();
        expected.push_back(4.25);
        expected.push_back(13.0);
        std::sort(expected.begin(), expected.end());
        QCOMPARE(s.orders, expected); // sorted union, each order once
        TORSION_COMPARE_NEAR(s.blockRevolutions, 12.0, 0, 0);
        TORSION_COMPARE_NEAR(s.overlap, 0.25, 0, 0);
        QVERIFY(s.window == AnalysisWindow::Rectangular);
        QVERIFY(!s.overrides.ringInertia_kg_m2 && !s.overrides.kinematicViscosity_m2_s &&
                !s.overrides.temperature_K);
        a.window = "hann";
        QVERIFY(runAnalysisSettings(a).window == AnalysisWindow::Hann);
        a.window = "flattop";
        try {
            (void)runAnalysisSettings(a);
            QFAIL("expected an InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("window"));
        }
        a.window = "hann";
        CampaignRun run;
        run.ringInertia_kg_m2 = 0.031;
        run.kinematicViscosity_m2_s = 0.2;
        run.temperature_K = 340.0;
        const RunAnalysisSettings o = runAnalysisSettings(a, &run);
        TORSION_COMPARE_NEAR(*o.overrides.ringInertia_kg_m2, 0.031, 0, 0);
        TORSION_COMPARE_NEAR(*o.overrides.kinematicViscosity_m2_s, 0.2, 0, 0);
        TORSION_COMPARE_NEAR(*o.overrides.temperature_K, 340.0, 0, 0);
        // The demo's orders are among the views' half orders: the union adds none of its own.
        QCOMPARE(runAnalysisSettings(m_campaign.analysis).orders, defaultOrders());
    }

    /// The campaign's window reaches the run analysis: the campaign's points equal those of
    /// analyseRun with that window set explicitly, and the two windows give different numbers.
    void windowReachesTheRunAnalysis()
    {
        Campaign c = m_campaign;
        c.runs.resize(1);
        const Run run = loadCampaignRun(m_path, c.runs[0]).run;
        std::vector<double> casing[2];
        for (int w = 0; w < 2; ++w) {
            c.analysis.window = w == 0 ? "rectangular" : "hann";
            RunAnalysisSettings explicitSettings;
            explicitSettings.orders = defaultOrders();
            explicitSettings.blockRevolutions = c.analysis.blockRevolutions;
            explicitSettings.overlap = c.analysis.overlap;
            explicitSettings.window = w == 0 ? AnalysisWindow::Rectangular : AnalysisWindow::Hann;
            const RunResult direct = analyseRun(run, explicitSettings);
            const CampaignResult r = analyseCampaign(c, m_path);
            QCOMPARE(r.runs.size(), std::size_t(1));
            QVERIFY2(r.runs[0].ok, r.runs[0].error.c_str());
            std::size_t i = 0;
            for (double order : c.analysis.orders)
                for (const IdentifiedTrack &t : direct.identified)
                    if (t.order == order)
                        for (const DamperPoint &p : t.points) {
                            QVERIFY(i < r.runs[0].orders.size());
                            const CampaignOrderPoint &q = r.runs[0].orders[i++];
                            TORSION_COMPARE_NEAR(q.casingAmplitude_rad, p.casingAmplitude_rad, 0,
                                                 1e-12);
                            TORSION_COMPARE_NEAR(q.stiffness_Nm_per_rad, p.stiffness_Nm_per_rad, 0,
                                                 1e-12);
                            casing[w].push_back(q.casingAmplitude_rad);
                        }
            QCOMPARE(i, r.runs[0].orders.size());
        }
        QCOMPARE(casing[0].size(), casing[1].size());
        double largest = 0.0;
        for (std::size_t i = 0; i < casing[0].size(); ++i)
            largest = std::max(largest, std::abs(casing[0][i] - casing[1][i]) / casing[1][i]);
        QVERIFY2(largest > 1e-4, qPrintable(QString::number(largest)));
    }

    /// The views' extra orders (every half order up to 12) do not move the campaign's points:
    /// the angle-domain rate is 256 samples per cycle for the demo's highest order 9 and for 12
    /// (8 x order x 2 revolutions, rounded up to a power of two), and each order is read from its
    /// own bin. Same numbers as an analysis of the campaign's orders alone.
    void viewOrdersDoNotMoveTheCampaignPoints()
    {
        const Run run = loadCampaignRun(m_path, m_campaign.runs[0]).run;
        RunAnalysisSettings own = runAnalysisSettings(m_campaign.analysis);
        own.orders = m_campaign.analysis.orders;
        const RunResult alone = analyseRun(run, own);
        const RunResult all = analyseRun(run, runAnalysisSettings(m_campaign.analysis));
        QCOMPARE(alone.identified.size(), m_campaign.analysis.orders.size());
        for (const IdentifiedTrack &t : alone.identified) {
            const auto u =
                std::find_if(all.identified.begin(), all.identified.end(),
                             [&](const IdentifiedTrack &x) { return x.order == t.order; });
            QVERIFY(u != all.identified.end());
            QCOMPARE(u->points.size(), t.points.size());
            for (std::size_t b = 0; b < t.points.size(); ++b) {
                TORSION_COMPARE_NEAR(u->points[b].casingAmplitude_rad,
                                     t.points[b].casingAmplitude_rad, 0, 0);
                TORSION_COMPARE_NEAR(u->points[b].stiffness_Nm_per_rad,
                                     t.points[b].stiffness_Nm_per_rad, 0, 0);
                TORSION_COMPARE_NEAR(u->points[b].dampingStdErr_Nms_per_rad,
                                     t.points[b].dampingStdErr_Nms_per_rad, 0, 0);
            }
        }
    }

    /// The campaign's ring inertia wins over the run file's metadata and is never written into
    /// the run. Eqs. 5-6 are linear in I at fixed M and theta: k and c scale with the inertia.
    void ringInertiaOverrideWinsWithoutTouchingTheRun()
    {
        Campaign c = m_campaign;
        c.runs.resize(1);
        const QString file = resolveRunPath(m_path, c.runs[0]);
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        auto shared = std::make_shared<const Run>(loadCampaignRun(m_path, c.runs[0]).run);
        const double fileInertia = *shared->metadata.ringInertia_kg_m2();
        const double override_kg_m2 = 1.5 * fileInertia;
        c.runs.push_back(c.runs[0]);
        c.runs[1].ringInertia_kg_m2 = override_kg_m2;
        CampaignAnalysisControl control;
        std::atomic<int> loads{0};
        control.loadRun = [&](const CampaignRun &, const QString &path) {
            ++loads;
            return path == file ? shared : nullptr;
        };
        const CampaignResult r = analyseCampaign(c, m_path, control);
        QCOMPARE(loads.load(), 2);
        QCOMPARE(r.runs.size(), std::size_t(2));
        QVERIFY2(r.runs[0].ok && r.runs[1].ok, (r.runs[0].error + r.runs[1].error).c_str());
        TORSION_COMPARE_NEAR(r.runs[0].ringInertia_kg_m2, fileInertia, 0, 0);
        TORSION_COMPARE_NEAR(r.runs[1].ringInertia_kg_m2, override_kg_m2, 0, 0);
        QCOMPARE(r.runs[0].orders.size(), r.runs[1].orders.size());
        for (std::size_t i = 0; i < r.runs[0].orders.size(); ++i) {
            const CampaignOrderPoint &plain = r.runs[0].orders[i];
            const CampaignOrderPoint &over = r.runs[1].orders[i];
            if (!std::isfinite(plain.stiffness_Nm_per_rad))
                continue;
            TORSION_COMPARE_NEAR(over.stiffness_Nm_per_rad, 1.5 * plain.stiffness_Nm_per_rad, 1e-9,
                                 1e-9);
            TORSION_COMPARE_NEAR(over.damping_Nms_per_rad, 1.5 * plain.damping_Nms_per_rad, 1e-9,
                                 1e-9);
        }
        // Neither the shared run nor its file changed.
        TORSION_COMPARE_NEAR(*shared->metadata.ringInertia_kg_m2(), fileInertia, 0, 0);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    /// A stop request ends the analysis at the running runs' next block: it returns well
    /// before the whole campaign would have taken, with cancelled = true and the finished runs.
    void stopTokenCancelsPromptly()
    {
        std::stop_source stop;
        std::chrono::steady_clock::time_point requested;
        std::atomic<bool> once{false};
        CampaignAnalysisControl control;
        control.threads = 1;
        control.stop = stop.get_token();
        control.progress = [&](int, int, const std::string &) {
            if (!once.exchange(true)) {
                requested = std::chrono::steady_clock::now();
                stop.request_stop();
            }
        };
        const CampaignResult r = analyseCampaign(m_campaign, m_path, control);
        const double afterStop_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - requested).count();
        QVERIFY(r.cancelled);
        QCOMPARE(r.runs.size(), std::size_t(1)); // one thread: the run that reported
        QVERIFY(r.runs[0].ok);
        qInfo("returned %.3f s after the stop between runs", afterStop_s);

        // A stop while a run is under way (loaded, its analysis about to start): that run is
        // dropped, not reported as failed, and no further run starts.
        std::stop_source midRun;
        CampaignAnalysisControl c2;
        c2.threads = 1;
        c2.stop = midRun.get_token();
        std::atomic<int> loads{0};
        c2.loadRun = [&](const CampaignRun &entry, const QString &) {
            auto run = std::make_shared<const Run>(loadCampaignRun(m_path, entry).run);
            if (++loads == 2)
                midRun.request_stop();
            return run;
        };
        const CampaignResult r2 = analyseCampaign(m_campaign, m_path, c2);
        QVERIFY(r2.cancelled);
        QCOMPARE(loads.load(), 2);
        QCOMPARE(r2.runs.size(), std::size_t(1));
        QVERIFY(r2.runs[0].ok);
        QCOMPARE(r2.runs[0].run.ring, m_campaign.runs[0].ring);
    }

    /// The run analysis' warnings (here: a channel it cannot analyse) reach the run's result
    /// and `campaign --json`.
    void warningsReachTheResult()
    {
        QTemporaryDir dir;
        Campaign c = m_campaign;
        c.runs.resize(1);
        QFile in(resolveRunPath(m_path, c.runs[0]));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray text = in.readAll();
        text.append("extra,0.5\nextra,1.0\nextra,1.5\n"); // no pulses_per_rev_extra
        QDir(dir.path()).mkpath("runs");
        const QString path = QDir(dir.path()).filePath("c.json");
        QFile out(resolveRunPath(path, c.runs[0]));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        c.truth.reset();
        const CampaignResult r = analyseCampaign(c, path);
        QCOMPARE(r.runs.size(), std::size_t(1));
        QVERIFY2(r.runs[0].ok, r.runs[0].error.c_str());
        const auto &w = r.runs[0].warnings;
        QVERIFY(std::any_of(w.begin(), w.end(), [](const std::string &s) {
            return s.find("extra") != std::string::npos;
        }));
        const QJsonArray json = campaignResultToJson(r)
                                    .value("runs")
                                    .toArray()
                                    .at(0)
                                    .toObject()
                                    .value("warnings")
                                    .toArray();
        QCOMPARE(json.size(), qsizetype(w.size()));
    }

    /// View outputs are kept per run only when asked for.
    void viewOutputsOnRequest()
    {
        Campaign c = m_campaign;
        c.runs.resize(1);
        QVERIFY(!analyseCampaign(c, m_path).runs[0].detail);
        CampaignAnalysisControl control;
        control.viewOutputs.orderMap = true;
        const CampaignResult r = analyseCampaign(c, m_path, control);
        QVERIFY(r.runs[0].detail);
        QVERIFY(!r.runs[0].detail->orderMap.empty());
        QCOMPARE(r.runs[0].detail->identified.size(), defaultOrders().size());
    }

    void longRecordingsStreamedGiveTheSameResult()
    {
        // A pulse run file of streamFrom_bytes or more is analysed from the file in bounded
        // memory (analyseRunFile); with 0 every run of the demo is: the same campaign result,
        // number for number, as the runs loaded whole. (analyseRunFile takes these files: the
        // stream path is the one taken.)
        Campaign c = m_campaign;
        c.runs.resize(3);
        const QString first = resolveRunPath(m_path, c.runs[0]);
        RunOutputs outputs;
        outputs.harmonics = false;
        outputs.identification = true;
        QVERIFY(analyseRunFile(first, runAnalysisSettings(c.analysis, &c.runs[0]), outputs)
                    .has_value());
        for (const bool views : {false, true}) {
            CampaignAnalysisControl whole;
            whole.viewOutputs.orderMap = views;
            CampaignAnalysisControl streamed = whole;
            streamed.streamFrom_bytes = 0;
            QJsonObject a = campaignResultToJson(analyseCampaign(c, m_path, whole));
            QJsonObject b = campaignResultToJson(analyseCampaign(c, m_path, streamed));
            a.remove("elapsed_s");
            b.remove("elapsed_s");
            QCOMPARE(b, a);
        }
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
