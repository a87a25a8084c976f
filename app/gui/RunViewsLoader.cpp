#include "RunViewsLoader.h"

#include "CampaignDocument.h"

#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/WaveformView.h>

#include <QFileInfo>

namespace torsion::app {

qint64 streamFromBytes()
{
    bool ok = false;
    const qint64 bytes = qEnvironmentVariable("TORSIONBENCH_STREAM_FROM_BYTES").toLongLong(&ok);
    return ok && bytes >= 0 ? bytes : core::kStreamFrom_bytes;
}

RunViewsRequest runViewsRequest(const CampaignDocument &document, int row)
{
    RunViewsRequest r;
    r.row = row;
    r.source = document.runSource(row);
    r.settings = core::runAnalysisSettings(document.campaign().analysis, &document.run(row));
    r.analysed = document.analysedRun(row);
    r.name = QFileInfo(r.source.path).completeBaseName();
    r.streamFrom_bytes = streamFromBytes();
    return r;
}

namespace {

/// Whether the views analyse the run straight from its file: a run CSV pulse file (no import
/// profile, given or named by its file) of the request's size or more.
bool streamsFromFile(const RunViewsRequest &request)
{
    return !request.source.profile && request.source.profilePath.isEmpty() &&
           QFileInfo(request.source.path).size() >= request.streamFrom_bytes &&
           core::PulseCsvReader::isPulseCsv(request.source.path);
}

/// The views' analysis of a long pulse recording from its file, or null when core cannot stream
/// it (then it is loaded whole). The waveform's pyramids grow with the waveform, in the pass
/// that makes it.
std::shared_ptr<const core::RunResult>
analyseFromFile(const RunViewsRequest &request, RunCache &cache, std::stop_token stop,
                widgets::LevelOfDetailPyramid::Builder &casingLevels,
                widgets::LevelOfDetailPyramid::Builder &ringLevels)
{
    core::AnalysisControl control;
    control.stop = stop;
    control.threads = 0; // one long analysis at a time: the file is parsed on every core
    control.waveformGrown = [&](const core::RunWaveform &w) {
        casingLevels.extend(w.casing_rad);
        ringLevels.extend(w.ring_rad);
    };
    std::optional<core::RunResult> streamed =
        core::analyseRunFile(request.source.path, request.settings, viewOutputs(), control);
    if (!streamed)
        return nullptr;
    auto result = std::make_shared<const core::RunResult>(std::move(*streamed));
    cache.keepResult(request.source, result);
    // The entry of a run file opened alone is described from its metadata (the header only).
    cache.keepMetadata(request.source, core::PulseCsvReader(request.source.path).metadata());
    return result;
}

} // namespace

RunViews loadRunViews(const RunViewsRequest &request, RunCache &cache,
                      const CampbellOverlay &overlay, std::stop_token stop)
{
    std::shared_ptr<const core::RunResult> result = request.analysed;
    const bool fromFile = streamsFromFile(request);
    widgets::LevelOfDetailPyramid::Builder casingLevels, ringLevels;
    bool levelsBuilt = false;
    if (!result && fromFile) {
        result = analyseFromFile(request, cache, stop, casingLevels, ringLevels);
        levelsBuilt = result != nullptr;
    }
    // Read once, off the GUI thread; a run streamed from its file is never read whole (its
    // result is kept), unless something else has read it already.
    LoadedRun loaded;
    if (!result || !fromFile || cache.find(request.source))
        loaded = cache.load(request.source, stop);
    if (!result) {
        core::AnalysisControl control;
        control.stop = stop;
        result = std::make_shared<const core::RunResult>(
            core::analyseRun(*loaded.run, request.settings, viewOutputs(), control));
        cache.keepResult(request.source, result);
    }
    RunViews views = runViews(result, request.name, request.settings.casingChannel,
                              request.settings.ringChannel, overlay);
    // The waveform's pyramids here too: the GUI thread then only attaches the curves.
    if (levelsBuilt) {
        widgets::WaveformData &w = views.waveform;
        w.casingPyramid = std::make_shared<const widgets::LevelOfDetailPyramid>(
            casingLevels.finish(w.casing_rad));
        w.ringPyramid =
            std::make_shared<const widgets::LevelOfDetailPyramid>(ringLevels.finish(w.ring_rad));
    } else {
        widgets::WaveformView::buildLevelOfDetail(views.waveform);
    }
    for (auto w = loaded.warnings.rbegin(); w != loaded.warnings.rend(); ++w)
        views.warnings.prepend(QString::fromStdString(*w));
    return views;
}

} // namespace torsion::app
