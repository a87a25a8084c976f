#pragma once

#include <string>

namespace torsion::widgets {

/// Version of the Qwt headers this layer was compiled against (Qwt has no run-time query).
[[nodiscard]] std::string qwtVersion();

} // namespace torsion::widgets
