// k and c per order (steady runs) and per order and block (run-up tracks) from the casing and
// ring phasors: Eqs. 5-6 of DOMAIN.md through the damper area, one DamperPoint each.
#include "analysis/AnalysisDetail.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace torsion::core::detail {

namespace {

PhasorEstimate toPhasor(double amplitude, double phase, double amplitudeSe, double phaseSe)
{
    PhasorEstimate p;
    p.phasor_rad = std::polar(amplitude, phase);
    // Unknown errors (NaN) enter as 0 = "not supplied"; the damper area then guards the point
    // by its relative-motion floor only, and we report the uncertainty as unknown.
    p.magnitudeStdErr_rad = std::isfinite(amplitudeSe) ? amplitudeSe : 0.0;
    p.phaseStdErr_rad = std::isfinite(phaseSe) ? phaseSe : 0.0;
    return p;
}

double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// Integer orders of a striped tape carry its uncorrectable stripe-width error (PulseDecoder.h).
bool isTapeLimited(double order, bool tapes)
{
    return tapes && std::abs(order - std::round(order)) < 1e-9;
}

} // namespace

DamperPoint identifyPoint(double order, double speed_rpm, const PhasorEstimate &pc,
                          const PhasorEstimate &pr, bool errorsKnown,
                          const IdentificationInput &input)
{
    DamperPoint r;
    r.order = order;
    r.speed_rpm = speed_rpm;
    const double omega = 2.0 * std::numbers::pi * order * speed_rpm / 60.0;
    r.frequency_Hz = omega / (2.0 * std::numbers::pi);
    r.casingAmplitude_rad = std::abs(pc.phasor_rad);
    r.ringAmplitude_rad = std::abs(pr.phasor_rad);
    r.amplitudeRatio =
        r.casingAmplitude_rad > 0.0 ? r.ringAmplitude_rad / r.casingAmplitude_rad : kNaN;
    r.phaseLag_rad = wrapPi(std::arg(pc.phasor_rad) - std::arg(pr.phasor_rad));
    r.tapeLimited = isTapeLimited(order, input.tapes);
    try {
        const DamperIdentification d =
            identifyDamper(pc, pr, omega, input.ringInertia_kg_m2, input.options);
        r.amplitudeRatio = d.ratio.amplitudeRatio;
        r.phaseLag_rad = d.ratio.phaseLag_rad;
        r.stiffness_Nm_per_rad = d.stiffness_Nm_per_rad;
        r.damping_Nms_per_rad = d.damping_Nms_per_rad;
        r.stiffnessStdErr_Nm_per_rad = errorsKnown ? d.stiffnessStdErr_Nm_per_rad : kNaN;
        r.dampingStdErr_Nms_per_rad = errorsKnown ? d.dampingStdErr_Nms_per_rad : kNaN;
        r.illConditioned = d.illConditioned;
        r.conditioningNote = d.conditioningNote;
        if (!errorsKnown) {
            r.conditioningNote += std::string(r.conditioningNote.empty() ? "" : "; ") +
                                  "no standard error available from the data";
        }
    } catch (const ComputationError &e) {
        // Exactly locked ring or a zero phasor: k and c cannot be formed. Report the measured
        // ratio and flag the point instead of failing the whole run.
        r.stiffness_Nm_per_rad = kNaN;
        r.damping_Nms_per_rad = kNaN;
        r.stiffnessStdErr_Nm_per_rad = kNaN;
        r.dampingStdErr_Nms_per_rad = kNaN;
        r.illConditioned = true;
        r.conditioningNote = e.what();
    }
    return r;
}

std::vector<DamperPoint> steadyPointsOf(const Run &run, const RunAnalysisSettings &settings,
                                        const RunHarmonics &harmonics,
                                        const IdentificationInput &input)
{
    const ChannelHarmonics *casing = nullptr;
    const ChannelHarmonics *ring = nullptr;
    for (const ChannelHarmonics &c : harmonics.channels) {
        if (c.channel == settings.casingChannel)
            casing = &c;
        if (c.channel == settings.ringChannel)
            ring = &c;
    }
    if (!casing || !ring || casing->orders.size() != ring->orders.size())
        throw ComputationError(run.sourceFile() + ": casing or ring harmonics missing");
    std::vector<DamperPoint> points;
    for (std::size_t k = 0; k < casing->orders.size(); ++k) {
        const OrderHarmonic &p = casing->orders[k];
        const OrderHarmonic &d = ring->orders[k];
        const bool errorsKnown =
            std::isfinite(p.amplitudeStdErr_rad) && std::isfinite(d.amplitudeStdErr_rad) &&
            std::isfinite(p.phaseStdErr_rad) && std::isfinite(d.phaseStdErr_rad);
        points.push_back(identifyPoint(
            p.order, harmonics.speed_rpm,
            toPhasor(p.amplitude_rad, p.phase_rad, p.amplitudeStdErr_rad, p.phaseStdErr_rad),
            toPhasor(d.amplitude_rad, d.phase_rad, d.amplitudeStdErr_rad, d.phaseStdErr_rad),
            errorsKnown, input));
    }
    return points;
}

std::vector<IdentifiedTrack> trackPointsOf(const TwoChannelOrderTracks &tracks,
                                           const IdentificationInput &input)
{
    std::vector<IdentifiedTrack> out;
    for (std::size_t k = 0; k < tracks.orders.size(); ++k) {
        IdentifiedTrack t{tracks.orders[k], {}};
        for (std::size_t b = 0; b < tracks.blocks.size(); ++b) {
            const OrderEstimate &p = tracks.casingAt(b, k);
            const OrderEstimate &d = tracks.ringAt(b, k);
            const bool known =
                std::isfinite(p.componentStdErr_rad) && std::isfinite(d.componentStdErr_rad);
            // Each block's noise floor gives a circular error of the phasor (OrderAnalysis.h).
            const auto phasor = [&](const OrderEstimate &e) {
                const std::complex<double> z = std::polar(e.amplitude_rad(), e.phase_rad());
                return known ? PhasorEstimate::fromComponentStdErr(z, e.componentStdErr_rad)
                             : toPhasor(e.amplitude_rad(), e.phase_rad(), kNaN, kNaN);
            };
            t.points.push_back(identifyPoint(t.order, tracks.blocks[b].speed_rpm, phasor(p),
                                             phasor(d), known, input));
        }
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace torsion::core::detail
