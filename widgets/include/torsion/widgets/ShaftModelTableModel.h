#pragma once

#include <torsion/widgets/DisplayUnits.h>

#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/widgets/ViewData.h>

#include <QAbstractTableModel>

#include <functional>
#include <optional>

namespace torsion::widgets {

/// Table of the shaft line, a view of the application's model: row 0 is the damper's inertia
/// ring (connected to the casing through the damper's k and c), rows 1..n are the stations,
/// each with the shaft that joins it to the next station. Numeric cells are SI values.
///
/// The table never changes what it shows by itself: an edit in a view is handed, as the core
/// quantity and index it names (quantityAt), to the edit handler, which edits the model (the
/// application pushes an undo command) and shows the result again through setShaftModel.
/// Without a handler the table is read-only.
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
    /// The model value behind a cell: core::setModelValue(model, quantity, index, value).
    struct Cell
    {
        core::ModelQuantity quantity = core::ModelQuantity::StationInertia;
        int index = 0;
    };
    /// Receives an edit of the value of `quantity` at `index` (ModelEdit.h) to `value`; returns
    /// whether the edit was accepted.
    using EditHandler = std::function<bool(core::ModelQuantity quantity, int index, double value)>;

    explicit ShaftModelTableModel(QObject *parent = nullptr);

    void setShaftModel(const ShaftModelData &model);
    [[nodiscard]] const ShaftModelData &shaftModel() const { return m_model; }
    void setEditHandler(EditHandler handler) { m_editHandler = std::move(handler); }
    /// The frequency unit of the damper's tooltip (the table's coefficients stay per radian).
    void setDisplayUnits(const DisplayUnits &units) { m_units = units; }

    /// The quantity and index of the value in (row, column); nullopt for the name column and
    /// cells without a value (the ring's absolute damping, the last station's shaft, a ring row
    /// without damper).
    [[nodiscard]] std::optional<Cell> quantityAt(int row, int column) const;
    /// The numeric value of a cell as shown, NaN for cells without one.
    [[nodiscard]] double value(int row, int column) const;

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    /// Hands a finite, non-negative number to the edit handler (core checks the rest); false
    /// without a handler, for other input or when the handler refuses.
    bool setData(const QModelIndex &index, const QVariant &value, int role) override;

private:
    ShaftModelData m_model;
    EditHandler m_editHandler;
    DisplayUnits m_units;
};

} // namespace torsion::widgets
