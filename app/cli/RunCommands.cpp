// torsionbench-cli orders / identify / track: the run analysis of core (analyseRun, one call per
// command) from the command line. Human-readable tables by default, --json for machines (the
// analysis area's JSON writers, AnalysisJson.h). Every error of the input (file, metadata,
// options) is thrown and becomes exit code 2 with the message on stderr.
#include "CliCommon.h"

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/core/io/ImportProfile.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace torsion::cli {

namespace {

/// One run at a time: its channels may use every core.
core::AnalysisControl allCores()
{
    core::AnalysisControl control;
    control.threads = 0;
    return control;
}

using core::RunAnalysisSettings;

QString cell(double v, int digits = 6)
{
    return std::isfinite(v) ? num(v, digits) : QStringLiteral("n/a");
}

void printWarnings(const std::vector<std::string> &warnings)
{
    for (const std::string &w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
}

/// The options every run command shares: RUN, --profile, --orders, --json (and --ring-inertia,
/// --identify for the commands that take them).
struct RunOptions
{
    QString path;
    std::optional<core::ImportProfile> profile;
    RunAnalysisSettings settings;
    bool json = false;
    bool identify = false;
    bool stream = false; ///< track --stream
};

RunOptions parseRunOptions(const QStringList &args, const QStringList &extraValueOptions = {},
                           const QStringList &extraFlags = {})
{
    const Arguments a(args,
                      QStringList{QStringLiteral("--orders"), QStringLiteral("--profile")} +
                          extraValueOptions,
                      QStringList{QStringLiteral("--json")} + extraFlags);
    a.expectPositionals(1);
    RunOptions o;
    o.path = a.positional(0, "RUN");
    o.json = a.flag(QStringLiteral("--json"));
    o.identify = a.flag(QStringLiteral("--identify"));
    o.stream = a.flag(QStringLiteral("--stream"));
    if (a.has(QStringLiteral("--profile")))
        o.profile = core::loadImportProfile(a.value(QStringLiteral("--profile")));
    if (a.has(QStringLiteral("--orders"))) {
        o.settings.orders =
            parseNumberList(a.value(QStringLiteral("--orders")), QStringLiteral("--orders"));
        for (double n : o.settings.orders)
            if (n <= 0.0)
                throw UsageError("--orders: orders must be positive, found " + std::to_string(n));
    }
    if (a.has(QStringLiteral("--ring-inertia"))) {
        const auto v = parseNumberList(a.value(QStringLiteral("--ring-inertia")),
                                       QStringLiteral("--ring-inertia"));
        if (v.size() != 1 || v.front() <= 0.0)
            throw UsageError("--ring-inertia: expected one positive number [kg m^2]");
        // A value typed on the command line is meant to be used: it outranks the run's metadata.
        o.settings.overrides.ringInertia_kg_m2 = v.front();
    }
    return o;
}

/// The run of RUN (through --profile when given); import warnings go to stderr.
core::Run loadRunOf(const RunOptions &o)
{
    core::ImportedRun imported = core::loadRunFile(o.path, o.profile ? &*o.profile : nullptr);
    printWarnings(imported.warnings);
    return std::move(imported.run);
}

QString sourceOf(const core::ResolvedRingInertia &inertia)
{
    return QString::fromLatin1(core::ringInertiaSourceName(inertia.source));
}

/// "order 3, 6, 9" style list of the tape-limited points' orders (each once).
void printTapeLimited(const std::vector<core::DamperPoint> &points)
{
    std::vector<double> orders;
    for (const core::DamperPoint &p : points)
        if (p.tapeLimited && std::find(orders.begin(), orders.end(), p.order) == orders.end())
            orders.push_back(p.order);
    if (orders.empty())
        return;
    QStringList list;
    for (double n : orders)
        list << num(n);
    std::printf("\ntape-limited orders (integer orders of striped tapes carry the tapes' "
                "stripe-width error, which +-k and +-c do not include): %s\n",
                qPrintable(list.join(QStringLiteral(", "))));
}

/// The k, c table of identify and track --identify; `withSpeed` adds the block speed column.
void printDamperPoints(const std::vector<core::DamperPoint> &points, bool withSpeed)
{
    QStringList headers{QStringLiteral("order")};
    if (withSpeed)
        headers << QStringLiteral("speed_rpm");
    headers << QStringLiteral("frequency_hz") << QStringLiteral("casing_rad")
            << QStringLiteral("ring_rad") << QStringLiteral("M") << QStringLiteral("lag_deg")
            << QStringLiteral("k_Nm_per_rad") << QStringLiteral("+-k")
            << QStringLiteral("c_Nms_per_rad") << QStringLiteral("+-c") << QStringLiteral("status");
    TextTable table(headers);
    bool anyIll = false;
    for (const core::DamperPoint &e : points) {
        anyIll = anyIll || e.illConditioned;
        // An ill-conditioned point is shown in parentheses: a number the data does not determine.
        const auto value = [&](double v) {
            return e.illConditioned ? QStringLiteral("(%1)").arg(cell(v, 3)) : cell(v, 5);
        };
        QStringList row{num(e.order)};
        if (withSpeed)
            row << cell(e.speed_rpm, 5);
        row << cell(e.frequency_Hz) << cell(e.casingAmplitude_rad, 4)
            << cell(e.ringAmplitude_rad, 4) << cell(e.amplitudeRatio, 5)
            << cell(e.phaseLag_rad * 180.0 / std::numbers::pi, 4) << value(e.stiffness_Nm_per_rad)
            << cell(e.stiffnessStdErr_Nm_per_rad, 2) << value(e.damping_Nms_per_rad)
            << cell(e.dampingStdErr_Nms_per_rad, 2)
            << (e.illConditioned ? QStringLiteral("ILL-CONDITIONED") : QStringLiteral("ok"));
        table.addRow(row);
    }
    table.print();
    if (anyIll) {
        std::printf("\nill-conditioned %s (k, c in parentheses are not determined by the "
                    "data):\n",
                    withSpeed ? "points" : "orders");
        for (const core::DamperPoint &e : points) {
            if (!e.illConditioned)
                continue;
            if (withSpeed)
                std::printf("  order %g at %.5g r/min: %s\n", e.order, e.speed_rpm,
                            e.conditioningNote.c_str());
            else
                std::printf("  order %g: %s\n", e.order, e.conditioningNote.c_str());
        }
    }
    printTapeLimited(points);
}

int runOrders(const QStringList &args)
{
    const RunOptions o = parseRunOptions(args);
    core::RunOutputs outputs;
    outputs.requireSteady = true;
    outputs.tracks = false;
    outputs.identification = false;
    const core::RunResult r = core::analyseRun(loadRunOf(o), o.settings, outputs, allCores());
    const core::RunHarmonics &h = *r.harmonics;
    if (o.json) {
        QJsonObject json = core::harmonicsToJson(h);
        json.insert(QStringLiteral("file"), o.path);
        printJson(json);
        return 0;
    }
    std::printf("%s: %.6g r/min, %d engine cycles (%.4g s) analysed\n", qPrintable(o.path),
                h.speed_rpm, h.cycles, h.analysed_s);
    TextTable table({QStringLiteral("channel"), QStringLiteral("order"),
                     QStringLiteral("frequency_hz"), QStringLiteral("amplitude_rad"),
                     QStringLiteral("+-amplitude_rad"), QStringLiteral("phase_rad"),
                     QStringLiteral("+-phase_rad")});
    for (const core::ChannelHarmonics &c : h.channels)
        for (const core::OrderHarmonic &e : c.orders)
            table.addRow({QString::fromStdString(c.channel), num(e.order), cell(e.frequency_Hz),
                          cell(e.amplitude_rad, 4), cell(e.amplitudeStdErr_rad, 2),
                          cell(e.phase_rad, 4), cell(e.phaseStdErr_rad, 2)});
    table.print();
    printWarnings(h.warnings);
    return 0;
}

int runIdentify(const QStringList &args)
{
    const RunOptions o = parseRunOptions(args, {QStringLiteral("--ring-inertia")});
    core::RunOutputs outputs;
    outputs.requireSteady = true;
    outputs.tracks = false;
    outputs.requireIdentification = true;
    const core::RunResult r = core::analyseRun(loadRunOf(o), o.settings, outputs, allCores());
    const core::ResolvedRingInertia &inertia = *r.ringInertia;
    if (o.json) {
        printJson(QJsonObject{
            {QStringLiteral("file"), o.path},
            {QStringLiteral("speed_rpm"), r.harmonics->speed_rpm},
            {QStringLiteral("ring_inertia_kg_m2"), inertia.inertia_kg_m2},
            {QStringLiteral("ring_inertia_source"), sourceOf(inertia)},
            {QStringLiteral("orders"), core::damperPointsToJson(r.steadyPoints)},
            {QStringLiteral("warnings"), core::jsonStrings(r.warnings)},
        });
        return 0;
    }
    std::printf("%s: %.6g r/min, ring inertia %.6g kg m^2 (%s)\n", qPrintable(o.path),
                r.harmonics->speed_rpm, inertia.inertia_kg_m2, qPrintable(sourceOf(inertia)));
    printDamperPoints(r.steadyPoints, false);
    printWarnings(r.warnings);
    return 0;
}

void printTrackTable(const core::RunTracks &t)
{
    TextTable table({QStringLiteral("channel"), QStringLiteral("order"), QStringLiteral("blocks"),
                     QStringLiteral("from_rpm"), QStringLiteral("to_rpm"),
                     QStringLiteral("peak_amplitude_rad"), QStringLiteral("at_rpm")});
    for (const core::ChannelTracks &c : t.channels) {
        for (const core::OrderTrack &track : c.tracks) {
            if (track.speed_rpm.empty())
                continue;
            const auto peak =
                std::max_element(track.amplitude_rad.begin(), track.amplitude_rad.end()) -
                track.amplitude_rad.begin();
            const auto [lo, hi] =
                std::minmax_element(track.speed_rpm.begin(), track.speed_rpm.end());
            table.addRow({QString::fromStdString(c.channel), num(track.order),
                          QString::number(track.speed_rpm.size()), cell(*lo, 5), cell(*hi, 5),
                          cell(track.amplitude_rad[static_cast<std::size_t>(peak)], 4),
                          cell(track.speed_rpm[static_cast<std::size_t>(peak)], 5)});
        }
    }
    table.print();
}

int runTrack(const QStringList &args)
{
    RunOptions o = parseRunOptions(args, {QStringLiteral("--ring-inertia")},
                                   {QStringLiteral("--identify"), QStringLiteral("--stream")});
    if (o.settings.overrides.ringInertia_kg_m2 && !o.identify)
        throw UsageError("--ring-inertia is used by the identification: add --identify");
    o.settings.computeOrderMap = false;
    core::RunOutputs outputs;
    outputs.harmonics = false;
    outputs.identification = o.identify;
    outputs.requireIdentification = o.identify;
    // A large pulse file (core::kStreamFrom_bytes) is streamed (bounded memory, the same
    // numbers, but its rows are counted and its edges copied to a scratch file for the later
    // passes: more CPU); a smaller one is loaded whole, which is faster and holds about 1.5
    // times the file. --stream streams any pulse file it can.
    std::optional<core::RunResult> streamed;
    if (!o.profile && (o.stream || QFileInfo(o.path).size() >= core::kStreamFrom_bytes))
        streamed = core::analyseRunFile(o.path, o.settings, outputs, allCores());
    const core::RunResult r = streamed
                                  ? std::move(*streamed)
                                  : core::analyseRun(loadRunOf(o), o.settings, outputs, allCores());
    if (o.json) {
        QJsonObject extra{{QStringLiteral("file"), o.path}};
        if (o.identify) {
            extra.insert(QStringLiteral("ring_inertia_kg_m2"), r.ringInertia->inertia_kg_m2);
            extra.insert(QStringLiteral("ring_inertia_source"), sourceOf(*r.ringInertia));
            extra.insert(QStringLiteral("identification"),
                         core::identifiedTracksToJson(r.identified));
        }
        // Streamed: the tracks of a long run-up are ~10^5 numbers.
        core::JsonTextWriter out(stdout);
        core::writeTracksJson(out, r.tracks, std::move(extra));
        out.finish();
        return 0;
    }
    std::printf("%s: order tracks, %g-revolution blocks, %g %% overlap\n", qPrintable(o.path),
                o.settings.blockRevolutions, o.settings.overlap * 100.0);
    printTrackTable(r.tracks);
    if (o.identify) {
        std::printf("\nk, c per order and block, ring inertia %.6g kg m^2 (%s):\n",
                    r.ringInertia->inertia_kg_m2, qPrintable(sourceOf(*r.ringInertia)));
        std::vector<core::DamperPoint> points;
        for (const core::IdentifiedTrack &t : r.identified)
            points.insert(points.end(), t.points.begin(), t.points.end());
        printDamperPoints(points, true);
    }
    printWarnings(r.tracks.warnings);
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("orders", "orders RUN [--profile P] [--orders LIST] [--json]", &runOrders);
TORSION_CLI_COMMAND("identify",
                    "identify RUN [--profile P] [--orders LIST] [--ring-inertia KG_M2] [--json]"
                    "  (--ring-inertia outranks the run's ring_inertia_kg_m2)",
                    &runIdentify);
TORSION_CLI_COMMAND("track",
                    "track RUN [--profile P] [--orders LIST] [--identify [--ring-inertia KG_M2]] "
                    "[--stream] [--json]  (--identify: k, c per order and block; a pulse file of "
                    "256 MB or more, or any with --stream, is read as a stream in bounded memory)",
                    &runTrack);

} // namespace torsion::cli
