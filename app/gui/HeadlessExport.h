#pragma once

#include <torsion/widgets/FigureExporter.h>

#include <QString>
#include <QStringList>

#include <functional>

namespace torsion::app {

/// What `torsionbench --export-figures DIR [--campaign FILE | --demo] [--formats ...]` does.
struct HeadlessExportRequest
{
    QString outputDir;
    QString campaignPath; ///< empty = the demo campaign (generated when missing)
    QString demoDir;      ///< where the demo lives; empty = app data folder
    QStringList formats{QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
    widgets::ExportOptions options = widgets::ExportOptions::preset(
        widgets::ExportOptions::SizePreset::SingleColumn, QStringLiteral("png"), 300);
    bool csv = true; ///< also write the data behind every figure
};

/// Renders every figure of the plot area and the model (per-run views of the first included
/// run, then one figure per FigureSpec of the campaign, named by its id) offscreen into
/// request.outputDir, one file per figure and format, plus CSV. Synchronous; `log` receives one
/// line per step. Returns the files written. Throws std::runtime_error / core::InputError on
/// failure.
QStringList exportFiguresHeadless(const HeadlessExportRequest &request,
                                  const std::function<void(const QString &)> &log = {});

} // namespace torsion::app
