#include "RunViewsLoader.h"

#include "CampaignDocument.h"

#include <torsion/widgets/WaveformView.h>

#include <QFileInfo>

namespace torsion::app {

RunViewsRequest runViewsRequest(const CampaignDocument &document, int row)
{
    RunViewsRequest r;
    r.row = row;
    r.source = document.runSource(row);
    r.settings = core::runAnalysisSettings(document.campaign().analysis, &document.run(row));
    r.analysed = document.analysedRun(row);
    r.name = QFileInfo(r.source.path).completeBaseName();
    return r;
}

RunViews loadRunViews(const RunViewsRequest &request, RunCache &cache,
                      const CampbellOverlay &overlay, std::stop_token stop)
{
    const LoadedRun loaded = cache.load(request.source, stop); // read once, off the GUI thread
    std::shared_ptr<const core::RunResult> result = request.analysed;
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
    widgets::WaveformView::buildLevelOfDetail(views.waveform);
    for (auto w = loaded.warnings.rbegin(); w != loaded.warnings.rend(); ++w)
        views.warnings.prepend(QString::fromStdString(*w));
    return views;
}

} // namespace torsion::app
