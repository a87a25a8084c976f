#pragma once
// analyseRunFile(): the run analysis of a long pulse recording straight from its run CSV file, in
// bounded memory (one block of the file, a few engine cycles of each channel and the per-block
// results), with the numbers analyseRun(readRunCsv(path), ...) gives, bit for bit.
//
// The file is read block by block three times: pass 1 repairs each channel's pulse train
// (PulseRepairPass), pass 2 finds its butt joint and stripe geometry (PulseGeometryPass; once more
// in the rare case the joint is not where the first revolutions put it), pass 3 turns the edges
// into angles and resamples both channels into order-track blocks (TwoChannelTrackStream).
// Errors are those of the whole-run path, in its order (the file's first, then the
// identification's, the decoder's, the resampler's, the tracker's).

#include <torsion/core/analysis/RunAnalysis.h>

#include <QString>

#include <optional>

namespace torsion::core {

/// The analysis of the run CSV pulse file `path` when it can be streamed: order tracks (with
/// their identification, order map and Campbell grids; no harmonics, no waveform) of a file whose
/// pulse channels are the casing and the ring (and maybe a `tacho`, which is not analysed).
/// nullopt when it cannot (another layout, other channels, harmonics or a waveform asked): the
/// caller loads the run and calls analyseRun(). Thread-safe; uses the calling thread.
[[nodiscard]] std::optional<RunResult> analyseRunFile(const QString &path,
                                                      const RunAnalysisSettings &settings,
                                                      const RunOutputs &outputs = {},
                                                      const AnalysisControl &control = {});

} // namespace torsion::core
