#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/Error.h>

#include <QString>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <thread>

namespace torsion::core {

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

} // namespace

QJsonValue jsonNumber(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonArray jsonNumbers(const std::vector<double> &values)
{
    QJsonArray out;
    for (double v : values)
        out.append(jsonNumber(v));
    return out;
}

QJsonArray jsonStrings(const std::vector<std::string> &strings)
{
    QJsonArray a;
    for (const std::string &s : strings)
        a.append(qs(s));
    return a;
}

const char *ringInertiaSourceName(RingInertiaSource source)
{
    switch (source) {
    case RingInertiaSource::Metadata:
        return "metadata";
    case RingInertiaSource::Override:
        return "override";
    case RingInertiaSource::Catalogue:
        return "catalogue";
    }
    return "metadata";
}

QJsonObject damperPointToJson(const DamperPoint &p)
{
    return QJsonObject{
        {QStringLiteral("order"), jsonNumber(p.order)},
        {QStringLiteral("speed_rpm"), jsonNumber(p.speed_rpm)},
        {QStringLiteral("frequency_hz"), jsonNumber(p.frequency_Hz)},
        {QStringLiteral("casing_amplitude_rad"), jsonNumber(p.casingAmplitude_rad)},
        {QStringLiteral("ring_amplitude_rad"), jsonNumber(p.ringAmplitude_rad)},
        {QStringLiteral("amplitude_ratio"), jsonNumber(p.amplitudeRatio)},
        {QStringLiteral("phase_lag_rad"), jsonNumber(p.phaseLag_rad)},
        {QStringLiteral("stiffness_Nm_per_rad"), jsonNumber(p.stiffness_Nm_per_rad)},
        {QStringLiteral("damping_Nms_per_rad"), jsonNumber(p.damping_Nms_per_rad)},
        {QStringLiteral("stiffness_uncertainty_Nm_per_rad"),
         jsonNumber(p.stiffnessStdErr_Nm_per_rad)},
        {QStringLiteral("damping_uncertainty_Nms_per_rad"),
         jsonNumber(p.dampingStdErr_Nms_per_rad)},
        {QStringLiteral("ill_conditioned"), p.illConditioned},
        {QStringLiteral("conditioning_note"), qs(p.conditioningNote)},
        {QStringLiteral("tape_limited"), p.tapeLimited},
    };
}

DamperPoint damperPointFromJson(const QJsonObject &object, const std::string &pointer,
                                const std::string &file)
{
    auto fail = [&](const char *key, const std::string &message) {
        throw InputError(InputLocation{file, 0, 0, pointer + "/" + key}, message);
    };
    // A number; null (what the writer makes of NaN) only where `nullable`, and then also a
    // missing key (the values a prediction does not need).
    auto number = [&](const char *key, bool nullable) {
        const QJsonValue v = object.value(QLatin1String(key));
        if ((v.isNull() || v.isUndefined()) && nullable)
            return std::numeric_limits<double>::quiet_NaN();
        if (v.isUndefined())
            fail(key, "missing required field");
        if (!v.isDouble())
            fail(key, nullable ? "expected a number or null" : "expected a number");
        return v.toDouble();
    };
    auto boolean = [&](const char *key) {
        const QJsonValue v = object.value(QLatin1String(key));
        if (v.isUndefined())
            return false;
        if (!v.isBool())
            fail(key, "expected true or false");
        return v.toBool();
    };
    DamperPoint p;
    p.order = number("order", false);
    if (!(p.order > 0.0))
        fail("order", "expected an order > 0");
    p.speed_rpm = number("speed_rpm", false);
    p.frequency_Hz = number("frequency_hz", false);
    if (!(p.frequency_Hz > 0.0))
        fail("frequency_hz", "expected a frequency > 0 Hz");
    p.casingAmplitude_rad = number("casing_amplitude_rad", true);
    p.ringAmplitude_rad = number("ring_amplitude_rad", true);
    p.amplitudeRatio = number("amplitude_ratio", true);
    p.phaseLag_rad = number("phase_lag_rad", true);
    p.stiffness_Nm_per_rad = number("stiffness_Nm_per_rad", true);
    p.damping_Nms_per_rad = number("damping_Nms_per_rad", true);
    p.stiffnessStdErr_Nm_per_rad = number("stiffness_uncertainty_Nm_per_rad", true);
    p.dampingStdErr_Nms_per_rad = number("damping_uncertainty_Nms_per_rad", true);
    p.illConditioned = boolean("ill_conditioned");
    p.conditioningNote = object.value(QLatin1String("conditioning_note")).toString().toStdString();
    p.tapeLimited = boolean("tape_limited");
    return p;
}

QJsonArray damperPointsToJson(const std::vector<DamperPoint> &points)
{
    QJsonArray a;
    for (const DamperPoint &p : points)
        a.append(damperPointToJson(p));
    return a;
}

QJsonArray identifiedTracksToJson(const std::vector<IdentifiedTrack> &tracks)
{
    QJsonArray a;
    for (const IdentifiedTrack &t : tracks)
        a.append(QJsonObject{{QStringLiteral("order"), jsonNumber(t.order)},
                             {QStringLiteral("points"), damperPointsToJson(t.points)}});
    return a;
}

QJsonObject harmonicsToJson(const RunHarmonics &h)
{
    QJsonObject channels;
    for (const ChannelHarmonics &c : h.channels) {
        QJsonArray orders;
        for (const OrderHarmonic &e : c.orders)
            orders.append(QJsonObject{
                {QStringLiteral("order"), jsonNumber(e.order)},
                {QStringLiteral("frequency_hz"), jsonNumber(e.frequency_Hz)},
                {QStringLiteral("amplitude_rad"), jsonNumber(e.amplitude_rad)},
                {QStringLiteral("phase_rad"), jsonNumber(e.phase_rad)},
                {QStringLiteral("amplitude_stderr_rad"), jsonNumber(e.amplitudeStdErr_rad)},
                {QStringLiteral("phase_stderr_rad"), jsonNumber(e.phaseStdErr_rad)},
            });
        channels.insert(qs(c.channel), orders);
    }
    return QJsonObject{
        {QStringLiteral("speed_rpm"), jsonNumber(h.speed_rpm)},
        {QStringLiteral("cycles"), h.cycles},
        {QStringLiteral("analysed_s"), jsonNumber(h.analysed_s)},
        {QStringLiteral("channels"), channels},
        {QStringLiteral("warnings"), jsonStrings(h.warnings)},
    };
}

namespace {

/// One channel's array of tracks.
void writeChannelTracks(JsonTextWriter &out, const ChannelTracks &c)
{
    out.beginArray();
    for (const OrderTrack &track : c.tracks) {
        out.beginObject();
        out.key("amplitude_rad");
        out.numbers(track.amplitude_rad);
        out.key("amplitude_stderr_rad");
        out.numbers(track.amplitudeStdErr_rad);
        out.key("order");
        out.number(track.order);
        out.key("phase_rad");
        out.numbers(track.phase_rad);
        out.key("speed_rpm");
        out.numbers(track.speed_rpm);
        out.endObject();
    }
    out.endArray();
}

} // namespace

void writeTracksJson(JsonTextWriter &out, const RunTracks &t, QJsonObject extra)
{
    extra.insert(QStringLiteral("warnings"), jsonStrings(t.warnings));
    std::vector<const ChannelTracks *> channels;
    std::size_t numbers = 0;
    for (const ChannelTracks &c : t.channels) {
        channels.push_back(&c);
        for (const OrderTrack &track : c.tracks)
            numbers += 4 * track.speed_rpm.size();
    }
    std::sort(channels.begin(), channels.end(), [](const ChannelTracks *a, const ChannelTracks *b) {
        return qs(a->channel) < qs(b->channel); // QJsonObject's key order
    });
    out.objectWith(extra, "channels", [&] {
        out.beginObject();
        // Most of the time goes into the shortest digits of each number: the channels after
        // the first are laid out in memory on threads of their own meanwhile, unless their
        // text would be long (a long run's tracks are written as they are laid out).
        std::vector<std::unique_ptr<JsonTextWriter>> laidOut(channels.size());
        std::vector<std::exception_ptr> failures(channels.size());
        std::vector<std::jthread> threads;
        if (numbers <= kJsonLaidOutInParallelUpTo_numbers)
            for (std::size_t k = 1; k < channels.size(); ++k) {
                laidOut[k] = std::make_unique<JsonTextWriter>(out.depth());
                threads.emplace_back([&, k] {
                    try {
                        writeChannelTracks(*laidOut[k], *channels[k]);
                    } catch (...) {
                        failures[k] = std::current_exception();
                    }
                });
            }
        for (std::size_t k = 0; k < channels.size(); ++k) {
            out.key(channels[k]->channel);
            if (k == 0 || threads.empty()) {
                writeChannelTracks(out, *channels[k]);
                continue;
            }
            threads[k - 1].join();
            if (failures[k])
                std::rethrow_exception(failures[k]);
            out.rawValue(laidOut[k]->text());
            laidOut[k].reset();
        }
        out.endObject();
    });
}

} // namespace torsion::core
