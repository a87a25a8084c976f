#pragma once

#include "CoreAdapters.h"
#include "RunCache.h"

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/analysis/RunFileAnalysis.h>

#include <QString>

#include <memory>
#include <stop_token>

namespace torsion::app {

class CampaignDocument;

/// What it takes to draw run `row` of a campaign document in the per-run views, gathered on
/// the GUI thread (the document is not thread-safe) for loadRunViews on a worker.
struct RunViewsRequest
{
    int row = -1;
    RunSource source;
    core::RunAnalysisSettings settings;
    /// The campaign analysis' result of the run (or the one the views made before); null: the
    /// run is read and analysed once.
    std::shared_ptr<const core::RunResult> analysed;
    QString name; ///< the run's name in titles and legends (its file's base name)
    /// A run CSV pulse file of this size or more is analysed straight from its file
    /// (core::analyseRunFile, bounded memory) and never loaded whole into the run cache.
    qint64 streamFrom_bytes = core::kStreamFrom_bytes;
};

/// The size from which the views stream a pulse file: core::kStreamFrom_bytes, or the
/// environment variable TORSIONBENCH_STREAM_FROM_BYTES when it holds a byte count (tests).
[[nodiscard]] qint64 streamFromBytes();

/// The request for run `row` of `document`. Throws what CampaignDocument::runSource and
/// core::runAnalysisSettings throw (an unreadable profile file, invalid settings).
[[nodiscard]] RunViewsRequest runViewsRequest(const CampaignDocument &document, int row);

/// The per-run views of `request`: the run read through `cache` (once), analysed by core when
/// the request holds no result (kept in the cache), mapped by runViews with `overlay`, the
/// waveform's level of detail built (WaveformView::buildLevelOfDetail); the reader's warnings
/// first. A long pulse file (RunViewsRequest::streamFrom_bytes) is analysed from its file
/// instead, its waveform's level of detail built as the waveform grows; the cache keeps its
/// result and metadata, not the run. Worker thread; throws what RunCache::load,
/// core::analyseRunFile and core::analyseRun throw, core::AnalysisCancelled on `stop`.
[[nodiscard]] RunViews loadRunViews(const RunViewsRequest &request, RunCache &cache,
                                    const CampbellOverlay &overlay, std::stop_token stop);

} // namespace torsion::app
