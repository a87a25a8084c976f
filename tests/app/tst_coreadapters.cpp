// Core adapters: the view data holds the core's numbers, rearranged but unchanged (order map
// transposed cell by cell, figure tables mapped to k or c, amplitude curves per run and order),
// and the number formatting of "value ± sigma".
#include "AppTestSupport.h"
#include "TestCompare.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"
#include "ModelDock.h"

#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/OrderSweep.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/widgets/ShaftLoadView.h>

#include <QComboBox>
#include <QTemporaryDir>
#include <QTest>
#include <QwtPlotCurve>
#include <QwtText>

#include <algorithm>
#include <cmath>

using namespace torsion;

class TestCoreAdapters : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")));
    }

    void formatting_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<double>("sigma");
        QTest::addColumn<QString>("text");
        QTest::newRow("integer sigma") << 10761.3 << 19.0 << QStringLiteral("10761 ± 19");
        QTest::newRow("sub-unit sigma") << 53.21 << 0.41 << QStringLiteral("53.21 ± 0.41");
        QTest::newRow("large sigma") << 25012.0 << 1234.0 << QStringLiteral("25012 ± 1234");
        QTest::newRow("no sigma") << 3.0e4 << 0.0 << QStringLiteral("30000");
    }

    void formatting()
    {
        QFETCH(double, value);
        QFETCH(double, sigma);
        QFETCH(QString, text);
        QCOMPARE(app::formatWithUncertainty(value, sigma), text);
    }

    void runViewsCarryTheCoreNumbers()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        core::RunAnalysisSettings s;
        s.orders = {3.0, 4.5, 6.0};
        const app::CampbellOverlay overlay =
            app::campbellOverlay(doc.model(), {6.0}, 1000.0, 3000.0);
        QVERIFY(!overlay.naturalFrequencies_Hz.empty());
        // The resonance marker of order 6 sits where the forced response of order 6 peaks:
        // checked with the core's sweep on a finer grid around it (an independent call).
        QCOMPARE(overlay.resonances.size(), size_t(1));
        const widgets::ResonanceMarker &peak = overlay.resonances.front();
        QCOMPARE(peak.order, 6.0);
        TORSION_COMPARE_NEAR(peak.frequency_Hz, 6.0 * peak.speed_rpm / 60.0, 0.0, 1e-12);
        {
            const core::EngineExcitation excitation(doc.model());
            core::SweepRequest fine;
            fine.orders = {6.0};
            for (double n = peak.speed_rpm - 40.0; n <= peak.speed_rpm + 40.0; n += 1.0)
                fine.speeds_rpm.push_back(n);
            fine.stations = {doc.model().damperStation()};
            const core::SweepResult r = core::sweepForcedResponse(doc.model(), excitation, fine);
            size_t best = 0;
            for (size_t i = 1; i < fine.speeds_rpm.size(); ++i)
                if (std::abs(r.angle(0, i)) > std::abs(r.angle(0, best)))
                    best = i;
            TORSION_COMPARE_NEAR(fine.speeds_rpm[best], peak.speed_rpm, 2.0, 0.0);
        }
        const core::Run run = core::loadRun(doc.runPath(0));
        const auto result =
            std::make_shared<const core::RunResult>(core::analyseRun(run, s, app::viewOutputs()));
        const app::RunViews v =
            app::runViews(result, QStringLiteral("run"), s.casingChannel, s.ringChannel, overlay);

        // The views share the result's vectors (mapped, not recomputed or copied).
        QCOMPARE(v.orderMap.amplitude.get(), &result->orderMap.amplitude_rad);
        QCOMPARE(v.campbell.amplitude.get(), &result->campbell.amplitude_rad);
        QCOMPARE(v.waveform.casing_rad.get(), &result->waveform.casing_rad);
        QCOMPARE(v.orderMap.speed_rpm, result->orderMap.speed_rpm);
        QCOMPARE(v.orderMap.rows, result->orderMap.rows);
        QCOMPARE(v.campbell.yMax, result->campbell.yMax);
        QCOMPARE(v.campbell.naturalFrequencies_Hz, overlay.naturalFrequencies_Hz);

        // The second, independent route: the order map of the core's track call itself,
        // [block * bins + bin] in core, [bin * blocks + block] in the view.
        const core::RunTracks tracks = core::trackRun(run, s);
        const core::OrderMap &map = tracks.channels.front().map;
        QCOMPARE(v.orderMap.speed_rpm, map.speed_rpm);
        QCOMPARE(v.orderMap.rows, map.binCount());
        for (size_t b : {size_t(0), map.blockCount() / 2, map.blockCount() - 1})
            for (size_t k : {size_t(0), map.binCount() / 3, map.binCount() - 1})
                QCOMPARE((*v.orderMap.amplitude)[k * map.blockCount() + b], map.at(b, k));
        QCOMPARE(v.tracks.tracks.size(), s.orders.size());
        QCOMPARE(v.tracks.tracks[2].casingAmplitude_rad,
                 tracks.channels.front().tracks[2].amplitude_rad);

        // The spectrum is the tracks at the block where the casing responds most (summed over
        // the orders), found here independently of the core's peakBlock.
        const core::ChannelTracks &casing = tracks.channels.front();
        size_t best = 0;
        double bestSum = -1.0;
        for (size_t b = 0; b < casing.tracks.front().amplitude_rad.size(); ++b) {
            double sum = 0.0;
            for (const core::OrderTrack &t : casing.tracks)
                sum += t.amplitude_rad[b];
            if (sum > bestSum) {
                bestSum = sum;
                best = b;
            }
        }
        QCOMPARE(result->peakBlock, best);
        QCOMPARE(v.spectrum.order, s.orders);
        for (size_t k = 0; k < s.orders.size(); ++k)
            QCOMPARE(v.spectrum.casingAmplitude_rad[k], casing.tracks[k].amplitude_rad[best]);
        QCOMPARE(v.spectrum.meanSpeed_rpm, casing.tracks.front().speed_rpm[best]);

        // Campbell cell (speed N, f) shows the order-map bin of order 60 f / N.
        const size_t b = map.blockCount() / 2;
        const double binWidth = map.orders[1] - map.orders[0];
        const double order = 6.0, f = order * map.speed_rpm[b] / 60.0;
        const auto row = size_t(std::lround(f / v.campbell.yMax * double(v.campbell.rows - 1)));
        const double fRow = v.campbell.yMax * double(row) / double(v.campbell.rows - 1);
        const auto bin = size_t(std::lround((60.0 * fRow / map.speed_rpm[b]) / binWidth));
        QCOMPARE((*v.campbell.amplitude)[row * map.blockCount() + b], map.at(b, bin));

        // Waveform: both channels on the same instants, each about its mean over one engine
        // cycle (720 deg of crank angle): no cycle's mean wanders off zero (what remains is the
        // moving average's second-order term where the amplitude changes fast; before, the
        // drift of the run-up moved the cycle means by more than the rms).
        QCOMPARE(v.waveform.time_s->size(), v.waveform.casing_rad->size());
        QCOMPARE(v.waveform.time_s->size(), v.waveform.ring_rad->size());
        QVERIFY(v.waveform.cycleMeanRemoved);
        const auto perCycle = size_t(std::lround(720.0 / v.waveform.crankAngle_deg->step));
        for (const auto &channel : {v.waveform.casing_rad, v.waveform.ring_rad}) {
            const std::vector<double> &y = *channel;
            double squares = 0.0;
            for (double x : y)
                squares += x * x;
            const double rms = std::sqrt(squares / double(y.size()));
            QVERIFY(rms > 0.0);
            double worst = 0.0;
            for (size_t c = 0; (c + 1) * perCycle <= y.size(); ++c) {
                double sum = 0.0;
                for (size_t j = c * perCycle; j < (c + 1) * perCycle; ++j)
                    sum += y[j];
                worst = std::max(worst, std::abs(sum / double(perCycle)));
            }
            QVERIFY2(worst < 0.05 * rms,
                     qPrintable(QStringLiteral("cycle mean %1, rms %2").arg(worst).arg(rms)));
        }
    }

    void campaignFiguresMapToViews()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const core::CampaignResult r = core::analyseCampaign(doc.campaign(), doc.path());
        QCOMPARE(r.figures.size(), doc.campaign().figures.size());
        for (const core::FigureData &figure : r.figures) {
            if (figure.spec.quantity == core::FigureQuantity::CasingAmplitudeVsSpeed) {
                const std::vector<double> orders = app::figureOrders(figure);
                QVERIFY(!orders.empty());
                QVERIFY(std::is_sorted(orders.begin(), orders.end()));
                const widgets::AmplitudeCurveData a = app::amplitudeCurves(figure, orders.front());
                size_t curves = 0;
                for (const core::AmplitudeCurve &c : figure.curves)
                    curves += c.order == orders.front();
                QCOMPARE(a.curves.size(), curves);
                QCOMPARE(a.curves.front().measuredAmplitude_rad,
                         figure.curves.front().measured_rad);
                continue;
            }
            const bool k = figure.spec.quantity != core::FigureQuantity::DampingVsViscosity;
            const bool f = figure.spec.quantity == core::FigureQuantity::StiffnessVsFrequency;
            const widgets::DynamicCharacteristicsData d = app::figurePoints(figure);
            QCOMPARE(d.points.size(), figure.points.size());
            for (size_t i = 0; i < d.points.size(); ++i) {
                const core::FigurePoint &p = figure.points[i];
                const widgets::DynamicPoint &v = d.points[i];
                QCOMPARE(k ? v.k_Nm_per_rad : v.c_Nms_per_rad, p.value);
                QCOMPARE(k ? v.kStdErr_Nm_per_rad : v.cStdErr_Nms_per_rad, p.stdErr);
                QCOMPARE(f ? v.frequency_Hz : v.viscosity_m2_per_s, p.x);
                QCOMPARE(v.illConditioned, p.illConditioned);
                QCOMPARE(v.tapeLimited, p.tapeLimited);
                QCOMPARE(v.reason, QString::fromStdString(p.conditioningNote));
            }
        }
    }

    void shaftLoadViewShowsTheCorePrediction()
    {
        // The model dock's shaft-load tab: each shaft's curve passes through core's prediction
        // of the document's model at the speeds asked for here (a request of our own).
        app::CampaignDocument doc;
        app::ModelDock dock(&doc);
        doc.openCampaign(m_campaign);
        const auto check = [&] {
            dock.waitForLoads();
            const core::CrankshaftModel &model = doc.model();
            core::PredictionRequest request;
            for (int k = 1; k <= 24; ++k)
                request.orders.push_back(0.5 * k);
            request.speeds_rpm = {1250.0, 2000.0, 2730.0};
            const core::Prediction truth =
                core::predictResponse(model, core::EngineExcitation(model), request);
            auto *quantity = dock.findChild<QComboBox *>(QStringLiteral("shaftLoadQuantity"));
            QVERIFY(quantity);
            for (int stress = 0; stress < 2; ++stress) {
                quantity->setCurrentIndex(stress);
                const QwtPlotItemList curves =
                    dock.shaftLoadView()->itemList(QwtPlotItem::Rtti_PlotCurve);
                QCOMPARE(curves.size(), qsizetype(truth.shafts.size()));
                for (const core::ShaftPrediction &shaft : truth.shafts) {
                    const auto *curve = static_cast<const QwtPlotCurve *>(
                        *std::find_if(curves.begin(), curves.end(), [&](const QwtPlotItem *c) {
                            return c->title().text() == QString::fromStdString(shaft.name);
                        }));
                    for (size_t s = 0; s < request.speeds_rpm.size(); ++s) {
                        const double expected =
                            stress ? shaft.shearStress_Pa[s] * 1e-6 : shaft.vibratoryTorque_Nm[s];
                        bool found = false;
                        for (size_t j = 0; j < curve->dataSize(); ++j)
                            if (curve->sample(j).x() == request.speeds_rpm[s]) {
                                TORSION_COMPARE_NEAR(curve->sample(j).y(), expected, 0.0, 1e-9);
                                found = true;
                            }
                        QVERIFY2(found, qPrintable(QString::number(request.speeds_rpm[s])));
                    }
                }
            }
        };
        check();
        if (QTest::currentTestFailed())
            return;
        // After an edit the curves are those of the edited model.
        QVERIFY(doc.push(std::make_unique<app::SetModelValueCommand>(
            &doc, core::ModelQuantity::ShaftStiffness, 1, 1.2e6)));
        check();
        QVERIFY(dock.message().isEmpty());
    }

    void shaftModelRoundTrip()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        core::CrankshaftModel model = doc.model();
        widgets::ShaftModelData d = app::shaftModelData(model);
        QCOMPARE(d.stations.size(), model.stations.size());
        QVERIFY(!d.modes.empty());
        QVERIFY(d.modes.front().frequency_Hz > 0.0);
        // Each shown mode solves the free-vibration equations with the ring on the fluid's
        // spring at that mode's own frequency: per station, the shaft torques balance the
        // inertia torque (checked directly from the model, not through the eigensolver).
        QCOMPARE(d.damperStation, model.damperStation());
        // The table's k and c are the damper's values (the fluid law's, when it has one) at the
        // frequency it names.
        QCOMPARE(d.damperFromFluidLaw, static_cast<bool>(model.damper->law));
        QVERIFY(d.damperFrequency_Hz > 0.0);
        const core::DamperCoefficients atF =
            model.damper->coefficients(2.0 * M_PI * d.damperFrequency_Hz);
        QCOMPARE(d.damperStiffness_Nm_per_rad, atF.stiffness_Nm_per_rad);
        QCOMPARE(d.damperDamping_Nms_per_rad, atF.damping_Nms_per_rad);
        for (const auto &mode : d.modes) {
            QVERIFY(std::isfinite(mode.ringAmplitude));
            const double w = 2.0 * M_PI * mode.frequency_Hz;
            const double k = model.damper->coefficients(w).stiffness_Nm_per_rad;
            const size_t n = model.stations.size();
            double scale = 0.0;
            for (size_t i = 0; i < n; ++i)
                scale = std::max(scale, w * w * model.stations[i].inertia_kg_m2);
            for (size_t i = 0; i < n; ++i) {
                double torque = 0.0; // elastic torque on station i
                if (i > 0)
                    torque -= model.shafts[i - 1].stiffness_Nm_per_rad *
                              (mode.shape[i] - mode.shape[i - 1]);
                if (i + 1 < n)
                    torque -=
                        model.shafts[i].stiffness_Nm_per_rad * (mode.shape[i] - mode.shape[i + 1]);
                if (int(i) == d.damperStation)
                    torque -= k * (mode.shape[i] - mode.ringAmplitude);
                const double inertia = -w * w * model.stations[i].inertia_kg_m2 * mode.shape[i];
                TORSION_COMPARE_NEAR(torque, inertia, 1e-7 * scale, 0.0);
            }
            const double ring = -k * (mode.ringAmplitude - mode.shape[size_t(d.damperStation)]);
            TORSION_COMPARE_NEAR(ring,
                                 -w * w * model.damper->ringInertia_kg_m2 * mode.ringAmplitude,
                                 1e-7 * scale, 0.0);
        }
    }
};

QTEST_MAIN(TestCoreAdapters)
#include "tst_coreadapters.moc"
