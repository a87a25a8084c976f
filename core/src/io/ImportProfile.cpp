// Import profile file v1: parsing with JSON-pointer errors, canonical writing, atomic save.
#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Units.h>

#include "NumberText.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>
#include <QSaveFile>

#include <cmath>
#include <set>

namespace torsion::core {

namespace {

constexpr const char *kFormat = "torsionbench-import";
constexpr int kVersion = 1;

/// Reads one JSON object and remembers which keys were consumed, so that a typo ("unti") is an
/// error naming the key instead of being ignored.
class ObjectReader
{
public:
    ObjectReader(const QJsonObject &object, std::string file, std::string pointer)
        : m_object(object), m_file(std::move(file)), m_pointer(std::move(pointer))
    {}

    [[nodiscard]] bool has(const char *key) const { return m_object.contains(key); }
    [[nodiscard]] std::string pointer(const std::string &key) const
    {
        return m_pointer + "/" + key;
    }
    [[noreturn]] void fail(const std::string &key, const std::string &message) const
    {
        throw InputError({m_file, 0, 0, key.empty() ? m_pointer : pointer(key)}, message);
    }

    QJsonValue take(const char *key)
    {
        m_used.insert(key);
        return m_object.value(key);
    }

    std::string string(const char *key, bool required)
    {
        const QJsonValue v = take(key);
        if (v.isUndefined() && !required)
            return {};
        if (!v.isString())
            fail(key, v.isUndefined() ? "missing (expected a string)" : "expected a string");
        return v.toString().toStdString();
    }

    std::optional<double> number(const char *key)
    {
        const QJsonValue v = take(key);
        if (v.isUndefined() || v.isNull())
            return std::nullopt;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(key, "expected a finite number");
        return v.toDouble();
    }

    std::optional<int> positiveInteger(const char *key)
    {
        const std::optional<double> v = number(key);
        if (!v)
            return std::nullopt;
        if (*v < 1.0 || *v > 1.0e9 || std::floor(*v) != *v)
            fail(key, "expected a whole number >= 1, found " + detail::formatDouble(*v));
        return static_cast<int>(*v);
    }

    QJsonObject object(const char *key, bool required)
    {
        const QJsonValue v = take(key);
        if (v.isUndefined() && !required)
            return {};
        if (!v.isObject())
            fail(key, v.isUndefined() ? "missing (expected an object)" : "expected an object");
        return v.toObject();
    }

    /// Every key of the object must have been taken.
    void finish() const
    {
        for (auto it = m_object.begin(); it != m_object.end(); ++it)
            if (!m_used.count(it.key().toStdString()))
                fail(it.key().toStdString(),
                     "unknown key '" + it.key().toStdString() + "' in an import profile");
    }

    [[nodiscard]] const std::string &file() const { return m_file; }

private:
    QJsonObject m_object;
    std::string m_file;
    std::string m_pointer;
    std::set<std::string> m_used;
};

bool isPulseQuantity(SourceQuantity q)
{
    return q == SourceQuantity::PulseEdgeTimes || q == SourceQuantity::PulseCounterTicks ||
           q == SourceQuantity::TachoSquareWave;
}

/// Which quantities each role may hold.
bool allowed(ChannelRole role, SourceQuantity q)
{
    switch (role) {
    case ChannelRole::Casing:
    case ChannelRole::Ring:
        return q != SourceQuantity::TachoSquareWave;
    case ChannelRole::Speed:
        return q == SourceQuantity::AngularSpeed;
    case ChannelRole::Tacho:
        return isPulseQuantity(q);
    }
    return false;
}

ChannelMapping parseMapping(ChannelRole role, const QJsonObject &object, const std::string &file,
                            const std::string &pointer)
{
    ObjectReader r(object, file, pointer);
    ChannelMapping m;
    m.role = role;
    m.source = r.string("source", true);
    if (m.source.empty())
        r.fail("source", "expected the id or name of a channel of the file");
    const std::string quantity = r.string("quantity", true);
    const auto q = sourceQuantityFromName(quantity);
    if (!q)
        r.fail("quantity", "unknown quantity '" + quantity +
                               "' (known: angular_displacement, angular_speed, pulse_edge_times, "
                               "pulse_counter_ticks, tacho_square_wave)");
    if (!allowed(role, *q))
        r.fail("quantity",
               std::string("a ") + channelRoleName(role) + " channel cannot hold " + quantity);
    m.quantity = *q;
    m.unit = r.string("unit", false);
    if (m.unit.empty() && m.quantity == SourceQuantity::PulseCounterTicks)
        m.unit = "ticks";
    if (m.unit.empty() && m.quantity == SourceQuantity::TachoSquareWave)
        m.unit = "V";
    (void)requireUnit(m.unit, sourceQuantityDimension(m.quantity), file, r.pointer("unit"));
    m.scale = r.number("scale").value_or(1.0);
    if (m.scale == 0.0)
        r.fail("scale", "must not be 0");
    m.offset = r.number("offset").value_or(0.0);
    m.pulsesPerRev = r.positiveInteger("pulses_per_rev");
    if (isPulseQuantity(m.quantity) && !m.pulsesPerRev) {
        if (role == ChannelRole::Tacho)
            m.pulsesPerRev = 1;
        else
            r.fail("pulses_per_rev", "missing: a pulse channel needs the number of stripes "
                                     "(pulses) per revolution");
    }
    if (!isPulseQuantity(m.quantity) && m.pulsesPerRev)
        r.fail("pulses_per_rev", "only pulse quantities have pulses per revolution");
    m.counterClock_Hz = r.number("counter_clock_Hz");
    if (m.quantity == SourceQuantity::PulseCounterTicks) {
        if (!m.counterClock_Hz || *m.counterClock_Hz <= 0.0)
            r.fail("counter_clock_Hz", "missing or not positive: counter ticks need the "
                                       "counter's clock frequency [Hz]");
    } else if (m.counterClock_Hz) {
        r.fail("counter_clock_Hz", "only pulse_counter_ticks have a counter clock");
    }
    const std::string mode = r.string("counter_mode", false);
    if (mode == "periods")
        m.counterMode = CounterMode::Periods;
    else if (!mode.empty() && mode != "timestamps")
        r.fail("counter_mode", "expected \"timestamps\" or \"periods\", found \"" + mode + "\"");
    if (!mode.empty() && m.quantity != SourceQuantity::PulseCounterTicks)
        r.fail("counter_mode", "only pulse_counter_ticks have a counter mode");
    m.threshold = r.number("threshold");
    if (m.threshold && m.quantity != SourceQuantity::TachoSquareWave)
        r.fail("threshold", "only tacho_square_wave channels have a threshold");
    r.finish();
    return m;
}

TimeBase parseTimeBase(const QJsonObject &object, const std::string &file,
                       const std::string &pointer)
{
    ObjectReader r(object, file, pointer);
    TimeBase t;
    const std::string source = r.string("source", true);
    if (source == "file") {
        t.kind = TimeBase::Kind::File;
    } else if (source == "channel") {
        t.kind = TimeBase::Kind::Channel;
        t.channel = r.string("channel", true);
        t.unit = r.string("unit", true);
        (void)requireUnit(t.unit, Dimension::Time, file, r.pointer("unit"));
    } else if (source == "explicit") {
        t.kind = TimeBase::Kind::Explicit;
        t.start_s = r.number("start_s").value_or(0.0);
        const auto dt = r.number("dt_s");
        if (!dt || *dt <= 0.0)
            r.fail("dt_s", "missing or not positive: an explicit time base needs the sample "
                           "interval [s]");
        t.dt_s = *dt;
    } else {
        r.fail("source",
               "expected \"file\", \"channel\" or \"explicit\", found \"" + source + "\"");
    }
    r.finish();
    return t;
}

MetadataSource parseMetadata(const std::string &key, const QJsonValue &value,
                             const std::string &file, const std::string &pointer)
{
    MetadataSource m;
    m.key = key;
    if (value.isString()) {
        m.literal = value.toString().toStdString();
        return m;
    }
    if (value.isDouble()) {
        m.literal = detail::formatDouble(value.toDouble());
        return m;
    }
    if (!value.isObject())
        throw InputError({file, 0, 0, pointer},
                         "expected a string, a number or an object {\"value\"|\"field\", "
                         "\"unit\", \"channel\"}");
    ObjectReader r(value.toObject(), file, pointer);
    const QJsonValue literal = r.take("value");
    if (literal.isString())
        m.literal = literal.toString().toStdString();
    else if (literal.isDouble())
        m.literal = detail::formatDouble(literal.toDouble());
    else if (!literal.isUndefined())
        r.fail("value", "expected a string or a number");
    m.field = r.string("field", false);
    m.channel = r.string("channel", false);
    m.unit = r.string("unit", false);
    if (m.literal.has_value() == !m.field.empty())
        r.fail("", "give exactly one of \"value\" and \"field\"");
    if (!m.channel.empty() && m.field.empty())
        r.fail("channel", "\"channel\" goes with \"field\" (a property of that channel)");
    r.finish();
    return m;
}

QJsonValue numberOrText(const std::string &text)
{
    double v = 0.0;
    if (detail::parseDouble(text, v) == detail::NumberStatus::Ok && detail::formatDouble(v) == text)
        return v;
    return QString::fromStdString(text);
}

} // namespace

Dimension sourceQuantityDimension(SourceQuantity q) noexcept
{
    switch (q) {
    case SourceQuantity::AngularDisplacement:
        return Dimension::Angle;
    case SourceQuantity::AngularSpeed:
        return Dimension::AngularSpeed;
    case SourceQuantity::PulseEdgeTimes:
        return Dimension::Time;
    case SourceQuantity::PulseCounterTicks:
        return Dimension::Ticks;
    case SourceQuantity::TachoSquareWave:
        return Dimension::Voltage;
    }
    return Dimension::Dimensionless;
}

const char *channelRoleName(ChannelRole role) noexcept
{
    switch (role) {
    case ChannelRole::Casing:
        return "casing";
    case ChannelRole::Ring:
        return "ring";
    case ChannelRole::Speed:
        return "speed";
    case ChannelRole::Tacho:
        return "tacho";
    }
    return "casing";
}

std::optional<ChannelRole> channelRoleFromName(std::string_view name) noexcept
{
    for (ChannelRole r :
         {ChannelRole::Casing, ChannelRole::Ring, ChannelRole::Speed, ChannelRole::Tacho})
        if (name == channelRoleName(r))
            return r;
    return std::nullopt;
}

const char *sourceQuantityName(SourceQuantity q) noexcept
{
    switch (q) {
    case SourceQuantity::AngularDisplacement:
        return "angular_displacement";
    case SourceQuantity::AngularSpeed:
        return "angular_speed";
    case SourceQuantity::PulseEdgeTimes:
        return "pulse_edge_times";
    case SourceQuantity::PulseCounterTicks:
        return "pulse_counter_ticks";
    case SourceQuantity::TachoSquareWave:
        return "tacho_square_wave";
    }
    return "angular_displacement";
}

std::optional<SourceQuantity> sourceQuantityFromName(std::string_view name) noexcept
{
    for (SourceQuantity q : {SourceQuantity::AngularDisplacement, SourceQuantity::AngularSpeed,
                             SourceQuantity::PulseEdgeTimes, SourceQuantity::PulseCounterTicks,
                             SourceQuantity::TachoSquareWave})
        if (name == sourceQuantityName(q))
            return q;
    return std::nullopt;
}

const ChannelMapping *ImportProfile::mapping(ChannelRole role) const
{
    for (const ChannelMapping &m : channels)
        if (m.role == role)
            return &m;
    return nullptr;
}

ImportProfile importProfileFromJson(const QJsonObject &object, const std::string &file,
                                    const std::string &prefix)
{
    ObjectReader r(object, file, prefix);
    const std::string format = r.string("format", true);
    if (format != kFormat)
        r.fail("format", "expected \"" + std::string(kFormat) + "\", found \"" + format + "\"");
    const QJsonValue version = r.take("version");
    if (!version.isDouble() || std::floor(version.toDouble()) != version.toDouble() ||
        version.toDouble() < 1.0)
        r.fail("version", "expected a whole number >= 1");
    if (version.toDouble() > kVersion)
        r.fail("version", "import profile version " + detail::formatDouble(version.toDouble()) +
                              " was written by a later TorsionBench; this one reads version " +
                              std::to_string(kVersion));

    ImportProfile p;
    p.sourceFile = file;
    p.name = r.string("name", false);
    p.reader = r.string("reader", false);
    const QJsonObject options = r.object("reader_options", false);
    for (auto it = options.begin(); it != options.end(); ++it) {
        const QJsonValue v = it.value();
        if (!v.isString() && !v.isDouble())
            throw InputError(
                {file, 0, 0, r.pointer("reader_options") + "/" + it.key().toStdString()},
                "expected a string or a number");
        p.readerOptions.push_back(
            {it.key().toStdString(),
             v.isString() ? v.toString().toStdString() : detail::formatDouble(v.toDouble())});
    }

    const QJsonObject channels = r.object("channels", true);
    for (auto it = channels.begin(); it != channels.end(); ++it) {
        const std::string role = it.key().toStdString();
        const std::string pointer = r.pointer("channels") + "/" + role;
        const auto parsed = channelRoleFromName(role);
        if (!parsed)
            throw InputError({file, 0, 0, pointer},
                             "unknown role '" + role + "' (known: casing, ring, speed, tacho)");
        if (!it.value().isObject())
            throw InputError({file, 0, 0, pointer}, "expected an object");
        p.channels.push_back(parseMapping(*parsed, it.value().toObject(), file, pointer));
    }
    if (!p.mapping(ChannelRole::Casing) || !p.mapping(ChannelRole::Ring))
        r.fail("channels", "a two-point run needs both a \"casing\" and a \"ring\" channel");

    if (r.has("time_base"))
        p.timeBase = parseTimeBase(r.object("time_base", true), file, r.pointer("time_base"));
    const QJsonObject meta = r.object("metadata", false);
    for (auto it = meta.begin(); it != meta.end(); ++it)
        p.metadata.push_back(parseMetadata(it.key().toStdString(), it.value(), file,
                                           r.pointer("metadata") + "/" + it.key().toStdString()));
    r.finish();
    return p;
}

ImportProfile parseImportProfile(const QByteArray &json, const std::string &file)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        const qsizetype offset = std::min<qsizetype>(error.offset, json.size());
        const std::int64_t line = 1 + json.left(offset).count('\n');
        throw InputError({file, line, 0, {}},
                         "not valid JSON: " + error.errorString().toStdString());
    }
    if (!doc.isObject())
        throw InputError({file, 0, 0, {}}, "expected a JSON object (an import profile)");
    return importProfileFromJson(doc.object(), file);
}

ImportProfile loadImportProfile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError({path.toStdString(), 0, 0, {}},
                         "cannot open import profile: " + f.errorString().toStdString());
    return parseImportProfile(f.readAll(), path.toStdString());
}

QJsonObject importProfileToJson(const ImportProfile &p)
{
    QJsonObject o;
    o["format"] = kFormat;
    o["version"] = kVersion;
    if (!p.name.empty())
        o["name"] = QString::fromStdString(p.name);
    if (!p.reader.empty())
        o["reader"] = QString::fromStdString(p.reader);
    if (!p.readerOptions.empty()) {
        QJsonObject options;
        for (const SourceProperty &kv : p.readerOptions)
            options[QString::fromStdString(kv.key)] = QString::fromStdString(kv.value);
        o["reader_options"] = options;
    }
    QJsonObject channels;
    for (const ChannelMapping &m : p.channels) {
        QJsonObject c;
        c["source"] = QString::fromStdString(m.source);
        c["quantity"] = sourceQuantityName(m.quantity);
        c["unit"] = QString::fromStdString(m.unit);
        if (m.scale != 1.0)
            c["scale"] = m.scale;
        if (m.offset != 0.0)
            c["offset"] = m.offset;
        if (m.pulsesPerRev)
            c["pulses_per_rev"] = *m.pulsesPerRev;
        if (m.counterClock_Hz)
            c["counter_clock_Hz"] = *m.counterClock_Hz;
        if (m.quantity == SourceQuantity::PulseCounterTicks)
            c["counter_mode"] = m.counterMode == CounterMode::Periods ? "periods" : "timestamps";
        if (m.threshold)
            c["threshold"] = *m.threshold;
        channels[channelRoleName(m.role)] = c;
    }
    o["channels"] = channels;
    QJsonObject t;
    switch (p.timeBase.kind) {
    case TimeBase::Kind::File:
        t["source"] = "file";
        break;
    case TimeBase::Kind::Channel:
        t["source"] = "channel";
        t["channel"] = QString::fromStdString(p.timeBase.channel);
        t["unit"] = QString::fromStdString(p.timeBase.unit);
        break;
    case TimeBase::Kind::Explicit:
        t["source"] = "explicit";
        t["start_s"] = p.timeBase.start_s;
        t["dt_s"] = p.timeBase.dt_s;
        break;
    }
    o["time_base"] = t;
    if (!p.metadata.empty()) {
        QJsonObject meta;
        for (const MetadataSource &m : p.metadata) {
            const QString key = QString::fromStdString(m.key);
            if (m.literal && m.unit.empty()) {
                meta[key] = numberOrText(*m.literal);
                continue;
            }
            QJsonObject e;
            if (m.literal)
                e["value"] = numberOrText(*m.literal);
            else
                e["field"] = QString::fromStdString(m.field);
            if (!m.channel.empty())
                e["channel"] = QString::fromStdString(m.channel);
            if (!m.unit.empty())
                e["unit"] = QString::fromStdString(m.unit);
            meta[key] = e;
        }
        o["metadata"] = meta;
    }
    return o;
}

QByteArray formatImportProfile(const ImportProfile &profile)
{
    return QJsonDocument(importProfileToJson(profile)).toJson(QJsonDocument::Indented);
}

void saveImportProfile(const ImportProfile &profile, const QString &path)
{
    QSaveFile f(path);
    const QByteArray bytes = formatImportProfile(profile);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        throw InputError({path.toStdString(), 0, 0, {}},
                         "cannot write import profile: " + f.errorString().toStdString());
}

} // namespace torsion::core
