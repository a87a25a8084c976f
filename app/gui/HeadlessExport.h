#pragma once

#include "PlotArea.h"

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/ShaftLoadView.h>

#include <QString>
#include <QStringList>

#include <functional>

namespace torsion::app {

class CampaignDocument;

/// Opens the campaign at `campaignPath` (empty = the demo in `demoDir`, generated when missing;
/// empty `demoDir` = the app data folder) into `document` and analyses it once for every view
/// (the runs stay in the document's cache, the fluid laws are fitted). `log` gets one line per
/// step. Throws core::InputError.
void openAndAnalyse(CampaignDocument &document, const QString &campaignPath, const QString &demoDir,
                    const std::function<void(const QString &)> &log = {});

/// The views of an analysed document, offscreen: the plot area with the campaign's figures and
/// the per-run views of run `row` (-1 = the first included analysed run), the model's modes and
/// its shaft loads, all in `units`. What the figure export and the report draw.
struct OffscreenViews
{
    explicit OffscreenViews(const CampaignDocument &document, int row = -1,
                            const widgets::DisplayUnits &units = {});
    PlotArea area;
    widgets::ModelView model;
    widgets::ShaftLoadView loads;
    int run = -1; ///< the document row of the per-run views (-1 = none)
};

/// What `torsionbench --export-figures DIR [--campaign FILE | --demo] [--formats ...]` does.
struct HeadlessExportRequest
{
    QString outputDir;
    QString campaignPath; ///< empty = the demo campaign (generated when missing)
    QString demoDir;      ///< where the demo lives; empty = app data folder
    QStringList formats{QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
    widgets::ExportOptions options = widgets::ExportOptions::preset(
        widgets::ExportOptions::SizePreset::SingleColumn, QStringLiteral("png"), 300);
    bool csv = true;             ///< also write the data behind every figure
    widgets::DisplayUnits units; ///< of the figures and their CSV (default SI)
};

/// Renders every figure of the plot area and the model (per-run views of the first included
/// run, then one figure per FigureSpec of the campaign, named by its id) offscreen into
/// request.outputDir, one file per figure and format, plus CSV. Synchronous; `log` receives one
/// line per step. Returns the files written. Throws std::runtime_error / core::InputError on
/// failure.
QStringList exportFiguresHeadless(const HeadlessExportRequest &request,
                                  const std::function<void(const QString &)> &log = {});

} // namespace torsion::app
