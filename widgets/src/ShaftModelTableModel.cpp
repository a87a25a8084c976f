#include <torsion/widgets/ShaftModelTableModel.h>

#include <cmath>
#include <limits>

namespace torsion::widgets {

ShaftModelTableModel::ShaftModelTableModel(QObject *parent) : QAbstractTableModel(parent) {}

void ShaftModelTableModel::setShaftModel(const ShaftModelData &model)
{
    beginResetModel();
    m_model = model;
    endResetModel();
}

std::optional<ShaftModelTableModel::Cell> ShaftModelTableModel::quantityAt(int row,
                                                                           int column) const
{
    using Q = core::ModelQuantity;
    if (row == 0) {
        if (m_model.damperStation < 0)
            return std::nullopt;
        switch (column) {
        case InertiaColumn:
            return Cell{Q::RingInertia, 0};
        case StiffnessColumn:
            return Cell{Q::DamperStiffness, 0};
        case RelativeDampingColumn:
            return Cell{Q::DamperDamping, 0};
        default:
            return std::nullopt;
        }
    }
    const int station = row - 1;
    if (station < 0 || station >= static_cast<int>(m_model.stations.size()))
        return std::nullopt;
    const bool hasShaft = station < static_cast<int>(m_model.shafts.size());
    switch (column) {
    case InertiaColumn:
        return Cell{Q::StationInertia, station};
    case AbsoluteDampingColumn:
        return Cell{Q::StationDamping, station};
    case StiffnessColumn:
        return hasShaft ? std::optional(Cell{Q::ShaftStiffness, station}) : std::nullopt;
    case RelativeDampingColumn:
        return hasShaft ? std::optional(Cell{Q::ShaftDamping, station}) : std::nullopt;
    default:
        return std::nullopt;
    }
}

double ShaftModelTableModel::value(int row, int column) const
{
    const std::optional<Cell> cell = quantityAt(row, column);
    if (!cell)
        return std::numeric_limits<double>::quiet_NaN();
    const auto i = static_cast<size_t>(cell->index);
    switch (cell->quantity) {
    case core::ModelQuantity::StationInertia:
        return m_model.stations[i].inertia_kg_m2;
    case core::ModelQuantity::StationDamping:
        return m_model.stations[i].absoluteDamping_Nms_per_rad;
    case core::ModelQuantity::ShaftStiffness:
        return m_model.shafts[i].stiffness_Nm_per_rad;
    case core::ModelQuantity::ShaftDamping:
        return m_model.shafts[i].relativeDamping_Nms_per_rad;
    case core::ModelQuantity::RingInertia:
        return m_model.ringInertia_kg_m2;
    case core::ModelQuantity::DamperStiffness:
        return m_model.damperStiffness_Nm_per_rad;
    case core::ModelQuantity::DamperDamping:
        return m_model.damperDamping_Nms_per_rad;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

int ShaftModelTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_model.stations.size()) + 1;
}

int ShaftModelTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ShaftModelTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    if (index.column() == NameColumn) {
        if (role != Qt::DisplayRole)
            return {};
        if (index.row() == 0)
            return tr("Damper ring");
        return m_model.stations[static_cast<size_t>(index.row() - 1)].name;
    }
    const double v = value(index.row(), index.column());
    if (std::isnan(v))
        return {};
    if (role == Qt::DisplayRole)
        return QString::number(v, 'g', 5);
    if (role == Qt::EditRole)
        return v;
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && index.row() == 0 && index.column() >= StiffnessColumn) {
        if (!m_model.damperFromFluidLaw)
            return tr("Damper between ring and casing: the complex spring k + jωc (constants)");
        return tr("Damper between ring and casing: the complex spring k + jωc of the fluid "
                  "law, shown at %1 %2 (first natural frequency with the ring locked). Editing "
                  "k or c replaces the frequency-dependent law by these constants; Undo "
                  "restores it.")
            .arg(m_units.frequencyFrom_Hz(m_model.damperFrequency_Hz), 0, 'f', 1)
            .arg(m_units.frequencyUnit());
    }
    return {};
}

QVariant ShaftModelTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section;
    switch (section) {
    case NameColumn:
        return tr("Station");
    case ShaftModelTableModel::InertiaColumn:
        return tr("Inertia [kg m²]");
    case ShaftModelTableModel::AbsoluteDampingColumn:
        return tr("Absolute damping [N m s/rad]");
    case ShaftModelTableModel::StiffnessColumn:
        return tr("Stiffness to next [N m/rad]");
    case ShaftModelTableModel::RelativeDampingColumn:
        return tr("Relative damping to next [N m s/rad]");
    default:
        return {};
    }
}

Qt::ItemFlags ShaftModelTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (m_editHandler && index.isValid() && quantityAt(index.row(), index.column()))
        f |= Qt::ItemIsEditable;
    return f;
}

bool ShaftModelTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || !m_editHandler)
        return false;
    const std::optional<Cell> cell = quantityAt(index.row(), index.column());
    bool ok = false;
    const double v = value.toDouble(&ok);
    // Inertias, stiffnesses and damping are physical magnitudes: finite and not negative
    // (core::setModelValue also refuses a zero inertia or stiffness).
    if (!cell || !ok || !std::isfinite(v) || v < 0.0)
        return false;
    return m_editHandler(cell->quantity, cell->index, v);
}

} // namespace torsion::widgets
