// PulseCsvReader: a run CSV pulse file block by block, the run CSV parser going on from block to
// block (RunCsv.h).
#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>

#include "NumberText.h"
#include "ParallelFor.h"
#include "RunCsvParser.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <bit>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

namespace torsion::core {

using detail::trimmed;
using detail::runcsv::CsvParser;

/// Text read from the file: the first `used` bytes of `bytes`, which only grows (a string resized
/// down and up again would zero what it grows by, the size of a block, at every block).
struct FileText
{
    std::string bytes;
    std::size_t used = 0;

    [[nodiscard]] std::string_view view() const { return {bytes.data(), used}; }
    /// Room for `more` bytes after the used ones.
    char *room(std::size_t more)
    {
        if (bytes.size() < used + more)
            bytes.resize(used + more);
        return bytes.data() + used;
    }
    /// Drops the first n bytes (the rest, a part of a line, moves to the front).
    void drop(std::size_t n)
    {
        std::memmove(bytes.data(), bytes.data() + n, used - n);
        used -= n;
    }
};

struct PulseCsvReader::Impl
{
    /// A block parsed on a worker: its text, its own parser (CsvParser::pulseBlockPart) or the
    /// parse's failure. Not moved once made: the parser views the text.
    struct Part
    {
        FileText text;
        std::optional<CsvParser> parser;
        std::exception_ptr failure;
        bool end = false; ///< the end of the file (or a read error in `failure`)
    };

    ~Impl()
    {
        {
            const std::lock_guard lock(mutex);
            stopping = true;
        }
        ready.notify_all();
        workers.clear(); // joined before the rest goes
    }

    std::string source;
    QFile file;
    std::size_t blockBytes = 0;
    FileText buffer; ///< text read and not parsed yet (starts at a line)
    bool atEnd = false;
    bool started = false;
    std::optional<CsvParser> parser; ///< the file's parser, carried past every block
    std::vector<std::size_t> counts; ///< edges per channel so far

    std::size_t firstBlock = 0; ///< whole lines of the first block (metadata and header in it)

    // Blocks parsed on `threads` workers, delivered in file order by next(). The file, the
    // buffer and the fields below are the mutex's; a worker reads its block under it (in file
    // order) and parses it outside.
    int threads = 1;
    std::optional<CsvParser> blankPart; ///< copied by each worker (read only once made)
    std::mutex mutex;
    std::condition_variable ready;
    std::map<std::uint64_t, std::unique_ptr<Part>> parsed;
    std::vector<FileText> spare; ///< texts of delivered blocks, their memory reused
    std::uint64_t nextBlock = 0; ///< the next block a worker takes
    std::uint64_t delivered = 0; ///< blocks next() gave out
    bool readDone = false;       ///< a worker took the end of the file (or a read error)
    bool stopping = false;
    FileText lastText; ///< a block the file's parser read itself (it views the text)
    std::vector<std::size_t> index;
    std::vector<std::jthread> workers; ///< last: joined first

    /// Appends what the next read(2) gives: up to `least` bytes in the buffer and 64 KiB more
    /// (so that a block's last line is mostly read with it and little is left over for the next
    /// block to move, and small blocks do not cost a system call each); sets atEnd when nothing
    /// came.
    void readMore(std::size_t least)
    {
        const std::size_t ask =
            (least > buffer.used ? least - buffer.used : 0) + (std::size_t(64) << 10);
        const qint64 got = file.read(buffer.room(ask), static_cast<qint64>(ask));
        if (got < 0)
            throw InputError({source, 0, 0, {}},
                             "cannot read run file: " + file.errorString().toStdString());
        buffer.used += static_cast<std::size_t>(got);
        atEnd = got == 0;
    }

    /// Reads until the buffer holds a block: its whole lines up to the first line end at or
    /// past `least` bytes (more when a line is longer), or the rest of the file; its length.
    std::size_t fill(std::size_t least)
    {
        while (true) {
            if (buffer.used >= least) {
                const std::size_t nl = buffer.view().find('\n', least - 1);
                if (nl != std::string::npos)
                    return nl + 1;
            }
            if (atEnd)
                return buffer.used;
            readMore(least);
        }
    }

    /// Reads to the end of the header line (the first line after a byte-order mark that is
    /// neither blank nor a comment, as the parser's preamble finds it); returns that end, or
    /// the buffer's length when the file has no such line.
    std::size_t readToHeader()
    {
        std::size_t at = 0;
        while (true) {
            if (at == 0 && buffer.used < 3 && !atEnd) {
                readMore(0); // the byte-order mark is whole before it is looked for
                continue;
            }
            const std::string_view text = buffer.view();
            if (at == 0 && text.starts_with("\xEF\xBB\xBF"))
                at = 3;
            const std::size_t nl = text.find('\n', at);
            if (nl == std::string::npos) {
                if (atEnd)
                    return buffer.used;
                readMore(0);
                continue;
            }
            const std::string_view line = trimmed(text.substr(at, nl - at));
            if (!line.empty() && line.front() != '#')
                return nl + 1;
            at = nl + 1;
        }
    }

    /// The next block of whole lines out of the buffer into `text` (whose memory is reused);
    /// empty at the end of the file.
    void takeBlock(FileText &text)
    {
        const std::size_t whole = fill(blockBytes);
        const std::size_t rest = buffer.used - whole; // a part of a line
        text.used = 0;
        std::memcpy(text.room(rest), buffer.bytes.data() + whole, rest);
        text.used = rest;
        std::swap(buffer, text);
        text.used = whole;
    }

    /// A worker: takes the next block while fewer than two per worker wait for next(), parses it.
    void work()
    {
        while (true) {
            auto part = std::make_unique<Part>();
            std::uint64_t block = 0;
            {
                std::unique_lock lock(mutex);
                ready.wait(lock, [&] {
                    return stopping || readDone ||
                           nextBlock < delivered + 2 * static_cast<std::uint64_t>(threads);
                });
                if (stopping || readDone)
                    return;
                block = nextBlock++;
                if (!spare.empty()) {
                    part->text = std::move(spare.back());
                    spare.pop_back();
                }
                try {
                    takeBlock(part->text);
                    part->end = part->text.used == 0;
                } catch (...) {
                    part->failure = std::current_exception();
                    part->end = true;
                }
                readDone = part->end;
            }
            if (!part->end) {
                try {
                    part->parser.emplace(*blankPart);
                    part->parser->readPulseBlock(part->text.view());
                } catch (...) {
                    part->failure = std::current_exception();
                }
            }
            {
                const std::lock_guard lock(mutex);
                parsed.emplace(block, std::move(part));
            }
            ready.notify_all();
        }
    }

    /// The next block in file order from the workers; the file's parser goes on past it (or,
    /// when the block's own parse failed or its edges do not go on from the block before, reads
    /// it itself, which reports the first problem with its line). Its edges per channel into the
    /// file parser's channels; false at the end of the file.
    bool nextParsed()
    {
        std::unique_ptr<Part> part;
        {
            std::unique_lock lock(mutex);
            ready.wait(lock, [&] { return parsed.contains(delivered); });
            const auto it = parsed.find(delivered);
            part = std::move(it->second);
            parsed.erase(it);
            ++delivered;
        }
        ready.notify_all();
        if (part->end) {
            if (part->failure)
                std::rethrow_exception(part->failure);
            return false;
        }
        std::vector<PulseChannel> &pulses = parser->run().pulses;
        if (!part->failure && parser->acceptPulseBlock(*part->parser, index)) {
            for (PulseChannel &c : pulses)
                c.edges_s.clear();
            std::vector<PulseChannel> &own = part->parser->run().pulses;
            for (std::size_t k = 0; k < own.size(); ++k)
                pulses[index[k]].edges_s.swap(own[k].edges_s);
            const std::lock_guard lock(mutex);
            spare.push_back(std::move(part->text));
        } else {
            lastText = std::move(part->text);
            parser->readPulseBlock(lastText.view());
        }
        return true;
    }
};

PulseCsvReader::PulseCsvReader(const QString &path, std::size_t blockBytes, int threads)
    : m(std::make_unique<Impl>())
{
    m->source = path.toStdString();
    m->blockBytes = std::max<std::size_t>(blockBytes, 1);
    m->threads = std::max(1, threads);
    m->file.setFileName(path);
    if (!m->file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
        throw InputError({m->source, 0, 0, {}},
                         "cannot open run file: " + m->file.errorString().toStdString());
    if (m->file.size() == 0)
        throw InputError({m->source, 0, 0, {}}, "empty file (expected a run CSV v1 file)");
    // The first block holds the metadata and the header (and at least the bytes the parser
    // looks at for another encoding).
    m->firstBlock = m->fill(std::max({m->blockBytes, std::size_t(64), m->readToHeader()}));
    m->parser.emplace(m->buffer.view().substr(0, m->firstBlock), m->source);
    if (!m->parser->beginPulseBlocks())
        throw InputError({m->source, m->parser->headerLine(), 0, {}},
                         "not a pulse file: expected the header 'channel,edge_s'");
}

PulseCsvReader::~PulseCsvReader() = default;

const RunMetadata &PulseCsvReader::metadata() const
{
    return m->parser->run().metadata;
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
    bool more = true;
    if (!d.started) {
        // The first block: its rows after the header, in the text the header was read from.
        d.started = true;
        d.parser->readPulseBlock(std::nullopt);
        d.buffer.drop(d.firstBlock);
        if (d.threads > 1) {
            d.blankPart.emplace(d.parser->pulseBlockPart());
            for (int t = 0; t < d.threads; ++t)
                d.workers.emplace_back([&d] { d.work(); });
        }
    } else if (d.threads > 1) {
        more = d.nextParsed();
    } else {
        const std::size_t whole = d.fill(d.blockBytes);
        more = whole > 0;
        if (more) {
            d.parser->readPulseBlock(d.buffer.view().substr(0, whole));
            d.buffer.drop(whole);
        }
    }
    if (!more) {
        if (pulses.empty())
            throw InputError({d.source, d.parser->headerLine(), 0, {}},
                             "header only: no data rows after the header");
        for (std::size_t k = 0; k < pulses.size(); ++k)
            if (d.counts[k] < 2)
                throw InputError({d.source, 0, 0, pulses[k].name},
                                 "expected at least 2 pulse edges");
        return false;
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

namespace {

using detail::runcsv::lineFeeds64;
using detail::runcsv::RowPrefix;

/// countRows() over the lines that start in bytes [from, to) of `path`: read in blocks with the
/// longest prefix's length read beyond each, so that a line starting in the block is compared
/// whole.
void countRange(const QString &path, const std::vector<RowPrefix> &prefixes, qint64 from, qint64 to,
                qint64 blockBytes, std::vector<std::uint64_t> &counts, const std::stop_token &stop)
{
    QFile file(path);
    const auto cannot = [&] {
        throw InputError({path.toStdString(), 0, 0, {}},
                         "cannot read run file: " + file.errorString().toStdString());
    };
    if (!file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
        cannot();
    std::size_t longest = 8;
    for (const RowPrefix &p : prefixes)
        longest = std::max(longest, p.text.size());
    // Not a std::string: resizing would zero it for every block.
    const std::size_t capacity =
        static_cast<std::size_t>(std::min(blockBytes, to - from)) + longest;
    const auto buffer = std::make_unique_for_overwrite<char[]>(capacity + 8);
    // A line starts at s when s is 0 or byte s - 1 is a line feed.
    bool lineStarts = from == 0;
    if (from > 0) {
        char before = 0;
        if (!file.seek(from - 1) || file.read(&before, 1) != 1)
            cannot();
        lineStarts = before == '\n';
    }
    for (qint64 block = from; block < to && !stop.stop_requested(); block += blockBytes) {
        const auto inBlock = static_cast<std::size_t>(std::min(blockBytes, to - block));
        if (!file.seek(block))
            cannot();
        const qint64 read = file.read(buffer.get(), static_cast<qint64>(inBlock + longest));
        if (read < 0)
            cannot();
        const auto got = static_cast<std::size_t>(read);
        std::memset(buffer.get() + got, 0, 8);
        const char *const text = buffer.get();
        const std::size_t scan = std::min(inBlock, got);
        const auto count = [&](std::size_t at) {
            for (std::size_t k = 0; k < prefixes.size(); ++k)
                if (prefixes[k].starts(text + at, got - at)) {
                    ++counts[k];
                    return;
                }
        };
        if (lineStarts && scan > 0)
            count(0);
        // The line feeds 64 bytes at a time (one compare and a bit mask: the scan costs far
        // less than the rows), then a line start after each.
        std::size_t base = 0;
        for (; base + 64 <= scan; base += 64)
            for (std::uint64_t hits = lineFeeds64(text + base); hits != 0; hits &= hits - 1) {
                const std::size_t i = base + static_cast<std::size_t>(std::countr_zero(hits));
                if (i + 1 < scan)
                    count(i + 1);
            }
        for (std::size_t i = base; i < scan; ++i)
            if (text[i] == '\n' && i + 1 < scan)
                count(i + 1);
        // A line start at the block's end is the next block's first byte.
        lineStarts = scan > 0 && text[scan - 1] == '\n';
    }
}

} // namespace

std::vector<std::uint64_t> PulseCsvReader::countRows(const QString &path,
                                                     const std::vector<std::string> &channels,
                                                     int threads, std::size_t blockBytes,
                                                     const std::stop_token &stop)
{
    const auto block = static_cast<qint64>(std::max<std::size_t>(blockBytes, 1));
    std::vector<RowPrefix> prefixes;
    for (const std::string &c : channels)
        prefixes.emplace_back(c + ",");
    const qint64 size = QFileInfo(path).size();
    // A range per thread, at least a block each.
    const qint64 parts = std::clamp<qint64>(size / block, 1, std::max(1, threads));
    std::vector<std::vector<std::uint64_t>> counts(static_cast<std::size_t>(parts),
                                                   std::vector<std::uint64_t>(channels.size(), 0));
    detail::parallelFor(counts.size(), static_cast<int>(parts), [&](std::size_t p) {
        const auto at = static_cast<qint64>(p);
        countRange(path, prefixes, size * at / parts, size * (at + 1) / parts, block, counts[p],
                   stop);
    });
    for (std::size_t p = 1; p < counts.size(); ++p)
        for (std::size_t k = 0; k < channels.size(); ++k)
            counts[0][k] += counts[p][k];
    return counts[0];
}

} // namespace torsion::core
