// Delimited text: the layout of a file from its first lines (DelimitedTextReader.cpp documents
// the rules).
#include "DelimitedText.h"
#include "DelimitedTextSupport.h"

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

namespace {

using namespace delim;

constexpr std::size_t kMaxHeadLines = 400; ///< lines inspected for the layout
constexpr std::size_t kProbeRows = 200;    ///< data rows inspected for column kinds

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
        layout.dt_s = sampleIntervalFrom(v * factor, rate);
    }
}

/// The head of the file: up to kMaxHeadLines lines, the last one only when it is complete
/// (`complete`: `text` is the whole file). InputError for a lone CR or a file without text.
std::vector<HeadLine> readHead(std::string_view text, bool complete, const std::string &file)
{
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

    return head;
}

/// The reader options that constrain the layout: delimiters and decimals to try, the date
/// order (set in `layout`), pinned header / units / first data lines (checked against the
/// `headLines` inspected).
struct LayoutOptions
{
    std::vector<char> delimiters = {';', '\t', ',', ' '};
    std::vector<char> decimals = {'.', ','};
    std::optional<std::int64_t> headerLine, unitsLine, firstDataLine;
    bool noHeader = false; ///< header_line = none
    bool noUnits = false;  ///< units_line = none
};

LayoutOptions layoutOptions(const ReaderOptions &options, std::size_t headLines, bool complete,
                            const std::string &file, DelimitedLayout &layout)
{
    LayoutOptions o;
    std::vector<char> &delimiters = o.delimiters;
    std::vector<char> &decimals = o.decimals;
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
    bool unusedNone = false;
    o.headerLine = lineOption(options, "header_line", file, true, o.noHeader);
    o.unitsLine = lineOption(options, "units_line", file, true, o.noUnits);
    o.firstDataLine = lineOption(options, "first_data_line", file, false, unusedNone);
    for (const auto &[key, value] :
         {std::pair{"header_line", o.headerLine}, std::pair{"units_line", o.unitsLine},
          std::pair{"first_data_line", o.firstDataLine}})
        if (value && static_cast<std::size_t>(*value) > headLines)
            throw InputError(
                {file, 0, 0, std::string("reader_options/") + key},
                "line " + std::to_string(*value) + " is beyond the first " +
                    std::to_string(headLines) + " lines the reader inspects" +
                    (complete ? " (the file has " + std::to_string(headLines) + " lines)" : ""));

    return o;
}

/// Tries every (delimiter, decimal) pair the options allow; keeps the one with the most
/// columns, then the most consistent rows, then the earlier in {';' ',' / ';' '.' / tab / ','
/// / blanks}. `bestLines` are the head lines split by it. InputError saying what the head holds
/// when no pair gives rows of numbers.
Candidate bestCandidate(const std::vector<HeadLine> &head, const LayoutOptions &opt, bool complete,
                        const std::string &file, std::vector<SplitLine> &bestLines)
{
    Candidate best;
    int preference = 0;
    // Ties go to the earlier pair: ';' usually carries a decimal comma, tab and blanks a point.
    static constexpr std::pair<char, char> pairs[] = {
        {';', ','}, {';', '.'}, {'\t', '.'}, {'\t', ','}, {',', '.'}, {' ', '.'}, {' ', ','}};
    for (const auto &[delimiter, decimal] : pairs) {
        {
            ++preference;
            if (std::find(opt.delimiters.begin(), opt.delimiters.end(), delimiter) ==
                    opt.delimiters.end() ||
                std::find(opt.decimals.begin(), opt.decimals.end(), decimal) == opt.decimals.end())
                continue;
            std::vector<SplitLine> lines;
            lines.reserve(head.size());
            for (const HeadLine &l : head)
                lines.push_back(classify(l.text, delimiter, decimal));
            Candidate c;
            c.delimiter = delimiter;
            c.decimal = decimal;
            c.preference = preference;
            findStructure(lines, c, opt.headerLine, opt.noHeader, opt.unitsLine, opt.noUnits,
                          opt.firstDataLine);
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
        if (opt.headerLine || opt.firstDataLine || opt.noHeader)
            throw InputError({file, opt.headerLine.value_or(opt.firstDataLine.value_or(0)), 0, {}},
                             "no rows of numbers found with the given reader options (header_line "
                             "/ first_data_line / delimiter / decimal)");
        // Say what is there: a header and nothing after it, or no structure at all.
        for (std::size_t i = 0; i < head.size(); ++i) {
            const SplitLine s = classify(head[i].text, opt.delimiters.front(), '.');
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

    return best;
}

} // namespace

DelimitedLayout detectLayout(std::string_view text, bool complete, const std::string &file,
                             const ReaderOptions &options)
{
    DelimitedLayout layout;
    const std::vector<HeadLine> head = readHead(text, complete, file);
    const LayoutOptions opt = layoutOptions(options, head.size(), complete, file, layout);
    std::vector<SplitLine> bestLines;
    const Candidate best = bestCandidate(head, opt, complete, file, bestLines);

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

    // Columns: names and units from the header, kinds from the first data rows, the time column.
    std::vector<std::string> header, units;
    if (best.headerIndex != SIZE_MAX)
        header = bestLines[best.headerIndex].fields;
    if (best.unitsIndex != SIZE_MAX)
        units = classify(head[best.unitsIndex].text, best.delimiter, best.decimal).fields;
    std::vector<const std::vector<std::string> *> rows;
    for (std::size_t i = best.dataIndex; i < bestLines.size() && rows.size() < kProbeRows; ++i) {
        const SplitLine &l = bestLines[i];
        if (l.kind == LineKind::Blank)
            continue;
        if (l.kind != LineKind::Numeric || l.fields.size() < best.fields)
            break;
        rows.push_back(&l.fields);
    }
    describeColumns(layout, best.fields, header, units, rows, options, file);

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

} // namespace torsion::core::detail
