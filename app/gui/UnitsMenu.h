#pragma once

#include <torsion/widgets/DisplayUnits.h>

#include <QMenu>

class QAction;

namespace torsion::app {

/// View > Units: per display-unit quantity (angle, speed, frequency) a section of exclusive
/// checkable actions, the choices of the Analysis settings dock (DisplayUnitChoices). Choosing
/// one emits displayUnitsChosen() with the units shown so far changed in that quantity; the
/// window persists and shows them and calls setDisplayUnits(), as it does when the dock's
/// choosers change.
class UnitsMenu final : public QMenu
{
    Q_OBJECT

public:
    explicit UnitsMenu(QWidget *parent = nullptr);

    /// Checks the actions of `units` (emits nothing).
    void setDisplayUnits(const widgets::DisplayUnits &units);
    [[nodiscard]] const widgets::DisplayUnits &displayUnits() const { return m_units; }
    /// The action choosing `unit` (a unit label: "deg") for quantity `quantity` (the chooser's
    /// name: "angleUnit"); null when there is none.
    [[nodiscard]] QAction *unitAction(const QString &quantity, const QString &unit) const;

signals:
    /// The user chose `units` (one quantity differs from displayUnits()).
    void displayUnitsChosen(const widgets::DisplayUnits &units);

private:
    widgets::DisplayUnits m_units;
};

} // namespace torsion::app
