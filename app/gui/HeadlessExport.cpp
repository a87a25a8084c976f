#include "HeadlessExport.h"

#include "CampaignDocument.h"
#include "ComparisonTab.h"
#include "CoreAdapters.h"
#include "PlotArea.h"
#include "RunCache.h"

#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftLoadView.h>

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <stdexcept>

namespace torsion::app {

void openAndAnalyse(CampaignDocument &document, const QString &campaignPathIn,
                    const QString &demoDir, const std::function<void(const QString &)> &log)
{
    const auto say = [&log](const QString &s) {
        if (log)
            log(s);
    };
    QString campaignPath = campaignPathIn;
    if (campaignPath.isEmpty()) {
        const QString dir =
            demoDir.isEmpty()
                ? QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                      .filePath(QStringLiteral("demo"))
                : demoDir;
        say(QStringLiteral("demo campaign in %1").arg(dir));
        campaignPath = core::ensureDemoCampaign(dir);
    }
    document.openCampaign(campaignPath);
    say(QStringLiteral("analysing %1 (%2 runs)").arg(campaignPath).arg(document.runCount()));
    // One analysis: the runs are read into the document's cache and keep what the per-run views
    // draw, so the first included run is shown without reading or analysing it again.
    core::CampaignAnalysisControl control;
    control.loadRun = RunCache::campaignLoader(document.runCache(), document.path(), {});
    control.viewOutputs = viewOutputs();
    control.fitFluidLaws = true;
    document.setResult(std::make_shared<const core::CampaignResult>(
        core::analyseCampaign(document.campaign(), document.path(), control)));
}

OffscreenViews::OffscreenViews(const CampaignDocument &document, int row,
                               const widgets::DisplayUnits &units)
{
    area.resize(1200, 800);
    area.setDisplayUnits(units);
    model.setDisplayUnits(units);
    loads.setDisplayUnits(units);
    area.setCampaignResult(document.result());
    const CampbellOverlay overlay =
        campbellOverlay(document.model(), {3.0, 4.5, 6.0, 7.5, 9.0, 12.0}, 1000.0, 3000.0);
    for (int r = row >= 0 ? row : 0; r < document.runCount(); ++r) {
        const std::shared_ptr<const core::RunResult> analysed = document.analysedRun(r);
        if (!document.run(r).included || !analysed) {
            if (row >= 0)
                break;
            continue;
        }
        const core::RunAnalysisSettings s =
            core::runAnalysisSettings(document.campaign().analysis, &document.run(r));
        area.comparisonTab()->setDocument(&document, [r] { return r; });
        area.setRunViews(std::make_shared<const RunViews>(
            runViews(analysed, QFileInfo(document.runPath(r)).completeBaseName(), s.casingChannel,
                     s.ringChannel, overlay)));
        run = r;
        break;
    }
    model.setShaftModel(shaftModelData(document.model()));
    loads.resize(1200, 800);
    loads.setData(shaftLoadData(document.model()));
}

QStringList exportFiguresHeadless(const HeadlessExportRequest &request,
                                  const std::function<void(const QString &)> &log)
{
    const auto say = [&log](const QString &s) {
        if (log)
            log(s);
    };
    for (const QString &f : request.formats)
        if (!widgets::ExportOptions::supportedFormats().contains(f))
            throw std::runtime_error(
                QStringLiteral("--formats: unknown format '%1' (expected png, svg, pdf)")
                    .arg(f)
                    .toStdString());
    if (!QDir().mkpath(request.outputDir))
        throw std::runtime_error(
            QStringLiteral("%1: cannot create the folder").arg(request.outputDir).toStdString());

    CampaignDocument document;
    openAndAnalyse(document, request.campaignPath, request.demoDir, log);
    OffscreenViews views(document, -1, request.units);
    PlotArea &area = views.area;
    widgets::ModelView &model = views.model;
    widgets::ShaftLoadView &loads = views.loads;

    std::vector<std::pair<QString, const widgets::Figure *>> figures;
    for (const PlotArea::FigureEntry &e : area.figures())
        figures.emplace_back(e.name, e.figure);
    figures.emplace_back(QStringLiteral("model_modes_frf"), &model);
    figures.emplace_back(QStringLiteral("model_shaft_torque"), &loads);

    QStringList written;
    const QDir out(request.outputDir);
    for (const auto &[name, figure] : figures) {
        for (const QString &format : request.formats) {
            widgets::ExportOptions o = request.options;
            o.format = format;
            const QString file = out.filePath(name + QLatin1Char('.') + format);
            widgets::FigureExporter::exportFigure(*figure, file, o);
            written.push_back(file);
        }
        if (request.csv) {
            const QString file = out.filePath(name + QStringLiteral(".csv"));
            widgets::FigureExporter::exportCsv(*figure, file);
            written.push_back(file);
        }
        say(QStringLiteral("wrote %1").arg(name));
    }
    return written;
}

} // namespace torsion::app
