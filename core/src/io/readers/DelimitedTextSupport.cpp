// Delimited text: helpers shared by the layout detection and the row parser (fields, numbers,
// dates and times), and the encoding check.
#include "DelimitedTextSupport.h"
#include "DelimitedText.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <tuple>

namespace torsion::core::detail {

namespace delim {

using detail::trimmed;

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

} // namespace delim

namespace {

using namespace delim;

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

} // namespace torsion::core::detail
