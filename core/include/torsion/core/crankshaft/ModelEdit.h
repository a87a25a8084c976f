#pragma once
// Reading and editing one value of a shaft-line model: the single place where a user's edit
// (model table, undo command, script) is applied to a CrankshaftModel.

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// An editable value of a CrankshaftModel. `index` in modelValue / setModelValue is the station
/// index for Station*, the shaft index (shaft i joins station i and i + 1) for Shaft*, and 0 for
/// the damper quantities (a model has at most one damper).
enum class ModelQuantity {
    StationInertia,  ///< Station::inertia_kg_m2 [kg m^2], > 0
    StationDamping,  ///< Station::damping_Nms_per_rad (absolute) [N m s/rad], >= 0
    ShaftStiffness,  ///< Shaft::stiffness_Nm_per_rad [N m/rad], > 0
    ShaftDamping,    ///< Shaft::damping_Nms_per_rad (relative) [N m s/rad], >= 0
    RingInertia,     ///< DamperModel::ringInertia_kg_m2 [kg m^2], > 0
    DamperStiffness, ///< damper k [N m/rad], >= 0
    DamperDamping,   ///< damper c [N m s/rad], >= 0
};

/// Where the model table quotes k and c of a damper with a frequency-dependent law [Hz]: the
/// first elastic natural frequency of the chain with the ring locked to its casing
/// (computeModes, RingCoupling::Locked), i.e. near where the damper works. Throws InputError
/// (validateModel) on an invalid model.
[[nodiscard]] double damperReferenceFrequency_Hz(const CrankshaftModel &model);

/// Human-readable name with unit, e.g. "station inertia [kg m^2]" (error messages, undo text).
[[nodiscard]] std::string_view modelQuantityName(ModelQuantity quantity);

/// The value of `quantity` at `index`. For DamperStiffness / DamperDamping of a damper with a
/// frequency-dependent law this is k or c at damperReferenceFrequency_Hz(model) (the value the
/// model table shows); of a constant damper the constant. Throws InputError
/// (field = JSON pointer of the value, e.g. "/stations/3/inertia_kg_m2") on a bad index or a
/// damper quantity of a model without damper.
[[nodiscard]] double modelValue(const CrankshaftModel &model, ModelQuantity quantity, int index);

/// Sets `quantity` at `index` to `value` (units as in ModelQuantity) and changes nothing else.
/// In particular an edit of a station, a shaft or the ring inertia leaves the damper's k, c as
/// they are: a fluid-law damper keeps its law k(omega), c(omega) and fluid reference.
/// Editing k or c of a damper with a law replaces the law by constants: the edited coefficient
/// takes `value`, the other one its law value at damperReferenceFrequency_Hz(model) (computed
/// before the edit, i.e. what the table showed), and the fluid reference is dropped (the model
/// file then stores the constants). Throws InputError naming the quantity, the index and the
/// JSON pointer of the value when the index is out of range, there is no damper, `value` is not
/// finite, an inertia or shaft stiffness is <= 0 or a damping or damper stiffness is < 0; the
/// model is unchanged then (strong guarantee, also when the reference frequency cannot be
/// computed).
void setModelValue(CrankshaftModel &model, ModelQuantity quantity, int index, double value);

/// When the damper refers to catalogue fluid `fluid` (a model file's "fluid_model"), replaces
/// that reference's Maxwell modes by `modes` (e.g. a law fitted to a campaign, FluidFit.h),
/// rebuilds k(omega), c(omega) and returns true. Returns false and changes nothing when the
/// damper has no reference to that fluid. Throws InputError for invalid modes (model
/// unchanged).
bool setDamperFluidModes(CrankshaftModel &model, const std::string &fluid,
                         const std::vector<MaxwellMode> &modes);

} // namespace torsion::core
