// MainWindow's exports: the current figure (PNG/SVG/PDF) and its data (CSV), every figure into
// a folder, the clipboard, and the campaign report (PDF).
#include "MainWindow.h"

#include "CampaignDocument.h"
#include "CampaignReport.h"
#include "DocumentSession.h"
#include "LogDock.h"
#include "PlotArea.h"
#include "Settings.h"

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/FigureExporter.h>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

namespace torsion::app {

void MainWindow::exportCurrentFigure()
{
    widgets::Figure *figure = m_plots->currentFigure();
    if (!figure)
        return;
    widgets::ExportOptions options = m_settings.lastExportOptions();
    const QString suggested =
        QDir(m_settings.lastExportDirectory())
            .filePath(m_plots->currentFigureName() + QLatin1Char('.') + options.format);
    QString selected;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export figure"), suggested,
        tr("PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)"), &selected);
    if (path.isEmpty())
        return;
    const QString suffix = QFileInfo(path).suffix().toLower();
    options.format = widgets::ExportOptions::supportedFormats().contains(suffix)
                         ? suffix
                         : (selected.contains(QLatin1String("svg"))   ? QStringLiteral("svg")
                            : selected.contains(QLatin1String("pdf")) ? QStringLiteral("pdf")
                                                                      : QStringLiteral("png"));
    try {
        widgets::FigureExporter::exportFigure(*figure, path, options);
        m_settings.setLastExportOptions(options);
        m_settings.setLastExportDirectory(QFileInfo(path).absolutePath());
        m_log->append(LogDock::Level::Info, tr("Exported %1").arg(path));
    } catch (const std::exception &e) {
        m_log->append(LogDock::Level::Error, QString::fromUtf8(e.what()));
        (void)m_session->ask(UserQuestion::Topic::Error, tr("Export failed"),
                             QString::fromUtf8(e.what()), QMessageBox::Ok, QMessageBox::Ok);
    }
}

void MainWindow::exportCurrentData()
{
    widgets::Figure *figure = m_plots->currentFigure();
    if (!figure)
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export figure data"),
        QDir(m_settings.lastExportDirectory()).filePath(m_plots->currentFigureName() + ".csv"),
        tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    try {
        widgets::FigureExporter::exportCsv(*figure, path);
        m_log->append(LogDock::Level::Info, tr("Exported %1").arg(path));
    } catch (const std::exception &e) {
        m_log->append(LogDock::Level::Error, QString::fromUtf8(e.what()));
        (void)m_session->ask(UserQuestion::Topic::Error, tr("Export failed"),
                             QString::fromUtf8(e.what()), QMessageBox::Ok, QMessageBox::Ok);
    }
}

void MainWindow::exportAllFigures()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export all figures to"),
                                                          m_settings.lastExportDirectory());
    if (dir.isEmpty())
        return;
    const widgets::ExportOptions options = m_settings.lastExportOptions();
    int written = 0;
    for (const PlotArea::FigureEntry &e : m_plots->figures()) {
        try {
            widgets::FigureExporter::exportFigure(*e.figure, QDir(dir).filePath(e.name), options);
            ++written;
        } catch (const std::exception &ex) {
            m_log->append(LogDock::Level::Error, QString::fromUtf8(ex.what()));
        }
    }
    m_settings.setLastExportDirectory(dir);
    m_log->append(LogDock::Level::Info, tr("Exported %1 figures to %2").arg(written).arg(dir));
}

bool MainWindow::exportReport(const QString &file)
{
    if (!m_document->result()) {
        m_log->append(LogDock::Level::Warning,
                      tr("Analyse the campaign first (Analysis > Analyse campaign): the report "
                         "shows its results."));
        return false;
    }
    QString path = file;
    if (path.isEmpty()) {
        path = QFileDialog::getSaveFileName(
            this, tr("Export campaign report"),
            QDir(m_settings.lastExportDirectory()).filePath(QStringLiteral("campaign-report.pdf")),
            tr("PDF (*.pdf)"));
        if (path.isEmpty())
            return false;
        m_settings.setLastExportDirectory(QFileInfo(path).absolutePath());
    }
    try {
        const int pages = writeCampaignReport(
            *m_document, ReportRequest{path, m_pendingRun, m_settings.displayUnits()});
        m_log->append(LogDock::Level::Info,
                      tr("Report of %1 pages written to %2").arg(pages).arg(path));
        return true;
    } catch (const std::exception &e) {
        m_log->append(LogDock::Level::Error, QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::copyCurrentFigure()
{
    if (widgets::Figure *figure = m_plots->currentFigure()) {
        widgets::FigureExporter::copyToClipboard(*figure, m_settings.lastExportOptions());
        statusBar()->showMessage(tr("Figure copied to the clipboard (image and CSV data)"), 4000);
    }
}

} // namespace torsion::app
