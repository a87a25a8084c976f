// Import of foreign measurement files: the suggested profile, the conversion of mapped channels to
// an SI run, plausibility warnings, and loadRunFile() (native or imported).
#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/core/io/Units.h>

#include "NumberText.h"

#include <QFileInfo>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <numeric>

namespace torsion::core {

namespace {

constexpr double kRadPerSecondPerRpm = 2.0 * std::numbers::pi / 60.0;

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool containsAny(const std::string &haystack, std::initializer_list<const char *> needles)
{
    return std::any_of(needles.begin(), needles.end(),
                       [&](const char *n) { return haystack.find(n) != std::string::npos; });
}

/// Whole-word-ish match for short tokens ("t", "rpm", "1pr") inside a name.
bool hasToken(const std::string &name, std::string_view token)
{
    std::size_t at = name.find(token);
    while (at != std::string::npos) {
        const bool startOk = at == 0 || !std::isalnum(static_cast<unsigned char>(name[at - 1]));
        const std::size_t end = at + token.size();
        const bool endOk =
            end == name.size() || !std::isalnum(static_cast<unsigned char>(name[end]));
        if (startOk && endOk)
            return true;
        at = name.find(token, at + 1);
    }
    return false;
}

std::optional<ChannelRole> roleFromName(const SourceChannel &c)
{
    const std::string n = lower(c.name.empty() ? c.id : c.name) + " " + lower(c.group);
    // "damper ring", "inertia ring": the ring; "ring" first so that those do not become casings.
    if (containsAny(n, {"ring", "inertia", "seismic", "flywheel mass"}))
        return ChannelRole::Ring;
    if (containsAny(n, {"casing", "damper", "hub", "housing", "gehaeuse", "geh\xC3\xA4use",
                        "crank nose", "pulley"}))
        return ChannelRole::Casing;
    if (containsAny(n, {"tacho", "trigger", "1pr", "once per rev", "once-per-rev", "keyphasor",
                        "opr", "tdc", "zero pulse", "index pulse"}))
        return ChannelRole::Tacho;
    if (containsAny(n, {"speed", "drehzahl", "rpm", "n_mot", "nmot", "engine_speed"}))
        return ChannelRole::Speed;
    return std::nullopt;
}

bool looksLikeTime(const SourceChannel &c)
{
    const std::string n = lower(c.name);
    return c.guess == QuantityGuess::Time || n == "t" || n == "time" || n == "zeit" ||
           n == "time_s" || hasToken(n, "time");
}

std::string describe(const SourceChannel &c)
{
    return "'" + c.id + "'" + (c.unit.empty() ? std::string() : " [" + c.unit + "]");
}

/// The counter clock of a ticks channel from its properties, if the file states it.
std::optional<double> counterClockOf(const SourceChannel &c)
{
    for (const SourceProperty &p : c.properties) {
        const std::string k = lower(p.key);
        if (containsAny(k, {"counter_clock", "timebase_rate", "timebaserate", "clock_hz",
                            "ctrtimebaserate"})) {
            double v = 0.0;
            if (detail::parseDouble(detail::trimmed(p.value), v) == detail::NumberStatus::Ok &&
                v > 0.0)
                return v;
        }
    }
    return std::nullopt;
}

std::optional<int> pulsesPerRevOf(const SourceChannel &c)
{
    for (const SourceProperty &p : c.properties) {
        const std::string k = lower(p.key);
        if (k == "pulses_per_rev" || k == "ppr" || k == "stripes" || k == "pulses per rev" ||
            k == "pulses_per_revolution") {
            double v = 0.0;
            if (detail::parseDouble(detail::trimmed(p.value), v) == detail::NumberStatus::Ok &&
                v >= 1.0 && v < 1e6 && std::floor(v) == v)
                return static_cast<int>(v);
        }
    }
    return std::nullopt;
}

/// The quantity a channel holds, from its unit first, then the reader's guess.
std::optional<SourceQuantity> quantityOf(const SourceChannel &c, ChannelRole role)
{
    if (const auto u = findUnit(c.unit)) {
        switch (u->dimension) {
        case Dimension::Angle:
            return SourceQuantity::AngularDisplacement;
        case Dimension::AngularSpeed:
            return SourceQuantity::AngularSpeed;
        case Dimension::Frequency: // "Hz" on a speed channel is rev/s; on a tacho a rate
            return role == ChannelRole::Tacho ? std::nullopt
                                              : std::optional(SourceQuantity::AngularSpeed);
        case Dimension::Time:
            return SourceQuantity::PulseEdgeTimes;
        case Dimension::Ticks:
            return SourceQuantity::PulseCounterTicks;
        case Dimension::Voltage:
            return role == ChannelRole::Tacho ? std::optional(SourceQuantity::TachoSquareWave)
                                              : std::nullopt;
        default:
            return std::nullopt;
        }
    }
    switch (c.guess) {
    case QuantityGuess::AngularDisplacement:
        return SourceQuantity::AngularDisplacement;
    case QuantityGuess::AngularSpeed:
        return SourceQuantity::AngularSpeed;
    case QuantityGuess::PulseEdgeTimes:
        return SourceQuantity::PulseEdgeTimes;
    case QuantityGuess::PulseCounterTicks:
        return SourceQuantity::PulseCounterTicks;
    case QuantityGuess::TachoSquareWave:
        return SourceQuantity::TachoSquareWave;
    default:
        return std::nullopt;
    }
}

/// Run metadata keys with a physical unit: their dimension and the factor from SI to the key's
/// own unit (speed_rpm is in r/min, everything else SI).
struct KeyUnit
{
    const char *key;
    Dimension dimension;
    double fromSI;
};
constexpr KeyUnit kKeyUnits[] = {
    {"kinematic_viscosity_m2_s", Dimension::KinematicViscosity, 1.0},
    {"density_kg_m3", Dimension::Density, 1.0},
    {"ring_inertia_kg_m2", Dimension::Inertia, 1.0},
    {"temperature_K", Dimension::Temperature, 1.0},
    {"speed_rpm", Dimension::AngularSpeed, 1.0 / kRadPerSecondPerRpm},
};

const KeyUnit *keyUnit(std::string_view key)
{
    for (const KeyUnit &k : kKeyUnits)
        if (key == k.key)
            return &k;
    return nullptr;
}

[[noreturn]] void profileError(const ImportProfile &p, const std::string &field,
                               const std::string &message)
{
    throw InputError(
        {p.sourceFile.empty() ? std::string("import profile") : p.sourceFile, 0, 0, field},
        message);
}

std::string roleField(const ChannelMapping &m, const char *key)
{
    return std::string("/channels/") + channelRoleName(m.role) + "/" + key;
}

const SourceChannel &requireChannel(const ChannelCatalogue &cat, const ImportProfile &p,
                                    const std::string &idOrName, const std::string &field)
{
    if (const SourceChannel *c = cat.find(idOrName))
        return *c;
    std::string known;
    for (const SourceChannel &c : cat.channels)
        known += (known.empty() ? "'" : ", '") + c.id + "'";
    const bool ambiguous =
        std::count_if(cat.channels.begin(), cat.channels.end(),
                      [&](const SourceChannel &c) { return c.name == idOrName; }) > 1;
    profileError(p, field,
                 "channel '" + idOrName + "' " +
                     (ambiguous ? "is ambiguous (several channels have that name; use the id)"
                                : "is not in " + cat.file) +
                     " (channels: " + known + ")");
}

/// value_SI = ((raw * scale) + offset) * unit.factor + unit.offset, in place.
void toSI(std::vector<double> &v, double scale, double offset, const UnitInfo &unit)
{
    const double a = scale * unit.factor;
    const double b = offset * unit.factor + unit.offset;
    for (double &x : v)
        x = x * a + b;
}

std::vector<double> evenTime(std::size_t n, double start_s, double dt_s)
{
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i)
        t[i] = start_s + static_cast<double>(i) * dt_s;
    return t;
}

bool sameTimeBase(const std::vector<double> &a, const std::vector<double> &b)
{
    if (a.size() != b.size())
        return false;
    if (a.size() < 2)
        return a == b;
    const double tol = 1e-9 * std::abs(a.back() - a.front()) / static_cast<double>(a.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > tol)
            return false;
    return true;
}

/// Linear interpolation of (t, v) at `at` (held constant outside).
std::vector<double> interpolate(const std::vector<double> &t, const std::vector<double> &v,
                                const std::vector<double> &at)
{
    std::vector<double> out(at.size());
    std::size_t j = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
        const double x = at[i];
        while (j + 1 < t.size() && t[j + 1] <= x)
            ++j;
        if (x <= t.front())
            out[i] = v.front();
        else if (j + 1 >= t.size())
            out[i] = v.back();
        else
            out[i] = v[j] + (v[j + 1] - v[j]) * (x - t[j]) / (t[j + 1] - t[j]);
    }
    return out;
}

double percentile(std::vector<double> v, double q)
{
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<std::size_t>(k)];
}

/// Rising edges of a sampled square wave at linearly interpolated threshold crossings; after an
/// edge the signal must fall below threshold - 10 % of the swing before the next one counts
/// (hysteresis against noise on the flanks).
std::vector<double> risingEdges(const std::vector<double> &t, const std::vector<double> &v,
                                double threshold, double swing)
{
    const double hysteresis = 0.1 * swing;
    const double low = threshold - hysteresis;
    std::vector<double> edges;
    bool armed = !v.empty() && v.front() < low;
    for (std::size_t i = 1; i < v.size(); ++i) {
        if (v[i] < low)
            armed = true;
        if (armed && v[i - 1] < threshold && v[i] >= threshold) {
            const double f = (threshold - v[i - 1]) / (v[i] - v[i - 1]);
            edges.push_back(t[i - 1] + f * (t[i] - t[i - 1]));
            armed = false;
        }
    }
    return edges;
}

struct Prepared
{
    const ChannelMapping *mapping = nullptr;
    const SourceChannel *source = nullptr;
    ChannelData data;
};

double mean(const std::vector<double> &v)
{
    return v.empty() ? 0.0
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

} // namespace

SuggestedProfile suggestProfile(const ChannelCatalogue &cat)
{
    SuggestedProfile s;
    s.profile.reader = cat.reader;
    s.profile.name =
        "suggested for " + QFileInfo(QString::fromStdString(cat.file)).fileName().toStdString();

    std::vector<std::pair<ChannelRole, const SourceChannel *>> chosen;
    const auto taken = [&](ChannelRole r) {
        return std::any_of(chosen.begin(), chosen.end(),
                           [&](const auto &x) { return x.first == r; });
    };
    for (const SourceChannel &c : cat.channels) {
        if (looksLikeTime(c) && c.guess != QuantityGuess::PulseEdgeTimes)
            continue;
        std::optional<ChannelRole> role = roleFromName(c);
        if (!role) {
            // Unnamed channels: a speed unit makes a speed reference.
            const auto u = findUnit(c.unit);
            if (u && u->dimension == Dimension::AngularSpeed)
                role = ChannelRole::Speed;
            else
                continue;
        }
        if (taken(*role)) {
            s.notes.push_back(std::string("also looks like the ") + channelRoleName(*role) + ": " +
                              describe(c) + " (not used)");
            continue;
        }
        chosen.emplace_back(*role, &c);
    }

    bool complete = true;
    const SourceChannel *timeSource = nullptr;
    for (ChannelRole role :
         {ChannelRole::Casing, ChannelRole::Ring, ChannelRole::Speed, ChannelRole::Tacho}) {
        const auto it = std::find_if(chosen.begin(), chosen.end(),
                                     [&](const auto &x) { return x.first == role; });
        const bool required = role == ChannelRole::Casing || role == ChannelRole::Ring;
        if (it == chosen.end()) {
            if (required) {
                s.notes.push_back(std::string("no channel looks like the ") +
                                  channelRoleName(role) + " (name it, or pick it by hand)");
                complete = false;
            }
            continue;
        }
        const SourceChannel &c = *it->second;
        ChannelMapping m;
        m.role = role;
        m.source = c.id;
        const auto q = quantityOf(c, role);
        if (!q) {
            s.notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) +
                              ": unit unknown, choose quantity and unit");
            if (required)
                complete = false;
            continue;
        }
        if (role == ChannelRole::Speed && *q != SourceQuantity::AngularSpeed)
            continue;
        m.quantity = *q;
        m.unit = c.unit;
        if (m.quantity == SourceQuantity::PulseCounterTicks) {
            m.unit = c.unit.empty() ? "ticks" : c.unit;
            m.counterClock_Hz = counterClockOf(c);
            if (!m.counterClock_Hz) {
                s.notes.push_back(std::string(channelRoleName(role)) +
                                  ": the counter clock [Hz] is not in the file; enter it");
                complete = false;
            }
        }
        if (m.quantity == SourceQuantity::TachoSquareWave && m.unit.empty())
            m.unit = "V";
        if (m.quantity == SourceQuantity::PulseEdgeTimes ||
            m.quantity == SourceQuantity::PulseCounterTicks ||
            m.quantity == SourceQuantity::TachoSquareWave) {
            m.pulsesPerRev = pulsesPerRevOf(c);
            if (!m.pulsesPerRev) {
                if (role == ChannelRole::Tacho) {
                    m.pulsesPerRev = 1;
                } else {
                    s.notes.push_back(std::string(channelRoleName(role)) +
                                      ": pulses per revolution not in the file; enter them");
                    complete = false;
                }
            }
        }
        if (!findUnit(m.unit, m.quantity == SourceQuantity::AngularDisplacement ? Dimension::Angle
                              : m.quantity == SourceQuantity::AngularSpeed ? Dimension::AngularSpeed
                              : m.quantity == SourceQuantity::PulseEdgeTimes ? Dimension::Time
                              : m.quantity == SourceQuantity::PulseCounterTicks
                                  ? Dimension::Ticks
                                  : Dimension::Voltage)) {
            s.notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) +
                              ": unit '" + m.unit + "' unknown, choose one");
            if (required)
                complete = false;
        }
        s.notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) + " as " +
                          sourceQuantityName(m.quantity));
        const bool sampled = m.quantity == SourceQuantity::AngularDisplacement ||
                             m.quantity == SourceQuantity::AngularSpeed ||
                             m.quantity == SourceQuantity::TachoSquareWave;
        if (sampled && !timeSource)
            timeSource = &c;
        s.profile.channels.push_back(std::move(m));
    }

    // Time base: the file's own (intervals or explicit abscissa), else the time channel.
    if (timeSource && !timeSource->dt_s && !timeSource->hasOwnAbscissa) {
        const SourceChannel *t =
            timeSource->timeChannel.empty() ? nullptr : cat.find(timeSource->timeChannel);
        if (!t)
            for (const SourceChannel &c : cat.channels)
                if (looksLikeTime(c) && c.guess != QuantityGuess::PulseEdgeTimes) {
                    t = &c;
                    break;
                }
        if (!t) {
            s.notes.push_back("no time base: the file gives no sample interval and has no time "
                              "channel; enter start and interval");
            complete = false;
        } else {
            s.profile.timeBase.kind = TimeBase::Kind::Channel;
            s.profile.timeBase.channel = t->id;
            if (findUnit(t->unit, Dimension::Time)) {
                s.profile.timeBase.unit = t->unit;
            } else if (t->unit.empty()) {
                s.profile.timeBase.unit = "s";
                s.notes.push_back("time <- " + describe(*t) + ": no unit in the file, assumed s");
            } else {
                s.notes.push_back("time <- " + describe(*t) + ": unknown time unit");
                complete = false;
            }
            if (complete)
                s.notes.push_back("time <- " + describe(*t));
        }
    }

    // Metadata fields of the file whose names are run metadata keys.
    for (const SourceProperty &p : cat.metadata) {
        const std::string k = lower(p.key);
        for (const char *key : {"ring", "fluid", "load", "notes"})
            if (k == key)
                s.profile.metadata.push_back({key, std::nullopt, p.key, {}, {}});
        if (keyUnit(p.key))
            s.profile.metadata.push_back({p.key, std::nullopt, p.key, {}, {}});
    }
    s.complete = complete;
    return s;
}

ImportedRun importRun(const QString &path, const ImportProfile &p)
{
    const ReaderRegistry &registry = ReaderRegistry::instance();
    const RunReader *reader = nullptr;
    if (!p.reader.empty()) {
        reader = registry.find(p.reader);
        if (!reader)
            profileError(p, "/reader", "unknown reader '" + p.reader + "'");
    } else {
        reader = &registry.detect(path);
    }
    return importRun(path, p, *reader);
}

ImportedRun importRun(const QString &path, const ImportProfile &p, const RunReader &readerRef)
{
    const RunReader *reader = &readerRef;
    const std::string file = path.toStdString();
    ImportedRun out;
    out.reader = reader->name();
    const ChannelCatalogue cat = reader->listChannels(path, p.readerOptions);
    out.warnings = cat.warnings;

    if (!p.mapping(ChannelRole::Casing) || !p.mapping(ChannelRole::Ring))
        profileError(p, "/channels", "a two-point run needs both a casing and a ring channel");

    // Which source channels to read: the mapped ones and the time channel(s) they need.
    std::vector<Prepared> prepared;
    std::vector<std::string> ids;
    for (const ChannelMapping &m : p.channels) {
        Prepared x;
        x.mapping = &m;
        x.source = &requireChannel(cat, p, m.source, roleField(m, "source"));
        ids.push_back(x.source->id);
        prepared.push_back(std::move(x));
    }
    const auto isSampled = [](SourceQuantity q) {
        return q == SourceQuantity::AngularDisplacement || q == SourceQuantity::AngularSpeed ||
               q == SourceQuantity::TachoSquareWave;
    };
    const SourceChannel *timeChannel = nullptr;
    UnitInfo timeUnit{"s", Dimension::Time, 1.0, 0.0};
    if (p.timeBase.kind == TimeBase::Kind::Channel) {
        timeChannel = &requireChannel(cat, p, p.timeBase.channel, "/time_base/channel");
        timeUnit = requireUnit(p.timeBase.unit, Dimension::Time, p.sourceFile, "/time_base/unit");
    } else if (p.timeBase.kind == TimeBase::Kind::File) {
        for (const Prepared &x : prepared)
            if (isSampled(x.mapping->quantity) && !x.source->dt_s && !x.source->hasOwnAbscissa &&
                !x.source->timeChannel.empty()) {
                timeChannel = &requireChannel(cat, p, x.source->timeChannel, "/time_base");
                if (timeChannel->unit.empty())
                    throw InputError({file, 0, 0, timeChannel->id},
                                     "time channel '" + timeChannel->id +
                                         "' has no unit in the file; give the time base in the "
                                         "profile: \"time_base\": {\"source\": \"channel\", "
                                         "\"channel\": \"" +
                                         timeChannel->id + "\", \"unit\": \"s\"}");
                timeUnit = requireUnit(timeChannel->unit, Dimension::Time, file, timeChannel->id);
                break;
            }
    }
    if (timeChannel)
        ids.push_back(timeChannel->id);
    std::vector<ChannelData> data = reader->read(path, ids, p.readerOptions);
    if (data.size() != ids.size())
        throw InputError({file, 0, 0, {}}, "the reader returned " + std::to_string(data.size()) +
                                               " channels for " + std::to_string(ids.size()) +
                                               " requested");
    for (std::size_t i = 0; i < prepared.size(); ++i)
        prepared[i].data = std::move(data[i]);
    std::vector<double> channelTime;
    if (timeChannel) {
        channelTime = std::move(data.back().values);
        toSI(channelTime, 1.0, 0.0, timeUnit);
    }

    Run &run = out.run;
    run.metadata.setSourceFile(file);
    const auto timeOf = [&](const Prepared &x) -> std::vector<double> {
        const std::size_t n = x.data.values.size();
        switch (p.timeBase.kind) {
        case TimeBase::Kind::Explicit:
            return evenTime(n, p.timeBase.start_s, p.timeBase.dt_s);
        case TimeBase::Kind::Channel:
            break;
        case TimeBase::Kind::File:
            if (!x.data.abscissa_s.empty())
                return x.data.abscissa_s;
            if (x.data.dt_s)
                return evenTime(n, x.data.start_s, *x.data.dt_s);
            break;
        }
        if (!timeChannel)
            throw InputError({file, 0, 0, x.source->id},
                             "channel '" + x.source->id +
                                 "' has no time base in the file (no sample interval, no time "
                                 "channel); give one in the profile's \"time_base\"");
        if (channelTime.size() != n)
            throw InputError({file, 0, 0, x.source->id},
                             "channel '" + x.source->id + "' has " + std::to_string(n) +
                                 " values but the time channel '" + timeChannel->id + "' " +
                                 std::to_string(channelTime.size()));
        return channelTime;
    };

    // Sampled channels share one time base: the first sampled of casing, ring (then the others).
    bool haveTime = false;
    std::string timeOwner;
    for (Prepared &x : prepared) {
        const ChannelMapping &m = *x.mapping;
        const std::string role = channelRoleName(m.role);
        const UnitInfo unit =
            requireUnit(m.unit,
                        m.quantity == SourceQuantity::AngularDisplacement ? Dimension::Angle
                        : m.quantity == SourceQuantity::AngularSpeed      ? Dimension::AngularSpeed
                        : m.quantity == SourceQuantity::PulseEdgeTimes    ? Dimension::Time
                        : m.quantity == SourceQuantity::PulseCounterTicks ? Dimension::Ticks
                                                                          : Dimension::Voltage,
                        p.sourceFile, roleField(m, "unit"));
        std::vector<double> &v = x.data.values;
        if (v.empty())
            throw InputError({file, 0, 0, x.source->id},
                             "channel '" + x.source->id + "' (" + role + ") holds no values");

        if (m.quantity == SourceQuantity::PulseEdgeTimes ||
            m.quantity == SourceQuantity::PulseCounterTicks) {
            if (m.quantity == SourceQuantity::PulseEdgeTimes) {
                toSI(v, m.scale, m.offset, unit);
            } else {
                const double clock = *m.counterClock_Hz;
                if (m.counterMode == CounterMode::Timestamps) {
                    for (double &t : v)
                        t = (t * m.scale + m.offset) / clock;
                } else {
                    std::vector<double> edges(v.size() + 1);
                    edges[0] = 0.0;
                    // Sum in ticks (exact for integer counts below 2^53), divide once.
                    double ticks = 0.0;
                    for (std::size_t i = 0; i < v.size(); ++i) {
                        ticks += v[i] * m.scale + m.offset;
                        edges[i + 1] = ticks / clock;
                    }
                    v = std::move(edges);
                }
            }
            for (std::size_t i = 1; i < v.size(); ++i)
                if (!(v[i] > v[i - 1]))
                    throw InputError({file, 0, 0, x.source->id},
                                     role + " pulse edges from '" + x.source->id +
                                         "' do not increase at value " + std::to_string(i + 1) +
                                         " (" + num(v[i - 1]) + " s then " + num(v[i]) +
                                         " s): wrong quantity or counter mode?");
            run.pulses.push_back({role, std::move(v)});
            run.metadata.setNumber("pulses_per_rev_" + role, *m.pulsesPerRev);
            continue;
        }

        std::vector<double> t = timeOf(x);
        if (m.quantity == SourceQuantity::TachoSquareWave) {
            for (double &y : v)
                y = (y * m.scale + m.offset) * unit.factor + unit.offset;
            const double lo = percentile(v, 0.05);
            const double hi = percentile(v, 0.95);
            if (!(hi > lo))
                throw InputError({file, 0, 0, x.source->id},
                                 "tacho '" + x.source->id +
                                     "' never changes level: not a square wave");
            const double threshold =
                m.threshold ? *m.threshold * unit.factor + unit.offset : 0.5 * (lo + hi);
            std::vector<double> edges = risingEdges(t, v, threshold, hi - lo);
            if (edges.size() < 2)
                throw InputError({file, 0, 0, x.source->id},
                                 "tacho '" + x.source->id + "' has " +
                                     std::to_string(edges.size()) + " rising edges through " +
                                     num(threshold) + "; expected a pulse train");
            run.pulses.push_back({role, std::move(edges)});
            run.metadata.setNumber("pulses_per_rev_" + role, *m.pulsesPerRev);
            continue;
        }

        toSI(v, m.scale, m.offset, unit);
        const SampledQuantity q = m.quantity == SourceQuantity::AngularDisplacement
                                      ? SampledQuantity::Displacement_rad
                                      : SampledQuantity::Speed_rad_s;
        if (!haveTime) {
            run.time_s = std::move(t);
            haveTime = true;
            timeOwner = x.source->id;
        } else if (!sameTimeBase(run.time_s, t)) {
            if (m.role != ChannelRole::Speed)
                throw InputError({file, 0, 0, x.source->id},
                                 role + " channel '" + x.source->id +
                                     "' is sampled on another time base than '" + timeOwner +
                                     "' (" + std::to_string(t.size()) + " vs " +
                                     std::to_string(run.time_s.size()) +
                                     " samples); casing and ring must be sampled together");
            v = interpolate(t, v, run.time_s);
            out.warnings.push_back("speed '" + x.source->id +
                                   "' is sampled on its own time base; interpolated linearly "
                                   "onto the time base of '" +
                                   timeOwner + "'");
        }
        // Plausibility: a sampled torsional angle varies; a speed is positive.
        const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
        if (m.quantity == SourceQuantity::AngularDisplacement && *mn == *mx)
            out.warnings.push_back(role + " '" + x.source->id + "': the angle is constant (" +
                                   num(*mn / unit.factor) + " " + unit.canonical +
                                   "); probably not a torsional displacement channel");
        if (m.quantity == SourceQuantity::AngularDisplacement &&
            *mx - *mn > 20.0 * std::numbers::pi)
            out.warnings.push_back(role + " '" + x.source->id + "' spans " +
                                   num((*mx - *mn) / (2.0 * std::numbers::pi)) +
                                   " revolutions: an accumulated rotation angle rather than a "
                                   "torsional displacement?");
        if (m.quantity == SourceQuantity::AngularSpeed && mean(v) <= 0.0)
            out.warnings.push_back(role + " '" + x.source->id + "': the speed is " +
                                   (mean(v) < 0.0 ? "negative" : "zero") + " (mean " +
                                   num(mean(v) / kRadPerSecondPerRpm) +
                                   " rpm); check its sign and scale");
        run.sampled.push_back({role, q, std::move(v)});
    }

    // Metadata: the profile's, converted to the keys' units.
    for (std::size_t i = 0; i < p.metadata.size(); ++i) {
        const MetadataSource &md = p.metadata[i];
        const std::string field = "/metadata/" + md.key;
        std::string text;
        if (md.literal) {
            text = *md.literal;
        } else if (md.channel.empty()) {
            const auto v = cat.property(md.field);
            if (!v)
                profileError(p, field,
                             "field '" + md.field + "' is not in the metadata of " + file);
            text = *v;
        } else {
            const SourceChannel &c = requireChannel(cat, p, md.channel, field + "/channel");
            const auto prop =
                std::find_if(c.properties.begin(), c.properties.end(),
                             [&](const SourceProperty &x) { return x.key == md.field; });
            if (prop == c.properties.end())
                profileError(p, field, "channel '" + c.id + "' has no property '" + md.field + "'");
            text = prop->value;
        }
        const KeyUnit *ku = keyUnit(md.key);
        if (ku && !md.unit.empty()) {
            double v = 0.0;
            std::string_view trimmedText = detail::trimmed(text);
            std::string normalised(trimmedText);
            std::replace(normalised.begin(), normalised.end(), ',', '.');
            if (detail::parseDouble(normalised, v) != detail::NumberStatus::Ok)
                profileError(p, field,
                             "expected a number for " + md.key + ", found '" + text + "'");
            const UnitInfo u = requireUnit(md.unit, ku->dimension, p.sourceFile, field + "/unit");
            run.metadata.setNumber(md.key, (v * u.factor + u.offset) * ku->fromSI);
        } else if (!md.unit.empty()) {
            profileError(p, field + "/unit", "'" + md.key + "' has no physical unit to convert");
        } else {
            run.metadata.set(md.key, text);
        }
    }
    run.metadata.set("import_reader", reader->name());
    if (!p.name.empty())
        run.metadata.set("import_profile", p.name);

    // A steady run of displacement channels needs its speed: the speed reference's mean.
    const SampledChannel *casing = run.sampledChannel("casing");
    const SampledChannel *speed = run.sampledChannel("speed");
    if (casing && casing->quantity == SampledQuantity::Displacement_rad &&
        !run.metadata.contains("speed_rpm") && speed && mean(speed->values) > 0.0) {
        run.metadata.setNumber("speed_rpm", mean(speed->values) / kRadPerSecondPerRpm);
        out.warnings.push_back("speed_rpm = " + num(mean(speed->values) / kRadPerSecondPerRpm) +
                               " from the mean of the speed channel");
    }
    run.validate();
    return out;
}

ImportedRun loadRunFile(const QString &path, const ImportProfile *profile)
{
    if (profile)
        return importRun(path, *profile);
    const RunReader &reader = ReaderRegistry::instance().detect(path);
    if (reader.isNative() && reader.nativeApplies(path))
        return {reader.readNative(path), reader.name(), {}};
    const ChannelCatalogue cat = reader.listChannels(path, {});
    const SuggestedProfile suggestion = suggestProfile(cat);
    std::string notes;
    for (const std::string &n : suggestion.notes)
        notes += "\n  " + n;
    if (!suggestion.complete)
        throw InputError({path.toStdString(), 0, 0, {}},
                         "a " + reader.displayName() +
                             " file needs an import profile saying which channel is the casing "
                             "and which the ring (`torsionbench-cli import FILE "
                             "--suggest-profile` writes a starting point):" +
                             notes);
    ImportedRun run = importRun(path, suggestion.profile);
    run.warnings.insert(run.warnings.begin(),
                        "no import profile given; used the suggested one:" + notes);
    return run;
}

} // namespace torsion::core
