#pragma once
// The run CSV v1 parser (io area, not installed): one class over a buffer of the file's text,
// used by readRunCsv() on the whole (mapped) file and by PulseCsvReader block by block.

#include <torsion/core/Error.h>
#include <torsion/core/io/Run.h>

#include "LineEnds.h"
#include "NumberText.h"
#include "PulseRowScan.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace torsion::core::detail::runcsv {

using detail::trimmed;

inline constexpr std::string_view kVersionKey = "torsionbench-run";

inline std::string quoted(std::string_view s)
{
    constexpr std::size_t maxShown = 40;
    std::string out(1, '\'');
    out.append(s.substr(0, maxShown));
    out.append(s.size() > maxShown ? "...'" : "'");
    return out;
}

/// The lone-CR scan of a text larger than twice this is split into ranges of at least this size,
/// one per core.
inline constexpr std::size_t kChunkBytes = 8u << 20;

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}

/// Whether the bytes at p start with `name`: a loop inlined into the row loop (a channel name is
/// a few bytes, compared on every row, where a call to memcmp costs more than the comparison).
inline bool sameBytes(const char *p, const std::string &name)
{
    for (std::size_t i = 0; i < name.size(); ++i)
        if (p[i] != name[i])
            return false;
    return true;
}

/// A NUL among a text's first this many bytes marks it as UTF-16/UTF-32 or binary.
inline constexpr std::size_t kEncodingProbeBytes = 64;

/// Streaming parser over one in-memory buffer. Keeps a line counter for messages and never
/// allocates per cell: numbers go straight from the buffer through std::from_chars into the
/// destination vectors.
class CsvParser
{
public:
    CsvParser(std::string_view text, const std::string &source) : m_text(text), m_source(source) {}

    Run parse()
    {
        checkEncoding();
        m_run.metadata.setSourceFile(m_source);
        reportingLoneCr([&] {
            readPreamble();
            if (m_header.empty())
                fail(0, {}, "empty file (expected '# key: value' lines, a header row and data)");
            if (m_header.size() == 2 && m_header[0] == "channel" && m_header[1] == "edge_s")
                readPulseRowsOneThread();
            else
                readSampledRows();
            m_run.validate();
        });
        return std::move(m_run);
    }

private:
    [[noreturn]] void fail(std::int64_t column, std::string field, const std::string &msg) const
    {
        throw InputError({m_source, m_line, column, std::move(field)}, msg);
    }

    void checkEncoding()
    {
        const auto *b = reinterpret_cast<const unsigned char *>(m_text.data());
        const std::size_t n = m_text.size();
        if (n >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
            throw InputError({m_source, 1, 0, {}},
                             "UTF-16/UTF-32 encoded file (byte-order mark found); run CSV must "
                             "be UTF-8 or ASCII");
        if (n >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
            m_pos = 3;
        // UTF-16 without a byte-order mark has a NUL in every other byte of ASCII text.
        const std::size_t probe = std::min(n, kEncodingProbeBytes);
        if (std::memchr(m_text.data(), '\0', probe) != nullptr)
            throw InputError({m_source, 1, 0, {}},
                             "NUL bytes found: the file looks UTF-16/UTF-32 encoded or binary; "
                             "run CSV must be UTF-8 or ASCII text");
    }

    // A lone CR (LineEnds.h) is reported as the problem of its line, before any other problem
    // of that line, and a file's problems in file order (as a reader of blocks sees them). The
    // rows are not scanned for it ahead of the parse: the row parsers never step over a lone CR
    // (a name or a number ends at a CR, a row's end wants LF after it), so one in a row is
    // always a parse error of its line, and reportingLoneCr() reports the CR instead. The lines
    // read without the row parsers (the preamble, comment rows) are scanned as they are read.

    [[noreturn]] void loneCrError(const char *p) const
    {
        const LoneCr at = locateLoneCr(m_text, p, m_textFirstLine);
        throw InputError({m_source, at.line, at.column, {}},
                         "carriage return (CR) without a line feed: expected LF or CRLF line "
                         "ends (a file with classic Mac CR line ends must be converted)");
    }

    /// Runs `read` (a parse of this text, which may only have checked the lines it skipped for
    /// a lone CR); when it throws, a lone CR on or before the line of its error (anywhere, for
    /// an error of no line) is reported instead.
    template <class Read> void reportingLoneCr(Read &&read)
    {
        try {
            read();
        } catch (const InputError &e) {
            const char *p = firstLoneCr(m_text, kChunkBytes);
            if (p && (e.location().line <= 0 ||
                      locateLoneCr(m_text, p, m_textFirstLine).line <= e.location().line))
                loneCrError(p);
            throw;
        }
    }

    /// For lines the row parsers do not read (the lines before are known to have no lone CR).
    void requireNoLoneCr(const char *from, const char *to) const
    {
        if (const char *p = firstLoneCr(m_text, from, to))
            loneCrError(p);
    }

    /// Metadata and column names are UTF-8; a Latin-1 / Windows-1252 byte would become a
    /// replacement character or garbage downstream.
    void requireUtf8(std::string_view text, std::string field) const
    {
        const auto *b = reinterpret_cast<const unsigned char *>(text.data());
        const std::size_t n = text.size();
        for (std::size_t i = 0; i < n;) {
            const unsigned char c = b[i];
            if (c == 0)
                fail(0, std::move(field), "NUL byte in a text line: expected UTF-8 text");
            std::size_t len = 0;
            if (c < 0x80)
                len = 1;
            else if (c >= 0xC2 && c <= 0xDF)
                len = 2;
            else if (c >= 0xE0 && c <= 0xEF)
                len = 3;
            else if (c >= 0xF0 && c <= 0xF4)
                len = 4;
            bool ok = len > 0 && i + len <= n;
            for (std::size_t k = 1; ok && k < len; ++k)
                ok = (b[i + k] & 0xC0) == 0x80;
            // Overlong 3/4-byte forms, UTF-16 surrogates and code points above U+10FFFF.
            if (ok && len == 3)
                ok = !(c == 0xE0 && b[i + 1] < 0xA0) && !(c == 0xED && b[i + 1] >= 0xA0);
            if (ok && len == 4)
                ok = !(c == 0xF0 && b[i + 1] < 0x90) && !(c == 0xF4 && b[i + 1] >= 0x90);
            if (!ok)
                fail(0, std::move(field),
                     "invalid UTF-8 byte 0x" + hexByte(c) +
                         " (the file looks Latin-1/Windows-1252 encoded): run CSV must be UTF-8; "
                         "re-save the file as UTF-8");
            i += len;
        }
    }

    static std::string hexByte(unsigned char c)
    {
        static constexpr char digits[] = "0123456789ABCDEF";
        return {digits[c >> 4], digits[c & 0xF]};
    }

    /// Next line without its terminator ('\n' or "\r\n"); false at the end of the buffer.
    bool nextLine(std::string_view &line)
    {
        if (m_pos >= m_text.size())
            return false;
        const char *start = m_text.data() + m_pos;
        const std::size_t remaining = m_text.size() - m_pos;
        const void *nl = std::memchr(start, '\n', remaining);
        const std::size_t len =
            nl ? static_cast<std::size_t>(static_cast<const char *>(nl) - start) : remaining;
        m_pos += len + (nl ? 1 : 0);
        line = std::string_view(start, len);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        ++m_line;
        return true;
    }

    void readPreamble()
    {
        std::string_view line;
        while (nextLine(line)) {
            const std::string_view t = trimmed(line);
            if (t.empty())
                continue;
            if (t.front() == '#') {
                readMetadataLine(t.substr(1));
                continue;
            }
            requireUtf8(t, {});
            splitHeader(t);
            m_headerLine = m_line;
            requireNoLoneCr(m_text.data(), m_text.data() + m_pos);
            return;
        }
    }

    void readMetadataLine(std::string_view body)
    {
        const std::size_t colon = body.find(':');
        if (colon == std::string_view::npos)
            return; // a free comment line
        const std::string_view key = trimmed(body.substr(0, colon));
        const std::string_view value = trimmed(body.substr(colon + 1));
        if (key == kVersionKey) {
            if (value != "1")
                fail(0, std::string(kVersionKey),
                     "unsupported run CSV version " + quoted(value) + " (this reader knows 1)");
            return;
        }
        if (key.empty())
            fail(0, {}, "metadata line without a key (expected '# key: value')");
        requireUtf8(key, {});
        requireUtf8(value, std::string(key));
        m_run.metadata.set(key, value, m_line);
    }

    void splitHeader(std::string_view t)
    {
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = t.find(',', start);
            const std::string_view name =
                trimmed(t.substr(start, comma == std::string_view::npos ? t.npos : comma - start));
            m_header.emplace_back(name);
            if (comma == std::string_view::npos)
                break;
            start = comma + 1;
        }
    }

    /// Parses one number starting at m_pos and leaves m_pos on the character after it and any
    /// trailing blanks. Errors name the cell.
    double parseCell(std::int64_t column)
    {
        const char *const end = m_text.data() + m_text.size();
        const char *p = m_text.data() + m_pos;
        while (p < end && isBlank(*p))
            ++p;
        const char *numStart = p;
        if (p < end && *p == '+')
            ++p;
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(p, end, v, std::chars_format::general);
        const char *q = ptr;
        while (q < end && isBlank(*q))
            ++q;
        const bool atDelimiter = q == end || *q == ',' || *q == '\n' || *q == '\r';
        if (ec != std::errc() || !atDelimiter || ptr == p)
            cellError(column, numStart, ec == std::errc::result_out_of_range && atDelimiter);
        // from_chars accepts nan/inf spellings: refuse them instead of storing a non-number.
        const char lead = (*p == '-' && p + 1 < end) ? p[1] : *p;
        if (lead == 'n' || lead == 'N' || lead == 'i' || lead == 'I')
            fail(column, m_header[static_cast<std::size_t>(column - 1)],
                 "expected a finite number, found " + quoted(cellText(numStart)));
        m_pos = static_cast<std::size_t>(q - m_text.data());
        return v;
    }

    std::string_view cellText(const char *start) const
    {
        const char *end = m_text.data() + m_text.size();
        const char *q = start;
        while (q < end && *q != ',' && *q != '\n' && *q != '\r')
            ++q;
        return trimmed(std::string_view(start, static_cast<std::size_t>(q - start)));
    }

    [[noreturn]] void cellError(std::int64_t column, const char *start, bool outOfRange) const
    {
        const std::string_view cell = cellText(start);
        const std::string field = m_header[static_cast<std::size_t>(column - 1)];
        if (outOfRange)
            fail(column, field,
                 "number out of range for a double (magnitude above 1.8e308, or non-zero "
                 "below 4.9e-324): " +
                     quoted(cell));
        if (cell.empty())
            fail(column, field, "expected a number, found an empty cell");
        fail(column, field, "expected a number ('.' decimal point), found " + quoted(cell));
    }

    /// After the last cell of a row: consume the line terminator, or report a ragged row.
    void endRow(std::size_t columns)
    {
        const char *const end = m_text.data() + m_text.size();
        const char *p = m_text.data() + m_pos;
        if (p < end && *p == '\r')
            ++p;
        if (p < end && *p != '\n') {
            fail(static_cast<std::int64_t>(columns + 1), {},
                 "expected " + std::to_string(columns) + " columns as in the header (line " +
                     std::to_string(m_headerLine) +
                     "), found more (a decimal comma? numbers need a '.' decimal point)");
        }
        m_pos = static_cast<std::size_t>(p - m_text.data()) + (p < end ? 1 : 0);
    }

    /// A data row whose first cell is a spreadsheet error value ("#N/A,0.75") starts with '#'
    /// but is not a comment: skipping it would silently drop a sample.
    void rejectSpreadsheetError(const char *q, const char *end) const
    {
        static constexpr std::string_view errors[] = {"#N/A",  "#NA",    "#VALUE!", "#DIV/0!",
                                                      "#REF!", "#NAME?", "#NUM!",   "#NULL!"};
        const char *cellEnd = q;
        while (cellEnd < end && *cellEnd != ',' && *cellEnd != '\n' && *cellEnd != '\r')
            ++cellEnd;
        if (cellEnd == end || *cellEnd != ',')
            return; // no second cell: a comment line
        const std::string_view cell =
            trimmed(std::string_view(q, static_cast<std::size_t>(cellEnd - q)));
        for (const std::string_view e : errors)
            if (cell == e)
                fail(1, m_header.empty() ? std::string() : m_header.front(),
                     "expected a number, found the spreadsheet error value " + quoted(cell));
    }

    /// Skips blank and '#' lines before a data row; false at the end of the buffer.
    bool startRow()
    {
        while (m_pos < m_text.size()) {
            ++m_line;
            const char *p = m_text.data() + m_pos;
            const char *const end = m_text.data() + m_text.size();
            const char *q = p;
            while (q < end && isBlank(*q))
                ++q;
            if (q < end && *q == '#') {
                rejectSpreadsheetError(q, end);
                const auto *nl = static_cast<const char *>(
                    std::memchr(q, '\n', static_cast<std::size_t>(end - q)));
                requireNoLoneCr(q, nl ? nl : end);
                m_pos = nl ? static_cast<std::size_t>(nl - m_text.data()) + 1 : m_text.size();
                continue;
            }
            if (q < end && *q == '\r')
                ++q;
            if (q == end) {
                m_pos = m_text.size();
                return false;
            }
            if (*q == '\n') {
                m_pos = static_cast<std::size_t>(q - m_text.data()) + 1;
                continue;
            }
            return true;
        }
        return false;
    }

    /// Rows left, estimated from the mean length of the next (up to) 1000 lines plus 10 %: a
    /// full counting pass would cost as much as a fifth of the parse.
    std::size_t estimateRows() const
    {
        const char *p = m_text.data() + m_pos;
        const char *const end = m_text.data() + m_text.size();
        std::size_t lines = 0;
        const char *q = p;
        while (lines < 1000 && q < end) {
            const void *nl = std::memchr(q, '\n', static_cast<std::size_t>(end - q));
            if (!nl)
                break;
            q = static_cast<const char *>(nl) + 1;
            ++lines;
        }
        if (q >= end || lines == 0)
            return lines + 1;
        const double perLine = static_cast<double>(q - p) / static_cast<double>(lines);
        return static_cast<std::size_t>(1.1 * static_cast<double>(end - p) / perLine) + 16;
    }

    void readSampledRows()
    {
        const std::size_t columns = m_header.size();
        std::vector<std::vector<double> *> targets(columns, nullptr);
        std::size_t timeColumn = columns;
        m_run.sampled.reserve(columns);
        for (std::size_t c = 0; c < columns; ++c) {
            const std::string &name = m_header[c];
            const auto column = static_cast<std::int64_t>(c + 1);
            if (name.empty())
                fail(column, {}, "empty column name in the header");
            if (std::count(m_header.begin(), m_header.begin() + static_cast<std::ptrdiff_t>(c),
                           name) > 0)
                fail(column, name, "duplicated column name");
            if (name == "time_s") {
                timeColumn = c;
                continue;
            }
            SampledChannel channel;
            if (!splitChannelColumn(name, channel))
                fail(column, name,
                     "unknown column: expected time_s or <channel>_<unit> with unit rad "
                     "(displacement), rad_s (speed) or rpm, separated by ','; a pulse file has "
                     "the header 'channel,edge_s'");
            for (const SampledChannel &other : m_run.sampled)
                if (other.name == channel.name)
                    fail(column, name, "channel '" + channel.name + "' appears twice");
            m_run.sampled.push_back(std::move(channel));
        }
        if (timeColumn == columns)
            fail(0, "time_s",
                 "missing time_s column in the header (expected time_s,<channel>_<unit>,... "
                 "separated by ','" +
                     std::string(columns == 1 && m_header[0].find(';') != std::string::npos
                                     ? "; this header uses ';'"
                                     : "") +
                     ")");
        if (m_run.sampled.empty())
            fail(0, {}, "no channel columns besides time_s");
        for (std::size_t c = 0, k = 0; c < columns; ++c)
            targets[c] = c == timeColumn ? &m_run.time_s : &m_run.sampled[k++].values;

        const std::size_t rows = estimateRows();
        for (auto *t : targets)
            t->reserve(rows);

        double lastTime = -std::numeric_limits<double>::infinity();
        std::int64_t lastTimeLine = 0;
        while (startRow()) {
            for (std::size_t c = 0; c < columns; ++c) {
                if (c > 0) {
                    const char ch = m_pos < m_text.size() ? m_text[m_pos] : '\n';
                    if (ch != ',')
                        fail(static_cast<std::int64_t>(c + 1), m_header[c],
                             "expected " + std::to_string(columns) +
                                 " columns as in the header (line " + std::to_string(m_headerLine) +
                                 "), found " + std::to_string(c));
                    ++m_pos;
                }
                const double v = parseCell(static_cast<std::int64_t>(c + 1));
                if (c == timeColumn) {
                    if (!(v > lastTime)) {
                        const auto col = static_cast<std::int64_t>(c + 1);
                        if (v == lastTime)
                            fail(col, "time_s",
                                 "duplicated time stamp " + detail::formatDouble(v) +
                                     " (also on line " + std::to_string(lastTimeLine) +
                                     "): expected strictly increasing time");
                        fail(col, "time_s",
                             "time stamp " + detail::formatDouble(v) + " is before " +
                                 detail::formatDouble(lastTime) + " on line " +
                                 std::to_string(lastTimeLine) +
                                 ": expected strictly increasing time");
                    }
                    lastTime = v;
                    lastTimeLine = m_line;
                }
                targets[c]->push_back(v);
            }
            endRow(columns);
        }
        if (m_run.time_s.empty())
            throw InputError({m_source, m_headerLine, 0, {}},
                             "header only: no data rows after the header");
        if (m_run.time_s.size() < 2)
            throw InputError({m_source, m_line, 0, "time_s"},
                             "only one data row: expected at least 2 samples");
    }

    static bool splitChannelColumn(const std::string &name, SampledChannel &channel)
    {
        static constexpr std::pair<std::string_view, SampledQuantity> units[] = {
            {"_rad_s", SampledQuantity::Speed_rad_s},
            {"_rpm", SampledQuantity::Speed_rpm},
            {"_rad", SampledQuantity::Displacement_rad},
        };
        for (const auto &[suffix, quantity] : units) {
            if (name.size() > suffix.size() &&
                std::string_view(name).substr(name.size() - suffix.size()) == suffix) {
                channel.name = name.substr(0, name.size() - suffix.size());
                channel.quantity = quantity;
                return true;
            }
        }
        return false;
    }

    /// Slow path of a pulse row: reads the channel name cell up to its comma, finds the
    /// channel or adds a new one. Returns the position of the comma.
    const char *newChannelRow(const char *p, const char *end, std::size_t rows, std::size_t &index)
    {
        const char *q = p;
        while (q < end && *q != ',' && *q != '\n' && *q != '\r')
            ++q;
        const std::string_view name = trimmed(std::string_view(p, static_cast<std::size_t>(q - p)));
        if (q == end || *q != ',')
            fail(2, "edge_s", "expected 2 columns (channel,edge_s), found 1");
        if (name.empty())
            fail(1, "channel", "expected a channel name, found an empty cell");
        for (std::size_t k = 0; k < m_run.pulses.size(); ++k) {
            if (m_run.pulses[k].name == name) { // known name with blanks around it
                index = k;
                return q;
            }
        }
        double dummy = 0.0;
        if (detail::parseDouble(name, dummy) == detail::NumberStatus::Ok)
            fail(1, "channel", "expected a channel name, found the number " + quoted(name));
        m_run.pulses.push_back({std::string(name), {}});
        // casing and ring share the rows; further channels (tacho) grow on demand.
        if (m_run.pulses.size() <= 2)
            m_run.pulses.back().edges_s.reserve(rows / 2 + 1);
        m_last.push_back({-std::numeric_limits<double>::infinity(), 0});
        index = m_run.pulses.size() - 1;
        return q;
    }

    void readPulseRowsOneThread(bool requireRows = true)
    {
        const std::size_t rows = m_rowsHint > 0 ? m_rowsHint : estimateRows();
        std::size_t currentIndex = 0;
        // The plain rows are read ahead (PulseRowScan.h), the others here; a text whose rows
        // the scan keeps declining (long names, blanks in the cells) is left to this loop.
        int declined = 0;
        while (true) {
            if (declined < 16) {
                const std::size_t from = m_pos;
                m_pos = readPlainPulseRows(m_text, m_pos, m_run.pulses, m_last, m_line);
                declined = m_pos == from ? declined + 1 : 0;
            }
            if (!startRow())
                break;
            const char *const end = m_text.data() + m_text.size();
            const char *p = m_text.data() + m_pos;
            // Fast path: the row starts with a known channel name and a comma (rows of the
            // channels usually alternate, so try them all; there are only a few).
            const char *q = nullptr;
            const std::size_t channels = m_run.pulses.size();
            for (std::size_t j = 0, k = currentIndex; j < channels && !q; ++j, ++k) {
                if (k >= channels)
                    k = 0;
                const std::string &known = m_run.pulses[k].name;
                if (static_cast<std::size_t>(end - p) > known.size() && p[known.size()] == ',' &&
                    sameBytes(p, known)) {
                    q = p + known.size();
                    currentIndex = k;
                }
            }
            if (!q)
                q = newChannelRow(p, end, rows, currentIndex);
            PulseChannel *current = &m_run.pulses[currentIndex];
            m_pos = static_cast<std::size_t>(q - m_text.data()) + 1;
            const double t = parseCell(2);
            LastEdge &l = m_last[currentIndex];
            if (!(t > l.time)) {
                if (t == l.time)
                    fail(2, "edge_s",
                         "duplicated edge time " + detail::formatDouble(t) + " of channel '" +
                             current->name + "' (also on line " + std::to_string(l.line) +
                             "): expected strictly increasing edge times per channel");
                fail(2, "edge_s",
                     "edge time " + detail::formatDouble(t) + " of channel '" + current->name +
                         "' is before " + detail::formatDouble(l.time) + " on line " +
                         std::to_string(l.line) +
                         ": expected strictly increasing edge times per channel");
            }
            l = {t, m_line};
            current->edges_s.push_back(t);
            endRow(2);
        }
        if (requireRows && m_run.pulses.empty())
            throw InputError({m_source, m_headerLine, 0, {}},
                             "header only: no data rows after the header");
    }

    std::string_view m_text;
    const std::string &m_source;
    std::size_t m_pos = 0;
    std::int64_t m_line = 0;
    std::int64_t m_headerLine = 0;
    std::vector<std::string> m_header;
    Run m_run;
    std::vector<LastEdge> m_last;     ///< per pulse channel: its last edge and line
    std::int64_t m_textFirstLine = 1; ///< line number of m_text's first line
    std::size_t m_rowsHint = 0;       ///< rows to reserve for; 0 = estimated from the text

public:
    // A pulse file read block by block (PulseCsvReader): the same parser goes on from block to
    // block with its line count, header, channels and their last edges.

    /// The first block (whole lines): encoding, metadata and header; false when the header is
    /// not the pulse layout. Its pulse rows are then read by nextBlock(-).
    bool beginPulseBlocks()
    {
        checkEncoding();
        m_run.metadata.setSourceFile(m_source);
        reportingLoneCr([&] {
            readPreamble();
            if (m_header.empty())
                fail(0, {}, "empty file (expected '# key: value' lines, a header row and data)");
        });
        return m_header.size() == 2 && m_header[0] == "channel" && m_header[1] == "edge_s";
    }
    /// Reads the pulse rows of `block` (whole lines; the first block again after
    /// beginPulseBlocks(), empty to read on from where that stopped).
    void readPulseBlock(std::optional<std::string_view> block)
    {
        if (block) {
            m_text = *block;
            m_pos = 0;
            m_textFirstLine = m_line + 1;
        }
        for (PulseChannel &c : m_run.pulses)
            c.edges_s.clear();
        reportingLoneCr([&] { readPulseRowsOneThread(false); });
    }
    [[nodiscard]] Run &run() { return m_run; }
    [[nodiscard]] std::int64_t headerLine() const { return m_headerLine; }
    /// Where the rows start after beginPulseBlocks(): the offset in the first block.
    [[nodiscard]] std::size_t position() const { return m_pos; }

    // A pulse file read in chunks, each chunk piece by piece through a buffer of its own
    // (PulseCsvChunks): a part per chunk keeps its edges from piece to piece, and the parser
    // that read the header joins the parts.

    void setRowsHint(std::size_t rows) { m_rowsHint = rows; }
    /// Appends the pulse rows of `piece` (whole lines) to those read before. Line numbers are
    /// the chunk's own: a problem is for the whole-file parse to report.
    void appendPulsePiece(std::string_view piece)
    {
        m_text = piece;
        m_pos = 0;
        readPulseRowsOneThread(false);
    }
    /// This parser gets the parts' channels in file order (a channel first seen in a later part
    /// comes after the earlier ones); false (its channels then undefined) when a channel's times
    /// do not increase across a seam.
    [[nodiscard]] bool joinParts(std::vector<CsvParser> &parts)
    {
        std::vector<PulseChannel> &out = m_run.pulses;
        out = std::move(parts[0].m_run.pulses);
        // The seams are checked first; then each channel's pieces are appended on a thread of
        // its own (the copy is mostly the first touch of the room reserved, which the kernel
        // zeroes).
        std::vector<std::vector<const std::vector<double> *>> pieces(out.size());
        std::vector<double> last(out.size(), -std::numeric_limits<double>::infinity());
        for (std::size_t k = 0; k < out.size(); ++k)
            if (!out[k].edges_s.empty())
                last[k] = out[k].edges_s.back();
        for (std::size_t c = 1; c < parts.size(); ++c) {
            for (PulseChannel &channel : parts[c].m_run.pulses) {
                const auto it = std::find_if(out.begin(), out.end(), [&](const PulseChannel &o) {
                    return o.name == channel.name;
                });
                const auto k = static_cast<std::size_t>(it - out.begin());
                if (it == out.end()) {
                    out.push_back(std::move(channel));
                    pieces.emplace_back();
                    last.push_back(out.back().edges_s.back());
                    continue;
                }
                if (channel.edges_s.empty())
                    continue;
                if (!(channel.edges_s.front() > last[k]))
                    return false;
                pieces[k].push_back(&channel.edges_s);
                last[k] = channel.edges_s.back();
            }
        }
        const auto append = [&](std::size_t k) {
            for (const std::vector<double> *piece : pieces[k])
                out[k].edges_s.insert(out[k].edges_s.end(), piece->begin(), piece->end());
        };
        std::vector<std::jthread> threads;
        for (std::size_t k = 1; k < out.size(); ++k)
            if (!pieces[k].empty())
                threads.emplace_back(append, k);
        if (!out.empty())
            append(0);
        return true;
    }

    // Blocks read on other threads: a part parses one block on its own, then the parser that
    // read the blocks before goes on past it as if it had read it.

    /// A parser of the pulse rows of a block on its own (readPulseBlock() with the block):
    /// this one's header, no channels yet, lines counted from the block's first.
    [[nodiscard]] CsvParser pulseBlockPart() const
    {
        CsvParser part({}, m_source);
        part.m_header = m_header;
        part.m_headerLine = m_headerLine;
        return part;
    }
    /// Goes on past the block `part` (pulseBlockPart()) read: its lines, its channels (those
    /// not known yet after the others, in the block's order) and their last edges; `index[k]`
    /// gets the channel of the part's channel k. False, and nothing changed, when a channel's
    /// first edge in the block is not after its last one before: readPulseBlock() of the block
    /// then reports it with its line.
    [[nodiscard]] bool acceptPulseBlock(const CsvParser &part, std::vector<std::size_t> &index)
    {
        const std::vector<PulseChannel> &channels = part.m_run.pulses;
        index.assign(channels.size(), std::numeric_limits<std::size_t>::max());
        for (std::size_t k = 0; k < channels.size(); ++k) {
            for (std::size_t j = 0; j < m_run.pulses.size(); ++j)
                if (m_run.pulses[j].name == channels[k].name)
                    index[k] = j;
            if (index[k] < m_last.size() && !channels[k].edges_s.empty() &&
                !(channels[k].edges_s.front() > m_last[index[k]].time))
                return false;
        }
        for (std::size_t k = 0; k < channels.size(); ++k) {
            if (index[k] >= m_run.pulses.size()) {
                index[k] = m_run.pulses.size();
                m_run.pulses.push_back({channels[k].name, {}});
                m_last.push_back({});
            }
            m_last[index[k]] = {part.m_last[k].time, m_line + part.m_last[k].line};
        }
        m_line += part.m_line;
        return true;
    }
};

} // namespace torsion::core::detail::runcsv
