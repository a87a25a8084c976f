#pragma once
// Internal: turns a model file's "fluid_model" reference into k(omega), c(omega).

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <string>

namespace torsion::core {

/// Looks the ring and fluid up in the built-in catalogue (damper area), computes K_g from the
/// ring in the (assumed) casing or the gaps given, and sets damper.law to the Maxwell
/// k(omega) = K_g G'(omega), c(omega) = K_g mu'(omega). Fills the ring inertia (when 0) and
/// geometry (when not given) from the catalogue. Throws InputError naming `pointer` + "/ring",
/// "/fluid", ... on unknown ids or bad values.
void resolveFluidLaw(DamperModel &damper, const std::string &pointer, const std::string &file);

} // namespace torsion::core
