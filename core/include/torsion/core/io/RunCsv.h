#pragma once
// Run CSV v1: the plain-text run format of TorsionBench (reader and atomic writer).
//
// Layout:
//   # torsionbench-run: 1            (optional, first line)
//   # key: value                     (optional metadata lines, see RunMetadata)
//   header row
//   data rows
// Sampled layout: header `time_s,<channel>_<unit>,...` with unit rad | rad_s | rpm.
// Pulse layout:   header exactly `channel,edge_s`, one row per stripe edge (`casing,0.0001234`).
// Comma separated, '.' decimal point regardless of the locale, LF or CRLF, optional UTF-8 BOM.
// UTF-16/32 files are refused. NaN/Inf are refused. Time stamps and edges per channel must be
// strictly increasing. Blank lines are ignored; '#' lines after the header are comments.

#include <torsion/core/io/Run.h>

#include <QString>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// Reads a run CSV v1 file (memory-mapped, streamed, std::from_chars). Throws InputError with
/// file, line, column (and column name) and what was expected for every malformed input, and for
/// an unreadable file. Thread-safe (no shared state).
[[nodiscard]] Run readRunCsv(const QString &path);

/// Parses run CSV v1 text already in memory; `sourceName` is used in error messages.
[[nodiscard]] Run parseRunCsv(std::string_view text, const std::string &sourceName);

/// Serialises a run as CSV v1 text (metadata first, `# torsionbench-run: 1` first line, numbers
/// in shortest round-trip form). A run with sampled channels is written in the sampled layout,
/// one with only pulse channels in the pulse layout; a run with both kinds throws InputError
/// (CSV v1 holds one layout per file). Calls run.validate() first.
[[nodiscard]] std::string formatRunCsv(const Run &run);

/// Writes formatRunCsv(run) atomically (QSaveFile: either the whole new file or the old one).
/// Throws InputError naming the path on any I/O failure. Thread-safe for distinct paths.
void writeRunCsv(const Run &run, const QString &path);

/// A run CSV v1 file in the pulse layout read block by block, for analyses that stream a long
/// record through (PulseRepairPass): it holds one block of text and the edges in it (a few per
/// thread when parsed on several), never the file (read with read(2), not mapped: no file pages
/// stay in the process). The same parser and
/// the same checks and messages (file, line, column) as readRunCsv(); a problem is reported when
/// its block is read, so of several problems the first in the file is (readRunCsv() reports a
/// carriage return without a line feed before any other). Thread-safety: one object per thread.
class PulseCsvReader
{
public:
    /// Opens `path` and reads its metadata and header. Throws InputError as readRunCsv() does,
    /// and when the file is not in the pulse layout (isPulseCsv() tells without throwing).
    /// `threads` > 1: the blocks after the first are read ahead and parsed on that many threads
    /// of the reader's own (at most two blocks each ahead of next()); the edges, checks and
    /// messages are the same.
    explicit PulseCsvReader(const QString &path, std::size_t blockBytes = std::size_t(4) << 20,
                            int threads = 1);
    ~PulseCsvReader();
    PulseCsvReader(const PulseCsvReader &) = delete;
    PulseCsvReader &operator=(const PulseCsvReader &) = delete;

    /// The file's metadata (its source file set).
    [[nodiscard]] const RunMetadata &metadata() const;
    /// Pulse channels in the order of their first row so far.
    [[nodiscard]] std::vector<std::string> channels() const;
    /// Reads the next block: `edges[k]` gets the edge times [s] of channel k of channels() in it
    /// (resized to the channels, cleared first). False at the end of the file, after the checks
    /// readRunCsv() makes of the whole (data rows, at least 2 edges per channel).
    bool next(std::vector<std::vector<double>> &edges);

    /// Whether `path` is a run CSV file whose header is the pulse layout `channel,edge_s` (read
    /// from its first lines; false for another layout or an unreadable file).
    [[nodiscard]] static bool isPulseCsv(const QString &path);

    /// The number of lines of `path` that start with each of `channels` and a comma: on a valid
    /// pulse file the rows (edges) of each channel, found without parsing a number (several
    /// times faster than reading the file), for a pass that needs a record's length before it
    /// reads it. A hint only: nothing is checked, and a row written another way (a blank before
    /// the name) is not counted. Reads in blocks of `blockBytes`, one range of at least a block
    /// per thread, on up to `threads` threads. Throws InputError when the file cannot be read.
    /// A stop request ends it between blocks, with the rows counted so far (the caller that
    /// asked for the stop does not use them).
    [[nodiscard]] static std::vector<std::uint64_t>
    countRows(const QString &path, const std::vector<std::string> &channels, int threads = 1,
              std::size_t blockBytes = std::size_t(4) << 20, const std::stop_token &stop = {});

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core
