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

#include <string>
#include <string_view>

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

} // namespace torsion::core
