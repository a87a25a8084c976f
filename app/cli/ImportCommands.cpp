// torsionbench-cli inspect / import: what a measurement file holds (through the reader registry)
// and its conversion to a TorsionBench run through an import profile.
#include "CliCommon.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <cstdio>
#include <limits>

namespace torsion::cli {

namespace {

/// Channels whose data in the file exceed this are not read whole by `inspect` (mean left out)
/// unless --full is given: inspect answers from the headers in well under a second.
constexpr std::int64_t kInspectFullReadLimit_bytes = 64ll * 1024 * 1024;

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonValue jsonOptional(const std::optional<double> &v)
{
    return v ? jsonNumber(*v) : QJsonValue(QJsonValue::Null);
}

QJsonObject jsonProperties(const std::vector<core::SourceProperty> &properties)
{
    QJsonObject o;
    for (const core::SourceProperty &p : properties)
        o.insert(QString::fromStdString(p.key), QString::fromStdString(p.value));
    return o;
}

QString text(const std::string &s)
{
    return QString::fromStdString(s);
}

/// The reader for FILE: --reader NAME, the profile's reader, or the registry's detection.
const core::RunReader &readerFor(const QString &path, const QString &name,
                                 const core::ImportProfile *profile)
{
    const core::ReaderRegistry &registry = core::ReaderRegistry::instance();
    std::string wanted = name.toStdString();
    if (wanted.empty() && profile)
        wanted = profile->reader;
    if (wanted.empty())
        return registry.detect(path);
    if (const core::RunReader *r = registry.find(wanted))
        return *r;
    std::string known;
    for (const auto &r : registry.readers())
        known += (known.empty() ? "" : ", ") + r->name();
    throw UsageError("--reader: unknown reader '" + wanted + "' (known: " + known + ")");
}

int runInspect(const QStringList &args)
{
    const Arguments a(args, {QStringLiteral("--reader"), QStringLiteral("--profile")},
                      {QStringLiteral("--json"), QStringLiteral("--full")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "FILE");
    std::optional<core::ImportProfile> profile;
    if (a.has(QStringLiteral("--profile")))
        profile = core::loadImportProfile(a.value(QStringLiteral("--profile")));
    const core::RunReader &reader =
        readerFor(path, a.value(QStringLiteral("--reader")), profile ? &*profile : nullptr);
    const core::ReaderOptions options = profile ? profile->readerOptions : core::ReaderOptions{};
    const core::ChannelCatalogue cat = reader.listChannels(path, options);
    const std::int64_t limit = a.flag(QStringLiteral("--full"))
                                   ? std::numeric_limits<std::int64_t>::max()
                                   : kInspectFullReadLimit_bytes;
    const std::vector<core::ChannelPreview> preview = reader.preview(path, cat, options, 3, limit);
    std::vector<std::string> warnings = cat.warnings;
    bool meanMissing = false;
    for (const core::ChannelPreview &p : preview)
        meanMissing = meanMissing || !p.mean;
    if (meanMissing && !cat.channels.empty())
        warnings.push_back("mean not computed for channels larger than " +
                           std::to_string(kInspectFullReadLimit_bytes / (1024 * 1024)) +
                           " MiB (use --full to read them whole)");
    const bool native = reader.isNative() && reader.nativeApplies(path);

    if (a.flag(QStringLiteral("--json"))) {
        QJsonArray channels;
        for (std::size_t i = 0; i < cat.channels.size(); ++i) {
            const core::SourceChannel &c = cat.channels[i];
            const core::ChannelPreview *p = i < preview.size() ? &preview[i] : nullptr;
            QJsonArray first;
            if (p)
                for (double v : p->first)
                    first.append(jsonNumber(v));
            QJsonObject o{{"id", text(c.id)},
                          {"group", text(c.group)},
                          {"name", text(c.name)},
                          {"unit", text(c.unit)},
                          {"samples", static_cast<double>(c.samples)},
                          {"dt_s", jsonOptional(c.dt_s)},
                          {"start_s", c.start_s},
                          {"time_channel", c.timeChannel.empty() ? QJsonValue(QJsonValue::Null)
                                                                 : QJsonValue(text(c.timeChannel))},
                          {"own_abscissa", c.hasOwnAbscissa},
                          {"quantity_guess", core::quantityGuessName(c.guess)},
                          {"first", first},
                          {"last", p ? jsonOptional(p->last) : QJsonValue(QJsonValue::Null)},
                          {"mean", p ? jsonOptional(p->mean) : QJsonValue(QJsonValue::Null)}};
            if (!c.properties.empty())
                o.insert("properties", jsonProperties(c.properties));
            channels.append(o);
        }
        QJsonArray w;
        for (const std::string &s : warnings)
            w.append(text(s));
        printJson(QJsonObject{{"file", path},
                              {"reader", text(reader.name())},
                              {"format", text(reader.displayName())},
                              {"native", native},
                              {"channels", channels},
                              {"metadata", jsonProperties(cat.metadata)},
                              {"warnings", w}});
        return 0;
    }

    std::printf("%s: %s (reader %s)%s\n", qPrintable(path), reader.displayName().c_str(),
                reader.name().c_str(), native ? ", loads as a run without a profile" : "");
    for (const core::SourceProperty &m : cat.metadata)
        std::printf("  %s: %s\n", m.key.c_str(), m.value.c_str());
    TextTable table({QStringLiteral("id"), QStringLiteral("unit"), QStringLiteral("samples"),
                     QStringLiteral("dt_s"), QStringLiteral("guess"), QStringLiteral("first"),
                     QStringLiteral("last"), QStringLiteral("mean")});
    for (std::size_t i = 0; i < cat.channels.size(); ++i) {
        const core::SourceChannel &c = cat.channels[i];
        const core::ChannelPreview *p = i < preview.size() ? &preview[i] : nullptr;
        QString first;
        if (p)
            for (double v : p->first)
                first += (first.isEmpty() ? QString() : QStringLiteral(" ")) + num(v);
        const QString dt = c.dt_s                   ? num(*c.dt_s)
                           : !c.timeChannel.empty() ? QStringLiteral("<- ") + text(c.timeChannel)
                           : c.hasOwnAbscissa       ? QStringLiteral("own x")
                                                    : QStringLiteral("-");
        table.addRow({text(c.id), text(c.unit), QString::number(c.samples), dt,
                      QString::fromLatin1(core::quantityGuessName(c.guess)), first,
                      p && p->last ? num(*p->last) : QStringLiteral("-"),
                      p && p->mean ? num(*p->mean) : QStringLiteral("-")});
    }
    table.print();
    for (const std::string &w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    return 0;
}

void writeOut(const QByteArray &bytes, const QString &out)
{
    if (out.isEmpty() || out == QLatin1String("-")) {
        std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
        return;
    }
    QFile f(out);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
        throw core::InputError({out.toStdString(), 0, 0, {}},
                               "cannot write: " + f.errorString().toStdString());
}

int runImport(const QStringList &args)
{
    const Arguments a(
        args, {QStringLiteral("--profile"), QStringLiteral("--out"), QStringLiteral("--reader")},
        {QStringLiteral("--suggest-profile")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "FILE");
    const QString out = a.value(QStringLiteral("--out"));

    if (a.flag(QStringLiteral("--suggest-profile"))) {
        if (a.has(QStringLiteral("--profile")))
            throw UsageError("--suggest-profile and --profile exclude each other");
        const core::RunReader &reader =
            readerFor(path, a.value(QStringLiteral("--reader")), nullptr);
        const core::SuggestedProfile s = core::suggestProfile(reader.listChannels(path, {}));
        for (const std::string &n : s.notes)
            std::fprintf(stderr, "note: %s\n", n.c_str());
        if (!s.complete)
            std::fprintf(stderr, "note: the suggestion is incomplete; edit it before importing\n");
        if (out.isEmpty() || out == QLatin1String("-")) {
            std::fflush(stderr);
            writeOut(core::formatImportProfile(s.profile), out);
        } else
            core::saveImportProfile(s.profile, out);
        return 0;
    }

    if (out.isEmpty())
        throw UsageError("import: --out RUN.csv (or RUN.mat) is required, or --suggest-profile");
    std::optional<core::ImportProfile> profile;
    if (a.has(QStringLiteral("--profile")))
        profile = core::loadImportProfile(a.value(QStringLiteral("--profile")));
    if (a.has(QStringLiteral("--reader"))) {
        if (!profile)
            throw UsageError("--reader goes with --profile (the profile's reader is replaced)");
        profile->reader = a.value(QStringLiteral("--reader")).toStdString();
    }
    const core::ImportedRun imported = core::loadRunFile(path, profile ? &*profile : nullptr);
    for (const std::string &w : imported.warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (out.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive))
        core::writeRunMat(imported.run, out);
    else
        core::writeRunCsv(imported.run, out);
    std::fprintf(stderr, "wrote %s: %zu sampled and %zu pulse channels (reader %s)\n",
                 qPrintable(out), imported.run.sampled.size(), imported.run.pulses.size(),
                 imported.reader.c_str());
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("inspect", "inspect FILE [--reader NAME] [--profile P] [--full] [--json]",
                    &runInspect);
TORSION_CLI_COMMAND(
    "import",
    "import FILE (--suggest-profile [--out P.json] | [--profile P] --out RUN.csv|RUN.mat)",
    &runImport);

} // namespace torsion::cli
