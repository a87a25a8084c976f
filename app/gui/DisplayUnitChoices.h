#pragma once

#include <torsion/widgets/DisplayUnits.h>

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace torsion::app {

/// One display unit a user can choose: its translated label and the unit label DisplayUnits
/// parses (the settings' spelling, plots/angleUnit etc.).
struct UnitChoice
{
    QString label; ///< e.g. "Hz (rev/s)"
    QString unit;  ///< e.g. "Hz"
};

/// A quantity whose display unit the user chooses (angle, speed, frequency) with its choices,
/// as the Analysis settings dock and View > Units both offer them: one list, so the two stay
/// alike. GUI thread (the texts are translated).
struct UnitQuantity
{
    enum class Kind { Angle, Speed, Frequency };
    Kind kind = Kind::Angle;
    QString name;     ///< object name of the dock's chooser and of the menu's group: "angleUnit"
    QString title;    ///< the menu's section: "Angles"
    QString rowLabel; ///< the dock's form row: "Angles in:"
    QString toolTip;
    std::vector<UnitChoice> choices;

    /// The unit label of this quantity in `units` ("deg").
    [[nodiscard]] QString unitOf(const widgets::DisplayUnits &units) const;
    /// `units` with this quantity shown in `unit` (a unit label; an unknown one leaves it SI).
    [[nodiscard]] widgets::DisplayUnits with(widgets::DisplayUnits units,
                                             const QString &unit) const;
};

/// The choosable display units (a class for its translation context only).
class DisplayUnitChoices
{
    Q_DECLARE_TR_FUNCTIONS(torsion::app::DisplayUnitChoices)

public:
    /// Angle, speed and frequency, in this order.
    [[nodiscard]] static std::vector<UnitQuantity> quantities();
};

} // namespace torsion::app
