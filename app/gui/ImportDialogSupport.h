#pragma once
// Private to ImportDialog (ImportDialog.cpp: construction, layout and import;
// ImportDialogForm.cpp: the profile form; ImportDialogPreview.cpp: the channel preview): the
// roles and quantities the form offers, their titles, the run-metadata keys and the small
// widget helpers the three share.

#include "ImportDialog.h"

#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/SourceChannels.h>
#include <torsion/core/io/Units.h>

#include <QString>
#include <QVariant>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

class QComboBox;
class QLineEdit;

namespace torsion::app::importdialog {

constexpr std::array<core::ChannelRole, 4> kRoles{core::ChannelRole::Casing,
                                                  core::ChannelRole::Ring, core::ChannelRole::Speed,
                                                  core::ChannelRole::Tacho};
constexpr std::array<core::SourceQuantity, 5> kQuantities{
    core::SourceQuantity::AngularDisplacement, core::SourceQuantity::AngularSpeed,
    core::SourceQuantity::PulseEdgeTimes, core::SourceQuantity::PulseCounterTicks,
    core::SourceQuantity::TachoSquareWave};
/// Channels the preview shows at most (the plot stays readable).
constexpr size_t kMaxPreviewChannels = 6;

[[nodiscard]] QString qs(const std::string &s);

[[nodiscard]] size_t roleIndex(core::ChannelRole role);

[[nodiscard]] QString roleTitle(core::ChannelRole role);

[[nodiscard]] QString quantityTitle(core::SourceQuantity q);

[[nodiscard]] std::optional<core::SourceQuantity> quantityOfGuess(core::QuantityGuess g);

/// A run metadata key the form offers: its label and the dimension of its value (nullopt =
/// text, or a number in the key's own unit).
struct MetadataKey
{
    std::string key;
    const char *label;
    std::optional<core::Dimension> dimension;
};

[[nodiscard]] const std::vector<MetadataKey> &metadataTable();

/// Selects the item whose data is `value`; when there is none, adds one showing `text`.
void selectData(QComboBox *box, const QVariant &value, const QString &text);

/// Fills a unit picker with the known units of `d` and selects `unit` (looked up through the
/// unit table, so "[deg]" selects "deg"); an unknown text is kept as an extra item.
void fillUnits(QComboBox *box, core::Dimension d, const std::string &unit);

[[nodiscard]] QString numberText(double v);

/// A number from a line edit ('.' or the locale's decimal separator); nullopt when empty.
/// Throws std::invalid_argument naming `what` when the text is not a finite number.
[[nodiscard]] std::optional<double> numberOf(const QLineEdit *edit, const QString &what);

[[nodiscard]] QLineEdit *numberEdit(const QString &objectName, const QString &placeholder = {});

[[nodiscard]] QString channelLabel(const core::SourceChannel &c);

} // namespace torsion::app::importdialog
