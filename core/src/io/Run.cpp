#include <torsion/core/Error.h>
#include <torsion/core/io/Run.h>

#include "FiniteIncreasing.h"
#include "NumberText.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace torsion::core {

namespace {

constexpr std::string_view kPulsesPrefix = "pulses_per_rev_";

bool isPulsesKey(std::string_view key)
{
    return key.size() > kPulsesPrefix.size() &&
           key.substr(0, kPulsesPrefix.size()) == kPulsesPrefix;
}

std::string quoted(std::string_view s)
{
    std::string out(1, '\'');
    out.append(s);
    out.push_back('\'');
    return out;
}

} // namespace

bool RunMetadata::isNumericKey(std::string_view key)
{
    return key == "kinematic_viscosity_m2_s" || key == "density_kg_m3" ||
           key == "ring_inertia_kg_m2" || key == "temperature_K" || key == "speed_rpm" ||
           isPulsesKey(key);
}

const RunMetadata::Entry *RunMetadata::find(std::string_view key) const
{
    for (const Entry &e : m_entries)
        if (e.key == key)
            return &e;
    return nullptr;
}

void RunMetadata::set(std::string_view key, std::string_view value, std::int64_t line)
{
    const std::string_view v = detail::trimmed(value);
    const InputLocation where{m_sourceFile, line, 0, std::string(key)};
    if (key.empty())
        throw InputError(where, "empty metadata key (expected '# key: value')");
    if (isNumericKey(key)) {
        double x = 0.0;
        const auto status = detail::parseDouble(v, x);
        if (status == detail::NumberStatus::NonFinite)
            throw InputError(where, "expected a finite number, found " + quoted(v));
        if (status != detail::NumberStatus::Ok)
            throw InputError(where, "expected a number ('.' decimal point), found " + quoted(v));
        if (isPulsesKey(key)) {
            if (x < 1.0 || x != std::floor(x) || x > 1e6)
                throw InputError(where, "expected a whole number of pulses per revolution >= 1, "
                                        "found " +
                                            quoted(v));
        } else if (!(x > 0.0)) {
            throw InputError(where, "expected a positive number, found " + quoted(v));
        }
    }
    for (Entry &e : m_entries) {
        if (e.key == key) {
            e.value = std::string(v);
            e.line = line;
            return;
        }
    }
    m_entries.push_back({std::string(key), std::string(v), line});
}

void RunMetadata::setNumber(std::string_view key, double value)
{
    set(key, detail::formatDouble(value));
}

void RunMetadata::remove(std::string_view key)
{
    std::erase_if(m_entries, [&](const Entry &e) { return e.key == key; });
}

std::optional<std::string> RunMetadata::text(std::string_view key) const
{
    if (const Entry *e = find(key))
        return e->value;
    return std::nullopt;
}

std::optional<double> RunMetadata::number(std::string_view key) const
{
    const Entry *e = find(key);
    if (!e)
        return std::nullopt;
    double x = 0.0;
    if (detail::parseDouble(e->value, x) != detail::NumberStatus::Ok)
        throw InputError({m_sourceFile, e->line, 0, e->key},
                         "expected a finite number, found " + quoted(e->value));
    return x;
}

std::optional<double> RunMetadata::kinematicViscosity_m2_s() const
{
    return number("kinematic_viscosity_m2_s");
}
std::optional<double> RunMetadata::density_kg_m3() const
{
    return number("density_kg_m3");
}
std::optional<double> RunMetadata::ringInertia_kg_m2() const
{
    return number("ring_inertia_kg_m2");
}
std::optional<double> RunMetadata::temperature_K() const
{
    return number("temperature_K");
}
std::optional<double> RunMetadata::speed_rpm() const
{
    return number("speed_rpm");
}

std::optional<int> RunMetadata::pulsesPerRev(std::string_view channel) const
{
    const std::string key = std::string(kPulsesPrefix) + std::string(channel);
    if (const auto n = number(key))
        return static_cast<int>(*n);
    if (channel == "tacho")
        return 1;
    return std::nullopt;
}

double RunMetadata::requireNumber(std::string_view key, std::string_view purpose) const
{
    if (const auto n = number(key))
        return *n;
    throw InputError({m_sourceFile, 0, 0, std::string(key)}, "missing metadata key " + quoted(key) +
                                                                 " (needed for " +
                                                                 std::string(purpose) + ")");
}

int RunMetadata::requirePulsesPerRev(std::string_view channel, std::string_view purpose) const
{
    if (const auto n = pulsesPerRev(channel))
        return *n;
    const std::string key = std::string(kPulsesPrefix) + std::string(channel);
    throw InputError({m_sourceFile, 0, 0, key}, "missing metadata key " + quoted(key) +
                                                    " (needed for " + std::string(purpose) + ")");
}

std::string_view unitSuffix(SampledQuantity quantity) noexcept
{
    switch (quantity) {
    case SampledQuantity::Displacement_rad:
        return "rad";
    case SampledQuantity::Speed_rad_s:
        return "rad_s";
    case SampledQuantity::Speed_rpm:
        return "rpm";
    }
    return "rad";
}

const SampledChannel *Run::sampledChannel(std::string_view name) const
{
    for (const SampledChannel &c : sampled)
        if (c.name == name)
            return &c;
    return nullptr;
}

const PulseChannel *Run::pulseChannel(std::string_view name) const
{
    for (const PulseChannel &c : pulses)
        if (c.name == name)
            return &c;
    return nullptr;
}

std::vector<std::string> Run::channelNames() const
{
    std::vector<std::string> names;
    for (const SampledChannel &c : sampled)
        names.push_back(c.name);
    for (const PulseChannel &c : pulses)
        names.push_back(c.name);
    return names;
}

void Run::validate() const
{
    const std::string &file = sourceFile();
    if (sampled.empty() && pulses.empty())
        throw InputError({file, 0, 0, {}}, "the run has no channels");
    std::unordered_set<std::string> names;
    for (const std::string &n : channelNames()) {
        if (n.empty())
            throw InputError({file, 0, 0, {}}, "a channel has an empty name");
        if (!names.insert(n).second)
            throw InputError({file, 0, 0, n}, "channel " + quoted(n) + " appears more than once");
    }
    if (!sampled.empty()) {
        if (time_s.size() < 2)
            throw InputError({file, 0, 0, "time_s"}, "expected at least 2 samples");
        for (std::size_t i = 0; i < time_s.size(); ++i) {
            if (!std::isfinite(time_s[i]))
                throw InputError({file, 0, 0, "time_s"},
                                 "sample " + std::to_string(i + 1) + " is not finite");
            if (i > 0 && !(time_s[i] > time_s[i - 1]))
                throw InputError({file, 0, 0, "time_s"}, "time stamps must be strictly "
                                                         "increasing (sample " +
                                                             std::to_string(i + 1) + ")");
        }
        for (const SampledChannel &c : sampled) {
            const std::string field = c.name + "_" + std::string(unitSuffix(c.quantity));
            if (c.values.size() != time_s.size())
                throw InputError({file, 0, 0, field}, "has " + std::to_string(c.values.size()) +
                                                          " samples, time_s " +
                                                          std::to_string(time_s.size()));
            const auto bad = std::find_if(c.values.begin(), c.values.end(),
                                          [](double v) { return !std::isfinite(v); });
            if (bad != c.values.end())
                throw InputError({file, 0, 0, field},
                                 "sample " + std::to_string(bad - c.values.begin() + 1) +
                                     " is not finite");
        }
    } else if (!time_s.empty()) {
        throw InputError({file, 0, 0, "time_s"}, "a time base without sampled channels");
    }
    for (const PulseChannel &c : pulses) {
        if (c.edges_s.size() < 2)
            throw InputError({file, 0, 0, c.name}, "expected at least 2 pulse edges");
        if (detail::finiteAndIncreasing(c.edges_s))
            continue;
        for (std::size_t i = 0; i < c.edges_s.size(); ++i) {
            if (!std::isfinite(c.edges_s[i]))
                throw InputError({file, 0, 0, c.name},
                                 "edge " + std::to_string(i + 1) + " is not finite");
            if (i > 0 && !(c.edges_s[i] > c.edges_s[i - 1]))
                throw InputError({file, 0, 0, c.name},
                                 "edge times must be strictly increasing (edge " +
                                     std::to_string(i + 1) + ")");
        }
    }
}

} // namespace torsion::core
