// Delimited text: the fast row count and the streaming row parser over the mapped file.
#include "DelimitedText.h"
#include "DelimitedTextSupport.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <tuple>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace torsion::core::detail {

using namespace delim;

// --- counting rows ---------------------------------------------------------------------------

void RowCounter::feed(std::string_view bytes)
{
    // rows = newlines - empty lines ("\n\n" and "\n\r\n" end an empty line) + an unterminated
    // last line. The first data line is never empty, so nothing before the first byte matters.
    const char *p = bytes.data();
    const char *const end = p + bytes.size();
#if defined(__SSE2__)
    const __m128i nlv = _mm_set1_epi8('\n');
    const __m128i crv = _mm_set1_epi8('\r');
    while (end - p >= 64) {
        std::uint64_t nl = 0, cr = 0;
        for (int k = 0; k < 4; ++k) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p + 16 * k));
            nl |= static_cast<std::uint64_t>(
                      static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, nlv))))
                  << (16 * k);
            cr |= static_cast<std::uint64_t>(
                      static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, crv))))
                  << (16 * k);
        }
        m_newlines += std::popcount(nl);
        // Byte j ends an empty line when j-1 is '\n', or j-1 is '\r' and j-2 is '\n'; bits 0
        // and 1 take the bytes before this block.
        const std::uint64_t nl1 = (nl << 1) | (m_prev1 == '\n' ? 1u : 0u);
        const std::uint64_t cr1 = (cr << 1) | (m_prev1 == '\r' ? 1u : 0u);
        const std::uint64_t nl2 =
            (nl << 2) | (m_prev1 == '\n' ? 2u : 0u) | (m_prev2 == '\n' ? 1u : 0u);
        m_empties += std::popcount(nl & (nl1 | (cr1 & nl2)));
        m_lineLength = nl ? std::countl_zero(nl) : m_lineLength + 64;
        m_prev2 = p[62];
        m_prev1 = p[63];
        p += 64;
    }
#endif
    for (; p < end; ++p) {
        if (*p == '\n') {
            ++m_newlines;
            if (m_prev1 == '\n' || (m_prev1 == '\r' && m_prev2 == '\n'))
                ++m_empties;
            m_lineLength = 0;
        } else {
            ++m_lineLength;
        }
        m_prev2 = m_prev1;
        m_prev1 = *p;
    }
}

std::int64_t RowCounter::rows() const
{
    // An unterminated last line is a row unless it is a lone CR.
    const bool lastRow = m_lineLength > 0 && !(m_lineLength == 1 && m_prev1 == '\r');
    return m_newlines - m_empties + (lastRow ? 1 : 0);
}

std::int64_t countDataRows(std::string_view text, std::size_t dataOffset)
{
    RowCounter counter;
    counter.feed(text.substr(std::min(dataOffset, text.size())));
    return counter.rows();
}

std::int64_t estimateDataRows(std::string_view text, std::size_t dataOffset)
{
    const std::string_view data = text.substr(std::min(dataOffset, text.size()));
    std::size_t pos = 0, lines = 0;
    while (lines < 1000 && pos < data.size()) {
        const void *nl = std::memchr(data.data() + pos, '\n', data.size() - pos);
        if (!nl)
            break;
        pos = static_cast<std::size_t>(static_cast<const char *>(nl) - data.data()) + 1;
        ++lines;
    }
    if (pos >= data.size() || lines == 0)
        return static_cast<std::int64_t>(lines + 1);
    const double perLine = static_cast<double>(pos) / static_cast<double>(lines);
    const auto estimate =
        static_cast<std::int64_t>(1.1 * static_cast<double>(data.size()) / perLine) + 16;
    // A row takes at least two bytes (a character and its line end).
    return std::min<std::int64_t>(estimate, static_cast<std::int64_t>(data.size() / 2 + 1));
}

// --- reading rows ----------------------------------------------------------------------------

namespace {

/// Characters of a decimal-comma number: 1 digits, signs, exponent; 2 the comma; 3 a point.
constexpr std::array<unsigned char, 256> kNumberChar = [] {
    std::array<unsigned char, 256> t{};
    for (const char c : std::string_view("0123456789+-eE"))
        t[static_cast<unsigned char>(c)] = 1;
    t[static_cast<unsigned char>(',')] = 2;
    t[static_cast<unsigned char>('.')] = 3;
    return t;
}();

/// Parses data rows. `Blanks`: fields separated by runs of blanks; `Comma`: decimal comma.
template <bool Blanks, bool Comma> class RowParser
{
public:
    RowParser(std::string_view text, const DelimitedLayout &layout, const std::vector<bool> &wanted,
              const std::string &file)
        : m_end(text.data() + text.size()), m_layout(layout), m_file(file),
          m_delim(layout.delimiter), m_columns(layout.columns.size()), m_first(m_columns),
          m_firstSet(m_columns, false), m_kinds(m_columns, Kind::Skip)
    {
        for (std::size_t c = 0; c < m_columns; ++c)
            if (c < wanted.size() && wanted[c] && !layout.columns[c].ignored)
                m_kinds[c] = layout.columns[c].dateTime ? Kind::DateTime : Kind::Number;
    }

    /// The date-time cells of the first row, to which date-time values are relative.
    void setFirstTimes(const std::vector<DateTimeCell> &first)
    {
        for (std::size_t c = 0; c < m_columns && c < first.size(); ++c) {
            m_first[c] = first[c];
            m_firstSet[c] = m_layout.columns[c].dateTime;
        }
    }
    [[nodiscard]] const std::vector<DateTimeCell> &firstTimes() const { return m_first; }

    /// Parses the row at `p` (line `line`); values of wanted columns go to sink(column, value).
    /// Returns the position after the line terminator.
    template <class Sink> const char *row(const char *p, std::int64_t line, Sink &&sink)
    {
        m_line = line;
        if constexpr (Blanks)
            p = skipBlanks(p);
        for (std::size_t c = 0; c < m_columns; ++c) {
            if (c > 0) {
                if constexpr (Blanks) {
                    if (atLineEnd(p))
                        shortRow(c);
                } else {
                    if (p < m_end && *p == m_delim)
                        ++p;
                    else if (atLineEnd(p))
                        shortRow(c);
                    else
                        unexpected(c, p);
                }
            }
            const Kind kind = m_kinds[c];
            if (kind == Kind::Skip) {
                p = skipField(p, c);
            } else if (kind == Kind::DateTime) {
                double v = 0.0;
                p = dateCell(p, c, v);
                sink(c, v);
            } else {
                double v = 0.0;
                p = numberCell(p, c, v);
                sink(c, v);
            }
        }
        return endRow(p);
    }

private:
    const char *skipBlanks(const char *p) const
    {
        if constexpr (Blanks) {
            while (p < m_end && isBlank(*p))
                ++p;
        } else {
            while (p < m_end && (*p == ' ' || (*p == '\t' && m_delim != '\t')))
                ++p;
        }
        return p;
    }

    bool atLineEnd(const char *p) const { return p >= m_end || *p == '\n' || *p == '\r'; }

    bool atFieldEnd(const char *p) const
    {
        if constexpr (Blanks)
            return atLineEnd(p) || isBlank(*p);
        else
            return atLineEnd(p) || *p == m_delim;
    }

    /// After a cell: blanks, then the delimiter or the line end must follow.
    const char *afterCell(const char *p, std::size_t c) const
    {
        if constexpr (!Blanks)
            if (p < m_end && (*p == m_delim || *p == '\n'))
                return p;
        const char *q = skipBlanks(p);
        if constexpr (Blanks) {
            if (q == p && !atLineEnd(q))
                unexpected(c, m_cellStart);
            return q;
        } else {
            if (!atFieldEnd(q))
                unexpected(c, m_cellStart);
            return q;
        }
    }

    /// Past a quoted field. A line break inside quotes is refused: rows are lines (the fast row
    /// count and the line numbers of messages rely on it).
    const char *skipQuoted(const char *p, std::size_t c) const
    {
        ++p;
        while (true) {
            while (p < m_end && *p != '"' && *p != '\n')
                ++p;
            if (p >= m_end || *p == '\n')
                unterminatedQuote(c);
            ++p;
            if (p < m_end && *p == '"') {
                ++p;
                continue;
            }
            return p;
        }
    }

    [[noreturn]] void unterminatedQuote(std::size_t c) const
    {
        fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
             "unterminated quoted field: a '\"' without its closing '\"' on the same line (line "
             "breaks inside quotes are not supported)");
    }

    const char *skipField(const char *p, std::size_t c) const
    {
        p = skipBlanks(p);
        if (p < m_end && *p == '"')
            p = skipQuoted(p, c);
        while (!atFieldEnd(p))
            ++p;
        if constexpr (!Blanks)
            return p;
        else
            return skipBlanks(p);
    }

    /// The text of the cell at `p` for a message (up to the delimiter or line end).
    std::string_view cellText(const char *p) const
    {
        const char *q = p;
        while (q < m_end && *q != '\n' && *q != '\r' && (Blanks ? !isBlank(*q) : *q != m_delim))
            ++q;
        return trimmed(std::string_view(p, static_cast<std::size_t>(q - p)));
    }

    /// A quoted cell's content into `buffer`; false when too long.
    const char *quotedContent(const char *p, std::size_t c, char *buffer, std::size_t &len) const
    {
        const char *q = p + 1;
        len = 0;
        while (true) {
            if (q >= m_end || *q == '\n')
                unterminatedQuote(c);
            if (*q == '"') {
                if (q + 1 < m_end && q[1] == '"') {
                    q += 2;
                    if (len < kMaxNumberChars)
                        buffer[len] = '"';
                    ++len;
                    continue;
                }
                ++q;
                break;
            }
            if (len < kMaxNumberChars)
                buffer[len] = *q;
            ++len;
            ++q;
        }
        return q;
    }

    const char *numberCell(const char *p, std::size_t c, double &v)
    {
        p = skipBlanks(p);
        m_cellStart = p;
        if (p < m_end && *p == '"')
            return quotedNumber(p, c, v);
        if constexpr (!Comma) {
            const char *q = p;
            if (q < m_end && *q == '+')
                ++q;
            const auto [ptr, ec] = std::from_chars(q, m_end, v, std::chars_format::general);
            if (ec != std::errc() || ptr == q)
                badNumber(c, p,
                          ec == std::errc::result_out_of_range && atFieldEnd(skipBlanks(ptr)));
            // from_chars accepts nan / inf spellings: refuse them instead of storing them.
            const char lead = (*q == '-' && q + 1 < m_end) ? q[1] : *q;
            if (lead == 'n' || lead == 'N' || lead == 'i' || lead == 'I')
                notFinite(c, p);
            return afterCell(ptr, c);
        } else {
            if (const char *q = exactDecimalComma(p, v))
                return afterCell(q, c);
            // Next: copy the number characters, the decimal comma as '.', and parse; any
            // problem goes to the careful loop below for its message.
            char buffer[kMaxNumberChars + 1];
            std::size_t len = 0;
            const char *q = p;
            bool point = false;
            while (q < m_end && len < kMaxNumberChars) {
                const unsigned char kind = kNumberChar[static_cast<unsigned char>(*q)];
                if (kind == 0)
                    break;
                point = point || kind == 3;
                buffer[len++] = kind == 2 ? '.' : *q;
                ++q;
            }
            if (!point && len > 0 && len < kMaxNumberChars) {
                const char *first = buffer + (buffer[0] == '+' ? 1 : 0);
                const auto [ptr, ec] =
                    std::from_chars(first, buffer + len, v, std::chars_format::general);
                if (ec == std::errc() && ptr == buffer + len && ptr != first)
                    return afterCell(q, c);
            }
            len = 0;
            q = p;
            while (!atFieldEnd(q)) {
                if (len == kMaxNumberChars)
                    badNumber(c, p, false);
                const char ch = *q;
                if (ch == '.')
                    badNumber(c, p, false); // '.' in a decimal-comma file (thousands separator?)
                buffer[len++] = ch == ',' ? '.' : ch;
                ++q;
            }
            while (len > 0 && isBlank(buffer[len - 1]))
                --len;
            parseBuffer(buffer, len, c, p, v);
            return afterCell(q, c);
        }
    }

    /// A decimal-comma number whose decimal mantissa is at most 2^53 and whose power of ten is
    /// within 1e+-22: both are exact doubles, so one multiplication or division rounds it
    /// correctly (the classic fast path of decimal-to-binary conversion). Returns the position
    /// after it, nullptr for anything else (the caller's general path decides).
    const char *exactDecimalComma(const char *p, double &v) const
    {
        static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        const char *q = p;
        bool negative = false;
        if (q < m_end && (*q == '-' || *q == '+')) {
            negative = *q == '-';
            ++q;
        }
        // Two digits a step halves the multiply chain; more than 19 digits (wrapped, unsigned)
        // are handed back below.
        const auto isDigit = [](char ch) { return static_cast<unsigned>(ch - '0') < 10; };
        const auto digitRun = [&](std::uint64_t &m) {
            const char *start = q;
            while (m_end - q >= 2 && isDigit(q[0]) && isDigit(q[1])) {
                m = m * 100 + static_cast<unsigned>(q[0] - '0') * 10 +
                    static_cast<unsigned>(q[1] - '0');
                q += 2;
            }
            if (q < m_end && isDigit(*q)) {
                m = m * 10 + static_cast<unsigned>(*q - '0');
                ++q;
            }
            return static_cast<int>(q - start);
        };
        std::uint64_t mantissa = 0;
        int digits = digitRun(mantissa);
        int exp10 = 0;
        if (q < m_end && *q == ',') {
            ++q;
            const int fraction = digitRun(mantissa);
            digits += fraction;
            exp10 = -fraction;
        }
        if (digits == 0 || digits > 19)
            return nullptr;
        if (q < m_end && (*q == 'e' || *q == 'E')) {
            ++q;
            int sign = 1;
            if (q < m_end && (*q == '-' || *q == '+')) {
                sign = *q == '-' ? -1 : 1;
                ++q;
            }
            int e = 0, eDigits = 0;
            while (q < m_end && static_cast<unsigned>(*q - '0') < 10 && e < 1000) {
                e = e * 10 + (*q - '0');
                ++eDigits;
                ++q;
            }
            if (eDigits == 0 || e >= 1000)
                return nullptr;
            exp10 += sign * e;
        }
        if (mantissa > (std::uint64_t(1) << 53))
            return nullptr;
        double x = 0.0;
        if (mantissa != 0) {
            if (exp10 < -22 || exp10 > 22)
                return nullptr;
            x = static_cast<double>(mantissa);
            x = exp10 >= 0 ? x * kPow10[exp10] : x / kPow10[-exp10];
        }
        v = negative ? -x : x;
        return q;
    }

    const char *quotedNumber(const char *p, std::size_t c, double &v)
    {
        char buffer[kMaxNumberChars + 1];
        std::size_t len = 0;
        const char *q = quotedContent(p, c, buffer, len);
        if (len > kMaxNumberChars)
            badNumber(c, p, false);
        std::string_view t = trimmed(std::string_view(buffer, len));
        std::memmove(buffer, t.data(), t.size());
        len = t.size();
        if constexpr (Comma) {
            for (std::size_t i = 0; i < len; ++i) {
                if (buffer[i] == '.')
                    badNumber(c, p, false);
                if (buffer[i] == ',')
                    buffer[i] = '.';
            }
        }
        parseBuffer(buffer, len, c, p, v);
        return afterCell(q, c);
    }

    void parseBuffer(const char *buffer, std::size_t len, std::size_t c, const char *cell,
                     double &v) const
    {
        const NumberStatus s = parseDouble(std::string_view(buffer, len), v);
        if (s == NumberStatus::NonFinite)
            notFinite(c, cell);
        if (s != NumberStatus::Ok)
            badNumber(c, cell, s == NumberStatus::OutOfRange);
    }

    const char *dateCell(const char *p, std::size_t c, double &v)
    {
        p = skipBlanks(p);
        m_cellStart = p;
        std::string_view text;
        std::string content;
        const char *q = p;
        if (p < m_end && *p == '"') {
            q = skipQuoted(p, c);
            content = unquoted(std::string_view(p, static_cast<std::size_t>(q - p)));
            text = content;
        } else {
            while (!atFieldEnd(q))
                ++q;
            text = trimmed(std::string_view(p, static_cast<std::size_t>(q - p)));
        }
        DateTimeCell cell;
        if (text.empty())
            emptyCell(c);
        if (!parseDateTime(text, m_layout.dateOrder, cell))
            fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
                 "expected a date / time like the first rows (e.g. 2024-03-01T12:00:00.125, "
                 "01.03.2024 12:00:00,125" +
                     std::string(m_layout.dateOrder == DateOrder::MonthFirst ? ", month first"
                                                                             : ", day first") +
                     "), found " + quotedForMessage(text));
        if (!m_firstSet[c]) {
            m_first[c] = cell;
            m_firstSet[c] = true;
        }
        v = static_cast<double>(cell.wholeSeconds - m_first[c].wholeSeconds) +
            (cell.fraction - m_first[c].fraction);
        return afterCell(q, c);
    }

    const char *endRow(const char *p) const
    {
        p = skipBlanks(p);
        if (!atLineEnd(p)) {
            if constexpr (!Blanks) {
                if (*p == m_delim) {
                    const char *q = skipBlanks(p + 1);
                    if (atLineEnd(q) || m_layout.tailIgnored) {
                        p = q; // a trailing delimiter, or LabVIEW comment text
                        while (!atLineEnd(p))
                            ++p;
                    }
                }
            } else if (m_layout.tailIgnored) {
                while (!atLineEnd(p))
                    ++p;
            }
            if (!atLineEnd(p))
                fail(static_cast<std::int64_t>(m_columns + 1), {},
                     "expected " + std::to_string(m_columns) + " fields as in the " + headerText() +
                         ", found more" +
                         (m_layout.delimiter == ',' && m_layout.decimal == '.'
                              ? " (a decimal comma? set reader options delimiter and decimal)"
                              : ""));
        }
        if (p < m_end && *p == '\r') {
            if (p + 1 < m_end && p[1] != '\n')
                fail(0, {},
                     "carriage return (CR) without a line feed: expected LF or CRLF line ends");
            ++p;
        }
        if (p < m_end)
            ++p; // '\n'
        return p;
    }

    std::string headerText() const
    {
        return m_layout.headerLine
                   ? "header (line " + std::to_string(m_layout.headerLine) + ")"
                   : "first data row (line " + std::to_string(m_layout.firstDataLine) + ")";
    }

    [[noreturn]] void shortRow(std::size_t c) const
    {
        fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
             "expected " + std::to_string(m_columns) + " fields as in the " + headerText() +
                 ", found " + std::to_string(c));
    }

    [[noreturn]] void emptyCell(std::size_t c) const
    {
        fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
             "expected a number, found an empty cell (a gap in the data is not read as NaN)");
    }

    [[noreturn]] void unexpected(std::size_t c, const char *cell) const
    {
        badNumber(c, cell, false);
    }

    [[noreturn]] void notFinite(std::size_t c, const char *cell) const
    {
        fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
             "expected a finite number, found " + quotedForMessage(cellText(cell)));
    }

    [[noreturn]] void badNumber(std::size_t c, const char *cell, bool outOfRange) const
    {
        const std::string_view text = cellText(cell);
        if (text.empty())
            emptyCell(c);
        if (outOfRange)
            fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
                 "number out of range for a double: " + quotedForMessage(text));
        fail(static_cast<std::int64_t>(c + 1), m_layout.columns[c].id,
             "expected a number (decimal separator '" + std::string(1, m_layout.decimal) +
                 "', fields separated by " + delimiterName(m_layout.delimiter) + "), found " +
                 quotedForMessage(text));
    }

    [[noreturn]] void fail(std::int64_t column, std::string field, const std::string &msg) const
    {
        throw InputError({m_file, m_line, column, std::move(field)}, msg);
    }

    const char *m_end;
    const DelimitedLayout &m_layout;
    const std::string &m_file;
    const char m_delim;
    const std::size_t m_columns;
    std::int64_t m_line = 0;
    const char *m_cellStart = nullptr;
    std::vector<DateTimeCell> m_first;
    std::vector<bool> m_firstSet;
    enum class Kind : unsigned char { Skip, Number, DateTime };
    std::vector<Kind> m_kinds; ///< per column, from `wanted` and the layout
};

template <bool Blanks, bool Comma>
std::int64_t readRowsWith(std::string_view text, const DelimitedLayout &layout,
                          const std::vector<bool> &wanted, std::vector<std::vector<double>> &out,
                          std::int64_t maxRows, const std::string &file)
{
    RowParser<Blanks, Comma> parser(text, layout, wanted, file);
    const char *p = text.data() + std::min(layout.dataOffset, text.size());
    const char *const end = text.data() + text.size();
    std::int64_t line = layout.firstDataLine;
    std::int64_t rows = 0;
    const std::size_t timeColumn = layout.timeColumn.value_or(SIZE_MAX);
    const bool checkTime = timeColumn < wanted.size() && wanted[timeColumn];
    double lastTime = -std::numeric_limits<double>::infinity();
    std::int64_t lastTimeLine = 0;
    std::vector<double> *const *targets = nullptr;
    std::vector<std::vector<double> *> targetList(out.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        targetList[i] = &out[i];
    targets = targetList.data();
    while (p < end && rows < maxRows) {
        if (*p == '\n') {
            ++p;
            ++line;
            continue;
        }
        if (*p == '\r' && (p + 1 == end || p[1] == '\n')) {
            p += p + 1 == end ? 1 : 2;
            ++line;
            continue;
        }
        p = parser.row(p, line, [targets](std::size_t c, double v) { targets[c]->push_back(v); });
        // The time check after the row keeps the per-cell sink small enough to inline.
        if (checkTime) {
            const double v = out[timeColumn].back();
            if (!(v > lastTime)) {
                const std::string id = layout.columns[timeColumn].id;
                throw InputError(
                    {file, line, static_cast<std::int64_t>(timeColumn + 1), id},
                    (v == lastTime ? "repeated time " : "time ") + formatDouble(v) +
                        (v == lastTime ? " (as on line " : " is before the time on line ") +
                        std::to_string(lastTimeLine) +
                        (v == lastTime ? ")" : " (" + formatDouble(lastTime) + ")") +
                        ": expected the time column to increase strictly");
            }
            lastTime = v;
            lastTimeLine = line;
        }
        ++rows;
        ++line;
    }
    return rows;
}

} // namespace

std::int64_t readDataRows(std::string_view text, const DelimitedLayout &layout,
                          const std::vector<bool> &wanted, std::vector<std::vector<double>> &out,
                          std::int64_t maxRows, const std::string &file)
{
    const bool blanks = layout.delimiter == ' ';
    const bool comma = layout.decimal == ',';
    if (blanks)
        return comma ? readRowsWith<true, true>(text, layout, wanted, out, maxRows, file)
                     : readRowsWith<true, false>(text, layout, wanted, out, maxRows, file);
    return comma ? readRowsWith<false, true>(text, layout, wanted, out, maxRows, file)
                 : readRowsWith<false, false>(text, layout, wanted, out, maxRows, file);
}

namespace {

template <bool Blanks, bool Comma>
void oneRowWith(std::string_view text, std::size_t offset, std::int64_t lineNumber,
                const DelimitedLayout &layout, const std::vector<bool> &wanted,
                const std::vector<DateTimeCell> &firstRowTimes, std::vector<double> &values,
                const std::string &file)
{
    RowParser<Blanks, Comma> parser(text, layout, wanted, file);
    if (!firstRowTimes.empty())
        parser.setFirstTimes(firstRowTimes);
    values.assign(layout.columns.size(), 0.0);
    parser.row(text.data() + offset, lineNumber, [&](std::size_t c, double v) { values[c] = v; });
}

template <bool Blanks, bool Comma>
std::vector<DateTimeCell> firstTimesWith(std::string_view text, const DelimitedLayout &layout,
                                         const std::string &file)
{
    std::vector<bool> wanted(layout.columns.size(), false);
    for (std::size_t c = 0; c < wanted.size(); ++c)
        wanted[c] = layout.columns[c].dateTime;
    RowParser<Blanks, Comma> parser(text, layout, wanted, file);
    parser.row(text.data() + layout.dataOffset, layout.firstDataLine, [](std::size_t, double) {});
    return parser.firstTimes();
}

} // namespace

void readOneRow(std::string_view text, std::size_t offset, std::int64_t lineNumber,
                const DelimitedLayout &layout, const std::vector<bool> &wanted,
                const std::vector<DateTimeCell> &firstRowTimes, std::vector<double> &values,
                const std::string &file)
{
    const bool blanks = layout.delimiter == ' ';
    const bool comma = layout.decimal == ',';
    if (blanks)
        comma ? oneRowWith<true, true>(text, offset, lineNumber, layout, wanted, firstRowTimes,
                                       values, file)
              : oneRowWith<true, false>(text, offset, lineNumber, layout, wanted, firstRowTimes,
                                        values, file);
    else
        comma ? oneRowWith<false, true>(text, offset, lineNumber, layout, wanted, firstRowTimes,
                                        values, file)
              : oneRowWith<false, false>(text, offset, lineNumber, layout, wanted, firstRowTimes,
                                         values, file);
}

std::vector<DateTimeCell> firstRowDateTimes(std::string_view text, const DelimitedLayout &layout,
                                            const std::string &file)
{
    const bool blanks = layout.delimiter == ' ';
    const bool comma = layout.decimal == ',';
    if (blanks)
        return comma ? firstTimesWith<true, true>(text, layout, file)
                     : firstTimesWith<true, false>(text, layout, file);
    return comma ? firstTimesWith<false, true>(text, layout, file)
                 : firstTimesWith<false, false>(text, layout, file);
}

} // namespace torsion::core::detail
