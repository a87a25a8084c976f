#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/core/crankshaft/ModelSummary.h>
#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace torsion::core {

namespace {

void checkOptions(const ModelSummaryOptions &o)
{
    auto fail = [](const char *field, const std::string &what) {
        throw InputError(InputLocation{{}, 0, 0, field}, what);
    };
    if (!std::isfinite(o.frfStart_Hz) || o.frfStart_Hz <= 0.0)
        fail("frfStart_Hz", "expected a start frequency > 0 Hz (the free-free chain has a "
                            "rigid-body mode at 0 Hz)");
    if (!std::isfinite(o.frfStop_Hz) || o.frfStop_Hz < o.frfStart_Hz)
        fail("frfStop_Hz", "expected a stop frequency >= the start frequency");
    if (!std::isfinite(o.frfStep_Hz) || o.frfStep_Hz <= 0.0)
        fail("frfStep_Hz", "expected a frequency step > 0 Hz");
    if ((o.frfStop_Hz - o.frfStart_Hz) / o.frfStep_Hz > 1e7)
        fail("frfStep_Hz", "expected at most 1e7 frequencies");
}

void summariseModes(const CrankshaftModel &model, std::size_t maxModes, ModelSummary &s)
{
    const ModalResult modes = computeModesIterated(model);
    s.naturalFrequencies_Hz = modes.naturalFrequencies_Hz;
    const auto stations = static_cast<Eigen::Index>(model.stations.size());
    for (size_t m = 0; m < modes.naturalFrequencies_Hz.size(); ++m) {
        if (maxModes > 0 && s.modes.size() >= maxModes)
            break;
        if (modes.naturalFrequencies_Hz[m] <= 0.0)
            continue; // rigid-body mode
        const auto column = static_cast<Eigen::Index>(m);
        ModelMode mode;
        mode.frequency_Hz = modes.naturalFrequencies_Hz[m];
        for (Eigen::Index i = 0; i < stations; ++i)
            mode.shape.push_back(modes.shapes(i, column));
        if (modes.shapes.rows() > stations)
            mode.ringAmplitude = modes.shapes(stations, column);
        s.modes.push_back(std::move(mode));
    }
}

} // namespace

ModelSummary summariseModel(const CrankshaftModel &model, const ModelSummaryOptions &options)
{
    validateModel(model);
    checkOptions(options);
    ModelSummary s;
    summariseModes(model, options.maxModes, s);

    if (model.damper) {
        s.damperStation = model.damperStation();
        s.damperFrequency_Hz = damperReferenceFrequency_Hz(model);
        const DamperCoefficients kc =
            model.damper->coefficients(2.0 * std::numbers::pi * s.damperFrequency_Hz);
        s.damperStiffness_Nm_per_rad = kc.stiffness_Nm_per_rad;
        s.damperDamping_Nms_per_rad = kc.damping_Nms_per_rad;
        s.damperFromFluidLaw = static_cast<bool>(model.damper->law);
    }

    const TransferMatrixSolver solver(model);
    s.frfStation = std::max(0, model.damperStation());
    // f = start + i step (not a running sum, which drifts on a fine grid); the tolerance keeps
    // a stop that lies on the grid up to rounding.
    const double span = options.frfStop_Hz - options.frfStart_Hz;
    const auto count = static_cast<size_t>(std::floor(span / options.frfStep_Hz * (1 + 1e-12))) + 1;
    s.frfFrequency_Hz.reserve(count);
    s.frfReceptance_rad_per_Nm.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const double f = options.frfStart_Hz + static_cast<double>(i) * options.frfStep_Hz;
        double magnitude = std::numeric_limits<double>::quiet_NaN();
        try {
            magnitude =
                std::abs(solver.receptance(2.0 * std::numbers::pi * f, s.frfStation, s.frfStation));
        } catch (const ComputationError &) {
            // Exactly singular (an undamped resonance on the grid): no finite receptance.
        }
        s.frfFrequency_Hz.push_back(f);
        s.frfReceptance_rad_per_Nm.push_back(magnitude);
    }
    return s;
}

} // namespace torsion::core
