// PulseCsvReader: a run CSV pulse file block by block, the run CSV parser going on from block to
// block (RunCsv.h).
#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>

#include "NumberText.h"
#include "RunCsvParser.h"

#include <QFile>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

namespace torsion::core {

using detail::trimmed;
using detail::runcsv::CsvParser;

struct PulseCsvReader::Impl
{
    std::string source;
    QFile file;
    std::size_t blockBytes = 0;
    std::string buffer; ///< text read and not parsed yet (starts at a line)
    bool atEnd = false;
    bool started = false;
    std::optional<CsvParser> parser;
    std::vector<std::size_t> counts; ///< edges per channel so far

    std::size_t firstBlock = 0; ///< whole lines of the first block (metadata and header in it)

    /// Reads until the buffer holds a block of whole lines (more when one line is longer) or
    /// the file ended; returns the length of its whole lines (all of it at the end of the file).
    std::size_t fill()
    {
        while (true) {
            if (atEnd)
                return buffer.size();
            const std::size_t nl = buffer.rfind('\n');
            if (nl != std::string::npos && buffer.size() >= blockBytes)
                return nl + 1;
            const std::size_t old = buffer.size();
            buffer.resize(old + blockBytes);
            const qint64 got = file.read(buffer.data() + old, static_cast<qint64>(blockBytes));
            if (got < 0)
                throw InputError({source, 0, 0, {}},
                                 "cannot read run file: " + file.errorString().toStdString());
            buffer.resize(old + static_cast<std::size_t>(got));
            atEnd = got == 0;
        }
    }
};

PulseCsvReader::PulseCsvReader(const QString &path, std::size_t blockBytes)
    : m(std::make_unique<Impl>())
{
    m->source = path.toStdString();
    m->blockBytes = std::max<std::size_t>(blockBytes, 4096);
    m->file.setFileName(path);
    if (!m->file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
        throw InputError({m->source, 0, 0, {}},
                         "cannot open run file: " + m->file.errorString().toStdString());
    if (m->file.size() == 0)
        throw InputError({m->source, 0, 0, {}}, "empty file (expected a run CSV v1 file)");
    m->firstBlock = m->fill();
    m->parser.emplace(std::string_view(m->buffer.data(), m->firstBlock), m->source);
    if (!m->parser->beginPulseBlocks())
        throw InputError({m->source, m->parser->headerLine(), 0, {}},
                         "not a pulse file: expected the header 'channel,edge_s'");
}

PulseCsvReader::~PulseCsvReader() = default;

const RunMetadata &PulseCsvReader::metadata() const
{
    return m->parser->run().metadata;
}

std::uint64_t PulseCsvReader::fileSize() const
{
    return static_cast<std::uint64_t>(m->file.size());
}

std::vector<std::string> PulseCsvReader::channels() const
{
    std::vector<std::string> names;
    for (const PulseChannel &c : m->parser->run().pulses)
        names.push_back(c.name);
    return names;
}

bool PulseCsvReader::next(std::vector<std::vector<double>> &edges)
{
    Impl &d = *m;
    std::vector<PulseChannel> &pulses = d.parser->run().pulses;
    if (!d.started) {
        // The first block: its rows after the header, in the text the header was read from.
        d.started = true;
        d.parser->readPulseBlock(std::nullopt);
        d.buffer.erase(0, d.firstBlock);
    } else {
        const std::size_t whole = d.fill();
        if (whole == 0) {
            if (pulses.empty())
                throw InputError({d.source, d.parser->headerLine(), 0, {}},
                                 "header only: no data rows after the header");
            for (std::size_t k = 0; k < pulses.size(); ++k)
                if (d.counts[k] < 2)
                    throw InputError({d.source, 0, 0, pulses[k].name},
                                     "expected at least 2 pulse edges");
            return false;
        }
        d.parser->readPulseBlock(std::string_view(d.buffer.data(), whole));
        d.buffer.erase(0, whole);
    }
    edges.resize(pulses.size());
    d.counts.resize(pulses.size(), 0);
    for (std::size_t k = 0; k < pulses.size(); ++k) {
        edges[k].swap(pulses[k].edges_s);
        pulses[k].edges_s.clear();
        d.counts[k] += edges[k].size();
    }
    return true;
}

bool PulseCsvReader::isPulseCsv(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    const QByteArray head = file.read(1 << 16);
    std::string_view text(head.constData(), static_cast<std::size_t>(head.size()));
    if (text.starts_with("\xEF\xBB\xBF"))
        text.remove_prefix(3);
    while (!text.empty()) {
        const std::size_t nl = text.find('\n');
        const std::string_view line = trimmed(text.substr(0, nl));
        if (!line.empty() && line.front() != '#') {
            const std::size_t comma = line.find(',');
            return comma != std::string_view::npos && trimmed(line.substr(0, comma)) == "channel" &&
                   trimmed(line.substr(comma + 1)) == "edge_s";
        }
        if (nl == std::string_view::npos)
            break;
        text.remove_prefix(nl + 1);
    }
    return false;
}

} // namespace torsion::core
