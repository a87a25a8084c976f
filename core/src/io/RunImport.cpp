// Import of foreign measurement files: the conversion of mapped channels to an SI run,
// plausibility warnings, and loadRunFile() (native or imported). The suggested profile is in
// SuggestProfile.cpp.

#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/core/io/Units.h>

#include "NumberText.h"
#include "RunImportSupport.h"

#include <QFileInfo>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <numeric>

namespace torsion::core {

namespace {

using namespace importdetail;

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

bool isSampled(SourceQuantity q)
{
    return q == SourceQuantity::AngularDisplacement || q == SourceQuantity::AngularSpeed ||
           q == SourceQuantity::TachoSquareWave;
}

/// The time channel the profile's time base names, or (time base "file") the one the first
/// sampled channel without its own time base refers to; nullptr when none. Sets `timeUnit`.
const SourceChannel *timeChannelOf(const ChannelCatalogue &cat, const ImportProfile &p,
                                   const std::vector<Prepared> &prepared, const std::string &file,
                                   UnitInfo &timeUnit)
{
    const SourceChannel *timeChannel = nullptr;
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
    return timeChannel;
}

/// The time [s] of the samples of `x` under the profile's time base.
std::vector<double> timeOf(const Prepared &x, const ImportProfile &p,
                           const SourceChannel *timeChannel, const std::vector<double> &channelTime,
                           const std::string &file)
{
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
}

/// Edge times or counter ticks (time stamps or periods) in `v` -> edge times [s]; they must
/// increase.
void toEdgeTimes(std::vector<double> &v, const ChannelMapping &m, const UnitInfo &unit,
                 const std::string &role, const std::string &id, const std::string &file)
{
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
            throw InputError({file, 0, 0, id},
                             role + " pulse edges from '" + id + "' do not increase at value " +
                                 std::to_string(i + 1) + " (" + num(v[i - 1]) + " s then " +
                                 num(v[i]) + " s): wrong quantity or counter mode?");
}

/// The rising edges [s] of a tacho square wave `v` sampled at `t` (threshold from the profile,
/// else midway between the 5th and 95th percentile).
std::vector<double> tachoEdges(const std::vector<double> &t, std::vector<double> &v,
                               const ChannelMapping &m, const UnitInfo &unit, const std::string &id,
                               const std::string &file)
{
    for (double &y : v)
        y = (y * m.scale + m.offset) * unit.factor + unit.offset;
    const double lo = percentile(v, 0.05);
    const double hi = percentile(v, 0.95);
    if (!(hi > lo))
        throw InputError({file, 0, 0, id},
                         "tacho '" + id + "' never changes level: not a square wave");
    const double threshold =
        m.threshold ? *m.threshold * unit.factor + unit.offset : 0.5 * (lo + hi);
    std::vector<double> edges = risingEdges(t, v, threshold, hi - lo);
    if (edges.size() < 2)
        throw InputError({file, 0, 0, id}, "tacho '" + id + "' has " +
                                               std::to_string(edges.size()) +
                                               " rising edges through " + num(threshold) +
                                               "; expected a pulse train");
    return edges;
}

/// Plausibility: a sampled torsional angle varies (and is no accumulated rotation); a speed is
/// positive. Warnings only.
void warnImplausible(const std::string &role, const std::string &id, SourceQuantity quantity,
                     const UnitInfo &unit, const std::vector<double> &v,
                     std::vector<std::string> &warnings)
{
    const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    if (quantity == SourceQuantity::AngularDisplacement && *mn == *mx)
        warnings.push_back(role + " '" + id + "': the angle is constant (" +
                           num(*mn / unit.factor) + " " + unit.canonical +
                           "); probably not a torsional displacement channel");
    if (quantity == SourceQuantity::AngularDisplacement && *mx - *mn > 20.0 * std::numbers::pi)
        warnings.push_back(role + " '" + id + "' spans " +
                           num((*mx - *mn) / (2.0 * std::numbers::pi)) +
                           " revolutions: an accumulated rotation angle rather than a "
                           "torsional displacement?");
    if (quantity == SourceQuantity::AngularSpeed && mean(v) <= 0.0)
        warnings.push_back(role + " '" + id + "': the speed is " +
                           (mean(v) < 0.0 ? "negative" : "zero") + " (mean " +
                           num(mean(v) / kRadPerSecondPerRpm) + " rpm); check its sign and scale");
}

/// The profile's run metadata (literals, file or channel fields), converted to the keys' units.
void applyMetadata(const ImportProfile &p, const ChannelCatalogue &cat, const std::string &file,
                   Run &run)
{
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
}

} // namespace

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
    UnitInfo timeUnit{"s", Dimension::Time, 1.0, 0.0};
    const SourceChannel *timeChannel = timeChannelOf(cat, p, prepared, file, timeUnit);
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

    // Sampled channels share one time base: the first sampled of casing, ring (then the others).
    bool haveTime = false;
    std::string timeOwner;
    for (Prepared &x : prepared) {
        const ChannelMapping &m = *x.mapping;
        const std::string role = channelRoleName(m.role);
        const UnitInfo unit = requireUnit(m.unit, sourceQuantityDimension(m.quantity), p.sourceFile,
                                          roleField(m, "unit"));
        std::vector<double> &v = x.data.values;
        if (v.empty())
            throw InputError({file, 0, 0, x.source->id},
                             "channel '" + x.source->id + "' (" + role + ") holds no values");

        if (m.quantity == SourceQuantity::PulseEdgeTimes ||
            m.quantity == SourceQuantity::PulseCounterTicks) {
            toEdgeTimes(v, m, unit, role, x.source->id, file);
            run.pulses.push_back({role, std::move(v)});
            run.metadata.setNumber("pulses_per_rev_" + role, *m.pulsesPerRev);
            continue;
        }

        std::vector<double> t = timeOf(x, p, timeChannel, channelTime, file);
        if (m.quantity == SourceQuantity::TachoSquareWave) {
            std::vector<double> edges = tachoEdges(t, v, m, unit, x.source->id, file);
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
        warnImplausible(role, x.source->id, m.quantity, unit, v, out.warnings);
        run.sampled.push_back({role, q, std::move(v)});
    }

    applyMetadata(p, cat, file, run);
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
