// Delimited text: the columns of a layout (names, units, kinds) and its time column, from the
// header texts and the first data rows that detectLayout() found (DelimitedTextReader.cpp
// documents the rules).
#include "DelimitedText.h"
#include "DelimitedTextSupport.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/Units.h>

#include <algorithm>
#include <charconv>
#include <limits>

namespace torsion::core::detail {

namespace {

using namespace delim;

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

/// Ids, names and units of the `n` columns from the header cells and the units-line cells.
void nameColumns(DelimitedLayout &layout, std::size_t n, const std::vector<std::string> &header,
                 const std::vector<std::string> &unitTexts)
{
    std::vector<std::string> names(n), units(n);
    for (std::size_t i = 0; i < n && i < header.size(); ++i)
        names[i] = header[i];
    for (std::size_t i = 0; i < n && i < unitTexts.size(); ++i)
        units[i] = stripBrackets(unitTexts[i]);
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
}

/// Empty, date-time and mixed columns and the date order from the first data rows; `increasing`
/// tells per column whether its numbers increase strictly.
void probeColumnKinds(DelimitedLayout &layout, std::size_t n,
                      std::span<const std::vector<std::string> *const> rows,
                      const ReaderOptions &options, std::vector<bool> &increasing)
{
    std::vector<std::size_t> nonEmpty(n, 0), dates(n, 0);
    increasing.assign(n, true);
    std::vector<double> last(n, -std::numeric_limits<double>::infinity());
    int maxFirst = 0, maxSecond = 0;
    bool slashDates = false;
    const std::size_t probed = rows.size();
    for (const std::vector<std::string> *row : rows) {
        for (std::size_t c = 0; c < n; ++c) {
            const std::string &f = (*row)[c];
            if (f.empty())
                continue;
            ++nonEmpty[c];
            double v = 0.0;
            if (parseNumber(f, layout.decimal, v)) {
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
}

/// The time column: the reader option, else a time name, else a date-time column, else the first
/// column in a time unit or without unit and increasing.
void chooseTimeColumn(DelimitedLayout &layout, std::size_t n, std::size_t probed,
                      const std::vector<bool> &increasing, const ReaderOptions &options,
                      const std::string &file)
{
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
}

} // namespace

void describeColumns(DelimitedLayout &layout, std::size_t n, const std::vector<std::string> &header,
                     const std::vector<std::string> &unitTexts,
                     std::span<const std::vector<std::string> *const> rows,
                     const ReaderOptions &options, const std::string &file)
{
    nameColumns(layout, n, header, unitTexts);
    std::vector<bool> increasing;
    probeColumnKinds(layout, n, rows, options, increasing);
    chooseTimeColumn(layout, n, rows.size(), increasing, options, file);
}

} // namespace torsion::core::detail
