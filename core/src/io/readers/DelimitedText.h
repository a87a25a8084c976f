#pragma once
// Delimited text (CSV / TSV / TXT exports of acquisition systems): the layout of a file found from
// its first lines (delimiter, decimal separator, preamble, header and units rows, time column),
// and the streaming row parser that reads the data rows of a memory-mapped file. Used by
// DelimitedTextReader.cpp only; the rules are documented there and in the README.

#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/SourceChannels.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core::detail {

/// How "01/03/2024" is read.
enum class DateOrder { DayFirst, MonthFirst };

/// A date and/or time of day as written in a cell. Seconds are split into whole seconds and a
/// fraction so that differences of nearby time stamps keep their microseconds.
struct DateTimeCell
{
    bool hasDate = false;
    bool hasTime = false;
    bool hasZone = false;
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    int zoneOffset_min = 0;
    std::int64_t wholeSeconds = 0; ///< since 1970-01-01 (or since midnight without a date), UTC
    double fraction = 0.0;         ///< [0, 1)
    std::string fractionDigits;    ///< as written, for the ISO text of the start
};

/// Parses "2024-03-01T12:00:00.125", "2024-03-01 12:00:00,125", "01.03.2024 12:00:00.125",
/// "01/03/2024 12:00", "2012/11/09", "12:00:00.5" (time of day), with an optional "Z" or
/// "+01:00" zone. False when `text` is none of these or a field is out of range.
[[nodiscard]] bool parseDateTime(std::string_view text, DateOrder order, DateTimeCell &out);
/// ISO 8601 text of a parsed cell ("2024-03-01T12:00:00.125", "12:00:00.5" without a date).
[[nodiscard]] std::string isoText(const DateTimeCell &cell);

struct DelimitedColumn
{
    std::string header;    ///< the header cell as written (unquoted, trimmed); empty when none
    std::string id;        ///< unique id (header text, " #2" for repeats, "Column 3" when empty)
    std::string name;      ///< header without its unit
    std::string unit;      ///< from the units row, else from the header; as written
    bool ignored = false;  ///< empty in every inspected row (LabVIEW X_Value without x values)
    bool dateTime = false; ///< cells are dates / times of day, read as seconds from the first row
};

/// Everything found about a file from its first lines.
struct DelimitedLayout
{
    char delimiter = ',';                 ///< ',', ';', '\t', or ' ' for runs of blanks
    char decimal = '.';                   ///< '.' or ','
    std::int64_t headerLine = 0;          ///< 1-based, 0 = the file has no header
    std::int64_t unitsLine = 0;           ///< 1-based, 0 = none
    std::int64_t firstDataLine = 0;       ///< 1-based
    std::size_t dataOffset = 0;           ///< byte offset of the first data line in the text
    std::vector<DelimitedColumn> columns; ///< one per field of a data row
    bool tailIgnored = false; ///< a trailing LabVIEW "Comment" column: text after the last field
    std::optional<std::size_t> timeColumn;
    DateOrder dateOrder = DateOrder::DayFirst;
    std::optional<double> dt_s; ///< from the preamble (sample rate / interval), no time column
    double start_s = 0.0;       ///< from the preamble (LabVIEW X0)
    std::vector<SourceProperty> metadata;
    std::vector<std::string> warnings;
};

/// Checks the encoding (UTF-16/32 refused, UTF-8 byte-order mark skipped) and returns the text
/// after the byte-order mark. InputError naming `file` on UTF-16 / binary input.
[[nodiscard]] std::string_view textAfterBom(std::string_view bytes, const std::string &file);

/// Finds the layout from the first lines of `text` (after the byte-order mark) honouring the
/// reader options (delimiter, decimal, header_line, units_line, time_column, first_data_line,
/// date_order). `complete` says whether `text` is the whole file (else its last, possibly cut
/// line is not used). InputError naming `file` when no header and data are found.
[[nodiscard]] DelimitedLayout detectLayout(std::string_view text, bool complete,
                                           const std::string &file, const ReaderOptions &options);

/// Part of detectLayout() (DelimitedColumns.cpp): the `n` columns of `layout` named from the
/// header and units-line cells (either may be empty), their kinds (empty, date-time) and the
/// date order from the first data `rows` (each with at least `n` fields), and the time column
/// (reader option "time_column", else by name, kind or unit). Adds warnings to `layout`.
void describeColumns(DelimitedLayout &layout, std::size_t n, const std::vector<std::string> &header,
                     const std::vector<std::string> &unitTexts,
                     std::span<const std::vector<std::string> *const> rows,
                     const ReaderOptions &options, const std::string &file);

/// Counts data rows (lines that are not empty; CRLF or LF) from the first data line on, fed in
/// pieces of any size, 64 bytes at a time: no parsing.
class RowCounter
{
public:
    void feed(std::string_view bytes);
    [[nodiscard]] std::int64_t rows() const;

private:
    std::int64_t m_newlines = 0;
    std::int64_t m_empties = 0;
    std::int64_t m_lineLength = 0; ///< bytes after the last '\n' so far
    char m_prev1 = 0;              ///< the last byte fed
    char m_prev2 = 0;              ///< the byte before it
};

/// Rows to reserve for a read: from the mean length of the first 1000 data lines, plus 10 %
/// (a full count would cost a pass over the mapped file), at most one per two bytes.
[[nodiscard]] std::int64_t estimateDataRows(std::string_view text, std::size_t dataOffset);

/// Number of data rows from `dataOffset` to the end of `text` (RowCounter over it).
[[nodiscard]] std::int64_t countDataRows(std::string_view text, std::size_t dataOffset);

/// Reads the data rows of `text` from `layout.dataOffset`: the columns whose `wanted` flag is
/// set go to `out` (one vector per column, same indexing as layout.columns; others untouched),
/// at most `maxRows` rows. Date-time columns become seconds relative to their first row; the
/// time column must increase strictly. Returns the rows read. InputError naming `file`, the
/// line, the field number and the column id for a bad cell, a short or long row.
std::int64_t readDataRows(std::string_view text, const DelimitedLayout &layout,
                          const std::vector<bool> &wanted, std::vector<std::vector<double>> &out,
                          std::int64_t maxRows, const std::string &file);

/// Parses the single data line starting at byte `offset` (the last row of the file, found from
/// its end) as line `lineNumber`; `firstRowTimes` are the date-time cells of the first row
/// (per column) so that date-time columns come out relative to it.
void readOneRow(std::string_view text, std::size_t offset, std::int64_t lineNumber,
                const DelimitedLayout &layout, const std::vector<bool> &wanted,
                const std::vector<DateTimeCell> &firstRowTimes, std::vector<double> &values,
                const std::string &file);

/// The date-time cells of the first data row (default cells for other columns).
[[nodiscard]] std::vector<DateTimeCell>
firstRowDateTimes(std::string_view text, const DelimitedLayout &layout, const std::string &file);

} // namespace torsion::core::detail
