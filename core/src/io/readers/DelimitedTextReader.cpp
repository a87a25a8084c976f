// Delimited text behind the registry: the CSV / TSV / TXT exports of acquisition systems
// (Dewesoft, HBM catman, NI LabVIEW / DIAdem text, imc, Simcenter), found from the file itself.
//
// Layout (DelimitedText.cpp detects it from the first 400 lines; reader options override it):
// - Encoding: UTF-8 or ASCII; a UTF-8 byte-order mark is skipped, UTF-16/32 is refused. LF or
//   CRLF line ends.
// - Delimiter and decimal separator: every pair of {';', tab, ',', runs of blanks} and {'.', ','}
//   (not ',' with ',') is tried; the pair is kept under which a header line is followed by rows
//   of numbers with the same field count, preferring (1) a layout with a header, (2) more
//   columns, (3) more consistent rows (up to 50), (4) the order ';'+',', ';'+'.', tab+'.', tab+',',
//   ','+'.', blanks+'.', blanks+','. Cells are
//   numbers in that decimal only: "1.5" in a decimal-comma file is an error, never re-guessed.
//   Fields may be quoted ("..." with "" for a quote; delimiters inside quotes are text).
// - Header: the first line with more text fields than numeric ones that is followed (blank lines
//   aside) by numeric rows of its field count, or by a units row and then numeric rows. Without
//   such a line the data start at the first of at least two numeric rows, columns are named
//   "Column 1", "Column 2", ... A trailing delimiter on every line is allowed; a last header
//   field "Comment" (LabVIEW) is not a channel and the text after the last field is ignored.
// - Units row: the line between header and data when every non-empty field is a bracketed text,
//   a unit of the unit table, or a short word without blanks, and at least one is a known unit
//   or bracketed. Units from the header: "Speed [rpm]", "Speed (rpm)", "Angle in deg". The units
//   row wins over the header's unit.
// - Preamble (lines above the header, and '#', '%', '//' comment lines up to the data): each line
//   "key<delimiter>value[<delimiter>value...]" (values joined by "; "), else "key: value" or
//   "key=value", becomes a file metadata entry in file order (repeated keys are kept; property()
//   gives the first). Lines without a key or value are skipped. The sample interval comes from
//   the first key among sample rate / sampling rate / Abtastrate / fs (value with an optional
//   frequency unit, default Hz) or Delta_X / dt / sample interval / time step (time unit, default
//   s); X0 gives the start time. It is used only when there is no time column.
// - Ids: the header text as written (quotes removed, trimmed); the second and later columns with
//   the same text get " #2", " #3", ...; an empty header cell is "Column <n>". Name = the header
//   without its unit. A column empty in all of the first 200 rows (LabVIEW X_Value without x
//   values) is not listed and not read, with a warning.
// - Time column: reader option time_column (id, name or 1-based index, "none"); else the first
//   column named time / zeit / t / time_s / timestamp / datetime / x_value / ... (case-insensitive,
//   also "Time (abs)"), else the first date-time column, else the first column when its unit is a
//   time unit, or when it has no unit and increases strictly over the inspected rows. Other
//   channels name it as their timeChannel. It must increase strictly: read() refuses a repeated
//   or decreasing time with the line (the run validation would refuse it later without a line).
// - Date-time cells (ISO "2024-03-01T12:00:00.125", "2024-03-01 12:00:00,125", German
//   "01.03.2024 12:00:00.125", "01/03/2024 12:00", year-first "2024/03/01", or a time of day
//   "12:00:00.125"; an optional "Z" or "+01:00" zone is applied) become seconds after the first
//   row, unit "s"; the first row's date-time is the property "start_datetime" (ISO 8601) of the
//   file and of the column. "dd/mm/yyyy" vs "mm/dd/yyyy": day first unless a second number above
//   12 appears in the inspected rows (then month first, with a warning); when every inspected date
//   is ambiguous, day first with a warning (reader option date_order: day_first | month_first).
//   A date and a time in separate columns are read as two date-time columns.
// - Sample count: the data lines after the first data line (empty lines are not rows) counted
//   without parsing. Every data row must have all fields: an empty cell, a short or long row, a
//   text or non-finite number is an InputError with file:line:field-number (column id).

#include "DelimitedText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cstring>
#include <limits>

namespace torsion::core {

namespace {

using detail::DelimitedLayout;

/// Largest head inspected for the layout; a longer first line is not a delimited text.
constexpr std::size_t kLayoutHeadBytes = 4u << 20;

/// The file's bytes, memory-mapped (read into memory only when mapping fails).
class FileText
{
public:
    explicit FileText(const QString &path) : m_file(path), m_name(path.toStdString())
    {
        if (!m_file.open(QIODevice::ReadOnly))
            throw InputError({m_name, 0, 0, {}},
                             "cannot open file: " + m_file.errorString().toStdString());
        const qint64 size = m_file.size();
        if (size > 0) {
            if (uchar *p = m_file.map(0, size)) {
                m_bytes = std::string_view(reinterpret_cast<const char *>(p),
                                           static_cast<std::size_t>(size));
            } else {
                m_copy = m_file.readAll();
                m_bytes =
                    std::string_view(m_copy.constData(), static_cast<std::size_t>(m_copy.size()));
            }
        }
        m_text = detail::textAfterBom(m_bytes, m_name);
    }

    [[nodiscard]] std::string_view text() const { return m_text; }
    [[nodiscard]] const std::string &name() const { return m_name; }

    [[nodiscard]] DelimitedLayout layout(const ReaderOptions &options) const
    {
        const bool complete = m_text.size() <= kLayoutHeadBytes;
        return detail::detectLayout(complete ? m_text : m_text.substr(0, kLayoutHeadBytes),
                                    complete, m_name, options);
    }

private:
    QFile m_file;
    std::string m_name;
    QByteArray m_copy;
    std::string_view m_bytes;
    std::string_view m_text;
};

/// The first kLayoutHeadBytes of a file, read (not mapped), and a streamed row count: listing a
/// 1 GB file reads the head and counts newlines through one small buffer.
class FileHead
{
public:
    explicit FileHead(const QString &path) : m_file(path), m_name(path.toStdString())
    {
        if (!m_file.open(QIODevice::ReadOnly))
            throw InputError({m_name, 0, 0, {}},
                             "cannot open file: " + m_file.errorString().toStdString());
        m_complete = m_file.size() <= static_cast<qint64>(kLayoutHeadBytes);
        m_head = m_file.read(static_cast<qint64>(kLayoutHeadBytes));
        m_text = detail::textAfterBom(
            std::string_view(m_head.constData(), static_cast<std::size_t>(m_head.size())), m_name);
    }

    [[nodiscard]] std::string_view text() const { return m_text; }
    [[nodiscard]] const std::string &name() const { return m_name; }

    [[nodiscard]] DelimitedLayout layout(const ReaderOptions &options) const
    {
        return detail::detectLayout(m_text, m_complete, m_name, options);
    }

    /// Rows from the first data line to the end of the file.
    [[nodiscard]] std::int64_t countRows(std::size_t dataOffset)
    {
        detail::RowCounter counter;
        counter.feed(m_text.substr(std::min(dataOffset, m_text.size())));
        QByteArray buffer(1 << 20, Qt::Uninitialized);
        while (true) {
            const qint64 n = m_file.read(buffer.data(), buffer.size());
            if (n < 0)
                throw InputError({m_name, 0, 0, {}},
                                 "read error: " + m_file.errorString().toStdString());
            if (n == 0)
                break;
            counter.feed(std::string_view(buffer.constData(), static_cast<std::size_t>(n)));
        }
        return counter.rows();
    }

private:
    QFile m_file;
    std::string m_name;
    QByteArray m_head;
    std::string_view m_text;
    bool m_complete = true;
};

bool containsAny(const std::string &lowerName, std::initializer_list<std::string_view> words)
{
    return std::any_of(words.begin(), words.end(),
                       [&](std::string_view w) { return lowerName.find(w) != std::string::npos; });
}

QuantityGuess guessOf(const std::string &name, const std::string &unit)
{
    std::string l(name);
    std::transform(l.begin(), l.end(), l.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool speedName = containsAny(l, {"speed", "drehzahl", "rpm", "velocity"});
    const bool tachoName = containsAny(l, {"tacho", "trigger", "1pr", "keyphasor", "once per"});
    if (const auto u = findUnit(unit)) {
        switch (u->dimension) {
        case Dimension::Angle:
            return QuantityGuess::AngularDisplacement;
        case Dimension::AngularSpeed:
            return QuantityGuess::AngularSpeed;
        case Dimension::Frequency:
            return speedName ? QuantityGuess::AngularSpeed : QuantityGuess::Unknown;
        case Dimension::Time:
            return containsAny(l, {"edge", "pulse", "flank", "impuls", "zebra"})
                       ? QuantityGuess::PulseEdgeTimes
                       : QuantityGuess::Unknown;
        case Dimension::Voltage:
            return tachoName ? QuantityGuess::TachoSquareWave : QuantityGuess::Unknown;
        case Dimension::Ticks:
            return QuantityGuess::PulseCounterTicks;
        default:
            return QuantityGuess::Unknown;
        }
    }
    if (speedName)
        return QuantityGuess::AngularSpeed;
    if (tachoName)
        return QuantityGuess::TachoSquareWave;
    if (containsAny(l, {"ticks", "counter"}))
        return QuantityGuess::PulseCounterTicks;
    return QuantityGuess::Unknown;
}

/// Column indices of the requested ids (all listed columns when empty), in request order.
std::vector<std::size_t> resolveColumns(const DelimitedLayout &layout,
                                        std::span<const std::string> ids, const std::string &file)
{
    std::vector<std::size_t> out;
    if (ids.empty()) {
        for (std::size_t c = 0; c < layout.columns.size(); ++c)
            if (!layout.columns[c].ignored)
                out.push_back(c);
        return out;
    }
    for (const std::string &id : ids) {
        std::optional<std::size_t> found;
        for (std::size_t c = 0; c < layout.columns.size() && !found; ++c)
            if (!layout.columns[c].ignored && layout.columns[c].id == id)
                found = c;
        if (!found) {
            std::size_t matches = 0;
            for (std::size_t c = 0; c < layout.columns.size(); ++c)
                if (!layout.columns[c].ignored && layout.columns[c].name == id) {
                    found = c;
                    ++matches;
                }
            if (matches > 1)
                throw InputError({file, layout.headerLine, 0, id},
                                 "channel name '" + id + "' is not unique: use its id");
        }
        if (!found) {
            std::string known;
            for (const detail::DelimitedColumn &c : layout.columns)
                if (!c.ignored)
                    known += (known.empty() ? "'" : ", '") + c.id + "'";
            throw InputError({file, layout.headerLine, 0, id},
                             "no channel '" + id + "' in the file (channels: " + known + ")");
        }
        out.push_back(*found);
    }
    return out;
}

class DelimitedTextReader final : public RunReader
{
public:
    std::string name() const override { return "delimited"; }
    std::string displayName() const override { return "Delimited text (CSV, TSV, TXT)"; }
    std::vector<std::string> extensions() const override
    {
        return {"csv", "txt", "tsv", "dat", "asc"};
    }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const std::string ext = lowerExtension(fileName);
        const std::vector<std::string> exts = extensions();
        const bool ours = std::find(exts.begin(), exts.end(), ext) != exts.end();
        std::string_view text(reinterpret_cast<const char *>(head.data()), head.size());
        try {
            text = detail::textAfterBom(text, std::string(fileName));
        } catch (const InputError &) {
            return ours ? 30 : 0; // UTF-16 text export: listChannels() says so clearly
        }
        // Binary files: control characters other than tab, CR, LF, form feed.
        for (const char ch : text) {
            const auto c = static_cast<unsigned char>(ch);
            if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f')
                return 0;
        }
        if (text.substr(0, 19) == "# torsionbench-run:")
            return 40; // run CSV v1 claims it with 100
        try {
            const DelimitedLayout l =
                detail::detectLayout(text, head.size() < kSniffBytes, std::string(fileName), {});
            std::size_t listed = 0;
            for (const detail::DelimitedColumn &c : l.columns)
                listed += c.ignored ? 0 : 1;
            int score = 50;
            if (l.headerLine && listed >= 2)
                score = 80;
            else if (l.headerLine)
                score = 70;
            else if (listed >= 2)
                score = 60;
            return ours ? score : score - 40; // a text file of another name: at most 40
        } catch (const std::exception &) {
            return ours ? 20 : 0;
        }
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &options) const override
    {
        FileHead file(path);
        const DelimitedLayout layout = file.layout(options);
        const std::int64_t rows = file.countRows(layout.dataOffset);
        ChannelCatalogue cat;
        cat.reader = name();
        cat.file = file.name();
        cat.metadata = layout.metadata;
        cat.warnings = layout.warnings;
        std::vector<detail::DateTimeCell> first;
        const bool anyDate = std::any_of(layout.columns.begin(), layout.columns.end(),
                                         [](const auto &c) { return c.dateTime && !c.ignored; });
        if (anyDate)
            first = detail::firstRowDateTimes(file.text(), layout, file.name());
        const std::string timeId = layout.timeColumn ? layout.columns[*layout.timeColumn].id : "";
        if (layout.timeColumn && layout.columns[*layout.timeColumn].dateTime)
            cat.metadata.push_back({"start_datetime", detail::isoText(first[*layout.timeColumn])});
        for (std::size_t c = 0; c < layout.columns.size(); ++c) {
            const detail::DelimitedColumn &col = layout.columns[c];
            if (col.ignored)
                continue;
            SourceChannel ch;
            ch.id = col.id;
            ch.name = col.name;
            ch.unit = col.unit;
            ch.samples = rows;
            const bool isTime = layout.timeColumn == c;
            if (isTime) {
                ch.guess = QuantityGuess::Time;
            } else {
                ch.guess = col.dateTime ? QuantityGuess::Time : guessOf(col.name, col.unit);
                ch.timeChannel = timeId;
                if (!layout.timeColumn && layout.dt_s) {
                    ch.dt_s = layout.dt_s;
                    ch.start_s = layout.start_s;
                }
            }
            ch.properties.push_back({"column", std::to_string(c + 1)});
            if (!col.header.empty() && col.header != col.id)
                ch.properties.push_back({"header", col.header});
            if (col.dateTime)
                ch.properties.push_back({"start_datetime", detail::isoText(first[c])});
            cat.channels.push_back(std::move(ch));
        }
        return cat;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &options) const override
    {
        const FileText file(path);
        const DelimitedLayout layout = file.layout(options);
        const std::vector<std::size_t> columns = resolveColumns(layout, ids, file.name());
        const std::int64_t rows = detail::estimateDataRows(file.text(), layout.dataOffset);
        std::vector<bool> wanted(layout.columns.size(), false);
        for (const std::size_t c : columns)
            wanted[c] = true;
        std::vector<std::vector<double>> values(layout.columns.size());
        for (std::size_t c = 0; c < values.size(); ++c)
            if (wanted[c])
                values[c].reserve(static_cast<std::size_t>(rows));
        detail::readDataRows(file.text(), layout, wanted, values,
                             std::numeric_limits<std::int64_t>::max(), file.name());
        return channelData(layout, columns, values);
    }

    std::vector<ChannelPreview> preview(const QString &path, const ChannelCatalogue &catalogue,
                                        const ReaderOptions &options, std::size_t firstCount,
                                        std::int64_t fullReadLimit_bytes) const override
    {
        if (QFileInfo(path).size() <= fullReadLimit_bytes)
            return RunReader::preview(path, catalogue, options, firstCount, fullReadLimit_bytes);
        const FileText file(path);
        const DelimitedLayout layout = file.layout(options);
        std::vector<std::string> ids;
        for (const SourceChannel &c : catalogue.channels)
            ids.push_back(c.id);
        const std::vector<std::size_t> columns = resolveColumns(layout, ids, file.name());
        std::vector<bool> wanted(layout.columns.size(), false);
        for (const std::size_t c : columns)
            wanted[c] = true;
        std::vector<std::vector<double>> firstValues(layout.columns.size());
        detail::readDataRows(file.text(), layout, wanted, firstValues,
                             static_cast<std::int64_t>(firstCount), file.name());
        std::vector<ChannelPreview> out;
        for (std::size_t k = 0; k < columns.size(); ++k)
            out.push_back({ids[k], firstValues[columns[k]], std::nullopt, std::nullopt});
        // The last row, found from the end of the file (no pass over the data).
        const std::string_view text = file.text();
        std::size_t end = text.size();
        while (end > layout.dataOffset && (text[end - 1] == '\n' || text[end - 1] == '\r'))
            --end;
        std::size_t start = end;
        while (start > layout.dataOffset && text[start - 1] != '\n')
            --start;
        if (end > start) {
            std::vector<detail::DateTimeCell> first;
            if (std::any_of(layout.columns.begin(), layout.columns.end(),
                            [](const auto &c) { return c.dateTime; }))
                first = detail::firstRowDateTimes(text, layout, file.name());
            std::vector<double> last;
            try {
                detail::readOneRow(text, start, 0, layout, wanted, first, last, file.name());
            } catch (const InputError &e) {
                // Only now is the line number worth a count of the lines before it.
                InputLocation where = e.location();
                where.line =
                    1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(start),
                                   '\n');
                throw InputError(where, e.message());
            }
            for (std::size_t k = 0; k < columns.size(); ++k)
                out[k].last = last[columns[k]];
        }
        return out;
    }

private:
    static std::string lowerExtension(std::string_view fileName)
    {
        const std::size_t dot = fileName.rfind('.');
        const std::size_t slash = fileName.find_last_of("/\\");
        if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
            return {};
        std::string ext(fileName.substr(dot + 1));
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return ext;
    }

    static std::vector<ChannelData> channelData(const DelimitedLayout &layout,
                                                const std::vector<std::size_t> &columns,
                                                std::vector<std::vector<double>> &values)
    {
        std::vector<ChannelData> out;
        out.reserve(columns.size());
        for (std::size_t k = 0; k < columns.size(); ++k) {
            const std::size_t c = columns[k];
            ChannelData d;
            d.id = layout.columns[c].id;
            // A column asked for twice is copied; the last request takes the vector.
            const bool again = std::find(columns.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                                         columns.end(), c) != columns.end();
            d.values = again ? values[c] : std::move(values[c]);
            if (!layout.timeColumn && layout.dt_s) {
                d.dt_s = layout.dt_s;
                d.start_s = layout.start_s;
            }
            out.push_back(std::move(d));
        }
        return out;
    }
};

} // namespace

std::unique_ptr<RunReader> makeDelimitedTextReader()
{
    return std::make_unique<DelimitedTextReader>();
}

} // namespace torsion::core
