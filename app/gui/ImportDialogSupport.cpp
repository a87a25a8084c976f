#include "ImportDialogSupport.h"

#include <QComboBox>
#include <QLineEdit>
#include <QLocale>

#include <cmath>
#include <stdexcept>

namespace torsion::app::importdialog {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

size_t roleIndex(core::ChannelRole role)
{
    return static_cast<size_t>(role);
}

QString roleTitle(core::ChannelRole role)
{
    switch (role) {
    case core::ChannelRole::Casing:
        return ImportDialog::tr("Casing");
    case core::ChannelRole::Ring:
        return ImportDialog::tr("Ring");
    case core::ChannelRole::Speed:
        return ImportDialog::tr("Speed reference");
    case core::ChannelRole::Tacho:
        return ImportDialog::tr("Tacho");
    }
    return {};
}

QString quantityTitle(core::SourceQuantity q)
{
    switch (q) {
    case core::SourceQuantity::AngularDisplacement:
        return ImportDialog::tr("Angular displacement");
    case core::SourceQuantity::AngularSpeed:
        return ImportDialog::tr("Angular speed");
    case core::SourceQuantity::PulseEdgeTimes:
        return ImportDialog::tr("Pulse edge times");
    case core::SourceQuantity::PulseCounterTicks:
        return ImportDialog::tr("Pulse counter ticks");
    case core::SourceQuantity::TachoSquareWave:
        return ImportDialog::tr("Tacho square wave");
    }
    return {};
}

std::optional<core::SourceQuantity> quantityOfGuess(core::QuantityGuess g)
{
    switch (g) {
    case core::QuantityGuess::AngularDisplacement:
        return core::SourceQuantity::AngularDisplacement;
    case core::QuantityGuess::AngularSpeed:
        return core::SourceQuantity::AngularSpeed;
    case core::QuantityGuess::PulseEdgeTimes:
        return core::SourceQuantity::PulseEdgeTimes;
    case core::QuantityGuess::PulseCounterTicks:
        return core::SourceQuantity::PulseCounterTicks;
    case core::QuantityGuess::TachoSquareWave:
        return core::SourceQuantity::TachoSquareWave;
    case core::QuantityGuess::Unknown:
    case core::QuantityGuess::Time:
        break;
    }
    return std::nullopt;
}

const std::vector<MetadataKey> &metadataTable()
{
    static const std::vector<MetadataKey> table{
        {"ring", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Ring"), std::nullopt},
        {"fluid", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Fluid"), std::nullopt},
        {"kinematic_viscosity_m2_s",
         QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Kinematic viscosity"),
         core::Dimension::KinematicViscosity},
        {"density_kg_m3", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Fluid density"),
         core::Dimension::Density},
        {"ring_inertia_kg_m2", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Ring inertia"),
         core::Dimension::Inertia},
        {"temperature_K", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Temperature"),
         core::Dimension::Temperature},
        {"speed_rpm", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Steady speed [rpm]"),
         std::nullopt},
        {"load", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Load"), std::nullopt},
        {"notes", QT_TRANSLATE_NOOP("torsion::app::ImportDialog", "Notes"), std::nullopt},
    };
    return table;
}

/// Selects the item whose data is `value`; when there is none, adds one showing `text`.
void selectData(QComboBox *box, const QVariant &value, const QString &text)
{
    int i = box->findData(value);
    if (i < 0) {
        box->addItem(text, value);
        i = box->count() - 1;
    }
    box->setCurrentIndex(i);
}

/// Fills a unit picker with the known units of `d` and selects `unit` (looked up through the
/// unit table, so "[deg]" selects "deg"); an unknown text is kept as an extra item.
void fillUnits(QComboBox *box, core::Dimension d, const std::string &unit)
{
    const QSignalBlocker block(box);
    box->clear();
    for (const std::string &u : core::knownUnits(d))
        box->addItem(qs(u), qs(u));
    if (unit.empty()) {
        const int si = box->findData(QString::fromLatin1(core::siUnitText(d)));
        box->setCurrentIndex(std::max(si, 0));
        return;
    }
    const std::optional<core::UnitInfo> info = core::findUnit(unit, d);
    const QString canonical = info ? qs(info->canonical) : qs(unit);
    selectData(box, canonical, canonical);
}

QString numberText(double v)
{
    return QString::number(v, 'g', 15);
}

/// A number from a line edit ('.' or the locale's decimal separator); nullopt when empty.
/// Throws std::invalid_argument naming `what` when the text is not a finite number.
std::optional<double> numberOf(const QLineEdit *edit, const QString &what)
{
    const QString text = edit->text().trimmed();
    if (text.isEmpty())
        return std::nullopt;
    bool ok = false;
    double v = QLocale::c().toDouble(text, &ok);
    if (!ok)
        v = QLocale().toDouble(text, &ok);
    if (!ok || !std::isfinite(v))
        throw std::invalid_argument(
            ImportDialog::tr("%1: \"%2\" is not a number").arg(what, text).toStdString());
    return v;
}

QLineEdit *numberEdit(const QString &objectName, const QString &placeholder)
{
    auto *e = new QLineEdit;
    e->setObjectName(objectName);
    e->setPlaceholderText(placeholder);
    return e;
}

QString channelLabel(const core::SourceChannel &c)
{
    QString label = c.group.empty() ? qs(c.name) : qs(c.group) + QStringLiteral(" / ") + qs(c.name);
    if (!c.unit.empty() && !label.contains(QLatin1Char('[')))
        label += QStringLiteral(" [%1]").arg(qs(c.unit));
    return label;
}

} // namespace torsion::app::importdialog
