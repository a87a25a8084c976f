#include "SourceChannelModel.h"

#include <QLocale>

namespace torsion::app {

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

} // namespace

SourceChannelModel::SourceChannelModel(QObject *parent) : QAbstractTableModel(parent) {}

void SourceChannelModel::setCatalogue(const core::ChannelCatalogue &catalogue)
{
    beginResetModel();
    m_catalogue = catalogue;
    endResetModel();
}

int SourceChannelModel::rowOf(const std::string &id) const
{
    for (size_t i = 0; i < m_catalogue.channels.size(); ++i)
        if (m_catalogue.channels[i].id == id)
            return static_cast<int>(i);
    return -1;
}

int SourceChannelModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_catalogue.channels.size());
}

int SourceChannelModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString SourceChannelModel::guessText(core::QuantityGuess guess)
{
    switch (guess) {
    case core::QuantityGuess::Unknown:
        return tr("unknown");
    case core::QuantityGuess::Time:
        return tr("time");
    case core::QuantityGuess::AngularDisplacement:
        return tr("angular displacement");
    case core::QuantityGuess::AngularSpeed:
        return tr("angular speed");
    case core::QuantityGuess::PulseEdgeTimes:
        return tr("pulse edge times");
    case core::QuantityGuess::PulseCounterTicks:
        return tr("pulse counter ticks");
    case core::QuantityGuess::TachoSquareWave:
        return tr("tacho square wave");
    }
    return {};
}

QVariant SourceChannelModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const core::SourceChannel &c = m_catalogue.channels[static_cast<size_t>(index.row())];
    if (role == IdRole)
        return qs(c.id);
    if (role == Qt::TextAlignmentRole)
        return index.column() == SamplesColumn || index.column() == IntervalColumn
                   ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                   : QVariant();
    if (role == Qt::ToolTipRole && index.column() == IdColumn) {
        QStringList lines;
        for (const core::SourceProperty &p : c.properties)
            lines.push_back(qs(p.key) + QStringLiteral(" = ") + qs(p.value));
        return lines.isEmpty() ? QVariant() : QVariant(lines.join(QLatin1Char('\n')));
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case IdColumn:
        return qs(c.id);
    case GroupColumn:
        return qs(c.group);
    case NameColumn:
        return qs(c.name);
    case UnitColumn:
        return qs(c.unit);
    case SamplesColumn:
        return QLocale().toString(static_cast<qlonglong>(c.samples));
    case IntervalColumn:
        if (c.dt_s)
            return QString::number(*c.dt_s, 'g', 6);
        if (!c.timeChannel.empty())
            return tr("vs %1").arg(qs(c.timeChannel));
        if (c.hasOwnAbscissa)
            return tr("own abscissa");
        return QString();
    case GuessColumn:
        return guessText(c.guess);
    default:
        return {};
    }
}

QVariant SourceChannelModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case IdColumn:
        return tr("Id");
    case GroupColumn:
        return tr("Group");
    case NameColumn:
        return tr("Name");
    case UnitColumn:
        return tr("Unit");
    case SamplesColumn:
        return tr("Samples");
    case IntervalColumn:
        return tr("dt [s]");
    case GuessColumn:
        return tr("Quantity (guess)");
    default:
        return {};
    }
}

} // namespace torsion::app
