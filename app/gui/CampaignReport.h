#pragma once

#include <torsion/widgets/DisplayUnits.h>

#include <QString>

#include <functional>

namespace torsion::app {

class CampaignDocument;

/// What the campaign report holds and where it goes.
struct ReportRequest
{
    QString outputPdf;
    int run = -1; ///< document row of the run whose Campbell diagram and order map are shown
                  ///< (-1 = the first included analysed run)
    widgets::DisplayUnits units; ///< of the figures and the k/c tables' frequencies
};

/// Writes the campaign report of an analysed document as one multi-page vector PDF (QPdfWriter,
/// figures through QwtPlotRenderer, A4 portrait): a title page (campaign, date, software and
/// library versions, analysis settings, the model's assumptions, a SYNTHETIC banner when the
/// data are), the campaign's figures (Figs. 3-8 by default), the Campbell diagram and order map
/// of one run, the model's modes, per ring a table of the identified k and c with their
/// standard errors per fluid and order, the conditioning notes, and the fluid-law fit when
/// there is one. The file is written atomically. Returns the number of pages. Throws
/// std::runtime_error (file named) when the document has no result or the file cannot be
/// written. GUI thread.
int writeCampaignReport(const CampaignDocument &document, const ReportRequest &request);

/// `torsionbench --export-report OUT.pdf [--campaign FILE | --demo]`: opens and analyses the
/// campaign (empty path: the demo in `demoDir`), then writeCampaignReport. Returns the pages.
int exportReportHeadless(const QString &campaignPath, const QString &demoDir,
                         const ReportRequest &request,
                         const std::function<void(const QString &)> &log = {});

} // namespace torsion::app
