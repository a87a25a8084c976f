#pragma once
// What the shaft-line model view shows besides the editable values: the elastic modes, the
// damper's k and c where the damper works, and the receptance at the damper station.

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace torsion::core {

struct ModelSummaryOptions
{
    /// Receptance grid f = start, start + step, ... <= stop [Hz] (start > 0: the free-free
    /// chain has a rigid-body mode at 0 Hz).
    double frfStart_Hz = 10.0;
    double frfStop_Hz = 1000.0;
    double frfStep_Hz = 2.0;
    /// Number of elastic modes in ModelSummary::modes (the lowest); 0 = all.
    std::size_t maxModes = 4;
};

/// One elastic mode with the ring as its own degree of freedom on the fluid's spring, k taken
/// at this mode's own frequency (computeModesIterated, FreeVibration.h).
struct ModelMode
{
    double frequency_Hz = 0.0;
    /// Relative amplitude per station (normalised with the ring: max |x| = 1 over stations and
    /// ring, the largest entry positive).
    std::vector<double> shape;
    /// Relative amplitude of the damper's inertia ring; NaN without damper.
    double ringAmplitude = std::numeric_limits<double>::quiet_NaN();
};

struct ModelSummary
{
    /// Natural frequencies [Hz] with the ring on k(omega) iterated to each mode's own frequency
    /// (naturalFrequenciesIterated), the rigid-body 0 Hz mode first; all of them.
    std::vector<double> naturalFrequencies_Hz;
    std::vector<ModelMode> modes; ///< elastic modes, ascending, at most options.maxModes

    int damperStation = -1; ///< station index of the damper casing; -1 without damper
    /// Where the damper's k, c below are taken [Hz]: damperReferenceFrequency_Hz (ModelEdit.h),
    /// the first elastic natural frequency with the ring locked. NaN without damper.
    double damperFrequency_Hz = std::numeric_limits<double>::quiet_NaN();
    double damperStiffness_Nm_per_rad = 0.0; ///< k at damperFrequency_Hz (the constant k)
    double damperDamping_Nms_per_rad = 0.0;  ///< c at damperFrequency_Hz (the constant c)
    /// True when k, c come from a frequency-dependent law (editing them replaces the law by
    /// constants, setModelValue); false for constant k, c or without damper.
    bool damperFromFluidLaw = false;

    /// Station of the receptance: the damper casing, station 0 without damper.
    int frfStation = 0;
    std::vector<double> frfFrequency_Hz;
    /// Driving-point receptance |theta / M| at frfStation [rad/(N m)]
    /// (TransferMatrixSolver::receptance, damping included); NaN where the chain is singular.
    std::vector<double> frfReceptance_rad_per_Nm;
};

/// Modes, damper coefficients and receptance of `model` (validateModel first: InputError on an
/// invalid model or options, naming the field). ComputationError when an eigen solve or the
/// k(omega) iteration fails. Pure and thread-safe (the damper law must be too).
[[nodiscard]] ModelSummary summariseModel(const CrankshaftModel &model,
                                          const ModelSummaryOptions &options = {});

} // namespace torsion::core
