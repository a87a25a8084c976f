#pragma once

#include <torsion/widgets/ViewData.h>

#include <QAbstractTableModel>

#include <functional>

namespace torsion::widgets {

/// Table of the shaft line for editing: row 0 is the damper's inertia ring (connected to the
/// casing, station 1, through the damper's k and c), rows 1..n are the stations, each with the
/// shaft that joins it to the next station. Numeric cells are SI values.
///
/// Edits made in a view go through the edit handler when one is set (the application pushes an
/// undo command that then calls setValue); without a handler they are applied directly.
class ShaftModelTableModel final : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column {
        NameColumn,
        InertiaColumn,         ///< [kg m^2]
        AbsoluteDampingColumn, ///< [N m s/rad] (station to ground)
        StiffnessColumn,       ///< [N m/rad] to the next station (ring row: damper k)
        RelativeDampingColumn, ///< [N m s/rad] to the next station (ring row: damper c)
        ColumnCount
    };
    /// Receives (row, column, new value); returns whether the edit was accepted.
    using EditHandler = std::function<bool(int row, int column, double value)>;

    explicit ShaftModelTableModel(QObject *parent = nullptr);

    void setShaftModel(const ShaftModelData &model);
    [[nodiscard]] const ShaftModelData &shaftModel() const { return m_model; }
    void setEditHandler(EditHandler handler) { m_editHandler = std::move(handler); }

    /// The numeric value of a cell, NaN for cells without one.
    [[nodiscard]] double value(int row, int column) const;
    /// Applies a value to the model (no undo); emits dataChanged and modelEdited.
    void setValue(int row, int column, double value);

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role) override;

signals:
    void modelEdited();

private:
    ShaftModelData m_model;
    EditHandler m_editHandler;
};

} // namespace torsion::widgets
