#include "UnitsMenu.h"

#include "DisplayUnitChoices.h"

#include <QAction>
#include <QActionGroup>

namespace torsion::app {

UnitsMenu::UnitsMenu(QWidget *parent) : QMenu(tr("&Units"), parent)
{
    setObjectName(QStringLiteral("unitsMenu"));
    for (const UnitQuantity &q : DisplayUnitChoices::quantities()) {
        addSection(q.title);
        auto *group = new QActionGroup(this);
        group->setObjectName(q.name);
        group->setExclusive(true);
        for (const UnitChoice &c : q.choices) {
            QAction *a = addAction(c.label);
            a->setCheckable(true);
            a->setData(c.unit);
            a->setToolTip(q.toolTip);
            group->addAction(a);
            connect(a, &QAction::triggered, this, [this, q, unit = c.unit] {
                const widgets::DisplayUnits units = q.with(m_units, unit);
                if (units == m_units)
                    return;
                m_units = units;
                emit displayUnitsChosen(units);
            });
        }
    }
    setDisplayUnits(m_units);
}

void UnitsMenu::setDisplayUnits(const widgets::DisplayUnits &units)
{
    m_units = units;
    for (const UnitQuantity &q : DisplayUnitChoices::quantities())
        if (QAction *a = unitAction(q.name, q.unitOf(units)))
            a->setChecked(true);
}

QAction *UnitsMenu::unitAction(const QString &quantity, const QString &unit) const
{
    if (const auto *group = findChild<QActionGroup *>(quantity, Qt::FindDirectChildrenOnly))
        for (QAction *a : group->actions())
            if (a->data().toString() == unit)
                return a;
    return nullptr;
}

} // namespace torsion::app
