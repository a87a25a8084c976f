// The import profile suggested for a channel catalogue: roles from the channel names,
// quantities from the units, counter clock and pulses per revolution from channel properties,
// the time base from the file (ImportProfile.h: suggestProfile).

#include "NumberText.h"
#include "RunImportSupport.h"

#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Units.h>

#include <QFileInfo>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core {

namespace {

using namespace importdetail;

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

/// The mapping of channel `c` to `role` a suggestion proposes: quantity and unit from the
/// channel, counter clock and pulses per revolution from its properties. nullopt when the
/// channel cannot be used (quantity unknown; a speed reference that is no speed). Adds a note for
/// what the user must enter and clears `complete` when that leaves the profile unusable.
std::optional<ChannelMapping> suggestMapping(ChannelRole role, const SourceChannel &c,
                                             bool required, std::vector<std::string> &notes,
                                             bool &complete)
{
    ChannelMapping m;
    m.role = role;
    m.source = c.id;
    const auto q = quantityOf(c, role);
    if (!q) {
        notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) +
                        ": unit unknown, choose quantity and unit");
        if (required)
            complete = false;
        return std::nullopt;
    }
    if (role == ChannelRole::Speed && *q != SourceQuantity::AngularSpeed)
        return std::nullopt;
    m.quantity = *q;
    m.unit = c.unit;
    if (m.quantity == SourceQuantity::PulseCounterTicks) {
        m.unit = c.unit.empty() ? "ticks" : c.unit;
        m.counterClock_Hz = counterClockOf(c);
        if (!m.counterClock_Hz) {
            notes.push_back(std::string(channelRoleName(role)) +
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
                notes.push_back(std::string(channelRoleName(role)) +
                                ": pulses per revolution not in the file; enter them");
                complete = false;
            }
        }
    }
    if (!findUnit(m.unit, sourceQuantityDimension(m.quantity))) {
        notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) + ": unit '" +
                        m.unit + "' unknown, choose one");
        if (required)
            complete = false;
    }
    notes.push_back(std::string(channelRoleName(role)) + " <- " + describe(c) + " as " +
                    sourceQuantityName(m.quantity));
    return m;
}

/// The suggestion's time base: the file's own (intervals or explicit abscissa), else the time
/// channel of `timeSource` (the first sampled channel mapped), else a time-like channel.
void suggestTimeBase(const ChannelCatalogue &cat, const SourceChannel *timeSource,
                     SuggestedProfile &s, bool &complete)
{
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
        const std::optional<ChannelMapping> mapping =
            suggestMapping(role, c, required, s.notes, complete);
        if (!mapping)
            continue;
        const ChannelMapping &m = *mapping;
        const bool sampled = m.quantity == SourceQuantity::AngularDisplacement ||
                             m.quantity == SourceQuantity::AngularSpeed ||
                             m.quantity == SourceQuantity::TachoSquareWave;
        if (sampled && !timeSource)
            timeSource = &c;
        s.profile.channels.push_back(m);
    }

    suggestTimeBase(cat, timeSource, s, complete);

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

} // namespace torsion::core
