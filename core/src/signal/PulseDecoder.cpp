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

namespace {

/// decodePulses() of `edges_s`. `own`, when given, holds these very edges and is taken for the
/// track's times when nothing is repaired, instead of copying them.
PulseDecodeResult decode(std::span<const double> edges_s, std::vector<double> *own,
                         const PulseDecoderOptions &o)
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
    const bool repaired = result.missingEdgesInserted > 0 || result.extraEdgesRemoved > 0;
    // The repaired train: the pass's when it repaired something, else the record itself (a
    // moved vector keeps its buffer, so the pass's view of the record stays valid).
    std::vector<double> t = repaired ? std::move(pass->repaired())
                            : own    ? std::move(*own)
                                     : std::vector<double>();
    const std::span<const double> train = repaired || own ? std::span<const double>(t) : edges_s;

    // --- 4.-5. the joint (stripe 0) on the repaired train, stripe geometry -----------------
    const std::size_t nInt = train.size() - 1;
    // Unrepaired, the train is the raw one and its ratios are those already at hand.
    std::optional<detail::LocalRatioStream> repairedRatios;
    if (repaired) {
        pass.reset(); // its ratios are those of the raw train: their memory is reused
        if (own)      // and so is the raw train's, when it was handed over
            std::vector<double>().swap(*own);
        repairedRatios.emplace(train, o.oddIntervalThreshold);
    }
    const std::span<const double> q =
        repairedRatios ? repairedRatios->ratios(0, nInt) : pass->rawRatios();
    detail::GeometryEstimator geometry(o, jointBig, qj, train.size());
    geometry.addWhole(train, q);
    const std::size_t j0 = geometry.jointInterval();
    (void)geometry.conclude(result, train[0]);
    pass.reset(); // the ratios are no longer needed: the angles below can take their memory
    repairedRatios.reset();

    // --- 6. angle at every edge -------------------------------------------------------------
    if (repaired || own)
        result.track.time_s = std::move(t);
    else
        result.track.time_s.assign(edges_s.begin(), edges_s.end());
    std::vector<double> &angle = result.track.angle_rad;
    angle.reserve(result.track.time_s.size());
    StripeAngles angles(result.geometry, j0);
    for (std::size_t e = 0; e < result.track.time_s.size(); ++e)
        angle.push_back(angles.next());
    return result;
}

} // namespace

PulseDecodeResult decodePulses(std::span<const double> edges_s, const PulseDecoderOptions &o)
{
    return decode(edges_s, nullptr, o);
}

PulseDecodeResult decodePulses(std::vector<double> &&edges_s, const PulseDecoderOptions &o)
{
    // Taken only once the pass has validated them: an error leaves the caller's edges intact.
    return decode(edges_s, &edges_s, o);
}

} // namespace torsion::core
