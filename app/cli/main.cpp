// torsionbench-cli: the analyses of the workbench from the command line (QtCore only).
// Sub-commands register themselves (CliCommon.h); this file only dispatches.
#include "CliCommon.h"

#include <torsion/core/BuildInfo.h>
#include <torsion/core/Error.h>

#include <QCoreApplication>

#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>

namespace {

int usage(std::FILE *out)
{
    std::fputs("usage: torsionbench-cli [--version] [--help] <command> [args]\n\ncommands:\n", out);
    for (const auto &c : torsion::cli::commands())
        std::fprintf(out, "  %s\n", qPrintable(c.synopsis));
    std::fputs("\nExit codes: 0 success, 2 bad input or usage (message on stderr).\n", out);
    return out == stdout ? 0 : 2;
}

} // namespace

int main(int argc, char *argv[])
{
    // The arguments as QCoreApplication::arguments() gives them on Unix (local 8-bit encoding);
    // the application object itself only for the commands that need one.
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    if (args.size() < 2)
        return usage(stderr);
    const QString name = args.at(1);
    if (name == QLatin1String("--version") || name == QLatin1String("-v")) {
        std::cout << torsion::core::versionReport("torsionbench-cli");
        return 0;
    }
    if (name == QLatin1String("--help") || name == QLatin1String("-h") ||
        name == QLatin1String("help"))
        return usage(stdout);

    for (const auto &command : torsion::cli::commands()) {
        if (command.name != name)
            continue;
        std::optional<QCoreApplication> app;
        if (command.application == torsion::cli::NeedsApplication::Yes) {
            app.emplace(argc, argv);
            QCoreApplication::setApplicationName(QStringLiteral("torsionbench-cli"));
            QCoreApplication::setApplicationVersion(
                QString::fromStdString(torsion::core::buildInfo().application));
        }
        try {
            return command.run(args.mid(2));
        } catch (const torsion::cli::UsageError &e) {
            std::fprintf(stderr, "torsionbench-cli %s: %s\nusage: torsionbench-cli %s\n",
                         qPrintable(name), e.what(), qPrintable(command.synopsis));
        } catch (const torsion::core::InputError &e) {
            std::fprintf(stderr, "torsionbench-cli %s: %s\n", qPrintable(name), e.what());
        } catch (const std::exception &e) {
            std::fprintf(stderr, "torsionbench-cli %s: %s\n", qPrintable(name), e.what());
        }
        return 2;
    }
    std::fprintf(stderr, "torsionbench-cli: unknown command '%s'\n", qPrintable(name));
    return usage(stderr);
}
