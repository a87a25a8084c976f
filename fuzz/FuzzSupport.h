#pragma once
// Shared helpers of the fuzz targets: a per-process scratch file for readers that take a path,
// and oracles that turn a silently wrong result into a crash libFuzzer reports.

#include <torsion/core/io/Run.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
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

} // namespace torsion::fuzz
