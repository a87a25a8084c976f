#pragma once

#include <QColor>

namespace torsion::widgets {

/// The fixed colours of the workbench (deterministic for tests and consistent in reports).
namespace style {

/// Casing (damper housing) channel: blue. Ring channel: orange-red.
[[nodiscard]] QColor casingColour();
[[nodiscard]] QColor ringColour();
/// Colour of the i-th series (ring, order, mode), cycling through a fixed 8-colour palette.
[[nodiscard]] QColor seriesColour(int index);
/// Ill-conditioned identification results.
[[nodiscard]] QColor illConditionedColour();

} // namespace style
} // namespace torsion::widgets
