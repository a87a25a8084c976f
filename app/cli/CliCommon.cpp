#include "CliCommon.h"

#include <torsion/core/crankshaft/CrankshaftModel.h>
#include <torsion/core/io/JsonText.h>

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace torsion::cli {

namespace {

std::vector<Command> &registry()
{
    static std::vector<Command> r;
    return r;
}

} // namespace

double parseNumber(const QString &text, const QString &option)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw UsageError(
            QStringLiteral("%1: expected a number, found '%2'").arg(option, text).toStdString());
    return v;
}

const std::vector<Command> &commands()
{
    return registry();
}

CommandRegistrar::CommandRegistrar(QString name, QString synopsis, CommandFunction run,
                                   NeedsApplication application)
{
    auto &r = registry();
    r.push_back({std::move(name), std::move(synopsis), std::move(run), application});
    std::sort(r.begin(), r.end(),
              [](const Command &a, const Command &b) { return a.name < b.name; });
}

Arguments::Arguments(const QStringList &args, const QStringList &valueOptions,
                     const QStringList &flags)
{
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString &a = args.at(i);
        if (a.startsWith(QLatin1String("--")) && a.size() > 2) {
            QString key = a, inlineValue;
            const qsizetype eq = a.indexOf(QLatin1Char('='));
            const bool hasInline = eq > 0;
            if (hasInline) {
                key = a.left(eq);
                inlineValue = a.mid(eq + 1);
            }
            if (flags.contains(key) && !hasInline) {
                m_flags << key;
            } else if (valueOptions.contains(key)) {
                if (hasInline) {
                    m_values.append({key, inlineValue});
                } else {
                    if (i + 1 >= args.size())
                        throw UsageError(QStringLiteral("%1 needs a value").arg(key).toStdString());
                    m_values.append({key, args.at(++i)});
                }
            } else {
                throw UsageError(QStringLiteral("unknown option '%1'").arg(a).toStdString());
            }
        } else {
            m_positionals << a;
        }
    }
}

bool Arguments::has(const QString &name) const
{
    return std::any_of(m_values.begin(), m_values.end(),
                       [&](const auto &kv) { return kv.first == name; });
}

QString Arguments::value(const QString &name, const QString &fallback) const
{
    for (auto it = m_values.rbegin(); it != m_values.rend(); ++it)
        if (it->first == name)
            return it->second;
    return fallback;
}

QStringList Arguments::values(const QString &name) const
{
    QStringList out;
    for (const auto &[key, value] : m_values)
        if (key == name)
            out << value;
    return out;
}

QString Arguments::positional(int i, const char *what) const
{
    if (i >= m_positionals.size())
        throw UsageError(std::string("missing argument ") + what);
    return m_positionals.at(i);
}

void Arguments::expectPositionals(int count) const
{
    if (m_positionals.size() > count)
        throw UsageError(
            QStringLiteral("unexpected argument '%1'").arg(m_positionals.at(count)).toStdString());
}

int positiveInteger(const Arguments &a, const QString &option, int fallback)
{
    if (!a.has(option))
        return fallback;
    bool ok = false;
    const qlonglong v = a.value(option).toLongLong(&ok);
    if (!ok || v < 1 || v > 1000000000)
        throw UsageError(QStringLiteral("%1: expected a positive integer, found '%2'")
                             .arg(option, a.value(option))
                             .toStdString());
    return int(v);
}

std::vector<double> parseNumberList(const QString &text, const QString &option)
{
    std::vector<double> out;
    const QStringList parts = text.split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (parts.isEmpty())
        throw UsageError(QStringLiteral("%1: expected a comma-separated list of numbers")
                             .arg(option)
                             .toStdString());
    for (const QString &p : parts)
        out.push_back(parseNumber(p, option));
    return out;
}

std::vector<double> parseRange(const QString &text, const QString &option)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 3)
        throw UsageError(QStringLiteral("%1: expected START:STOP:STEP, found '%2'")
                             .arg(option, text)
                             .toStdString());
    const double start = parseNumber(parts[0], option);
    const double stop = parseNumber(parts[1], option);
    const double step = parseNumber(parts[2], option);
    if (step <= 0.0 || stop < start)
        throw UsageError(QStringLiteral("%1: need STEP > 0 and STOP >= START, found '%2'")
                             .arg(option, text)
                             .toStdString());
    const double count = std::floor((stop - start) / step * (1.0 + 1e-12) + 1e-6) + 1.0;
    if (count > 1e7)
        throw UsageError(
            QStringLiteral("%1: more than 10 million values").arg(option).toStdString());
    std::vector<double> out;
    out.reserve(static_cast<size_t>(count));
    for (size_t i = 0; i < static_cast<size_t>(count); ++i)
        out.push_back(start + static_cast<double>(i) * step);
    return out;
}

void printJson(const QJsonObject &object)
{
    // The text of QJsonDocument::toJson(Indented), written as it is produced.
    core::JsonTextWriter out(stdout);
    out.value(object);
    out.finish();
}

TextTable::TextTable(QStringList headers) : m_headers(std::move(headers)) {}

void TextTable::addRow(QStringList cells)
{
    m_rows.append(std::move(cells));
}

void TextTable::print() const
{
    QList<qsizetype> widths;
    for (const QString &h : m_headers)
        widths << h.size();
    for (const QStringList &row : m_rows)
        for (qsizetype c = 0; c < row.size() && c < widths.size(); ++c)
            widths[c] = std::max(widths[c], row[c].size());
    auto line = [&](const QStringList &cells) {
        QString out;
        for (qsizetype c = 0; c < widths.size(); ++c) {
            const QString cell = c < cells.size() ? cells[c] : QString();
            out += (c ? QStringLiteral("  ") : QString()) + cell.rightJustified(widths[c]);
        }
        std::fputs(qPrintable(out + QLatin1Char('\n')), stdout);
    };
    line(m_headers);
    for (const QStringList &row : m_rows)
        line(row);
}

QString num(double value, int digits)
{
    return QString::number(value, 'g', digits);
}

QString modelDir(const QString &model)
{
    return model == QLatin1String("default") ? QString() : QFileInfo(model).absolutePath();
}

int dofIndex(const core::CrankshaftModel &m, const QString &name, const char *option,
             bool allowRing)
{
    const int i = m.stationIndex(name.toStdString());
    if (i >= 0)
        return i;
    if (allowRing && m.damper &&
        (name == QLatin1String("ring") || name == QLatin1String("damper ring")))
        return static_cast<int>(m.stations.size());
    QStringList known;
    for (const core::Station &s : m.stations)
        known << QString::fromStdString(s.name);
    if (allowRing && m.damper)
        known << QStringLiteral("damper ring");
    throw UsageError(QStringLiteral("%1: unknown station '%2' (stations: %3)")
                         .arg(QLatin1String(option), name, known.join(QStringLiteral(", ")))
                         .toStdString());
}

} // namespace torsion::cli
