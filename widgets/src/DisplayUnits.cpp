#include <torsion/widgets/DisplayUnits.h>

#include <algorithm>
#include <numbers>

namespace torsion::widgets {

double DisplayUnits::angleScale() const
{
    switch (angle) {
    case Angle::Milliradian:
        return 1000.0;
    case Angle::Degree:
        return 180.0 / std::numbers::pi;
    case Angle::Radian:
        break;
    }
    return 1.0;
}

double DisplayUnits::speedScale() const
{
    return speed == Speed::Hertz ? 1.0 / 60.0 : 1.0;
}

double DisplayUnits::frequencyScale() const
{
    return frequency == Frequency::CyclesPerMinute ? 60.0 : 1.0;
}

QString DisplayUnits::angleUnit() const
{
    switch (angle) {
    case Angle::Milliradian:
        return QStringLiteral("mrad");
    case Angle::Degree:
        return QStringLiteral("deg");
    case Angle::Radian:
        break;
    }
    return QStringLiteral("rad");
}

QString DisplayUnits::speedUnit() const
{
    return speed == Speed::Hertz ? QStringLiteral("Hz") : QStringLiteral("r/min");
}

QString DisplayUnits::speedText(double speed_rpm) const
{
    return QStringLiteral("%1 %2")
        .arg(speedFrom_rpm(speed_rpm), 0, 'f', speed == Speed::Hertz ? 2 : 0)
        .arg(speedUnit());
}

QString DisplayUnits::frequencyUnit() const
{
    return frequency == Frequency::CyclesPerMinute ? QStringLiteral("cpm") : QStringLiteral("Hz");
}

double DisplayUnits::frequencyPerSpeed() const
{
    return frequencyScale() / (60.0 * speedScale());
}

QVector<double> DisplayUnits::scaled(const std::vector<double> &values, double scale, std::size_t n)
{
    QVector<double> out;
    const std::size_t count = std::min(n, values.size());
    out.reserve(static_cast<qsizetype>(count));
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(values[i] * scale);
    return out;
}

std::optional<DisplayUnits::Angle> DisplayUnits::parseAngle(const QString &unit)
{
    for (const Angle a : {Angle::Radian, Angle::Milliradian, Angle::Degree})
        if (DisplayUnits{a, {}, {}}.angleUnit() == unit)
            return a;
    return std::nullopt;
}

std::optional<DisplayUnits::Speed> DisplayUnits::parseSpeed(const QString &unit)
{
    for (const Speed s : {Speed::RevolutionsPerMinute, Speed::Hertz})
        if (DisplayUnits{{}, s, {}}.speedUnit() == unit)
            return s;
    return std::nullopt;
}

std::optional<DisplayUnits::Frequency> DisplayUnits::parseFrequency(const QString &unit)
{
    for (const Frequency f : {Frequency::Hertz, Frequency::CyclesPerMinute})
        if (DisplayUnits{{}, {}, f}.frequencyUnit() == unit)
            return f;
    return std::nullopt;
}

DisplayUnits DisplayUnits::fromUnits(const QString &angle, const QString &speed,
                                     const QString &frequency)
{
    const DisplayUnits si;
    return {parseAngle(angle).value_or(si.angle), parseSpeed(speed).value_or(si.speed),
            parseFrequency(frequency).value_or(si.frequency)};
}

} // namespace torsion::widgets
