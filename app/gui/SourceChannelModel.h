#pragma once

#include <torsion/core/io/SourceChannels.h>

#include <QAbstractTableModel>

namespace torsion::app {

/// The channels of a file as its reader lists them (core::ChannelCatalogue), one row each, for
/// the import dialog's table. Read-only; a view of the catalogue, which it copies.
class SourceChannelModel final : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column {
        IdColumn,
        GroupColumn,
        NameColumn,
        UnitColumn,
        SamplesColumn,
        IntervalColumn, ///< dt [s], or the time channel the channel is sampled against
        GuessColumn,
        ColumnCount
    };
    /// Qt::UserRole of every cell: the channel id (std::string as QString).
    static constexpr int IdRole = Qt::UserRole;

    explicit SourceChannelModel(QObject *parent = nullptr);

    void setCatalogue(const core::ChannelCatalogue &catalogue);
    [[nodiscard]] const core::ChannelCatalogue &catalogue() const { return m_catalogue; }
    /// Row of the channel with this id, -1 when none.
    [[nodiscard]] int rowOf(const std::string &id) const;

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

    /// Translated display text of a quantity guess ("angular displacement").
    [[nodiscard]] static QString guessText(core::QuantityGuess guess);

private:
    core::ChannelCatalogue m_catalogue;
};

} // namespace torsion::app
