#include "CampaignReport.h"
#include "HeadlessExport.h"
#include "MainWindow.h"
#include "Settings.h"
#include "Translations.h"

#include <torsion/core/BuildInfo.h>
#include <torsion/widgets/WidgetsInfo.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>

namespace {

/// The command line's options besides --help and --version (translated in the "main" context).
struct Options
{
    QCommandLineOption exportFigures{
        QStringLiteral("export-figures"),
        QCoreApplication::translate("main", "Render every figure into DIR and exit."),
        QStringLiteral("DIR")};
    QCommandLineOption report{
        QStringLiteral("export-report"),
        QCoreApplication::translate("main", "Write the campaign report (PDF) to FILE and exit."),
        QStringLiteral("FILE")};
    QCommandLineOption campaign{QStringLiteral("campaign"),
                                QCoreApplication::translate("main", "Campaign file to open."),
                                QStringLiteral("FILE")};
    QCommandLineOption demo{QStringLiteral("demo"),
                            QCoreApplication::translate("main", "Use the demo campaign.")};
    QCommandLineOption formats{
        QStringLiteral("formats"),
        QCoreApplication::translate("main", "Figure formats, comma separated (png,svg,pdf)."),
        QStringLiteral("LIST"), QStringLiteral("png,svg,pdf")};
    QCommandLineOption dpi{QStringLiteral("dpi"),
                           QCoreApplication::translate("main", "PNG resolution."),
                           QStringLiteral("DPI"), QStringLiteral("300")};
    QCommandLineOption size{
        QStringLiteral("size"),
        QCoreApplication::translate("main", "Figure size: single (90 mm) or double (190 mm)."),
        QStringLiteral("PRESET"), QStringLiteral("single")};
    QCommandLineOption units{
        QStringLiteral("units"),
        QCoreApplication::translate(
            "main", "Display units of the exported figures: angle,speed,frequency, e.g. "
                    "deg,Hz,cpm (rad|mrad|deg, r/min|Hz, Hz|cpm)."),
        QStringLiteral("LIST"), QStringLiteral("rad,r/min,Hz")};
};

/// The units of --units; nullopt (with a message on stderr) for a list that does not parse.
std::optional<torsion::widgets::DisplayUnits> headlessUnits(const QCommandLineParser &parser,
                                                            const Options &o)
{
    using torsion::widgets::DisplayUnits;
    QStringList parts = parser.value(o.units).split(QLatin1Char(','));
    for (QString &p : parts)
        p = p.trimmed();
    if (parts.size() == 3) {
        const auto angle = DisplayUnits::parseAngle(parts[0]);
        const auto speed = DisplayUnits::parseSpeed(parts[1]);
        const auto frequency = DisplayUnits::parseFrequency(parts[2]);
        if (angle && speed && frequency)
            return DisplayUnits{*angle, *speed, *frequency};
    }
    std::fprintf(stderr,
                 "torsionbench: --units: '%s' is not angle,speed,frequency (rad|mrad|deg, "
                 "r/min|Hz, Hz|cpm)\n",
                 qPrintable(parser.value(o.units)));
    return std::nullopt;
}

/// The campaign the headless modes read: --campaign FILE, or empty for the demo.
QString headlessCampaign(const QCommandLineParser &parser, const Options &o)
{
    return parser.isSet(o.campaign) && !parser.isSet(o.demo) ? parser.value(o.campaign) : QString();
}

void logLine(const QString &line)
{
    std::fprintf(stderr, "%s\n", qPrintable(line));
}

int writeReport(const QCommandLineParser &parser, const Options &o)
{
    torsion::app::ReportRequest request;
    request.outputPdf = parser.value(o.report);
    const auto units = headlessUnits(parser, o);
    if (!units)
        return 2;
    request.units = *units;
    try {
        const int pages =
            torsion::app::exportReportHeadless(headlessCampaign(parser, o), {}, request, logLine);
        std::printf("%d pages written to %s\n", pages, qPrintable(request.outputPdf));
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "torsionbench: %s\n", e.what());
        return 2;
    }
}

int writeFigures(const QCommandLineParser &parser, const Options &o)
{
    torsion::app::HeadlessExportRequest request;
    request.outputDir = parser.value(o.exportFigures);
    const auto units = headlessUnits(parser, o);
    if (!units)
        return 2;
    request.units = *units;
    request.campaignPath = headlessCampaign(parser, o);
    request.formats = parser.value(o.formats).toLower().split(QLatin1Char(','), Qt::SkipEmptyParts);
    bool ok = false;
    const int dpi = parser.value(o.dpi).toInt(&ok);
    const auto preset = parser.value(o.size) == QLatin1String("double")
                            ? torsion::widgets::ExportOptions::SizePreset::DoubleColumn
                            : torsion::widgets::ExportOptions::SizePreset::SingleColumn;
    request.options = torsion::widgets::ExportOptions::preset(preset, QStringLiteral("png"),
                                                              ok && dpi > 0 ? dpi : 300);
    try {
        const QStringList files = torsion::app::exportFiguresHeadless(request, logLine);
        std::printf("%lld files written to %s\n", static_cast<long long>(files.size()),
                    qPrintable(request.outputDir));
        return 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "torsionbench: %s\n", e.what());
        return 2;
    }
}

} // namespace

int main(int argc, char *argv[])
{
    // --version must work without a display, so answer it before a QApplication exists; the
    // headless export must too, so it selects the offscreen platform before one exists.
    bool headless = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--version" || arg == "-v") {
            const std::string report =
                torsion::core::versionReport("torsionbench", torsion::widgets::qwtVersion());
            std::fputs(report.c_str(), stdout);
            return 0;
        }
        headless = headless || arg == "--export-figures" || arg == "--export-report";
    }
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TorsionBench"));
    QApplication::setOrganizationName(QStringLiteral("TorsionBench"));
    QApplication::setApplicationVersion(
        QString::fromStdString(torsion::core::buildInfo().application));

    torsion::app::Settings settings;
    torsion::app::installTranslations(app, settings.language());

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "Torsional-vibration workbench for viscous dampers"));
    parser.addHelpOption();
    parser.addOption({QStringList{QStringLiteral("v"), QStringLiteral("version")},
                      QCoreApplication::translate(
                          "main", "Print the versions of TorsionBench and its libraries.")});
    const Options o;
    parser.addOptions(
        {o.exportFigures, o.report, o.campaign, o.demo, o.formats, o.dpi, o.size, o.units});
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QCoreApplication::translate("main", "Campaign or run to open."),
                                 QStringLiteral("[file]"));
    parser.process(app);

    if (parser.isSet(o.report))
        return writeReport(parser, o);
    if (parser.isSet(o.exportFigures))
        return writeFigures(parser, o);

    torsion::app::MainWindow window(settings);
    window.showAsLastClosed();
    const QStringList files = parser.positionalArguments();
    QTimer::singleShot(0, &window, [&window, &parser, &o, files] {
        if (parser.isSet(o.demo))
            window.openDemo();
        else if (parser.isSet(o.campaign))
            window.openFile(parser.value(o.campaign));
        else if (!files.isEmpty())
            window.openFile(files.front());
        else
            window.startUp();
    });
    return QApplication::exec();
}
