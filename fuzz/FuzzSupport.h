#pragma once
// Shared helpers of the fuzz targets: a per-process scratch file for readers that take a path,
// and oracles that turn a silently wrong result into a crash libFuzzer reports.

#include <torsion/core/Error.h>
#include <torsion/core/io/Run.h>
#include <torsion/core/io/RunReader.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::fuzz {

/// Stops the fuzzer with a message: libFuzzer records the input as a crash.
[[noreturn]] inline void fuzzFail(const std::string &what)
{
    std::fprintf(stderr, "fuzz oracle failed: %s\n", what.c_str());
    std::abort();
}

/// Writes `data` to a scratch file of this process (same path every call) and returns its path.
inline QString writeScratchFile(const std::uint8_t *data, std::size_t size, const char *suffix)
{
    static const QString path =
        QDir::tempPath() +
        QStringLiteral("/torsionbench-fuzz-%1%2")
            .arg(QString::number(QCoreApplication::applicationPid()), QString::fromLatin1(suffix));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        fuzzFail("cannot create scratch file " + path.toStdString());
    if (file.write(reinterpret_cast<const char *>(data), static_cast<qint64>(size)) !=
        static_cast<qint64>(size))
        fuzzFail("cannot write scratch file " + path.toStdString());
    return path;
}

inline void requireFinite(const std::vector<double> &values, const std::string &what)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            fuzzFail(what + "[" + std::to_string(i) + "] is not finite");
}

inline void requireFinite(double value, const std::string &what)
{
    if (!std::isfinite(value))
        fuzzFail(what + " is not finite");
}

/// A run a reader returned must satisfy its own invariants and hold finite numbers only.
inline void requireSaneRun(const core::Run &run)
{
    try {
        run.validate();
    } catch (const std::exception &e) {
        fuzzFail(std::string("reader returned a run that fails validate(): ") + e.what());
    }
    requireFinite(run.time_s, "time_s");
    for (const core::SampledChannel &c : run.sampled)
        requireFinite(c.values, c.name);
    for (const core::PulseChannel &c : run.pulses)
        requireFinite(c.edges_s, c.name);
}

/// Two runs hold exactly the same channels (compared by name; order may differ) and metadata.
inline void requireSameRun(const core::Run &a, const core::Run &b)
{
    if (a.time_s != b.time_s)
        fuzzFail("round trip changed time_s");
    if (a.sampled.size() != b.sampled.size() || a.pulses.size() != b.pulses.size())
        fuzzFail("round trip changed the channel count");
    for (const core::SampledChannel &c : a.sampled) {
        const core::SampledChannel *d = b.sampledChannel(c.name);
        if (!d || d->quantity != c.quantity || d->values != c.values)
            fuzzFail("round trip changed sampled channel '" + c.name + "'");
    }
    for (const core::PulseChannel &c : a.pulses) {
        const core::PulseChannel *d = b.pulseChannel(c.name);
        if (!d || d->edges_s != c.edges_s)
            fuzzFail("round trip changed pulse channel '" + c.name + "'");
    }
    const auto &ea = a.metadata.entries();
    const auto &eb = b.metadata.entries();
    if (ea.size() != eb.size())
        fuzzFail("round trip changed the number of metadata keys");
    for (std::size_t i = 0; i < ea.size(); ++i)
        if (ea[i].key != eb[i].key || ea[i].value != eb[i].value)
            fuzzFail("round trip changed metadata key '" + ea[i].key + "'");
}

// --- oracles of the registry readers (fuzz_audio, fuzz_hdf5, fuzz_mat_catalogue, fuzz_tdms,
// fuzz_uff58, fuzz_delimited): what every RunReader promises about list / read / preview ---

/// The registry's reader `name`; stops the fuzzer when none is registered.
inline const core::RunReader &registeredReader(std::string_view name)
{
    const core::RunReader *reader = core::ReaderRegistry::instance().find(name);
    if (!reader)
        fuzzFail("no reader '" + std::string(name) + "' registered");
    return *reader;
}

/// A format-specific check of one channel read against its listing (a target's own oracle).
using ChannelCheck = void (*)(const core::ChannelData &read, const core::SourceChannel &listed);

inline void noExtraCheck(const core::ChannelData &, const core::SourceChannel &) {}

/// Calls sniff() on the head of the input, as the registry's detect() does (it must not throw).
inline void sniffHead(const core::RunReader &reader, const std::uint8_t *data, std::size_t size,
                      std::string_view fileName)
{
    (void)reader.sniff(std::span(reinterpret_cast<const std::byte *>(data),
                                 std::min<std::size_t>(size, core::kSniffBytes)),
                       fileName);
}

/// listChannels() of the file; nullopt when the reader refuses it with InputError. A catalogue
/// it returns has no negative sample count and finite dt_s and start_s where dt_s is set.
inline std::optional<core::ChannelCatalogue> listedChannels(const core::RunReader &reader,
                                                            const QString &path)
{
    core::ChannelCatalogue cat;
    try {
        cat = reader.listChannels(path, {});
    } catch (const core::InputError &) {
        return std::nullopt;
    }
    for (const core::SourceChannel &c : cat.channels) {
        if (c.samples < 0)
            fuzzFail(c.id + ": negative sample count");
        if (c.dt_s) {
            requireFinite(*c.dt_s, c.id + " dt_s");
            requireFinite(c.start_s, c.id + " start_s");
        }
    }
    return cat;
}

/// One channel read agrees with its listing: same id, exactly the listed number of values, an
/// abscissa exactly when the listing says so (and as long as the values), everything finite;
/// then `extra`, the target's own check.
inline void requireMatchesListing(const core::ChannelData &d, const core::SourceChannel &c,
                                  ChannelCheck extra)
{
    if (d.id != c.id)
        fuzzFail("channel read as '" + d.id + "', listed as '" + c.id + "'");
    if (static_cast<std::int64_t>(d.values.size()) != c.samples)
        fuzzFail(c.id + ": read " + std::to_string(d.values.size()) +
                 " values, the catalogue lists " + std::to_string(c.samples));
    if (c.samples > 0 && c.hasOwnAbscissa != !d.abscissa_s.empty())
        fuzzFail(c.id + ": abscissa presence differs from the catalogue");
    if (!d.abscissa_s.empty() && d.abscissa_s.size() != d.values.size())
        fuzzFail(c.id + ": abscissa and values differ in length");
    requireFinite(d.values, c.id);
    requireFinite(d.abscissa_s, c.id + " abscissa");
    if (d.dt_s)
        requireFinite(*d.dt_s, c.id + " dt_s");
    extra(d, c);
}

/// read() of all channels gives one entry per listed channel, in catalogue order, each agreeing
/// with its listing (requireMatchesListing). Returns the channels, nullopt when read() refused
/// the file with InputError.
inline std::optional<std::vector<core::ChannelData>>
requireReadAllMatches(const core::RunReader &reader, const QString &path,
                      const core::ChannelCatalogue &cat, ChannelCheck extra = noExtraCheck)
{
    std::vector<core::ChannelData> channels;
    try {
        channels = reader.read(path, {}, {});
    } catch (const core::InputError &) {
        return std::nullopt;
    }
    if (channels.size() != cat.channels.size())
        fuzzFail("read() returned " + std::to_string(channels.size()) +
                 " channels, the catalogue lists " + std::to_string(cat.channels.size()));
    for (std::size_t k = 0; k < channels.size(); ++k)
        requireMatchesListing(channels[k], cat.channels[k], extra);
    return channels;
}

/// read() of each listed channel alone: a channel refused with InputError is skipped (one
/// refused channel must not hide the others), any other gives exactly that channel, agreeing
/// with its listing.
inline void requireEachReadMatches(const core::RunReader &reader, const QString &path,
                                   const core::ChannelCatalogue &cat,
                                   ChannelCheck extra = noExtraCheck)
{
    for (const core::SourceChannel &c : cat.channels) {
        std::vector<core::ChannelData> one;
        try {
            one = reader.read(path, std::vector<std::string>{c.id}, {});
        } catch (const core::InputError &) {
            continue;
        }
        if (one.size() != 1)
            fuzzFail("read(" + c.id + ") returned " + std::to_string(one.size()) + " channels");
        requireMatchesListing(one[0], c, extra);
    }
}

} // namespace torsion::fuzz
