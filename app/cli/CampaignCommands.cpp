// torsionbench-cli demo / campaign: the built-in synthetic campaign and campaign analysis.

#include "CliCommon.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/ModelFile.h>

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace torsion::cli {

namespace {

std::vector<std::string> idList(const QString &text)
{
    std::vector<std::string> ids;
    for (const QString &s : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        ids.push_back(s.trimmed().toStdString());
    return ids;
}

int runDemo(const QStringList &args)
{
    const Arguments a(args,
                      {QStringLiteral("--out"), QStringLiteral("--seed"),
                       QStringLiteral("--duration"), QStringLiteral("--stripes"),
                       QStringLiteral("--rings"), QStringLiteral("--fluids"),
                       QStringLiteral("--repeats")},
                      {});
    a.expectPositionals(0);
    if (!a.has(QStringLiteral("--out")))
        throw UsageError("demo needs --out DIR");
    core::DemoOptions options;
    if (a.has(QStringLiteral("--seed"))) {
        bool ok = false;
        options.seed = a.value(QStringLiteral("--seed")).toULongLong(&ok);
        if (!ok || options.seed > (1ULL << 53))
            throw UsageError("--seed: expected an integer 0 <= N <= 2^53");
    }
    if (a.has(QStringLiteral("--duration"))) {
        const std::vector<double> d =
            parseNumberList(a.value(QStringLiteral("--duration")), QStringLiteral("--duration"));
        if (d.size() != 1 || !(d[0] >= 2.0) || d[0] > 600.0)
            throw UsageError("--duration: expected seconds in [2, 600]");
        options.duration_s = d[0];
    }
    options.stripes = positiveInteger(a, QStringLiteral("--stripes"), options.stripes);
    options.rings = idList(a.value(QStringLiteral("--rings")));
    options.fluids = idList(a.value(QStringLiteral("--fluids")));
    options.repeats = positiveInteger(a, QStringLiteral("--repeats"), 1);

    QElapsedTimer timer;
    timer.start();
    const QString path = core::writeDemoCampaign(a.value(QStringLiteral("--out")), options);
    std::printf("%s\n", qPrintable(path));
    std::fprintf(stderr, "demo campaign (SYNTHETIC) written in %.2f s\n",
                 double(timer.elapsed()) / 1000.0);
    return 0;
}

QString plusMinus(double value, double sigma)
{
    return num(value, 4) + QStringLiteral(" +- ") + num(sigma, 2);
}

int runCampaign(const QStringList &args)
{
    const Arguments a(args, {QStringLiteral("--threads")}, {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "CAMPAIGN");
    const core::Campaign campaign = core::loadCampaign(path);
    core::CampaignAnalysisControl control;
    control.threads = positiveInteger(a, QStringLiteral("--threads"), 0);
    const core::CampaignResult result = core::analyseCampaign(campaign, path, control);

    if (a.flag(QStringLiteral("--json"))) {
        printJson(core::campaignResultToJson(result));
    } else {
        if (result.synthetic)
            std::printf("%s\n", result.syntheticLabel.c_str());
        std::printf("%s: %zu runs analysed in %.2f s\n", result.campaignName.c_str(),
                    result.runs.size(), result.elapsed_s);
        const bool truth = campaign.truth.has_value();
        QStringList headers{QStringLiteral("ring"),        QStringLiteral("fluid"),
                            QStringLiteral("nu m2/s"),     QStringLiteral("k N m/rad"),
                            QStringLiteral("c N m s/rad"), QStringLiteral("points"),
                            QStringLiteral("fit rms rel")};
        if (truth)
            headers << QStringLiteral("k err") << QStringLiteral("c err")
                    << QStringLiteral("in 2 sigma");
        TextTable table(headers);
        for (const core::CampaignRunResult &r : result.runs) {
            for (const std::string &w : r.warnings)
                std::fprintf(stderr, "%s %s: warning: %s\n", r.run.ring.c_str(),
                             r.run.fluid.c_str(), w.c_str());
            if (!r.ok) {
                std::fprintf(stderr, "%s %s: %s\n", r.run.ring.c_str(), r.run.fluid.c_str(),
                             r.error.c_str());
                continue;
            }
            QStringList row{QString::fromStdString(r.run.ring),
                            QString::fromStdString(r.run.fluid),
                            num(r.kinematicViscosity_m2_s, 3),
                            r.wellConditionedPoints > 0
                                ? plusMinus(r.stiffness_Nm_per_rad, r.stiffnessStdErr_Nm_per_rad)
                                : QStringLiteral("ill-conditioned"),
                            r.wellConditionedPoints > 0
                                ? plusMinus(r.damping_Nms_per_rad, r.dampingStdErr_Nms_per_rad)
                                : QStringLiteral("ill-conditioned"),
                            QString::number(r.wellConditionedPoints),
                            num(r.fitRmsRelative, 3)};
            if (truth)
                row << num(r.recoveryStiffnessMedianRelError, 2)
                    << num(r.recoveryDampingMedianRelError, 2) << num(r.recoveryWithin2Sigma, 2);
            table.addRow(row);
        }
        table.print();
    }
    int failed = 0;
    for (const core::CampaignRunResult &r : result.runs)
        failed += r.ok ? 0 : 1;
    return failed == 0 ? 0 : 1;
}

/// The run `--run` names: a 1-based position in the campaign, or "RING/FLUID".
const core::CampaignRun &chosenRun(const core::Campaign &campaign, const QString &text)
{
    bool isIndex = false;
    const int index = text.toInt(&isIndex);
    if (isIndex) {
        if (index < 1 || index > int(campaign.runs.size()))
            throw UsageError("--run: expected a run from 1 to " +
                             std::to_string(campaign.runs.size()) + ", found " +
                             text.toStdString());
        return campaign.runs[std::size_t(index - 1)];
    }
    const QStringList parts = text.split(QLatin1Char('/'));
    if (parts.size() == 2)
        for (const core::CampaignRun &r : campaign.runs)
            if (r.ring == parts[0].toStdString() && r.fluid == parts[1].toStdString())
                return r;
    throw UsageError("--run: expected a run number or RING/FLUID of the campaign, found \"" +
                     text.toStdString() + "\"");
}

/// `--station`: a station's name or index in the campaign's model, or "ring".
void chooseStation(const core::Campaign &campaign, const QString &campaignPath, const QString &text,
                   core::MeasuredVsComputedRequest &request)
{
    if (text.isEmpty())
        return;
    if (text == QLatin1String("ring")) {
        request.ring = true;
        return;
    }
    const core::CrankshaftModel model =
        core::loadModel(core::resolveModelPath(campaignPath, campaign));
    bool isIndex = false;
    const int index = text.toInt(&isIndex);
    if (isIndex) {
        request.station = index; // core checks the range
        return;
    }
    const int named = model.stationIndex(text.toStdString());
    if (named < 0) {
        std::string names;
        for (const core::Station &st : model.stations)
            names += (names.empty() ? "" : ", ") + st.name;
        throw UsageError("--station: expected \"ring\", a station index or one of " + names +
                         "; found \"" + text.toStdString() + "\"");
    }
    request.station = named;
}

int runCompare(const QStringList &args)
{
    const Arguments a(args,
                      {QStringLiteral("--run"), QStringLiteral("--order"),
                       QStringLiteral("--station"), QStringLiteral("--points")},
                      {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "CAMPAIGN");
    if (!a.has(QStringLiteral("--run")) || !a.has(QStringLiteral("--order")))
        throw UsageError("compare needs --run N and --order N");
    const core::Campaign campaign = core::loadCampaign(path);
    const core::CampaignRun &run = chosenRun(campaign, a.value(QStringLiteral("--run")));
    core::MeasuredVsComputedRequest request;
    request.order = parseNumber(a.value(QStringLiteral("--order")), QStringLiteral("--order"));
    request.curvePoints = positiveInteger(a, QStringLiteral("--points"), request.curvePoints);
    chooseStation(campaign, path, a.value(QStringLiteral("--station")), request);

    const core::CampaignRunAnalyser analyser(campaign, path);
    core::CampaignAnalysisControl control;
    control.viewOutputs = core::RunOutputs{.harmonics = true, .tracks = true};
    const core::CampaignRunResult analysed = analyser.analyse(run, control);
    for (const std::string &w : analysed.warnings)
        std::fprintf(stderr, "%s %s: warning: %s\n", run.ring.c_str(), run.fluid.c_str(),
                     w.c_str());
    const core::MeasuredVsComputed c = analyser.compare(analysed, request);

    if (a.flag(QStringLiteral("--json"))) {
        QJsonObject o = core::measuredVsComputedToJson(c);
        o.insert(QStringLiteral("run"), QString::fromStdString(analysed.resolvedPath));
        o.insert(QStringLiteral("ring"), QString::fromStdString(run.ring));
        o.insert(QStringLiteral("fluid"), QString::fromStdString(run.fluid));
        printJson(o);
        return 0;
    }
    if (campaign.synthetic)
        std::printf("%s\n", campaign.syntheticLabel.c_str());
    std::printf("%s %s, order %s at %s, computed with %s\n", run.ring.c_str(), run.fluid.c_str(),
                qPrintable(num(c.order)), c.place.c_str(),
                c.fromFluidLaw ? "the fluid law" : "the representative k, c");
    if (c.measuredChannel.empty())
        std::printf("not measured here: computed only\n");
    else
        std::printf("measured by channel %s; residual RMS %s rad (%s of the RMS measured)\n",
                    c.measuredChannel.c_str(), qPrintable(num(c.residualRms_rad, 3)),
                    qPrintable(num(c.residualRmsRelative, 3)));
    TextTable table({QStringLiteral("speed r/min"), QStringLiteral("measured rad"),
                     QStringLiteral("computed rad"), QStringLiteral("residual rad")});
    for (std::size_t i = 0; i < c.speed_rpm.size(); ++i) {
        const bool measured = !c.measured_rad.empty();
        table.addRow(
            {num(c.speed_rpm[i], 5),
             measured ? plusMinus(c.measured_rad[i], c.measuredStdErr_rad[i]) : QStringLiteral("-"),
             plusMinus(c.computed_rad[i], c.computedStdErr_rad[i]),
             measured ? plusMinus(c.residual_rad[i], c.residualStdErr_rad[i])
                      : QStringLiteral("-")});
    }
    table.print();
    TextTable shafts({QStringLiteral("shaft"), QStringLiteral("max torque N m"),
                      QStringLiteral("at r/min"), QStringLiteral("max stress MPa")});
    for (const core::ShaftOrderLoad &s : c.shafts) {
        const auto peak = std::max_element(s.torque_Nm.begin(), s.torque_Nm.end());
        const std::size_t at = std::size_t(peak - s.torque_Nm.begin());
        shafts.addRow(
            {QString::fromStdString(s.name), plusMinus(*peak, s.torqueStdErr_Nm[at]),
             num(c.curveSpeed_rpm[at], 5),
             s.shearStress_Pa.empty() ? QStringLiteral("-") : num(s.shearStress_Pa[at] * 1e-6, 4)});
    }
    shafts.print();
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("compare",
                    "compare CAMPAIGN --run N|RING/FLUID --order N [--station NAME|INDEX|ring] "
                    "[--points N] [--json]   measured vs computed for one run and order, with "
                    "the residual and the shaft loads",
                    &runCompare);
TORSION_CLI_COMMAND("demo",
                    "demo --out DIR [--seed N] [--duration S] [--stripes N] [--rings LIST] "
                    "[--fluids LIST] [--repeats N]   write the synthetic demo campaign",
                    &runDemo);
TORSION_CLI_COMMAND("campaign",
                    "campaign CAMPAIGN [--json] [--threads N]   analyse a campaign (exit 1 when a "
                    "run could not be analysed)",
                    &runCampaign);

} // namespace torsion::cli
