#include "MainWindow.h"

#include <torsion/core/BuildInfo.h>
#include <torsion/widgets/WidgetsInfo.h>

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>
#include <string_view>

int main(int argc, char *argv[])
{
    // --version must work without a display, so answer it before a QApplication exists.
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--version" || arg == "-v") {
            const std::string report =
                torsion::core::versionReport("torsionbench", torsion::widgets::qwtVersion());
            std::fputs(report.c_str(), stdout);
            return 0;
        }
    }

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TorsionBench"));
    QApplication::setOrganizationName(QStringLiteral("TorsionBench"));
    QApplication::setApplicationVersion(
        QString::fromStdString(torsion::core::buildInfo().application));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QObject::tr("Torsional-vibration workbench for viscous dampers"));
    parser.addHelpOption();
    parser.addOption({QStringList{QStringLiteral("v"), QStringLiteral("version")},
                      QObject::tr("Print the versions of TorsionBench and its libraries.")});
    parser.process(app);

    torsion::app::MainWindow window;
    window.show();
    return QApplication::exec();
}
