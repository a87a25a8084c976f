#pragma once
// analyseRunFile(): the run analysis of a long pulse recording straight from its run CSV file, in
// bounded memory (one block of the file, a few engine cycles of each channel and the per-block
// results), with the numbers analyseRun(readRunCsv(path), ...) gives, bit for bit.
//
// The file is read block by block, its rows first counted per channel without reading a
// number (PulseCsvReader::countRows, the record's length the geometry needs from its start).
// Pass 1 repairs each channel's pulse train (PulseRepairPass) and, beside it, finds its butt
// joint and stripe geometry (PulseGeometryPass) on the counted length; a channel whose repaired
// length is not the count (edges inserted or removed), or whose joint is not where its first
// revolutions put it, has its geometry found again in one more pass (rarely two). The last pass
// turns the edges into angles and resamples both channels into order-track blocks
// (TwoChannelTrackStream) and, when asked, the waveform (WaveformStream); a channel with nothing
// repaired goes in as read. With
// AnalysisControl::threads other than 1 the blocks are parsed on the reader's workers.
//
// The text is parsed once: pass 1 keeps a copy of the two channels' edges in a temporary file
// (io/EdgeScratch.h, in $TMPDIR: 4 bytes an edge, about a sixth of the file, gone with the
// analysis), which the later passes read back. Where no such file can be made or written, they
// read the text again; the results are the same either way.
// Errors are those of the whole-run path, in its order (the file's first, then the
// identification's, the decoder's, the resampler's, the tracker's).

#include <torsion/core/analysis/RunAnalysis.h>

#include <QString>

#include <optional>

namespace torsion::core {

/// Pulse files of this size or more are streamed by analyseRunFile() rather than loaded whole
/// (torsionbench-cli track, the GUI's per-run views): below it loading is faster (streaming costs
/// about 1.3 times the CPU: the rows counted, the edges copied to a scratch file and read back),
/// above it the whole run would hold about 1.5 times the file in memory.
inline constexpr long long kStreamFrom_bytes = 256LL << 20;

/// The analysis of the run CSV pulse file `path` when it can be streamed: order tracks (with
/// their identification, order map and Campbell grids) and the waveform (made in the last pass,
/// handed out as it grows through AnalysisControl::waveformGrown; no harmonics) of a file whose
/// pulse channels are the casing and the ring (and maybe a `tacho`, which is not analysed).
/// nullopt when it cannot (another layout, other channels, harmonics asked): the caller loads
/// the run and calls analyseRun(). Stops between blocks of every read (AnalysisCancelled).
/// Thread-safe; uses the calling thread and, with `control.threads` other than 1, that many
/// (0: one per core) to parse the file.
[[nodiscard]] std::optional<RunResult> analyseRunFile(const QString &path,
                                                      const RunAnalysisSettings &settings,
                                                      const RunOutputs &outputs = {},
                                                      const AnalysisControl &control = {});

} // namespace torsion::core
