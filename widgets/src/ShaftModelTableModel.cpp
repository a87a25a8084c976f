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

namespace {

/// The value behind a cell, or null; const-correct for both const and mutable models.
template <class Model>
auto cellOf(Model &model, int row, int column) -> decltype(&model.ringInertia_kg_m2)
{
    if (row == 0) {
        switch (column) {
        case ShaftModelTableModel::InertiaColumn:
            return &model.ringInertia_kg_m2;
        case ShaftModelTableModel::StiffnessColumn:
            return &model.damperStiffness_Nm_per_rad;
        case ShaftModelTableModel::RelativeDampingColumn:
            return &model.damperDamping_Nms_per_rad;
        default:
            return nullptr;
        }
    }
    const auto s = static_cast<size_t>(row - 1);
    if (row < 1 || s >= model.stations.size())
        return nullptr;
    switch (column) {
    case ShaftModelTableModel::InertiaColumn:
        return &model.stations[s].inertia_kg_m2;
    case ShaftModelTableModel::AbsoluteDampingColumn:
        return &model.stations[s].absoluteDamping_Nms_per_rad;
    case ShaftModelTableModel::StiffnessColumn:
        return s < model.shafts.size() ? &model.shafts[s].stiffness_Nm_per_rad : nullptr;
    case ShaftModelTableModel::RelativeDampingColumn:
        return s < model.shafts.size() ? &model.shafts[s].relativeDamping_Nms_per_rad : nullptr;
    default:
        return nullptr;
    }
}

} // namespace

double ShaftModelTableModel::value(int row, int column) const
{
    const double *v = cellOf(m_model, row, column);
    return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

void ShaftModelTableModel::setValue(int row, int column, double value)
{
    double *v = cellOf(m_model, row, column);
    if (!v)
        return;
    *v = value;
    const QModelIndex i = index(row, column);
    emit dataChanged(i, i, {Qt::DisplayRole, Qt::EditRole});
    emit modelEdited();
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
                  "law, shown at %1 Hz (first natural frequency with the ring locked). Editing "
                  "k or c replaces the frequency-dependent law by these constants; Undo "
                  "restores it.")
            .arg(m_model.damperFrequency_Hz, 0, 'f', 1);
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
    if (index.isValid() && !std::isnan(value(index.row(), index.column())))
        f |= Qt::ItemIsEditable;
    return f;
}

bool ShaftModelTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || !index.isValid())
        return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    // Inertias, stiffnesses and damping are physical magnitudes: finite and not negative.
    if (!ok || !std::isfinite(v) || v < 0.0 || std::isnan(this->value(index.row(), index.column())))
        return false;
    if (m_editHandler)
        return m_editHandler(index.row(), index.column(), v);
    setValue(index.row(), index.column(), v);
    return true;
}

} // namespace torsion::widgets
