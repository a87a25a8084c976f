#include "DisplayUnitChoices.h"

namespace torsion::app {

QString UnitQuantity::unitOf(const widgets::DisplayUnits &units) const
{
    switch (kind) {
    case Kind::Speed:
        return units.speedUnit();
    case Kind::Frequency:
        return units.frequencyUnit();
    case Kind::Angle:
        break;
    }
    return units.angleUnit();
}

widgets::DisplayUnits UnitQuantity::with(widgets::DisplayUnits units, const QString &unit) const
{
    const widgets::DisplayUnits si;
    switch (kind) {
    case Kind::Speed:
        units.speed = widgets::DisplayUnits::parseSpeed(unit).value_or(si.speed);
        break;
    case Kind::Frequency:
        units.frequency = widgets::DisplayUnits::parseFrequency(unit).value_or(si.frequency);
        break;
    case Kind::Angle:
        units.angle = widgets::DisplayUnits::parseAngle(unit).value_or(si.angle);
        break;
    }
    return units;
}

std::vector<UnitQuantity> DisplayUnitChoices::quantities()
{
    using Kind = UnitQuantity::Kind;
    return {
        {Kind::Angle,
         QStringLiteral("angleUnit"),
         tr("Angles"),
         tr("Angles in:"),
         tr("Unit of torsional displacements and amplitudes (phases and crank angles stay in "
            "degrees)"),
         {{tr("rad"), QStringLiteral("rad")},
          {tr("mrad"), QStringLiteral("mrad")},
          {tr("deg"), QStringLiteral("deg")}}},
        {Kind::Speed,
         QStringLiteral("speedUnit"),
         tr("Speeds"),
         tr("Speeds in:"),
         tr("Unit of engine speed"),
         {{tr("r/min"), QStringLiteral("r/min")}, {tr("Hz (rev/s)"), QStringLiteral("Hz")}}},
        {Kind::Frequency,
         QStringLiteral("frequencyUnit"),
         tr("Frequencies"),
         tr("Frequencies in:"),
         tr("Unit of frequencies (natural frequencies, spectra, k(f))"),
         {{tr("Hz"), QStringLiteral("Hz")}, {tr("cycles/min (cpm)"), QStringLiteral("cpm")}}},
    };
}

} // namespace torsion::app
