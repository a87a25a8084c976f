#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>

#include "NumberText.h"
#include "PulseCsvChunks.h"
#include "RunCsvParser.h"

#include <QFile>
#include <QSaveFile>

#include <sys/mman.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <queue>
#include <thread>

namespace torsion::core {

namespace {

using detail::runcsv::CsvParser;
using detail::runcsv::kVersionKey;

void appendMetadata(std::string &out, const RunMetadata &meta)
{
    out += "# torsionbench-run: 1\n";
    for (const RunMetadata::Entry &e : meta.entries()) {
        if (e.key == kVersionKey)
            continue;
        std::string value = e.value;
        std::replace(value.begin(), value.end(), '\n', ' ');
        std::replace(value.begin(), value.end(), '\r', ' ');
        out += "# " + e.key + ": " + value + "\n";
    }
}

} // namespace

Run parseRunCsv(std::string_view text, const std::string &sourceName)
{
    return CsvParser(text, sourceName).parse();
}

Run readRunCsv(const QString &path)
{
    const std::string source = path.toStdString();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError({source, 0, 0, {}},
                         "cannot open run file: " + file.errorString().toStdString());
    const qint64 size = file.size();
    if (size == 0)
        throw InputError({source, 0, 0, {}}, "empty file (expected a run CSV v1 file)");
    if (static_cast<std::size_t>(size) >= detail::kChunkedReadFrom_bytes)
        if (std::optional<Run> run =
                detail::readPulseCsvInChunks(file.handle(), static_cast<std::size_t>(size), source))
            return std::move(*run);
    // Memory-mapping avoids copying a 10-million-row file; fall back to reading for devices
    // that cannot be mapped.
    if (uchar *mapped = file.map(0, size)) {
#ifdef MADV_POPULATE_READ
        // Map the cached pages in one call instead of faulting on each (Linux >= 5.14; on older
        // kernels the call fails and the pages fault in as they are read).
        (void)madvise(mapped, static_cast<std::size_t>(size), MADV_POPULATE_READ);
#endif
        Run run = parseRunCsv(
            std::string_view(reinterpret_cast<const char *>(mapped), static_cast<size_t>(size)),
            source);
        file.unmap(mapped);
        return run;
    }
    const QByteArray bytes = file.readAll();
    return parseRunCsv(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())),
                       source);
}

std::string formatRunCsv(const Run &run)
{
    run.validate();
    if (!run.sampled.empty() && !run.pulses.empty())
        throw InputError({run.sourceFile(), 0, 0, {}},
                         "run CSV v1 holds either sampled or pulse channels, this run has both "
                         "(write it as .mat)");
    std::string out;
    appendMetadata(out, run.metadata);
    if (!run.sampled.empty()) {
        out.reserve(out.size() + run.time_s.size() * (run.sampled.size() + 1) * 24);
        out += "time_s";
        for (const SampledChannel &c : run.sampled)
            out += "," + c.name + "_" + std::string(unitSuffix(c.quantity));
        out += '\n';
        for (std::size_t i = 0; i < run.time_s.size(); ++i) {
            detail::appendDouble(out, run.time_s[i]);
            for (const SampledChannel &c : run.sampled) {
                out += ',';
                detail::appendDouble(out, c.values[i]);
            }
            out += '\n';
        }
        return out;
    }
    std::size_t total = 0;
    for (const PulseChannel &c : run.pulses)
        total += c.edges_s.size();
    out.reserve(out.size() + total * 32);
    out += "channel,edge_s\n";
    // Merge the channels by time, as a counter/timer would have recorded them.
    using Head = std::pair<double, std::size_t>;
    std::priority_queue<Head, std::vector<Head>, std::greater<>> heads;
    std::vector<std::size_t> next(run.pulses.size(), 0);
    for (std::size_t k = 0; k < run.pulses.size(); ++k)
        heads.emplace(run.pulses[k].edges_s.front(), k);
    while (!heads.empty()) {
        const auto [t, k] = heads.top();
        heads.pop();
        out += run.pulses[k].name;
        out += ',';
        detail::appendDouble(out, t);
        out += '\n';
        if (++next[k] < run.pulses[k].edges_s.size())
            heads.emplace(run.pulses[k].edges_s[next[k]], k);
    }
    return out;
}

void writeRunCsv(const Run &run, const QString &path)
{
    const std::string text = formatRunCsv(run);
    QSaveFile file(path);
    const std::string source = path.toStdString();
    if (!file.open(QIODevice::WriteOnly))
        throw InputError({source, 0, 0, {}},
                         "cannot create run file: " + file.errorString().toStdString());
    if (file.write(text.data(), static_cast<qint64>(text.size())) !=
        static_cast<qint64>(text.size()))
        throw InputError({source, 0, 0, {}},
                         "cannot write run file: " + file.errorString().toStdString());
    if (!file.commit())
        throw InputError({source, 0, 0, {}},
                         "cannot write run file: " + file.errorString().toStdString());
}

} // namespace torsion::core
