#include "DelimitedText.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <array>
#include <bit>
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

namespace {

constexpr std::size_t kMaxHeadLines = 400; ///< lines inspected for the layout
constexpr std::size_t kProbeRows = 200;    ///< data rows inspected for column kinds
constexpr std::size_t kMaxNumberChars = 63;

bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}

std::string quotedForMessage(std::string_view s)
{
    constexpr std::size_t maxShown = 40;
    std::string out(1, '\'');
    out.append(s.substr(0, maxShown));
    out.append(s.size() > maxShown ? "...'" : "'");
    return out;
}

std::string lower(std::string_view s)
{
    std::string out(s);
    for (char &c : out)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return out;
}

std::string delimiterName(char d)
{
    switch (d) {
    case ';':
        return "';'";
    case '\t':
        return "tab";
    case ' ':
        return "blanks";
    default:
        return "','";
    }
}

std::string delimiterOptionText(char d)
{
    switch (d) {
    case ';':
        return ";";
    case '\t':
        return "tab";
    case ' ':
        return "whitespace";
    default:
        return ",";
    }
}

/// A cell without surrounding blanks and quotes ("" inside quotes becomes ").
std::string unquoted(std::string_view cell)
{
    cell = trimmed(cell);
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
        std::string out;
        for (std::size_t i = 1; i + 1 < cell.size(); ++i) {
            out.push_back(cell[i]);
            if (cell[i] == '"' && i + 2 < cell.size() && cell[i + 1] == '"')
                ++i;
        }
        return out;
    }
    return std::string(cell);
}

/// Splits one line into fields: at `delimiter` outside double quotes, or at runs of blanks for
/// ' ' (leading and trailing blanks ignored). Fields are unquoted and trimmed.
std::vector<std::string> splitFields(std::string_view line, char delimiter)
{
    std::vector<std::string> fields;
    const bool ws = delimiter == ' ';
    std::size_t i = 0;
    const std::size_t n = line.size();
    if (ws)
        while (i < n && isBlank(line[i]))
            ++i;
    if (ws && i == n)
        return fields;
    while (true) {
        std::size_t start = i;
        bool inQuotes = false;
        while (i < n) {
            const char c = line[i];
            if (c == '"') {
                if (inQuotes && i + 1 < n && line[i + 1] == '"')
                    ++i;
                else if (inQuotes || trimmed(line.substr(start, i - start)).empty())
                    inQuotes = !inQuotes;
            } else if (!inQuotes && (ws ? isBlank(c) : c == delimiter)) {
                break;
            }
            ++i;
        }
        fields.push_back(unquoted(line.substr(start, i - start)));
        if (i >= n)
            break;
        ++i; // the delimiter
        if (ws) {
            while (i < n && isBlank(line[i]))
                ++i;
            if (i == n)
                break;
        }
    }
    return fields;
}

/// Parses a whole cell text (no blanks, no quotes) as a finite number with `decimal`.
bool parseNumber(std::string_view text, char decimal, double &value)
{
    if (text.empty() || text.size() > kMaxNumberChars)
        return false;
    if (decimal == ',') {
        char buffer[kMaxNumberChars + 1];
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '.')
                return false; // a '.' in a decimal-comma file: not this layout's number
            buffer[i] = text[i] == ',' ? '.' : text[i];
        }
        return parseDouble(std::string_view(buffer, text.size()), value) == NumberStatus::Ok;
    }
    return parseDouble(text, value) == NumberStatus::Ok;
}

bool isNumberCell(std::string_view text, char decimal)
{
    double v = 0.0;
    return parseNumber(text, decimal, v);
}

bool isDateTimeCell(std::string_view text)
{
    DateTimeCell cell;
    return parseDateTime(text, DateOrder::DayFirst, cell) ||
           parseDateTime(text, DateOrder::MonthFirst, cell);
}

// --- date and time ---------------------------------------------------------------------------

/// Days since 1970-01-01 of a proleptic Gregorian date (the usual era / day-of-era reduction).
std::int64_t daysFromCivil(std::int64_t y, int m, int d)
{
    y -= m <= 2 ? 1 : 0;
    const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
    const std::int64_t yearOfEra = y - era * 400;
    const std::int64_t dayOfYear = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const std::int64_t dayOfEra = yearOfEra * 365 + yearOfEra / 4 - yearOfEra / 100 + dayOfYear;
    return era * 146097 + dayOfEra - 719468;
}

int daysInMonth(int y, int m)
{
    static constexpr int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return m == 2 && leap ? 29 : days[m - 1];
}

/// Reads minDigits..maxDigits decimal digits at `pos`.
bool readDigits(std::string_view s, std::size_t &pos, std::size_t minDigits, std::size_t maxDigits,
                int &out)
{
    std::size_t k = 0;
    int v = 0;
    while (pos + k < s.size() && k < maxDigits && s[pos + k] >= '0' && s[pos + k] <= '9') {
        v = v * 10 + (s[pos + k] - '0');
        ++k;
    }
    if (k < minDigits)
        return false;
    pos += k;
    out = v;
    return true;
}

bool parseDate(std::string_view s, std::size_t &pos, DateOrder order, DateTimeCell &c)
{
    std::size_t p = pos;
    int a = 0, b = 0, y = 0;
    if (!readDigits(s, p, 1, 4, a) || p >= s.size())
        return false;
    const std::size_t firstDigits = p - pos;
    const char sep = s[p];
    if (sep != '-' && sep != '/' && sep != '.')
        return false;
    ++p;
    if (!readDigits(s, p, 1, 2, b) || p >= s.size() || s[p] != sep)
        return false;
    ++p;
    int third = 0;
    const std::size_t thirdStart = p;
    if (!readDigits(s, p, 1, 4, third))
        return false;
    const std::size_t thirdDigits = p - thirdStart;
    int day = 0, month = 0;
    if (firstDigits == 4) { // year first: YYYY-MM-DD, YYYY/MM/DD, YYYY.MM.DD
        if (thirdDigits > 2)
            return false;
        y = a;
        month = b;
        day = third;
    } else if (thirdDigits == 4 && firstDigits <= 2) {
        y = third;
        if (sep == '/' && order == DateOrder::MonthFirst) {
            month = a;
            day = b;
        } else { // DD.MM.YYYY, DD-MM-YYYY, DD/MM/YYYY
            day = a;
            month = b;
        }
    } else {
        return false;
    }
    if (month < 1 || month > 12 || day < 1 || day > daysInMonth(y, month))
        return false;
    c.hasDate = true;
    c.year = y;
    c.month = month;
    c.day = day;
    pos = p;
    return true;
}

bool parseTimeOfDay(std::string_view s, std::size_t &pos, DateTimeCell &c)
{
    std::size_t p = pos;
    int h = 0, m = 0, sec = 0;
    if (!readDigits(s, p, 1, 2, h) || p >= s.size() || s[p] != ':')
        return false;
    ++p;
    if (!readDigits(s, p, 2, 2, m))
        return false;
    if (p < s.size() && s[p] == ':') {
        ++p;
        if (!readDigits(s, p, 2, 2, sec))
            return false;
        if (p < s.size() && (s[p] == '.' || s[p] == ',') && p + 1 < s.size() && s[p + 1] >= '0' &&
            s[p + 1] <= '9') {
            ++p;
            const std::size_t start = p;
            double scale = 0.1;
            double frac = 0.0;
            while (p < s.size() && s[p] >= '0' && s[p] <= '9') {
                frac += (s[p] - '0') * scale;
                scale *= 0.1;
                ++p;
            }
            if (p - start > 12)
                return false;
            c.fraction = frac;
            c.fractionDigits = std::string(s.substr(start, p - start));
        }
    }
    if (h > 23 || m > 59 || sec > 60)
        return false;
    c.hasTime = true;
    c.hour = h;
    c.minute = m;
    c.second = sec;
    pos = p;
    return true;
}

bool parseZone(std::string_view s, std::size_t &pos, DateTimeCell &c)
{
    std::size_t p = pos;
    while (p < s.size() && s[p] == ' ')
        ++p;
    if (p < s.size() && (s[p] == 'Z' || s[p] == 'z')) {
        c.hasZone = true;
        pos = p + 1;
        return true;
    }
    if (p < s.size() && (s[p] == '+' || s[p] == '-')) {
        const int sign = s[p] == '-' ? -1 : 1;
        ++p;
        int hh = 0, mm = 0;
        if (!readDigits(s, p, 2, 2, hh))
            return false;
        if (p < s.size() && s[p] == ':')
            ++p;
        if (p < s.size() && !readDigits(s, p, 2, 2, mm))
            return false;
        if (hh > 14 || mm > 59)
            return false;
        c.hasZone = true;
        c.zoneOffset_min = sign * (hh * 60 + mm);
        pos = p;
        return true;
    }
    return true;
}

} // namespace

bool parseDateTime(std::string_view text, DateOrder order, DateTimeCell &out)
{
    text = trimmed(text);
    DateTimeCell c;
    std::size_t pos = 0;
    if (text.empty() || text[0] < '0' || text[0] > '9')
        return false;
    if (parseDate(text, pos, order, c)) {
        if (pos < text.size()) {
            if (text[pos] == 'T' || text[pos] == 't') {
                ++pos;
            } else if (text[pos] == ' ') {
                while (pos < text.size() && text[pos] == ' ')
                    ++pos;
            } else {
                return false;
            }
            if (!parseTimeOfDay(text, pos, c))
                return false;
        }
    } else {
        c = DateTimeCell{};
        pos = 0;
        if (!parseTimeOfDay(text, pos, c))
            return false;
    }
    if (c.hasTime && !parseZone(text, pos, c))
        return false;
    if (pos != text.size())
        return false;
    const std::int64_t days = c.hasDate ? daysFromCivil(c.year, c.month, c.day) : 0;
    c.wholeSeconds = days * 86400 + c.hour * 3600 + c.minute * 60 + c.second -
                     static_cast<std::int64_t>(c.zoneOffset_min) * 60;
    out = std::move(c);
    return true;
}

std::string isoText(const DateTimeCell &c)
{
    char buffer[64];
    std::string out;
    if (c.hasDate) {
        std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02d", c.year, c.month, c.day);
        out += buffer;
        if (c.hasTime)
            out += 'T';
    }
    if (c.hasTime) {
        std::snprintf(buffer, sizeof buffer, "%02d:%02d:%02d", c.hour, c.minute, c.second);
        out += buffer;
        if (!c.fractionDigits.empty())
            out += "." + c.fractionDigits;
        if (c.hasZone) {
            if (c.zoneOffset_min == 0) {
                out += 'Z';
            } else {
                const int m = std::abs(c.zoneOffset_min);
                std::snprintf(buffer, sizeof buffer, "%c%02d:%02d",
                              c.zoneOffset_min < 0 ? '-' : '+', m / 60, m % 60);
                out += buffer;
            }
        }
    }
    return out;
}

std::string_view textAfterBom(std::string_view bytes, const std::string &file)
{
    const auto *b = reinterpret_cast<const unsigned char *>(bytes.data());
    const std::size_t n = bytes.size();
    if (n >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
        throw InputError({file, 1, 0, {}},
                         std::string("UTF-16/UTF-32 encoded text (byte-order mark ") +
                             (b[0] == 0xFF ? "FF FE" : "FE FF") +
                             "): delimited text must be UTF-8 or ASCII; export or re-save the "
                             "file as UTF-8");
    if (n >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
        bytes.remove_prefix(3);
    const std::size_t probe = std::min<std::size_t>(bytes.size(), 256);
    if (std::memchr(bytes.data(), '\0', probe) != nullptr)
        throw InputError({file, 1, 0, {}},
                         "NUL bytes in the first line: the file looks UTF-16 encoded (without a "
                         "byte-order mark) or binary; delimited text must be UTF-8 or ASCII");
    return bytes;
}

// --- layout ----------------------------------------------------------------------------------

namespace {

struct HeadLine
{
    std::string_view text; ///< without the line terminator
    std::size_t offset = 0;
    std::int64_t number = 0; ///< 1-based
};

enum class LineKind { Blank, Comment, Numeric, Text };

struct SplitLine
{
    std::vector<std::string> fields; ///< a trailing empty field (delimiter at the end) removed
    bool trailingEmpty = false;
    LineKind kind = LineKind::Blank;
};

bool isCommentLine(std::string_view t)
{
    return !t.empty() && (t.front() == '#' || t.front() == '%' || t.substr(0, 2) == "//");
}

/// A numeric row: every non-empty field a number (with `decimal`) or a date / time, at least
/// one. A header: more non-numeric fields than numeric ones.
SplitLine classify(std::string_view line, char delimiter, char decimal)
{
    SplitLine s;
    const std::string_view t = trimmed(line);
    if (t.empty()) {
        s.kind = LineKind::Blank;
        return s;
    }
    if (isCommentLine(t)) {
        s.kind = LineKind::Comment;
        return s;
    }
    s.fields = splitFields(line, delimiter);
    if (s.fields.size() > 1 && s.fields.back().empty()) {
        s.fields.pop_back();
        s.trailingEmpty = true;
    }
    std::size_t numbers = 0, texts = 0;
    for (const std::string &f : s.fields) {
        if (f.empty())
            continue;
        if (isNumberCell(f, decimal) || isDateTimeCell(f))
            ++numbers;
        else
            ++texts;
    }
    s.kind = texts == 0 && numbers > 0 ? LineKind::Numeric : LineKind::Text;
    if (s.kind == LineKind::Text && texts <= numbers)
        s.kind = LineKind::Comment; // neither data nor a header ("Samples;1000;1000")
    return s;
}

bool bracketed(std::string_view s)
{
    return s.size() >= 2 &&
           ((s.front() == '[' && s.back() == ']') || (s.front() == '(' && s.back() == ')'));
}

/// A row of unit texts under the names ("s;deg;deg;rpm", "[s]\t[deg]").
bool looksLikeUnits(const std::vector<std::string> &fields)
{
    bool known = false;
    std::size_t nonEmpty = 0;
    for (const std::string &f : fields) {
        if (f.empty())
            continue;
        ++nonEmpty;
        if (bracketed(f) || findUnit(f)) {
            known = true;
            continue;
        }
        if (f.size() > 12 || f.find(' ') != std::string::npos)
            return false;
    }
    return nonEmpty > 0 && known;
}

/// A candidate layout for one (delimiter, decimal) pair.
struct Candidate
{
    char delimiter = ',';
    char decimal = '.';
    bool found = false;
    std::size_t headerIndex = SIZE_MAX; ///< into the head lines, SIZE_MAX = none
    std::size_t unitsIndex = SIZE_MAX;
    std::size_t dataIndex = 0;
    std::size_t fields = 0;
    bool tailIgnored = false;
    std::size_t rows = 0; ///< consecutive matching numeric rows from dataIndex
    int preference = 0;
};

std::optional<std::int64_t> lineOption(const ReaderOptions &options, std::string_view key,
                                       const std::string &file, bool allowNone, bool &none)
{
    none = false;
    const auto v = readerOption(options, key);
    if (!v)
        return std::nullopt;
    const std::string t(trimmed(*v));
    if (allowNone && lower(t) == "none") {
        none = true;
        return std::nullopt;
    }
    std::int64_t n = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || n < 1)
        throw InputError({file, 0, 0, "reader_options/" + std::string(key)},
                         "expected a line number >= 1" +
                             std::string(allowNone ? " or \"none\"" : "") + ", found " +
                             quotedForMessage(t));
    return n;
}

/// Number of matching numeric rows from `from` with `fields` fields (empty lines skipped).
std::size_t countMatchingRows(const std::vector<SplitLine> &lines, std::size_t from,
                              std::size_t fields, bool tailIgnored)
{
    std::size_t rows = 0;
    for (std::size_t i = from; i < lines.size(); ++i) {
        const SplitLine &l = lines[i];
        if (l.kind == LineKind::Blank)
            continue;
        if (l.kind != LineKind::Numeric)
            break;
        if (l.fields.size() != fields && !(tailIgnored && l.fields.size() == fields + 1))
            break;
        ++rows;
    }
    return rows;
}

std::size_t nextUsed(const std::vector<SplitLine> &lines, std::size_t i)
{
    while (i < lines.size() && lines[i].kind == LineKind::Blank)
        ++i;
    return i;
}

/// Header fields without a trailing LabVIEW "Comment" column (rows may carry comment text).
std::size_t headerFields(const SplitLine &h, bool &tailIgnored)
{
    tailIgnored = false;
    std::size_t n = h.fields.size();
    if (n > 1 && lower(h.fields.back()) == "comment") {
        tailIgnored = true;
        --n;
    }
    return n;
}

void findStructure(const std::vector<SplitLine> &lines, Candidate &c,
                   std::optional<std::int64_t> headerOpt, bool noHeader,
                   std::optional<std::int64_t> unitsOpt, bool noUnits,
                   std::optional<std::int64_t> dataOpt)
{
    const auto idx = [](std::int64_t line) { return static_cast<std::size_t>(line - 1); };
    const auto accept = [&](std::size_t header, std::size_t units, std::size_t data,
                            std::size_t fields, bool tail) {
        const std::size_t rows = countMatchingRows(lines, data, fields, tail);
        // Without a header, one lone numeric line is more likely a preamble value.
        if (rows == 0 || (header == SIZE_MAX && rows < 2 && !dataOpt))
            return false;
        c.found = true;
        c.headerIndex = header;
        c.unitsIndex = units;
        c.dataIndex = data;
        c.fields = fields;
        c.tailIgnored = tail;
        c.rows = rows;
        return true;
    };
    if (headerOpt || dataOpt || noHeader) {
        // Explicit lines: the header where given, data after it (or where given).
        std::size_t header = SIZE_MAX;
        std::size_t fields = 0;
        bool tail = false;
        if (headerOpt && !noHeader) {
            header = idx(*headerOpt);
            if (header >= lines.size() || lines[header].fields.empty())
                return;
            fields = headerFields(lines[header], tail);
        }
        std::size_t units = SIZE_MAX;
        std::size_t data = 0;
        if (dataOpt) {
            data = nextUsed(lines, idx(*dataOpt));
        } else {
            data = header == SIZE_MAX ? 0 : header + 1;
            data = nextUsed(lines, data);
            // Skip the units row and comment lines up to the first numeric row.
            while (data < lines.size() && lines[data].kind != LineKind::Numeric)
                data = nextUsed(lines, data + 1);
        }
        if (data >= lines.size())
            return;
        if (header == SIZE_MAX) {
            while (data < lines.size() && lines[data].kind != LineKind::Numeric)
                data = nextUsed(lines, data + 1);
            if (data >= lines.size())
                return;
            fields = lines[data].fields.size();
        }
        if (unitsOpt && !noUnits)
            units = idx(*unitsOpt);
        else if (!noUnits && header != SIZE_MAX) {
            const std::size_t u = nextUsed(lines, header + 1);
            if (u < data && lines[u].kind != LineKind::Numeric &&
                lines[u].fields.size() >= fields && looksLikeUnits(lines[u].fields))
                units = u;
        }
        accept(header, units, data, fields, tail);
        return;
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const SplitLine &l = lines[i];
        if (l.kind == LineKind::Numeric) {
            // No header: the data start at the first numeric line.
            if (accept(SIZE_MAX, SIZE_MAX, i, l.fields.size(), false))
                return;
            continue;
        }
        if (l.kind != LineKind::Text)
            continue;
        bool tail = false;
        const std::size_t n = headerFields(l, tail);
        const std::size_t j = nextUsed(lines, i + 1);
        if (j >= lines.size())
            continue;
        if (lines[j].kind == LineKind::Numeric &&
            (lines[j].fields.size() == n || (tail && lines[j].fields.size() == n + 1))) {
            if (accept(i, SIZE_MAX, j, n, tail))
                return;
        } else if (lines[j].kind != LineKind::Numeric && !noUnits && lines[j].fields.size() >= n &&
                   lines[j].fields.size() <= l.fields.size() && looksLikeUnits(lines[j].fields)) {
            const std::size_t k = nextUsed(lines, j + 1);
            if (k < lines.size() && lines[k].kind == LineKind::Numeric &&
                (lines[k].fields.size() == n || (tail && lines[k].fields.size() == n + 1)) &&
                accept(i, unitsOpt ? idx(*unitsOpt) : j, k, n, tail))
                return;
        }
    }
}

// --- preamble key / value pairs and the sample interval ------------------------------------

std::optional<SourceProperty> preambleProperty(std::string_view line, char delimiter)
{
    std::string_view t = trimmed(line);
    while (!t.empty() && (t.front() == '#' || t.front() == '%' || t.front() == '/'))
        t.remove_prefix(1);
    t = trimmed(t);
    if (t.empty() || t.find_first_not_of('*') == std::string_view::npos)
        return std::nullopt;
    std::string key;
    std::string value;
    const char split = delimiter == ' ' ? '\t' : delimiter;
    if (t.find(split) != std::string_view::npos) {
        std::vector<std::string> f = splitFields(t, split);
        key = f.front();
        for (std::size_t i = 1; i < f.size(); ++i) {
            if (f[i].empty())
                continue;
            if (!value.empty())
                value += "; ";
            value += f[i];
        }
    } else {
        const std::size_t at = t.find_first_of(":=");
        if (at == std::string_view::npos)
            return std::nullopt;
        key = std::string(trimmed(t.substr(0, at)));
        value = unquoted(t.substr(at + 1));
    }
    while (!key.empty() && (key.back() == ':' || key.back() == '=' || isBlank(key.back())))
        key.pop_back();
    key = unquoted(key);
    if (key.empty() || key.size() > 80 || value.empty())
        return std::nullopt;
    if (key.find_first_not_of("0123456789") == std::string::npos)
        return std::nullopt; // "12:00:00" is not a key
    return SourceProperty{key, value};
}

std::string normalisedKey(std::string_view key)
{
    std::string out;
    for (char c : key) {
        if (c >= 'A' && c <= 'Z')
            out.push_back(static_cast<char>(c - 'A' + 'a'));
        else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))
            out.push_back(c);
    }
    return out;
}

/// The first number in a metadata value and the unit text right after it.
bool leadingNumber(std::string_view value, double &number, std::string &unit)
{
    std::size_t i = 0;
    while (i < value.size() && !(value[i] >= '0' && value[i] <= '9') && value[i] != '-' &&
           value[i] != '+' && value[i] != '.')
        ++i;
    std::size_t j = i;
    while (j < value.size() && value[j] != '\0' &&
           std::strchr("0123456789+-.,eE", value[j]) != nullptr)
        ++j;
    std::string_view num = value.substr(i, j - i);
    // Several values ("1e-4; 1e-4" from a LabVIEW Delta_X row): the first.
    if (const std::size_t semi = num.find(';'); semi != std::string_view::npos)
        num = num.substr(0, semi);
    while (!num.empty() && (num.back() == ',' || num.back() == '.'))
        num.remove_suffix(1);
    if (!parseNumber(num, '.', number) && !parseNumber(num, ',', number))
        return false;
    std::string_view rest = trimmed(value.substr(i + num.size()));
    while (!rest.empty() && (rest.front() == ';' || isBlank(rest.front())))
        rest.remove_prefix(1); // "1000; Hz": a value and its unit in two fields
    const std::size_t end = rest.find_first_of(" ;\t");
    unit = std::string(rest.substr(0, end));
    if (!unit.empty() && ((unit[0] >= '0' && unit[0] <= '9') || unit[0] == '-' || unit[0] == '+'))
        unit.clear(); // "2E-6; 2E-6": the next value, not a unit
    return true;
}

/// dt from "Sample rate: 10000 Hz", "Abtastrate;10 kHz", "dt=1e-4", LabVIEW "Delta_X".
void intervalFromPreamble(const std::vector<SourceProperty> &metadata, DelimitedLayout &layout)
{
    static constexpr std::string_view rateKeys[] = {
        "samplerate", "samplingrate",    "samplingfrequency", "samplefrequency",
        "abtastrate", "abtastfrequenz",  "messrate",          "fs",
        "rate",       "samplespersecond"};
    static constexpr std::string_view intervalKeys[] = {
        "deltax",    "dt",           "sampleinterval",  "samplinginterval",
        "timestep",  "interval",     "abtastintervall", "xincrement",
        "increment", "timeincrement"};
    for (const SourceProperty &p : metadata) {
        const std::string k = normalisedKey(p.key);
        double v = 0.0;
        std::string unit;
        if (k == "x0" && leadingNumber(p.value, v, unit)) {
            layout.start_s = v;
            continue;
        }
        if (layout.dt_s)
            continue;
        const bool rate =
            std::find(std::begin(rateKeys), std::end(rateKeys), k) != std::end(rateKeys);
        const bool interval = std::find(std::begin(intervalKeys), std::end(intervalKeys), k) !=
                              std::end(intervalKeys);
        if ((!rate && !interval) || !leadingNumber(p.value, v, unit) || !(v > 0.0))
            continue;
        double factor = 1.0;
        if (!unit.empty() && lower(unit) != "s/s" && lower(unit) != "sps") {
            const auto u = findUnit(unit);
            if (!u || u->dimension != (rate ? Dimension::Frequency : Dimension::Time)) {
                layout.warnings.push_back("preamble '" + p.key + "': unit '" + unit +
                                          "' is not a " + (rate ? "frequency" : "time") +
                                          " unit; no sample interval taken from it");
                continue;
            }
            factor = u->factor;
        }
        layout.dt_s = rate ? 1.0 / (v * factor) : v * factor;
        if (!std::isfinite(*layout.dt_s) || !(*layout.dt_s > 0.0))
            layout.dt_s.reset();
    }
}

// --- columns ---------------------------------------------------------------------------------

bool isTimeName(const std::string &label)
{
    static constexpr std::string_view names[] = {
        "time",          "zeit",          "t",        "time_s",        "times",     "timestamp",
        "time stamp",    "zeitstempel",   "datetime", "date time",     "date/time", "datum/zeit",
        "datum zeit",    "datum/uhrzeit", "x_value",  "relative time", "rel. time", "abs time",
        "absolute time", "messzeit",      "sec",      "seconds",       "zeit_s",    "t_s",
        "elapsed time",  "time_ms",       "time_us"};
    const std::string l = lower(label);
    if (std::find(std::begin(names), std::end(names), l) != std::end(names))
        return true;
    // "Time (abs)", "Time-Channel", "Zeit 1"
    for (const std::string_view prefix : {std::string_view("time"), std::string_view("zeit")})
        if (l.size() > prefix.size() && l.compare(0, prefix.size(), prefix) == 0 &&
            !(l[prefix.size()] >= 'a' && l[prefix.size()] <= 'z'))
            return true;
    return false;
}

/// "Angle in deg" -> ("Angle", "deg") when the word after " in " is a known unit.
bool splitInUnit(const std::string &label, std::string &name, std::string &unit)
{
    const std::size_t at = label.rfind(" in ");
    if (at == std::string::npos || at == 0)
        return false;
    const std::string u(trimmed(std::string_view(label).substr(at + 4)));
    if (u.empty() || !findUnit(u))
        return false;
    name = std::string(trimmed(std::string_view(label).substr(0, at)));
    unit = u;
    return true;
}

std::string stripBrackets(std::string s)
{
    std::string_view t = trimmed(s);
    if (bracketed(t) || (t.size() >= 2 && t.front() == '{' && t.back() == '}'))
        t = trimmed(t.substr(1, t.size() - 2));
    return std::string(t);
}

std::optional<std::size_t> columnOption(const ReaderOptions &options,
                                        const std::vector<DelimitedColumn> &columns,
                                        const std::string &file, bool &none)
{
    none = false;
    const auto v = readerOption(options, "time_column");
    if (!v)
        return std::nullopt;
    const std::string t(trimmed(*v));
    if (lower(t) == "none") {
        none = true;
        return std::nullopt;
    }
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i].id == t)
            return i;
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == t || columns[i].header == t)
            return i;
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (!t.empty() && ec == std::errc() && ptr == t.data() + t.size() && n >= 1 &&
        n <= columns.size())
        return n - 1;
    std::string known;
    for (const DelimitedColumn &c : columns)
        known += (known.empty() ? "'" : ", '") + c.id + "'";
    throw InputError({file, 0, 0, "reader_options/time_column"},
                     "no column " + quotedForMessage(t) +
                         " (expected a column name or a 1-based "
                         "index up to " +
                         std::to_string(columns.size()) + "; columns: " + known + ")");
}

} // namespace

DelimitedLayout detectLayout(std::string_view text, bool complete, const std::string &file,
                             const ReaderOptions &options)
{
    DelimitedLayout layout;
    // The head: up to kMaxHeadLines lines, the last one only when it is complete.
    std::vector<HeadLine> head;
    std::size_t pos = 0;
    while (pos < text.size() && head.size() < kMaxHeadLines) {
        const void *nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
        if (!nl && !complete)
            break;
        const std::size_t len =
            nl ? static_cast<std::size_t>(static_cast<const char *>(nl) - text.data()) - pos
               : text.size() - pos;
        std::string_view line = text.substr(pos, len);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (line.find('\r') != std::string_view::npos)
            throw InputError({file,
                              static_cast<std::int64_t>(head.size() + 1),
                              static_cast<std::int64_t>(line.find('\r') + 1),
                              {}},
                             "carriage return (CR) without a line feed: expected LF or CRLF line "
                             "ends (convert a file with classic Mac CR line ends)");
        head.push_back({line, pos, static_cast<std::int64_t>(head.size() + 1)});
        pos += len + (nl ? 1 : 0);
    }
    bool anyText = false;
    for (const HeadLine &l : head)
        anyText = anyText || !trimmed(l.text).empty();
    if (!anyText)
        throw InputError({file, 0, 0, {}},
                         "empty file: expected a header line with channel names and rows of "
                         "numbers");

    // Options.
    std::vector<char> delimiters = {';', '\t', ',', ' '};
    std::vector<char> decimals = {'.', ','};
    if (const auto d = readerOption(options, "delimiter")) {
        const std::string v = lower(*d);
        if (v == ",")
            delimiters = {','};
        else if (v == ";")
            delimiters = {';'};
        else if (v == "tab" || v == "\t")
            delimiters = {'\t'};
        else if (v == "space" || v == "whitespace" || v == " ")
            delimiters = {' '};
        else
            throw InputError({file, 0, 0, "reader_options/delimiter"},
                             "expected \",\", \";\", \"tab\", \"space\" or \"whitespace\", found " +
                                 quotedForMessage(*d));
    }
    if (const auto d = readerOption(options, "decimal")) {
        if (*d == ".")
            decimals = {'.'};
        else if (*d == ",")
            decimals = {','};
        else
            throw InputError({file, 0, 0, "reader_options/decimal"},
                             "expected \".\" or \",\", found " + quotedForMessage(*d));
        if (decimals.front() == ',' && delimiters.size() == 1 && delimiters.front() == ',')
            throw InputError({file, 0, 0, "reader_options/decimal"},
                             "a decimal comma needs another delimiter than ','");
    }
    if (const auto d = readerOption(options, "date_order")) {
        const std::string v = lower(*d);
        if (v == "month_first")
            layout.dateOrder = DateOrder::MonthFirst;
        else if (v != "day_first")
            throw InputError({file, 0, 0, "reader_options/date_order"},
                             "expected \"day_first\" or \"month_first\", found " +
                                 quotedForMessage(*d));
    }
    bool noHeader = false, noUnits = false, unusedNone = false;
    const auto headerOpt = lineOption(options, "header_line", file, true, noHeader);
    const auto unitsOpt = lineOption(options, "units_line", file, true, noUnits);
    const auto dataOpt = lineOption(options, "first_data_line", file, false, unusedNone);
    for (const auto &[key, value] :
         {std::pair{"header_line", headerOpt}, std::pair{"units_line", unitsOpt},
          std::pair{"first_data_line", dataOpt}})
        if (value && static_cast<std::size_t>(*value) > head.size())
            throw InputError(
                {file, 0, 0, std::string("reader_options/") + key},
                "line " + std::to_string(*value) + " is beyond the first " +
                    std::to_string(head.size()) + " lines the reader inspects" +
                    (complete ? " (the file has " + std::to_string(head.size()) + " lines)" : ""));

    // Try every (delimiter, decimal) pair; keep the one with the most columns, then the most
    // consistent rows, then the earlier in {';' ',' / ';' '.' / tab / ',' / blanks}.
    Candidate best;
    std::vector<SplitLine> bestLines;
    int preference = 0;
    // Ties go to the earlier pair: ';' usually carries a decimal comma, tab and blanks a point.
    static constexpr std::pair<char, char> pairs[] = {
        {';', ','}, {';', '.'}, {'\t', '.'}, {'\t', ','}, {',', '.'}, {' ', '.'}, {' ', ','}};
    for (const auto &[delimiter, decimal] : pairs) {
        {
            ++preference;
            if (std::find(delimiters.begin(), delimiters.end(), delimiter) == delimiters.end() ||
                std::find(decimals.begin(), decimals.end(), decimal) == decimals.end())
                continue;
            std::vector<SplitLine> lines;
            lines.reserve(head.size());
            for (const HeadLine &l : head)
                lines.push_back(classify(l.text, delimiter, decimal));
            Candidate c;
            c.delimiter = delimiter;
            c.decimal = decimal;
            c.preference = preference;
            findStructure(lines, c, headerOpt, noHeader, unitsOpt, noUnits, dataOpt);
            if (!c.found)
                continue;
            const bool withHeader = c.headerIndex != SIZE_MAX;
            const bool bestHeader = best.found && best.headerIndex != SIZE_MAX;
            const auto key = [](const Candidate &x, bool h) {
                return std::tuple(h, x.fields, std::min<std::size_t>(x.rows, 50), -x.preference);
            };
            if (!best.found || key(c, withHeader) > key(best, bestHeader)) {
                best = c;
                bestLines = std::move(lines);
            }
        }
    }
    if (!best.found) {
        if (headerOpt || dataOpt || noHeader)
            throw InputError({file, headerOpt.value_or(dataOpt.value_or(0)), 0, {}},
                             "no rows of numbers found with the given reader options (header_line "
                             "/ first_data_line / delimiter / decimal)");
        // Say what is there: a header and nothing after it, or no structure at all.
        for (std::size_t i = 0; i < head.size(); ++i) {
            const SplitLine s = classify(head[i].text, delimiters.front(), '.');
            if (s.kind == LineKind::Text) {
                bool more = false;
                for (std::size_t j = i + 1; j < head.size(); ++j)
                    more = more || !trimmed(head[j].text).empty();
                if (!more && complete)
                    throw InputError({file, head[i].number, 0, {}},
                                     "header only: no data rows after the header line (expected "
                                     "rows of numbers)");
                break;
            }
        }
        throw InputError({file, 0, 0, {}},
                         "no data found: expected a header line followed by rows of numbers "
                         "separated by ',', ';', tab or blanks (the first " +
                             std::to_string(head.size()) + " lines were inspected)");
    }

    layout.delimiter = best.delimiter;
    layout.decimal = best.decimal;
    layout.tailIgnored = best.tailIgnored;
    layout.headerLine = best.headerIndex == SIZE_MAX ? 0 : head[best.headerIndex].number;
    layout.unitsLine = best.unitsIndex == SIZE_MAX ? 0 : head[best.unitsIndex].number;
    layout.firstDataLine = head[best.dataIndex].number;
    layout.dataOffset = head[best.dataIndex].offset;
    if (best.unitsIndex != SIZE_MAX && best.unitsIndex >= head.size())
        throw InputError({file, 0, 0, "reader_options/units_line"},
                         "units_line is beyond the inspected lines");

    // Preamble: lines above the header (or the data) and comment lines up to the data.
    const std::size_t preambleEnd =
        best.headerIndex == SIZE_MAX ? best.dataIndex : best.headerIndex;
    for (std::size_t i = 0; i < best.dataIndex; ++i) {
        if (i == best.headerIndex || i == best.unitsIndex)
            continue;
        if (i >= preambleEnd && bestLines[i].kind != LineKind::Comment)
            continue;
        if (auto p = preambleProperty(head[i].text, best.delimiter))
            layout.metadata.push_back(std::move(*p));
    }
    intervalFromPreamble(layout.metadata, layout);

    // Columns.
    const std::size_t n = best.fields;
    std::vector<std::string> names(n), units(n);
    if (best.headerIndex != SIZE_MAX) {
        const auto &h = bestLines[best.headerIndex].fields;
        for (std::size_t i = 0; i < n && i < h.size(); ++i)
            names[i] = h[i];
    }
    if (best.unitsIndex != SIZE_MAX) {
        const SplitLine u = classify(head[best.unitsIndex].text, best.delimiter, best.decimal);
        for (std::size_t i = 0; i < n && i < u.fields.size(); ++i)
            units[i] = stripBrackets(u.fields[i]);
    }
    layout.columns.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        DelimitedColumn &c = layout.columns[i];
        c.header = names[i];
        std::string name = labelWithoutUnit(names[i]);
        std::string unit = unitFromLabel(names[i]);
        std::string inName, inUnit;
        if (unit.empty() && splitInUnit(names[i], inName, inUnit)) {
            name = inName;
            unit = inUnit;
        }
        c.name = name;
        c.unit = units[i].empty() ? unit : units[i];
        std::string id = names[i].empty() ? "Column " + std::to_string(i + 1) : names[i];
        // Repeated header texts: the second is "<text> #2", the third "<text> #3", ...
        const std::string base = id;
        for (int k = 2; std::any_of(layout.columns.begin(),
                                    layout.columns.begin() + static_cast<std::ptrdiff_t>(i),
                                    [&](const DelimitedColumn &o) { return o.id == id; });
             ++k)
            id = base + " #" + std::to_string(k);
        c.id = id;
        if (c.name.empty())
            c.name = names[i].empty() ? c.id : names[i];
    }

    // Column kinds from the inspected rows: empty columns, date-time columns, date order.
    std::vector<std::size_t> nonEmpty(n, 0), dates(n, 0);
    std::vector<bool> increasing(n, true);
    std::vector<double> last(n, -std::numeric_limits<double>::infinity());
    int maxFirst = 0, maxSecond = 0;
    bool slashDates = false;
    std::size_t probed = 0;
    for (std::size_t i = best.dataIndex; i < bestLines.size() && probed < kProbeRows; ++i) {
        const SplitLine &l = bestLines[i];
        if (l.kind == LineKind::Blank)
            continue;
        if (l.kind != LineKind::Numeric || l.fields.size() < n)
            break;
        ++probed;
        for (std::size_t c = 0; c < n; ++c) {
            const std::string &f = l.fields[c];
            if (f.empty())
                continue;
            ++nonEmpty[c];
            double v = 0.0;
            if (parseNumber(f, best.decimal, v)) {
                increasing[c] = increasing[c] && v > last[c];
                last[c] = v;
            } else if (isDateTimeCell(f)) {
                ++dates[c];
                int a = 0, b = 0;
                std::size_t p = 0;
                if (readDigits(f, p, 1, 2, a) && p < f.size() && f[p] == '/') {
                    ++p;
                    if (readDigits(f, p, 1, 2, b) && p < f.size() && f[p] == '/') {
                        slashDates = true;
                        maxFirst = std::max(maxFirst, a);
                        maxSecond = std::max(maxSecond, b);
                    }
                }
            }
        }
    }
    if (slashDates && !readerOption(options, "date_order")) {
        if (maxSecond > 12 && maxFirst <= 12) {
            layout.dateOrder = DateOrder::MonthFirst;
            layout.warnings.push_back("dates with '/' read month first (mm/dd/yyyy): a day " +
                                      std::to_string(maxSecond) + " is in the second place");
        } else if (maxFirst <= 12) {
            layout.warnings.push_back(
                "dates like 01/03/2024 are ambiguous in the inspected rows: read day first "
                "(dd/mm/yyyy); set reader option date_order to \"month_first\" for US dates");
        }
    }
    for (std::size_t c = 0; c < n; ++c) {
        DelimitedColumn &col = layout.columns[c];
        if (nonEmpty[c] == 0 && probed > 0) {
            col.ignored = true;
            layout.warnings.push_back("column " + std::to_string(c + 1) + " '" + col.id +
                                      "' is empty in the first " + std::to_string(probed) +
                                      " rows: not listed and not read");
        } else if (dates[c] > 0 && dates[c] == nonEmpty[c]) {
            col.dateTime = true;
            col.unit = "s";
        } else if (dates[c] > 0) {
            layout.warnings.push_back("column '" + col.id +
                                      "' mixes numbers and date-times in the first rows");
        }
    }

    // The time column.
    bool noTime = false;
    if (const auto t = columnOption(options, layout.columns, file, noTime)) {
        if (layout.columns[*t].ignored)
            throw InputError({file, layout.headerLine, static_cast<std::int64_t>(*t + 1),
                              "reader_options/time_column"},
                             "time column '" + layout.columns[*t].id + "' is empty");
        layout.timeColumn = *t;
    } else if (!noTime) {
        for (std::size_t c = 0; c < n && !layout.timeColumn; ++c)
            if (!layout.columns[c].ignored && isTimeName(layout.columns[c].name))
                layout.timeColumn = c;
        for (std::size_t c = 0; c < n && !layout.timeColumn; ++c)
            if (!layout.columns[c].ignored && layout.columns[c].dateTime)
                layout.timeColumn = c;
        if (!layout.timeColumn && n > 0 && !layout.columns[0].ignored) {
            const auto u = findUnit(layout.columns[0].unit);
            const bool timeUnit = u && u->dimension == Dimension::Time;
            // The first column when it is in a time unit, or has no unit and increases strictly
            // (a sample index is taken as time too: the profile may override it).
            if (timeUnit ||
                (layout.columns[0].unit.empty() && increasing[0] && probed >= 2 && n > 1))
                layout.timeColumn = 0;
        }
    }
    if (layout.timeColumn)
        layout.dt_s.reset(); // the time column rules over a preamble rate

    // What was found, in the option syntax, so that a profile can pin it.
    layout.metadata.push_back({"reader.delimiter", delimiterOptionText(layout.delimiter)});
    layout.metadata.push_back({"reader.decimal", std::string(1, layout.decimal)});
    layout.metadata.push_back(
        {"reader.header_line", layout.headerLine ? std::to_string(layout.headerLine) : "none"});
    layout.metadata.push_back(
        {"reader.units_line", layout.unitsLine ? std::to_string(layout.unitsLine) : "none"});
    layout.metadata.push_back({"reader.first_data_line", std::to_string(layout.firstDataLine)});
    return layout;
}

// --- counting rows ---------------------------------------------------------------------------

std::int64_t countDataRows(std::string_view text, std::size_t dataOffset)
{
    // rows = newlines - empty lines ("\n\n" and "\n\r\n" end an empty line) + an unterminated
    // last line. The first data line is never empty, so nothing before dataOffset matters.
    const char *const begin = text.data() + std::min(dataOffset, text.size());
    const char *const end = text.data() + text.size();
    std::int64_t newlines = 0, empties = 0;
    const char *p = begin;
#if defined(__SSE2__)
    std::uint64_t prevNl = 0, prevCr = 0; // bits 62-63: the previous block's last two bytes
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
        newlines += std::popcount(nl);
        // Byte j ends an empty line when j-1 is '\n', or j-1 is '\r' and j-2 is '\n'.
        const std::uint64_t nl1 = (nl << 1) | (prevNl >> 63);
        const std::uint64_t cr1 = (cr << 1) | (prevCr >> 63);
        const std::uint64_t nl2 = (nl << 2) | (prevNl >> 62);
        empties += std::popcount(nl & (nl1 | (cr1 & nl2)));
        prevNl = nl;
        prevCr = cr;
        p += 64;
    }
#endif
    for (; p < end; ++p) {
        if (*p != '\n')
            continue;
        ++newlines;
        if (p > begin && (p[-1] == '\n' || (p[-1] == '\r' && p - 1 > begin && p[-2] == '\n')))
            ++empties;
    }
    std::int64_t rows = newlines - empties;
    // An unterminated last line is a row unless it is empty or a lone CR.
    if (end > begin && end[-1] != '\n') {
        std::size_t k = static_cast<std::size_t>(end - begin);
        while (k > 0 && begin[k - 1] != '\n')
            --k;
        const char *lineStart = begin + k;
        if (!(end - lineStart == 1 && *lineStart == '\r'))
            ++rows;
    }
    return rows;
}

// --- reading rows ----------------------------------------------------------------------------

namespace {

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
            char buffer[kMaxNumberChars + 1];
            std::size_t len = 0;
            const char *q = p;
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
        p = parser.row(p, line, [&](std::size_t c, double v) {
            if (c == timeColumn && checkTime) {
                if (!(v > lastTime)) {
                    const std::string id = layout.columns[c].id;
                    throw InputError(
                        {file, line, static_cast<std::int64_t>(c + 1), id},
                        (v == lastTime ? "repeated time " : "time ") + formatDouble(v) +
                            (v == lastTime ? " (as on line " : " is before the time on line ") +
                            std::to_string(lastTimeLine) +
                            (v == lastTime ? ")" : " (" + formatDouble(lastTime) + ")") +
                            ": expected the time column to increase strictly");
                }
                lastTime = v;
                lastTimeLine = line;
            }
            targets[c]->push_back(v);
        });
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
