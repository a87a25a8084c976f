// torsionbench-cli: the analyses of the workbench from the command line (QtCore only).
#include <torsion/core/BuildInfo.h>

#include <QCoreApplication>
#include <QStringList>

#include <cstdio>
#include <iostream>

namespace {

int usage(std::FILE *out)
{
    std::fputs("usage: torsionbench-cli [--version] [--help] <command> [args]\n", out);
    return out == stdout ? 0 : 2;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("torsionbench-cli"));
    const QStringList args = QCoreApplication::arguments();
    if (args.size() < 2)
        return usage(stderr);
    const QString command = args.at(1);
    if (command == QLatin1String("--version") || command == QLatin1String("-v")) {
        std::cout << torsion::core::versionReport("torsionbench-cli");
        return 0;
    }
    if (command == QLatin1String("--help") || command == QLatin1String("-h"))
        return usage(stdout);
    std::fprintf(stderr, "torsionbench-cli: unknown command '%s'\n", qPrintable(command));
    return usage(stderr);
}
