// Campaign figures as data: the paper's figure list, the FigureSpec JSON form and its errors, the
// campaign file's "figures" key, and the run selection of buildFigures (on hand-made run
// results, so the expected selection follows from the filters alone).

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <set>

using namespace torsion::core;

namespace {

/// A hand-made analysed run: two orders (4.5 and 6) x three blocks; the middle block of each
/// order is the resonance (the only point near the natural frequency).
CampaignRunResult run(const std::string &ring, const std::string &fluid, RingSeries series,
                      double viscosity)
{
    CampaignRunResult r;
    r.run.ring = ring;
    r.run.fluid = fluid;
    r.run.series = series;
    r.ok = true;
    r.kinematicViscosity_m2_s = viscosity;
    r.ringInertia_kg_m2 = 0.03;
    r.stiffness_Nm_per_rad = 1.0e4;
    r.stiffnessStdErr_Nm_per_rad = 10.0;
    r.damping_Nms_per_rad = 50.0;
    r.dampingStdErr_Nms_per_rad = 0.5;
    r.wellConditionedPoints = 2;
    for (double order : {4.5, 6.0})
        for (int b = 0; b < 3; ++b) {
            CampaignOrderPoint p;
            p.order = order;
            p.speed_rpm = 1000.0 + 500.0 * b;
            p.frequency_Hz = order * p.speed_rpm / 60.0;
            p.casingAmplitude_rad = b == 1 ? 1e-3 : 1e-4;
            p.stiffness_Nm_per_rad = 1.0e4 + b;
            p.nearNaturalFrequency = b == 1;
            r.orders.push_back(p);
        }
    return r;
}

std::vector<CampaignRunResult> matrix()
{
    std::vector<CampaignRunResult> runs;
    const std::vector<std::pair<std::string, RingSeries>> rings{
        {"No.02-S", RingSeries::Standard},
        {"No.03-L", RingSeries::LateralGap},
        {"No.04-L", RingSeries::LateralGap},
        {"No.03-P", RingSeries::PeripheralGap}};
    const std::vector<std::pair<std::string, double>> fluids{
        {"No.01", 0.05}, {"No.02", 0.1}, {"No.03", 0.3}};
    for (const auto &[ring, series] : rings)
        for (const auto &[fluid, nu] : fluids)
            runs.push_back(run(ring, fluid, series, nu));
    return runs;
}

std::set<std::string> ringsOf(const std::vector<FigurePoint> &points)
{
    std::set<std::string> out;
    for (const FigurePoint &p : points)
        out.insert(p.ring);
    return out;
}

QByteArray withFigures(const QJsonValue &figures)
{
    QJsonObject root = QJsonDocument::fromJson(serializeCampaign(makeDemoCampaign())).object();
    root.insert("figures", figures);
    return QJsonDocument(root).toJson();
}

} // namespace

class TestCampaignFigures : public QObject
{
    Q_OBJECT

private slots:
    /// The paper's Figs. 3-8 (DOMAIN.md section 5) with the `campaign --json` keys as ids.
    void paperFiguresContent()
    {
        const std::vector<FigureSpec> f = paperFigures();
        QCOMPARE(f.size(), std::size_t(6));
        QCOMPARE(f[0].id, std::string("fig3_casing_amplitude_peripheral_series"));
        QVERIFY(f[0].quantity == FigureQuantity::CasingAmplitudeVsSpeed);
        QVERIFY((f[0].series ==
                 std::vector<RingSeries>{RingSeries::PeripheralGap, RingSeries::Standard}));
        QCOMPARE(f[0].fluids, std::vector<std::string>{"No.02"});
        QCOMPARE(f[1].id, std::string("fig4_casing_amplitude_lateral_series"));
        QVERIFY(
            (f[1].series == std::vector<RingSeries>{RingSeries::LateralGap, RingSeries::Standard}));
        QCOMPARE(f[1].fluids, std::vector<std::string>{"No.02"});
        QCOMPARE(f[2].id, std::string("fig5_stiffness_vs_frequency_No03L"));
        QVERIFY(f[2].quantity == FigureQuantity::StiffnessVsFrequency);
        QCOMPARE(f[2].rings, std::vector<std::string>{"No.03-L"});
        QVERIFY(f[2].fluids.empty() && f[2].series.empty() && !f[2].order);
        QCOMPARE(f[3].id, std::string("fig6_damping_vs_viscosity_peripheral_series"));
        QVERIFY(f[3].quantity == FigureQuantity::DampingVsViscosity);
        QVERIFY((f[3].series ==
                 std::vector<RingSeries>{RingSeries::PeripheralGap, RingSeries::Standard}));
        QCOMPARE(f[4].id, std::string("fig7_stiffness_vs_viscosity"));
        QVERIFY(f[4].quantity == FigureQuantity::StiffnessVsViscosity);
        QCOMPARE(f[5].id, std::string("fig8_damping_vs_viscosity"));
        QVERIFY(f[5].quantity == FigureQuantity::DampingVsViscosity);
        for (const FigureSpec &s : {f[4], f[5]})
            QVERIFY(s.series.empty() && s.rings.empty() && s.fluids.empty());
        for (const FigureSpec &s : f)
            QVERIFY(!s.title.empty());
    }

    void jsonRoundTrip_data()
    {
        QTest::addColumn<int>("which");
        for (int i = 0; i < 7; ++i)
            QTest::newRow(qPrintable(QString::number(i))) << i;
    }

    void jsonRoundTrip()
    {
        QFETCH(int, which);
        FigureSpec spec;
        if (which < 6) {
            spec = paperFigures()[std::size_t(which)];
        } else {
            spec.id = "mine";
            spec.title = "k of two rings at order 6";
            spec.quantity = FigureQuantity::StiffnessVsFrequency;
            spec.series = {RingSeries::LateralGap};
            spec.rings = {"No.03-L", "No.05-L"};
            spec.fluids = {"No.01", "No.03"};
            spec.order = 6.0;
        }
        const QJsonObject j = figureSpecToJson(spec);
        QVERIFY(figureSpecFromJson(j, "c.json", "/figures/0") == spec);
        // And through text, as the campaign file stores it.
        const QJsonObject text = QJsonDocument::fromJson(QJsonDocument(j).toJson()).object();
        QVERIFY(figureSpecFromJson(text, "c.json", "/figures/0") == spec);
    }

    void titleDefaultsToId()
    {
        const FigureSpec s = figureSpecFromJson(
            QJsonObject{{"id", "k7"}, {"quantity", "stiffness_vs_viscosity"}}, "c.json", "/f/0");
        QCOMPARE(s.title, std::string("k7"));
    }

    void jsonErrorsNameTheField_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("says");
        const QString base = R"("id": "f", "quantity": "stiffness_vs_viscosity")";
        QTest::newRow("no id") << R"({"quantity": "stiffness_vs_viscosity"})"
                               << "/figures/2/id"
                               << "missing";
        QTest::newRow("id path") << R"({"id": "../x", "quantity": "stiffness_vs_viscosity"})"
                                 << "/figures/2/id"
                                 << "file base name";
        QTest::newRow("no quantity") << R"({"id": "f"})"
                                     << "/figures/2/quantity"
                                     << "missing";
        QTest::newRow("quantity") << R"({"id": "f", "quantity": "k_vs_rpm"})"
                                  << "/figures/2/quantity"
                                  << "stiffness_vs_frequency";
        QTest::newRow("quantity number") << R"({"id": "f", "quantity": 3})"
                                         << "/figures/2/quantity"
                                         << "string";
        QTest::newRow("series") << "{" + base + R"(, "series": ["P", "Q"]})"
                                << "/figures/2/series/1"
                                << "\"Q\"";
        QTest::newRow("rings not array") << "{" + base + R"(, "rings": "No.03-L"})"
                                         << "/figures/2/rings"
                                         << "array";
        QTest::newRow("fluid number") << "{" + base + R"(, "fluids": ["No.01", 2]})"
                                      << "/figures/2/fluids/1"
                                      << "string";
        QTest::newRow("order negative")
            << R"({"id": "f", "quantity": "stiffness_vs_frequency", "order": -6})"
            << "/figures/2/order"
            << "> 0";
        QTest::newRow("order on viscosity figure") << "{" + base + R"(, "order": 6})"
                                                   << "/figures/2/order"
                                                   << "take an order";
        QTest::newRow("unknown key") << "{" + base + R"(, "ring": ["No.03-L"]})"
                                     << "/figures/2/ring"
                                     << "unknown key";
    }

    void jsonErrorsNameTheField()
    {
        QFETCH(QString, json);
        QFETCH(QString, field);
        QFETCH(QString, says);
        const QJsonObject o = QJsonDocument::fromJson(json.toUtf8()).object();
        QVERIFY2(!o.isEmpty(), qPrintable(json));
        try {
            (void)figureSpecFromJson(o, "c.json", "/figures/2");
            QFAIL("expected an InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), field);
            QCOMPARE(QString::fromStdString(e.location().file), QStringLiteral("c.json"));
            QVERIFY2(QString::fromStdString(e.message()).contains(says), e.what());
        }
    }

    /// A campaign file without "figures" gets the paper's and is written back byte-identically
    /// (no "figures" key appears).
    void fileWithoutFiguresRoundTrips()
    {
        const QByteArray original = serializeCampaign(makeDemoCampaign());
        QVERIFY(!QJsonDocument::fromJson(original).object().contains("figures"));
        const Campaign c = parseCampaign(original, "demo.json", false);
        QVERIFY(c.figures == paperFigures());
        QCOMPARE(serializeCampaign(c), original);
    }

    void customFiguresAreSaved()
    {
        Campaign c = makeDemoCampaign();
        FigureSpec mine;
        mine.id = "k_two_rings";
        mine.title = "k, two rings";
        mine.quantity = FigureQuantity::StiffnessVsViscosity;
        mine.rings = {"No.03-L", "No.04-L"};
        c.figures.push_back(mine);
        const QByteArray bytes = serializeCampaign(c);
        QCOMPARE(QJsonDocument::fromJson(bytes).object().value("figures").toArray().size(), 7);
        const Campaign back = parseCampaign(bytes, "c.json", false);
        QVERIFY(back.figures == c.figures);
        QCOMPARE(serializeCampaign(back), bytes);
        // An empty list is a choice too: no figures.
        c.figures.clear();
        QVERIFY(parseCampaign(serializeCampaign(c), "c.json", false).figures.empty());
    }

    void campaignFileFigureErrors_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field");
        const QJsonObject ok{{"id", "a"}, {"quantity", "damping_vs_viscosity"}};
        QTest::newRow("not an array") << withFigures(QJsonObject{}) << "/figures";
        QTest::newRow("not an object") << withFigures(QJsonArray{ok, 3}) << "/figures/1";
        QTest::newRow("duplicate id") << withFigures(QJsonArray{ok, ok}) << "/figures/1/id";
        QJsonObject bad = ok;
        bad.insert("series", QJsonArray{"X"});
        QTest::newRow("bad series") << withFigures(QJsonArray{ok, bad}) << "/figures/1/series/0";
    }

    void campaignFileFigureErrors()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        try {
            (void)parseCampaign(json, "c.json", false);
            QFAIL("expected an InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), field);
            QCOMPARE(QString::fromStdString(e.location().file), QStringLiteral("c.json"));
        }
    }

    /// A user figure of two chosen rings takes exactly their runs (every fluid), in campaign
    /// order; series and fluid filters combine with it.
    void customFigureSelectsExactlyItsRuns()
    {
        const std::vector<CampaignRunResult> runs = matrix();
        FigureSpec k;
        k.id = "k_two";
        k.quantity = FigureQuantity::StiffnessVsViscosity;
        k.rings = {"No.04-L", "No.02-S"};
        FigureSpec c = k;
        c.id = "c_two_L_No03";
        c.quantity = FigureQuantity::DampingVsViscosity;
        c.series = {RingSeries::LateralGap};
        c.fluids = {"No.03"};
        const std::vector<FigureData> f = buildFigures(runs, {k, c});
        QCOMPARE(f.size(), std::size_t(2));
        QVERIFY(f[0].spec == k);
        QCOMPARE(f[0].points.size(), std::size_t(6));
        QCOMPARE(ringsOf(f[0].points), (std::set<std::string>{"No.02-S", "No.04-L"}));
        QCOMPARE(f[0].points[0].ring, std::string("No.02-S")); // campaign order
        QCOMPARE(f[0].points[3].ring, std::string("No.04-L"));
        for (const FigurePoint &p : f[0].points) {
            TORSION_COMPARE_NEAR(p.x, p.kinematicViscosity_m2_s, 0, 0);
            TORSION_COMPARE_NEAR(p.value, 1.0e4, 0, 0);
            TORSION_COMPARE_NEAR(p.stdErr, 10.0, 0, 0);
            QVERIFY(!p.illConditioned && !p.tapeLimited);
        }
        QCOMPARE(f[1].points.size(), std::size_t(1));
        QCOMPARE(f[1].points[0].ring, std::string("No.04-L"));
        QCOMPARE(f[1].points[0].fluid, std::string("No.03"));
        TORSION_COMPARE_NEAR(f[1].points[0].value, 50.0, 0, 0);
        TORSION_COMPARE_NEAR(f[1].points[0].stdErr, 0.5, 0, 0);
    }

    void failedRunsAreLeftOut()
    {
        std::vector<CampaignRunResult> runs = matrix();
        runs[0].ok = false;
        const std::vector<FigureData> f = buildFigures(runs, paperFigures());
        QCOMPARE(f[4].points.size(), runs.size() - 1);
    }

    /// Amplitude figures hold every order of every matching run; the spec's order only says
    /// which one the view shows first.
    void amplitudeCurvesOfEveryOrder()
    {
        FigureSpec a = paperFigures()[1]; // L and S series at No.02
        a.order = 6.0;
        const std::vector<FigureData> f = buildFigures(matrix(), {a});
        QCOMPARE(f[0].curves.size(), std::size_t(3 * 2)); // 3 rings x 2 orders
        for (std::size_t i = 0; i < f[0].curves.size(); ++i) {
            const AmplitudeCurve &c = f[0].curves[i];
            QCOMPARE(c.fluid, std::string("No.02"));
            QVERIFY(c.series != RingSeries::PeripheralGap);
            TORSION_COMPARE_NEAR(c.order, i % 2 ? 6.0 : 4.5, 0, 0);
            TORSION_COMPARE_NEAR(c.kinematicViscosity_m2_s, 0.1, 0, 0);
            QCOMPARE(c.speed_rpm.size(), std::size_t(3));
            QCOMPARE(c.measured_rad.size(), std::size_t(3));
            QCOMPARE(c.computed_rad.size(), std::size_t(3));
        }
        QVERIFY(f[0].points.empty());
    }

    /// k vs frequency: the points near the natural frequency, of one order when asked.
    void stiffnessVsFrequencyPoints()
    {
        FigureSpec s = paperFigures()[2]; // ring No.03-L
        std::vector<FigureData> f = buildFigures(matrix(), {s});
        QCOMPARE(f[0].points.size(), std::size_t(3 * 2)); // 3 fluids x 2 orders, middle block
        for (const FigurePoint &p : f[0].points) {
            QCOMPARE(p.ring, std::string("No.03-L"));
            TORSION_COMPARE_NEAR(p.x, p.order * 1500.0 / 60.0, 1e-12, 1e-12);
            TORSION_COMPARE_NEAR(p.value, 1.0e4 + 1.0, 0, 0);
        }
        s.order = 4.5;
        f = buildFigures(matrix(), {s});
        QCOMPARE(f[0].points.size(), std::size_t(3));
        for (const FigurePoint &p : f[0].points)
            TORSION_COMPARE_NEAR(p.order, 4.5, 0, 0);
    }

    /// A run without a well-conditioned point says why, with the damper area's reason.
    void representativeConditioningNote()
    {
        std::vector<CampaignRunResult> runs{run("No.02-S", "No.02", RingSeries::Standard, 0.1)};
        runs[0].wellConditionedPoints = 0;
        for (CampaignOrderPoint &p : runs[0].orders) {
            p.illConditioned = true;
            p.conditioningNote = p.order == 4.5 ? "relative motion |r - 1| below the floor"
                                                : "uncertainty of k too large: sigma_k/|k| = 0.5; "
                                                  "relative motion |r - 1| below the floor";
        }
        const std::vector<FigureData> f = buildFigures(runs, {paperFigures()[4]});
        QCOMPARE(f[0].points.size(), std::size_t(1));
        const FigurePoint &p = f[0].points[0];
        QVERIFY(p.illConditioned);
        const QString note = QString::fromStdString(p.conditioningNote);
        QVERIFY2(note.contains("no well-conditioned point near the natural frequency"),
                 p.conditioningNote.c_str());
        // Two points near resonance (one per order): both below the floor, one also too
        // uncertain; the most frequent reason comes first.
        QVERIFY2(note.contains("2 points there, all ill-conditioned: relative motion |r - 1| "
                               "below the floor 2x, uncertainty of k too large 1x"),
                 p.conditioningNote.c_str());
        // Only tape-limited points qualified: the value is marked so.
        runs[0].wellConditionedPoints = 2;
        for (CampaignOrderPoint &o : runs[0].orders) {
            o.illConditioned = false;
            o.conditioningNote.clear();
            o.tapeLimited = true;
        }
        const FigurePoint t = buildFigures(runs, {paperFigures()[4]})[0].points[0];
        QVERIFY(!t.illConditioned && t.tapeLimited && t.conditioningNote.empty());
    }

    void figureLookupById()
    {
        CampaignResult r;
        r.figures = buildFigures(matrix(), paperFigures());
        QVERIFY(r.figure("fig7_stiffness_vs_viscosity") == &r.figures[4]);
        QVERIFY(r.figure("nothing") == nullptr);
    }
};

QTEST_GUILESS_MAIN(TestCampaignFigures)
#include "tst_campaignfigures.moc"
