#include "CampaignReport.h"

#include "CampaignDocument.h"
#include "HeadlessExport.h"
#include "Translations.h"

#include <torsion/core/BuildInfo.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/WidgetsInfo.h>

#include <QDateTime>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSaveFile>

#include <cmath>
#include <map>
#include <stdexcept>

namespace torsion::app {

namespace {

QString number(double v, int digits = 5)
{
    return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("-");
}

/// "12345 +- 67": the value to the digit its 2-digit standard error reaches.
QString plusMinus(double value, double stdErr)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    if (!(stdErr > 0.0) || !std::isfinite(stdErr))
        return number(value);
    const int decimals = std::max(0, 1 - int(std::floor(std::log10(stdErr))));
    return QStringLiteral("%1 \u00b1 %2")
        .arg(value, 0, 'f', decimals)
        .arg(stdErr, 0, 'f', decimals);
}

/// One A4 page after the other: text, tables and figures laid out top to bottom in millimetres,
/// a new page when the next block does not fit; a footer on every page: `footer` on the left
/// (red when the data are synthetic), `pageNumber` ("page %1", translated by the caller) on the
/// right.
class ReportPages
{
public:
    ReportPages(QPdfWriter &writer, QString footer, QString pageNumber, bool synthetic)
        : m_writer(writer), m_painter(&writer), m_footer(std::move(footer)),
          m_pageNumber(std::move(pageNumber)), m_synthetic(synthetic)
    {
        if (!m_painter.isActive())
            throw std::runtime_error("cannot paint the report");
        m_y = kTop;
    }

    [[nodiscard]] int pages() const { return m_page; }
    [[nodiscard]] double spaceLeft() const { return kBottom - m_y; }

    void finish()
    {
        drawFooter();
        m_painter.end();
    }

    void newPage()
    {
        drawFooter();
        m_writer.newPage();
        ++m_page;
        m_y = kTop;
    }

    void skip(double mm) { m_y += mm; }

    /// A paragraph in `pointSize` (bold when asked), wrapped to the text width.
    void text(const QString &text, double pointSize = 10.0, bool bold = false,
              const QColor &colour = Qt::black)
    {
        const QFont f = font(pointSize, bold);
        const double h = textHeight(text, f, kWidth);
        ensure(h + 1.0);
        m_painter.setFont(f);
        m_painter.setPen(colour);
        m_painter.drawText(rect(kLeft, m_y, kWidth, h), Qt::TextWordWrap | Qt::AlignLeft, text);
        m_y += h + 1.0;
    }

    void heading(const QString &text, double pointSize = 14.0)
    {
        ensure(40.0); // not alone at the bottom of a page
        skip(2.0);
        this->text(text, pointSize, true);
        skip(1.0);
    }

    /// A framed box of text (the SYNTHETIC banner).
    void banner(const QString &text, const QColor &colour)
    {
        const QFont f = font(11.0, true);
        const double h = textHeight(text, f, kWidth - 6.0) + 4.0;
        ensure(h + 2.0);
        m_painter.setPen(QPen(colour, mm(0.6)));
        m_painter.setBrush(Qt::NoBrush);
        m_painter.drawRect(rect(kLeft, m_y, kWidth, h));
        m_painter.setFont(f);
        m_painter.setPen(colour);
        m_painter.drawText(rect(kLeft + 3.0, m_y + 2.0, kWidth - 6.0, h - 4.0),
                           Qt::TextWordWrap | Qt::AlignLeft, text);
        m_y += h + 3.0;
    }

    /// A table: `widths` in fractions of the text width; the header is repeated on every page.
    void table(const QStringList &header, const std::vector<QStringList> &rows,
               const std::vector<double> &widths, double pointSize = 8.0)
    {
        const QFont body = font(pointSize, false), bold = font(pointSize, true);
        const auto rowHeight = [&](const QStringList &cells, const QFont &f) {
            double h = 0.0;
            for (qsizetype c = 0; c < cells.size(); ++c)
                h = std::max(h, textHeight(cells[c], f, widths[size_t(c)] * kWidth - 1.5));
            return h + 1.2;
        };
        const auto drawRow = [&](const QStringList &cells, const QFont &f, double h) {
            m_painter.setFont(f);
            m_painter.setPen(Qt::black);
            double x = kLeft;
            for (qsizetype c = 0; c < cells.size(); ++c) {
                const double w = widths[size_t(c)] * kWidth;
                m_painter.drawText(rect(x + 0.5, m_y + 0.6, w - 1.5, h - 1.2),
                                   Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, cells[c]);
                x += w;
            }
            m_painter.setPen(QPen(QColor(170, 170, 170), mm(0.15)));
            m_painter.drawLine(QPointF(mm(kLeft), mm(m_y + h)),
                               QPointF(mm(kLeft + kWidth), mm(m_y + h)));
            m_y += h;
        };
        const double headerHeight = rowHeight(header, bold);
        ensure(headerHeight + rowHeight(rows.empty() ? header : rows.front(), body));
        drawRow(header, bold, headerHeight);
        for (const QStringList &r : rows) {
            const double h = rowHeight(r, body);
            if (m_y + h > kBottom) {
                newPage();
                drawRow(header, bold, headerHeight);
            }
            drawRow(r, body, h);
        }
        skip(3.0);
    }

    /// A figure at the text width and `height` mm, with its caption below.
    void figure(const widgets::Figure &figure, double height, const QString &caption)
    {
        const QFont f = font(9.0, false);
        const double captionHeight = textHeight(caption, f, kWidth);
        ensure(height + captionHeight + 3.0);
        widgets::ExportOptions options = widgets::ExportOptions::preset(
            widgets::ExportOptions::SizePreset::DoubleColumn, QStringLiteral("pdf"));
        options.size_mm = {kWidth, height};
        m_painter.save();
        widgets::FigureExporter::paintFigure(figure, m_painter, rect(kLeft, m_y, kWidth, height),
                                             options);
        m_painter.restore();
        m_y += height + 1.0;
        text(caption, 9.0);
        skip(2.0);
    }

private:
    static constexpr double kLeft = 18.0, kTop = 16.0, kWidth = 174.0, kBottom = 276.0;

    [[nodiscard]] double mm(double v) const { return v * m_writer.resolution() / 25.4; }
    [[nodiscard]] QRectF rect(double x, double y, double w, double h) const
    {
        return {mm(x), mm(y), mm(w), mm(h)};
    }
    [[nodiscard]] QFont font(double pointSize, bool bold) const
    {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPointSizeF(pointSize);
        f.setBold(bold);
        return f;
    }
    /// Height [mm] of `text` wrapped at `width` mm.
    [[nodiscard]] double textHeight(const QString &text, const QFont &f, double width) const
    {
        const QFontMetricsF metrics(f, &m_writer);
        const QRectF r = metrics.boundingRect(QRectF(0, 0, mm(width), 1e9),
                                              Qt::TextWordWrap | Qt::AlignLeft, text);
        return r.height() * 25.4 / m_writer.resolution();
    }
    void ensure(double height)
    {
        if (m_y + height > kBottom && m_y > kTop + 0.1)
            newPage();
    }
    void drawFooter()
    {
        m_painter.setFont(font(7.0, false));
        m_painter.setPen(m_synthetic ? QColor(180, 0, 0) : QColor(90, 90, 90));
        m_painter.drawText(rect(kLeft, kBottom + 6.0, kWidth, 6.0), Qt::AlignLeft, m_footer);
        m_painter.setPen(QColor(90, 90, 90));
        m_painter.drawText(rect(kLeft, kBottom + 6.0, kWidth, 6.0), Qt::AlignRight,
                           m_pageNumber.arg(m_page));
    }

    QPdfWriter &m_writer;
    QPainter m_painter;
    QString m_footer;
    QString m_pageNumber;
    bool m_synthetic;
    double m_y = 0.0;
    int m_page = 1;
};

void titlePage(ReportPages &pages, const CampaignDocument &document, const QString &runName)
{
    const core::Campaign &c = document.campaign();
    const core::CampaignResult &result = *document.result();
    pages.text(tr("TorsionBench campaign report"), 20.0, true);
    pages.text(QString::fromStdString(c.name), 13.0);
    pages.skip(3.0);
    if (c.synthetic)
        pages.banner(QString::fromStdString(c.syntheticLabel), QColor(180, 0, 0));
    std::size_t ok = 0;
    for (const core::CampaignRunResult &r : result.runs)
        ok += r.ok ? 1 : 0;
    QStringList orders;
    for (double o : c.analysis.orders)
        orders << number(o);
    const core::BuildInfo b = core::buildInfo();
    const core::CrankshaftModel &model = document.model();
    std::vector<QStringList> facts = {
        {tr("Campaign file"), document.path()},
        {tr("Report written"),
         QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd hh:mm 'UTC'"))},
        {tr("Runs"), tr("%1 in the campaign, %2 analysed, %3 identified")
                         .arg(c.runs.size())
                         .arg(result.runs.size())
                         .arg(ok)},
        {tr("Analysis"), tr("orders %1; blocks of %2 revolutions, overlap %3, %4 window; points "
                            "near the natural frequency: %5")
                             .arg(orders.join(QStringLiteral(", ")))
                             .arg(number(c.analysis.blockRevolutions))
                             .arg(number(c.analysis.overlap))
                             .arg(QString::fromStdString(c.analysis.window))
                             .arg(c.analysis.nearNaturalBand_Hz > 0.0
                                      ? tr("within %1 Hz of each order's peak")
                                            .arg(number(c.analysis.nearNaturalBand_Hz))
                                      : tr("the half-power points of each order"))},
        {tr("Model"),
         tr("%1: %2 stations%3")
             .arg(QString::fromStdString(c.model))
             .arg(model.stations.size())
             .arg(model.damper ? tr(", viscous damper at station %1")
                                     .arg(QString::fromStdString(model.damper->station))
                               : QString())},
        {tr("Per-run figures"), runName.isEmpty() ? tr("none (no analysed run)") : runName},
        {tr("Software"),
         tr("TorsionBench %1; Qt %2, Qwt %3, Eigen %4, FFTW %5, matio %6")
             .arg(QString::fromStdString(b.application), QString::fromStdString(b.qt),
                  QString::fromStdString(widgets::qwtVersion()), QString::fromStdString(b.eigen),
                  QString::fromStdString(b.fftw), QString::fromStdString(b.matio))},
    };
    pages.table({tr("Item"), tr("Value")}, facts, {0.22, 0.78}, 9.0);
    if (!model.assumptions.empty()) {
        pages.heading(tr("Assumptions of the model"), 12.0);
        for (const std::string &a : model.assumptions)
            pages.text(QStringLiteral("\u2022 ") + QString::fromStdString(a), 8.5);
    }
}

void kcTables(ReportPages &pages, const core::CampaignResult &result,
              const widgets::DisplayUnits &units)
{
    pages.newPage();
    pages.heading(tr("Identified dynamic spring constant k and damping c"));
    pages.text(tr("Per run and order: the inverse-variance weighted mean of the points near the "
                  "order's natural frequency that are not ill-conditioned (tape-limited integer "
                  "orders only when no other point qualifies), with its 1-sigma standard "
                  "error."),
               9.0);
    std::vector<std::string> rings;
    for (const core::CampaignRunResult &r : result.runs)
        if (std::find(rings.begin(), rings.end(), r.run.ring) == rings.end())
            rings.push_back(r.run.ring);
    // Four digits in Hz are five in cycles per minute (192.0 Hz = 11520 cpm).
    const int fDigits =
        units.frequency == widgets::DisplayUnits::Frequency::CyclesPerMinute ? 5 : 4;
    for (const std::string &ring : rings) {
        std::vector<QStringList> rows;
        core::RingSeries series = core::RingSeries::Standard;
        for (const core::CampaignRunResult &r : result.runs) {
            if (r.run.ring != ring)
                continue;
            series = r.run.series;
            if (!r.ok) {
                rows.push_back({QString::fromStdString(r.run.fluid), QString(), QString(),
                                QString(), QString(), QString(), QString(),
                                tr("not analysed: %1").arg(QString::fromStdString(r.error))});
                continue;
            }
            for (const core::OrderSummary &s : core::orderSummaries(r)) {
                QStringList note;
                if (s.points == 0)
                    note << tr("no qualifying point");
                if (s.tapeLimited)
                    note << tr("tape-limited only");
                if (s.illConditionedPoints > 0)
                    note << tr("%1 ill-conditioned left out").arg(s.illConditionedPoints);
                rows.push_back(
                    {QString::fromStdString(r.run.fluid), number(r.kinematicViscosity_m2_s, 3),
                     number(s.order, 3),
                     s.points ? number(units.frequencyFrom_Hz(s.frequency_Hz), fDigits) : QString(),
                     s.points ? plusMinus(s.stiffness_Nm_per_rad, s.stiffnessStdErr_Nm_per_rad)
                              : QString(),
                     s.points ? plusMinus(s.damping_Nms_per_rad, s.dampingStdErr_Nms_per_rad)
                              : QString(),
                     QString::number(s.points), note.join(QStringLiteral("; "))});
            }
        }
        pages.heading(tr("Ring %1 (series %2)")
                          .arg(QString::fromStdString(ring))
                          .arg(QString::fromUtf8(core::seriesCode(series).data(),
                                                 qsizetype(core::seriesCode(series).size()))),
                      11.0);
        pages.table({tr("Fluid"), tr("\u03bd [m\u00b2/s]"), tr("Order"),
                     tr("f [%1]").arg(units.frequencyUnit()), tr("k [N m/rad]"),
                     tr("c [N m s/rad]"), tr("Points"), tr("Note")},
                    rows, {0.08, 0.09, 0.07, 0.08, 0.19, 0.17, 0.07, 0.25});
    }
}

void conditioningNotes(ReportPages &pages, const core::CampaignResult &result)
{
    // Notes differ in their numbers only (the uncertainty reached, the threshold): grouped by
    // their words, each group shown with its count and its first note as the example.
    static const QRegularExpression numbers(
        QStringLiteral("[-+]?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?"));
    struct Group
    {
        int count = 0;
        QString example;
    };
    std::map<QString, Group> groups;
    int points = 0, flagged = 0;
    for (const core::CampaignRunResult &r : result.runs)
        for (const core::CampaignOrderPoint &p : r.orders) {
            ++points;
            if (!p.illConditioned)
                continue;
            ++flagged;
            const QString note = p.conditioningNote.empty()
                                     ? tr("(no note)")
                                     : QString::fromStdString(p.conditioningNote);
            Group &g = groups[QString(note).replace(numbers, QStringLiteral("#"))];
            if (g.count++ == 0)
                g.example = note;
        }
    pages.heading(tr("Conditioning notes"));
    if (groups.empty()) {
        pages.text(tr("None of the %1 identified points is ill-conditioned.").arg(points), 9.0);
        return;
    }
    std::vector<std::pair<QString, Group>> sorted(groups.begin(), groups.end());
    std::sort(sorted.begin(), sorted.end(),
              [](const auto &a, const auto &b) { return a.second.count > b.second.count; });
    std::vector<QStringList> rows;
    for (const auto &[key, g] : sorted)
        rows.push_back({QString::number(g.count), g.example});
    pages.text(tr("%1 of the %2 identified points are flagged ill-conditioned and left out of the "
                  "tables above. The reasons, each with the number of points and one example:")
                   .arg(flagged)
                   .arg(points),
               9.0);
    pages.table({tr("Points"), tr("Reason (example)")}, rows, {0.1, 0.9});
}

void fluidFit(ReportPages &pages, const core::FluidFitResult &fit)
{
    pages.heading(tr("Fluid-law fit"));
    pages.text(tr("One Maxwell law per fluid, k = K_g G'(\u03c9), c = K_g \u03bc'(\u03c9), fitted "
                  "to the well-conditioned points of every ring with that fluid."),
               9.0);
    std::vector<QStringList> rows;
    for (const core::FluidLawFit &f : fit.fluids) {
        if (!f.ok) {
            rows.push_back({QString::fromStdString(f.fluid), QString(), QString(), QString(),
                            QString(), tr("not fitted: %1").arg(QString::fromStdString(f.error))});
            continue;
        }
        const std::vector<core::MaxwellMode> &modes = f.fit.fluid.modes();
        for (std::size_t m = 0; m < modes.size(); ++m)
            rows.push_back(
                {m == 0 ? QString::fromStdString(f.fluid) : QString(),
                 m == 0 ? number(f.temperature_K, 4) : QString(), QString::number(m + 1),
                 plusMinus(modes[m].viscosity_Pa_s, f.fit.viscosityStdErr_Pa_s[m]),
                 plusMinus(modes[m].relaxationTime_s * 1e3, f.fit.relaxationTimeStdErr_s[m] * 1e3),
                 m == 0 ? tr("%1 points, reduced \u03c7\u00b2 %2; G = %3 Pa")
                              .arg(f.points.size())
                              .arg(number(f.fit.reducedChiSquare, 3))
                              .arg(plusMinus(f.plateauModulus_Pa, f.plateauModulusStdErr_Pa))
                        : QString()});
    }
    pages.table(
        {tr("Fluid"), tr("T [K]"), tr("Mode"), tr("\u03bc [Pa s]"), tr("\u03bb [ms]"), tr("Fit")},
        rows, {0.09, 0.08, 0.07, 0.18, 0.2, 0.38});
    if (fit.commonModulus)
        pages.text(tr("One plateau modulus for every fluid: G = %1 Pa (chi-square %2 with %3 "
                      "degrees of freedom, p = %4).")
                       .arg(plusMinus(fit.commonModulus_Pa, fit.commonModulusStdErr_Pa))
                       .arg(number(fit.commonModulus->chiSquare, 3))
                       .arg(fit.commonModulus->degreesOfFreedom)
                       .arg(number(fit.commonModulus->pValue, 3)),
                   9.0);
}

} // namespace

int writeCampaignReport(const CampaignDocument &document, const ReportRequest &request)
{
    const std::shared_ptr<const core::CampaignResult> result = document.result();
    if (!result)
        throw std::runtime_error(QStringLiteral("%1: the campaign has not been analysed")
                                     .arg(request.outputPdf)
                                     .toStdString());
    OffscreenViews views(document, request.run, request.units);
    const QString runName =
        views.run >= 0 ? QFileInfo(document.runPath(views.run)).completeBaseName() : QString();

    QSaveFile file(request.outputPdf);
    if (!file.open(QIODevice::WriteOnly))
        throw std::runtime_error(QStringLiteral("%1: cannot write: %2")
                                     .arg(request.outputPdf, file.errorString())
                                     .toStdString());
    int pageCount = 0;
    {
        QPdfWriter writer(&file);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setResolution(300);
        writer.setCreator(QStringLiteral("TorsionBench"));
        writer.setTitle(
            tr("Campaign report: %1").arg(QString::fromStdString(document.campaign().name)));
        const core::Campaign &campaign = document.campaign();
        ReportPages pages(writer,
                          (campaign.synthetic ? tr("SYNTHETIC DATA - ") : QString()) +
                              QString::fromStdString(campaign.name),
                          tr("page %1"), campaign.synthetic);
        titlePage(pages, document, runName);

        pages.newPage();
        pages.heading(tr("Campaign figures"));
        int n = 0;
        const std::vector<PlotArea::FigureEntry> figures = views.area.figures();
        for (const PlotArea::FigureEntry &e : figures) {
            const bool perRun =
                e.name == QLatin1String("waveform") || e.name == QLatin1String("order_spectrum") ||
                e.name == QLatin1String("order_tracks") || e.name == QLatin1String("order_map") ||
                e.name == QLatin1String("campbell");
            if (!perRun && e.figure)
                pages.figure(*e.figure, 110.0,
                             tr("Figure %1: %2 (%3)").arg(++n).arg(e.title, e.name));
        }
        if (views.run >= 0) {
            pages.newPage();
            pages.heading(tr("Run %1").arg(runName));
            for (const PlotArea::FigureEntry &e : figures)
                if (e.figure &&
                    (e.name == QLatin1String("campbell") || e.name == QLatin1String("order_map")))
                    pages.figure(*e.figure, 110.0,
                                 tr("Figure %1: %2 of run %3").arg(++n).arg(e.title, runName));
        }
        pages.newPage();
        pages.heading(tr("Shaft-line model"));
        pages.figure(views.model, 200.0,
                     tr("Figure %1: mode shapes (the inertia ring as its own degree of freedom "
                        "on the fluid's k(f)) and receptance at the pulley")
                         .arg(++n));
        kcTables(pages, *result, request.units);
        conditioningNotes(pages, *result);
        if (result->fluidFit)
            fluidFit(pages, *result->fluidFit);
        pageCount = pages.pages();
        pages.finish();
    }
    if (!file.commit())
        throw std::runtime_error(QStringLiteral("%1: cannot write: %2")
                                     .arg(request.outputPdf, file.errorString())
                                     .toStdString());
    return pageCount;
}

int exportReportHeadless(const QString &campaignPath, const QString &demoDir,
                         const ReportRequest &request,
                         const std::function<void(const QString &)> &log)
{
    CampaignDocument document;
    openAndAnalyse(document, campaignPath, demoDir, log);
    const int pages = writeCampaignReport(document, request);
    if (log)
        log(QStringLiteral("wrote %1 (%2 pages)").arg(request.outputPdf).arg(pages));
    return pages;
}

} // namespace torsion::app
