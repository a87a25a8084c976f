#include "NativeRunChannels.h"

#include <torsion/core/Error.h>

namespace torsion::core::detail {

namespace {

QuantityGuess guessOf(SampledQuantity q)
{
    return q == SampledQuantity::Displacement_rad ? QuantityGuess::AngularDisplacement
                                                  : QuantityGuess::AngularSpeed;
}

std::string unitText(SampledQuantity q)
{
    switch (q) {
    case SampledQuantity::Displacement_rad:
        return "rad";
    case SampledQuantity::Speed_rad_s:
        return "rad/s";
    case SampledQuantity::Speed_rpm:
        return "rpm";
    }
    return "rad";
}

} // namespace

ChannelCatalogue catalogueOfRun(const Run &run, const std::string &reader)
{
    ChannelCatalogue cat;
    cat.reader = reader;
    cat.file = run.sourceFile();
    for (const RunMetadata::Entry &e : run.metadata.entries())
        cat.metadata.push_back({e.key, e.value});
    if (!run.time_s.empty()) {
        SourceChannel t;
        t.id = "time_s";
        t.name = "time";
        t.unit = "s";
        t.samples = static_cast<std::int64_t>(run.time_s.size());
        t.guess = QuantityGuess::Time;
        cat.channels.push_back(std::move(t));
    }
    for (const SampledChannel &s : run.sampled) {
        SourceChannel c;
        c.id = s.name + "_" + std::string(unitSuffix(s.quantity));
        c.name = s.name;
        c.unit = unitText(s.quantity);
        c.samples = static_cast<std::int64_t>(s.values.size());
        c.timeChannel = "time_s";
        c.guess = guessOf(s.quantity);
        cat.channels.push_back(std::move(c));
    }
    for (const PulseChannel &p : run.pulses) {
        SourceChannel c;
        c.id = p.name + "_edge_s";
        c.name = p.name;
        c.unit = "s";
        c.samples = static_cast<std::int64_t>(p.edges_s.size());
        c.guess = QuantityGuess::PulseEdgeTimes;
        if (const auto n = run.metadata.pulsesPerRev(p.name))
            c.properties.push_back({"pulses_per_rev", std::to_string(*n)});
        cat.channels.push_back(std::move(c));
    }
    return cat;
}

std::vector<ChannelData> channelDataOfRun(const Run &run, std::span<const std::string> ids)
{
    const ChannelCatalogue cat = catalogueOfRun(run, {});
    std::vector<std::string> wanted(ids.begin(), ids.end());
    if (wanted.empty())
        for (const SourceChannel &c : cat.channels)
            wanted.push_back(c.id);
    std::vector<ChannelData> out;
    out.reserve(wanted.size());
    for (const std::string &id : wanted) {
        ChannelData d;
        d.id = id;
        if (id == "time_s" && !run.time_s.empty()) {
            d.values = run.time_s;
            out.push_back(std::move(d));
            continue;
        }
        bool found = false;
        for (const SampledChannel &s : run.sampled)
            if (s.name + "_" + std::string(unitSuffix(s.quantity)) == id) {
                d.values = s.values;
                found = true;
            }
        for (const PulseChannel &p : run.pulses)
            if (p.name + "_edge_s" == id) {
                d.values = p.edges_s;
                found = true;
            }
        if (!found)
            throw InputError({run.sourceFile(), 0, 0, id}, "no channel '" + id + "' in this file");
        out.push_back(std::move(d));
    }
    return out;
}

} // namespace torsion::core::detail
