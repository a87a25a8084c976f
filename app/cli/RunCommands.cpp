// torsionbench-cli orders / identify / track: the run analysis of core (RunAnalysis) from the
// command line. Human-readable tables by default, --json for machines. Every error of the input
// (file, metadata, options) is thrown and becomes exit code 2 with the message on stderr.
#include "CliCommon.h"

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/io/ImportProfile.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace torsion::cli {

namespace {

using core::RunAnalysisSettings;

/// A number for JSON: NaN / Inf (an unknown uncertainty, k of an exactly locked ring) is null.
QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QString cell(double v, int digits = 6)
{
    return std::isfinite(v) ? num(v, digits) : QStringLiteral("n/a");
}

QJsonArray jsonStrings(const std::vector<std::string> &strings)
{
    QJsonArray a;
    for (const std::string &s : strings)
        a.append(QString::fromStdString(s));
    return a;
}

void printWarnings(const std::vector<std::string> &warnings)
{
    for (const std::string &w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
}

/// The options every run command shares: RUN, --profile, --orders, --json.
struct RunOptions
{
    QString path;
    std::optional<core::ImportProfile> profile;
    RunAnalysisSettings settings;
    bool json = false;
};

RunOptions parseRunOptions(const QStringList &args, const QStringList &extraValueOptions = {})
{
    const Arguments a(args,
                      QStringList{QStringLiteral("--orders"), QStringLiteral("--profile")} +
                          extraValueOptions,
                      {QStringLiteral("--json")});
    a.expectPositionals(1);
    RunOptions o;
    o.path = a.positional(0, "RUN");
    o.json = a.flag(QStringLiteral("--json"));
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
        o.settings.ringInertiaOverride_kg_m2 = v.front();
    }
    return o;
}

const char *sourceName(core::RingInertiaSource s)
{
    switch (s) {
    case core::RingInertiaSource::Metadata:
        return "metadata";
    case core::RingInertiaSource::Override:
        return "override";
    case core::RingInertiaSource::Catalogue:
        return "catalogue";
    }
    return "metadata";
}

/// The run of RUN (through --profile when given); import warnings go to stderr.
core::Run loadRunOf(const RunOptions &o)
{
    core::ImportedRun imported = core::loadRunFile(o.path, o.profile ? &*o.profile : nullptr);
    printWarnings(imported.warnings);
    return std::move(imported.run);
}

int runOrders(const QStringList &args)
{
    const RunOptions o = parseRunOptions(args);
    const core::Run run = loadRunOf(o);
    const core::RunHarmonics h = core::analyseHarmonics(run, o.settings);
    if (o.json) {
        QJsonObject channels;
        for (const core::ChannelHarmonics &c : h.channels) {
            QJsonArray orders;
            for (const core::OrderHarmonic &e : c.orders)
                orders.append(QJsonObject{
                    {QStringLiteral("order"), e.order},
                    {QStringLiteral("frequency_hz"), e.frequency_Hz},
                    {QStringLiteral("amplitude_rad"), e.amplitude_rad},
                    {QStringLiteral("phase_rad"), e.phase_rad},
                    {QStringLiteral("amplitude_stderr_rad"), jsonNumber(e.amplitudeStdErr_rad)},
                    {QStringLiteral("phase_stderr_rad"), jsonNumber(e.phaseStdErr_rad)},
                });
            channels.insert(QString::fromStdString(c.channel), orders);
        }
        printJson(QJsonObject{
            {QStringLiteral("file"), o.path},
            {QStringLiteral("speed_rpm"), h.speed_rpm},
            {QStringLiteral("cycles"), h.cycles},
            {QStringLiteral("analysed_s"), h.analysed_s},
            {QStringLiteral("channels"), channels},
            {QStringLiteral("warnings"), jsonStrings(h.warnings)},
        });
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
    const core::Run run = loadRunOf(o);
    const core::RunIdentification id = core::identifyRun(run, o.settings);
    if (o.json) {
        QJsonArray orders;
        for (const core::OrderIdentification &e : id.orders)
            orders.append(QJsonObject{
                {QStringLiteral("order"), e.order},
                {QStringLiteral("frequency_hz"), e.frequency_Hz},
                {QStringLiteral("casing_amplitude_rad"), e.casingAmplitude_rad},
                {QStringLiteral("ring_amplitude_rad"), e.ringAmplitude_rad},
                {QStringLiteral("amplitude_ratio"), jsonNumber(e.amplitudeRatio)},
                {QStringLiteral("phase_lag_rad"), e.phaseLag_rad},
                {QStringLiteral("stiffness_Nm_per_rad"), jsonNumber(e.stiffness_Nm_per_rad)},
                {QStringLiteral("damping_Nms_per_rad"), jsonNumber(e.damping_Nms_per_rad)},
                {QStringLiteral("stiffness_uncertainty_Nm_per_rad"),
                 jsonNumber(e.stiffnessStdErr_Nm_per_rad)},
                {QStringLiteral("damping_uncertainty_Nms_per_rad"),
                 jsonNumber(e.dampingStdErr_Nms_per_rad)},
                {QStringLiteral("ill_conditioned"), e.illConditioned},
                {QStringLiteral("conditioning_note"), QString::fromStdString(e.conditioningNote)},
            });
        printJson(QJsonObject{
            {QStringLiteral("file"), o.path},
            {QStringLiteral("speed_rpm"), id.speed_rpm},
            {QStringLiteral("ring_inertia_kg_m2"), id.ringInertia.inertia_kg_m2},
            {QStringLiteral("ring_inertia_source"),
             QString::fromLatin1(sourceName(id.ringInertia.source))},
            {QStringLiteral("orders"), orders},
            {QStringLiteral("warnings"), jsonStrings(id.warnings)},
        });
        return 0;
    }
    std::printf("%s: %.6g r/min, ring inertia %.6g kg m^2 (%s)\n", qPrintable(o.path), id.speed_rpm,
                id.ringInertia.inertia_kg_m2, sourceName(id.ringInertia.source));
    TextTable table({QStringLiteral("order"), QStringLiteral("frequency_hz"),
                     QStringLiteral("casing_rad"), QStringLiteral("ring_rad"), QStringLiteral("M"),
                     QStringLiteral("lag_deg"), QStringLiteral("k_Nm_per_rad"),
                     QStringLiteral("+-k"), QStringLiteral("c_Nms_per_rad"), QStringLiteral("+-c"),
                     QStringLiteral("status")});
    bool anyIll = false;
    for (const core::OrderIdentification &e : id.orders) {
        anyIll = anyIll || e.illConditioned;
        // An ill-conditioned point is shown in parentheses: a number the data does not determine.
        const auto value = [&](double v) {
            return e.illConditioned ? QStringLiteral("(%1)").arg(cell(v, 3)) : cell(v, 5);
        };
        table.addRow({num(e.order), cell(e.frequency_Hz), cell(e.casingAmplitude_rad, 4),
                      cell(e.ringAmplitude_rad, 4), cell(e.amplitudeRatio, 5),
                      cell(e.phaseLag_rad * 180.0 / std::numbers::pi, 4),
                      value(e.stiffness_Nm_per_rad), cell(e.stiffnessStdErr_Nm_per_rad, 2),
                      value(e.damping_Nms_per_rad), cell(e.dampingStdErr_Nms_per_rad, 2),
                      e.illConditioned ? QStringLiteral("ILL-CONDITIONED") : QStringLiteral("ok")});
    }
    table.print();
    if (anyIll) {
        std::printf("\nill-conditioned orders (k, c in parentheses are not determined by the "
                    "data):\n");
        for (const core::OrderIdentification &e : id.orders)
            if (e.illConditioned)
                std::printf("  order %g: %s\n", e.order, e.conditioningNote.c_str());
    }
    printWarnings(id.warnings);
    return 0;
}

int runTrack(const QStringList &args)
{
    RunOptions o = parseRunOptions(args);
    o.settings.computeOrderMap = false;
    const core::Run run = loadRunOf(o);
    const core::RunTracks t = core::trackRun(run, o.settings);
    if (o.json) {
        QJsonObject channels;
        for (const core::ChannelTracks &c : t.channels) {
            QJsonArray tracks;
            for (const core::OrderTrack &track : c.tracks) {
                QJsonArray speed, amplitude, phase, stderrs;
                for (std::size_t b = 0; b < track.speed_rpm.size(); ++b) {
                    speed.append(track.speed_rpm[b]);
                    amplitude.append(track.amplitude_rad[b]);
                    phase.append(track.phase_rad[b]);
                    stderrs.append(jsonNumber(track.amplitudeStdErr_rad[b]));
                }
                tracks.append(QJsonObject{{QStringLiteral("order"), track.order},
                                          {QStringLiteral("speed_rpm"), speed},
                                          {QStringLiteral("amplitude_rad"), amplitude},
                                          {QStringLiteral("phase_rad"), phase},
                                          {QStringLiteral("amplitude_stderr_rad"), stderrs}});
            }
            channels.insert(QString::fromStdString(c.channel), tracks);
        }
        printJson(QJsonObject{{QStringLiteral("file"), o.path},
                              {QStringLiteral("channels"), channels},
                              {QStringLiteral("warnings"), jsonStrings(t.warnings)}});
        return 0;
    }
    std::printf("%s: order tracks, %g-revolution blocks, %g %% overlap\n", qPrintable(o.path),
                o.settings.blockRevolutions, o.settings.overlap * 100.0);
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
    printWarnings(t.warnings);
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("orders", "orders RUN [--profile P] [--orders LIST] [--json]", &runOrders);
TORSION_CLI_COMMAND("identify",
                    "identify RUN [--profile P] [--orders LIST] [--ring-inertia KG_M2] [--json]",
                    &runIdentify);
TORSION_CLI_COMMAND("track", "track RUN [--profile P] [--orders LIST] [--json]", &runTrack);

} // namespace torsion::cli
