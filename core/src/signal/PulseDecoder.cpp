#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/PulseGeometryPass.h>
#include <torsion/core/signal/PulseRepairPass.h>

#include "PulseRepair.h"
#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

namespace torsion::core {

double PulseDecodeResult::tapeGeometryStdErr_rad(double order) const
{
    const auto n = static_cast<double>(geometry.width_rad.size());
    if (!(order > 0.0) || std::abs(order - std::round(order)) > 1e-9 || !(order < 0.5 * n))
        return 0.0;
    return std::sqrt(2.0) * stripeWidthStd / (order * std::sqrt(n));
}

PulseDecodeResult decodePulses(std::span<const double> edges_s, const PulseDecoderOptions &o)
{
    PulseDecodeResult result;

    // --- 1.-3. ratios to the local expectation, the joint's width, repair walk ----------------
    // (validates the input; the same pass a streamed record goes through)
    std::optional<PulseRepairPass> pass(std::in_place, edges_s, o);
    const PulseRepairSummary &repairs = pass->summary();
    result.missingEdgesInserted = repairs.missingEdgesInserted;
    result.extraEdgesRemoved = repairs.extraEdgesRemoved;
    result.track.warnings = repairs.warnings;
    const bool jointBig = repairs.jointBig;
    const double qj = repairs.jointRatio;
    std::vector<double> t = std::move(pass->repaired());

    // --- 4.-5. the joint (stripe 0) on the repaired train, stripe geometry -----------------
    const std::size_t nInt = t.size() - 1;
    // Unrepaired, the train is the raw one and its ratios are those already at hand.
    std::optional<detail::LocalRatioStream> repairedRatios;
    if (result.missingEdgesInserted > 0 || result.extraEdgesRemoved > 0) {
        pass.reset(); // its ratios are those of the raw train: their memory is reused
        repairedRatios.emplace(t, o.oddIntervalThreshold);
    }
    const std::span<const double> q =
        repairedRatios ? repairedRatios->ratios(0, nInt) : pass->rawRatios();
    detail::GeometryEstimator geometry(o, jointBig, qj, t.size());
    geometry.addWhole(t, q);
    const std::size_t j0 = geometry.jointInterval();
    (void)geometry.conclude(result, t[0]);
    pass.reset(); // the ratios are no longer needed: the angles below can take their memory
    repairedRatios.reset();

    // --- 6. angle at every edge -------------------------------------------------------------
    result.track.time_s = std::move(t);
    std::vector<double> &angle = result.track.angle_rad;
    angle.reserve(result.track.time_s.size());
    StripeAngles angles(result.geometry, j0);
    for (std::size_t e = 0; e < result.track.time_s.size(); ++e)
        angle.push_back(angles.next());
    return result;
}

} // namespace torsion::core
