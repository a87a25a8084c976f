#include <torsion/core/signal/PulseDecoder.h>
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

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using detail::edgeWhere;
using detail::JointEstimate;

std::string fmt(double v)
{
    return detail::formatNumber(v);
}

// Stripe order below which width patterns are left alone (vibration band), see the header.
std::size_t protectedOrder(const PulseDecoderOptions &o)
{
    const auto n = static_cast<std::size_t>(o.stripesPerRevolution);
    std::size_t p = o.protectedOrder > 0 ? static_cast<std::size_t>(o.protectedOrder)
                                         : std::max<std::size_t>(24, n / 4);
    return std::min(p, n / 2 - 2);
}

// Relative stripe widths (mean 1) by the spectral method of the header: per-revolution
// averaged width ratios against a quadratic (constant-acceleration) timing model through three
// consecutive revolution marks; the joint as a single delta estimated from the stripe orders
// above `keep`; of everything else only the orders above `keep` are taken as tape errors.
struct SpectralGeometry
{
    std::vector<double> g; ///< relative widths, mean 1
    double sigma = 0.0;    ///< relative std of the random stripe errors (from orders > keep)
};

SpectralGeometry spectralGeometry(const std::vector<double> &t, std::size_t j0, std::size_t N,
                                  std::size_t keep)
{
    const std::size_t nInt = t.size() - 1;
    std::vector<double> sum(N, 0.0);
    // Revolutions r = 1 .. R-2 need the marks r-1, r, r+1; use an even count so that half-order
    // vibration (alternating sign per revolution) cancels in the average.
    const std::size_t marks = (nInt - j0) / N + 1; // revolution marks at j0 + k N
    std::size_t revs = marks >= 3 ? marks - 2 : 0;
    if (revs > 1 && revs % 2 == 1)
        --revs;
    const double invN = 1.0 / static_cast<double>(N);
    for (std::size_t r = 1; r <= revs; ++r) {
        const std::size_t e = j0 + r * N;
        if (e + N > nInt)
            break;
        const double tm = t[e - N], t0 = t[e], tp = t[e + N];
        const double b = 0.5 * (tp - tm), c = 0.5 * (tp - 2.0 * t0 + tm);
        for (std::size_t s = 0; s < N; ++s) {
            const double expected = b * invN + c * static_cast<double>(2 * s + 1) * invN * invN;
            sum[s] += (t[e + s + 1] - t[e + s]) / expected;
        }
    }
    // Work with log ratios: an interval is (stripe width) x (1 / local speed), so the joint's
    // longer interval also carries a longer share of the vibration; in logs the two add and
    // the vibration stays a smooth, low-order pattern even at the joint.
    std::vector<double> delta(N);
    double mean = 0.0;
    for (std::size_t s = 0; s < N; ++s) {
        delta[s] = std::log(sum[s] / static_cast<double>(revs));
        mean += delta[s];
    }
    mean /= static_cast<double>(N);
    for (double &x : delta)
        x -= mean;
    // Real DFT over the stripes (N is small: direct evaluation with a recurrence-free table).
    std::vector<double> cosT(N), sinT(N);
    for (std::size_t m = 0; m < N; ++m) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(m) * invN;
        cosT[m] = std::cos(a);
        sinT[m] = std::sin(a);
    }
    const std::size_t half = N / 2;
    std::vector<double> re(half + 1, 0.0), im(half + 1, 0.0);
    for (std::size_t k = keep + 1; k <= half; ++k) {
        double a = 0.0, bb = 0.0;
        for (std::size_t s = 0; s < N; ++s) {
            const std::size_t m = (k * s) % N;
            a += delta[s] * cosT[m];
            bb -= delta[s] * sinT[m];
        }
        re[k] = a;
        im[k] = bb;
    }
    // The joint: a delta at stripe 0 has the flat real spectrum a; estimate a from the bins
    // above `keep` (the Nyquist bin of an even N counts half). What remains there is taken as
    // random stripe errors: white errors of relative std s give E|X_k|^2 = N s^2 per bin.
    double aSum = 0.0, wSum = 0.0;
    for (std::size_t k = keep + 1; k <= half; ++k) {
        const double w = (N % 2 == 0 && k == half) ? 0.5 : 1.0;
        aSum += w * re[k];
        wSum += w;
    }
    const double jointExcess = aSum / wSum;
    double power = 0.0;
    for (std::size_t k = keep + 1; k <= half; ++k) {
        const double w = (N % 2 == 0 && k == half) ? 0.5 : 1.0;
        re[k] -= jointExcess;
        power += w * (re[k] * re[k] + im[k] * im[k]);
    }
    SpectralGeometry out;
    out.sigma = std::sqrt(power / (std::max(wSum - 1.0, 1.0) * static_cast<double>(N)));
    // e = jointExcess * delta_0 + (high-pass part of delta - jointExcess * delta_0).
    std::vector<double> &g = out.g;
    g.assign(N, 0.0);
    for (std::size_t s = 0; s < N; ++s) {
        double v = 0.0;
        for (std::size_t k = keep + 1; k <= half; ++k) {
            const std::size_t m = (k * s) % N;
            const double w = (N % 2 == 0 && k == half) ? 1.0 : 2.0;
            v += w * (re[k] * cosT[m] - im[k] * sinT[m]);
        }
        g[s] = std::exp(v * invN + (s == 0 ? jointExcess : 0.0));
    }
    return out;
}

// Step 4 of decodePulses: the joint (stripe 0) on the repaired train `t` with the ratios `q` of
// its intervals. Returns the joint estimate; fills result.jointFound and jointRelativeWidth, or
// warns that there is no joint.
JointEstimate locateJoint(const std::vector<double> &t, std::span<const double> q,
                          const PulseDecoderOptions &o, bool jointBig, double qj,
                          PulseDecodeResult &result)
{
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
    const double thr = o.oddIntervalThreshold;
    const std::size_t nInt = t.size() - 1;
    const JointEstimate joint = detail::findJoint(q, 0, nInt, N, 256);
    if (joint.detected) {
        const std::size_t j0 = joint.residue;
        result.jointFound = true;
        result.jointRelativeWidth = joint.ratio;
        if (jointBig) {
            // Consistency: every joint occurrence must sit on the schedule.
            for (std::size_t i = j0; i < nInt; i += nStripes)
                if (!(std::abs(q[i] - qj) < thr))
                    throw ComputationError(
                        "pulse train: the butt joint is missing from its place at " +
                        edgeWhere(i, t[i]) +
                        " (repaired numbering); the edge count between joints is wrong");
        }
    } else {
        result.track.warnings.push_back(SignalWarning{
            -1, t[0],
            "pulse train: no butt joint recurring every " + std::to_string(N) +
                " intervals was found; stripe 0 is the first edge's stripe, so the angle origin "
                "(and order phases) refer to the first edge. If the tape has a joint, check "
                "pulses_per_rev"});
    }
    return joint;
}

// Step 5 of decodePulses: relative stripe widths (given, averaged per revolution, spectral or
// equal) on the repaired train `t` with the joint at interval j0; sets result.stripeWidthStd.
std::vector<double> relativeStripeWidths(const std::vector<double> &t, std::size_t j0,
                                         const JointEstimate &joint, const PulseDecoderOptions &o,
                                         PulseDecodeResult &result)
{
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
    const std::size_t nInt = t.size() - 1;
    std::vector<double> g(nStripes, 1.0);
    if (o.geometry) {
        for (std::size_t s = 0; s < nStripes; ++s) {
            const double w = o.geometry->width_rad[s];
            if (!std::isfinite(w) || !(w > 0.0))
                throw InputError(InputLocation{{}, 0, 0, "geometry"},
                                 "stripe width " + std::to_string(s) + " is not positive");
            g[s] = w;
        }
    } else if (o.correction != StripeCorrection::None) {
        if (result.revolutions < o.minRevolutions)
            throw ComputationError("stripe geometry: " + std::to_string(result.revolutions) +
                                   " complete revolutions, at least " +
                                   std::to_string(o.minRevolutions) + " are needed to average");
        if (o.correction == StripeCorrection::PerRevolution) {
            std::vector<double> sum(nStripes, 0.0);
            std::size_t revs = 0;
            for (std::size_t start = j0; start + nStripes <= nInt; start += nStripes, ++revs) {
                const double T = t[start + nStripes] - t[start];
                for (std::size_t s = 0; s < nStripes; ++s)
                    sum[s] += (t[start + s + 1] - t[start + s]) / T;
            }
            for (std::size_t s = 0; s < nStripes; ++s)
                g[s] = sum[s] * static_cast<double>(N) / static_cast<double>(revs);
            result.track.warnings.push_back(SignalWarning{
                -1, t[0],
                "stripe geometry averaged per revolution: this also removes the "
                "revolution-synchronous (integer-order) part of the vibration averaged over "
                "the record; use it on a calibration record"});
        } else {
            SpectralGeometry sg = spectralGeometry(t, j0, nStripes, protectedOrder(o));
            g = std::move(sg.g);
            result.stripeWidthStd = sg.sigma;
        }
    } else if (joint.detected) {
        g[0] = joint.ratio; // correction None: equal stripes, but the joint is too obvious
    }
    if (o.geometry || o.correction == StripeCorrection::PerRevolution) {
        result.stripeWidthStd = 0.0;
    } else if (o.correction == StripeCorrection::None) {
        result.stripeWidthStd = std::numeric_limits<double>::quiet_NaN();
    }
    return g;
}

// Normalises the relative widths g to result.geometry (sum 2 pi), warns about the tape
// uncertainty of integer orders and returns the start angle of every stripe.
std::vector<double> storeGeometry(const std::vector<double> &g, double firstEdge_s, int N,
                                  PulseDecodeResult &result)
{
    const std::size_t nStripes = static_cast<std::size_t>(N);
    double total = 0.0;
    for (double gk : g)
        total += gk;
    result.geometry.width_rad.resize(nStripes);
    std::vector<double> startAngle(nStripes);
    double acc = 0.0;
    for (std::size_t s = 0; s < nStripes; ++s) {
        result.geometry.width_rad[s] = kTwoPi * g[s] / total;
        startAngle[s] = acc;
        acc += result.geometry.width_rad[s];
    }
    if (result.tapeGeometryStdErr_rad(1.0) > 1e-6)
        result.track.warnings.push_back(SignalWarning{
            -1, firstEdge_s,
            "stripe widths scatter by " + fmt(100.0 * result.stripeWidthStd) +
                " %; the slowly varying part of that scatter cannot be told apart from a "
                "vibration that repeats every revolution, so integer orders n carry a tape "
                "uncertainty of about " +
                fmt(result.tapeGeometryStdErr_rad(1.0)) +
                " / n rad (per component); half orders are not affected. Only a tape geometry "
                "measured on a motored (non-firing) record removes it, and this version cannot "
                "apply one to a run yet"});

    result.track.tapeStripesPerRevolution = N;
    result.track.tapeStdErrOrder1_rad =
        std::isfinite(result.stripeWidthStd) ? result.tapeGeometryStdErr_rad(1.0) : 0.0;
    return startAngle;
}

} // namespace

double PulseDecodeResult::tapeGeometryStdErr_rad(double order) const
{
    const auto n = static_cast<double>(geometry.width_rad.size());
    if (!(order > 0.0) || std::abs(order - std::round(order)) > 1e-9 || !(order < 0.5 * n))
        return 0.0;
    return std::sqrt(2.0) * stripeWidthStd / (order * std::sqrt(n));
}

PulseDecodeResult decodePulses(std::span<const double> edges_s, const PulseDecoderOptions &o)
{
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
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

    // --- 4. the joint (stripe 0) on the repaired train --------------------------------------
    const std::size_t nInt = t.size() - 1;
    // Unrepaired, the train is the raw one and its ratios are those already at hand.
    std::optional<detail::LocalRatioStream> repairedRatios;
    if (result.missingEdgesInserted > 0 || result.extraEdgesRemoved > 0) {
        pass.reset(); // its ratios are those of the raw train: their memory is reused
        repairedRatios.emplace(t, o.oddIntervalThreshold);
    }
    const std::span<const double> q =
        repairedRatios ? repairedRatios->ratios(0, nInt) : pass->rawRatios();
    const JointEstimate joint = locateJoint(t, q, o, jointBig, qj, result);
    const std::size_t j0 = joint.detected ? joint.residue : 0;
    result.revolutions = static_cast<int>((nInt - j0) / nStripes);

    // --- 5. stripe geometry -------------------------------------------------------------------
    const std::vector<double> g = relativeStripeWidths(t, j0, joint, o, result);
    const std::vector<double> startAngle = storeGeometry(g, t[0], N, result);
    pass.reset(); // the ratios are no longer needed: the angles below can take their memory
    repairedRatios.reset();

    // --- 6. angle at every edge -------------------------------------------------------------
    result.track.time_s = std::move(t);
    // Revolution of edge e: floor((e - j0) / N) + 1 when edges precede the first joint, so that
    // the first edge's angle lies in [0, 2 pi). Stripe and revolution counted, not divided.
    const std::size_t shift = j0 % nStripes == 0 ? 0 : nStripes - j0 % nStripes;
    std::vector<double> &angle = result.track.angle_rad;
    angle.reserve(result.track.time_s.size());
    std::size_t rev = shift / nStripes, stripe = shift % nStripes;
    for (std::size_t e = 0; e < result.track.time_s.size(); ++e) {
        angle.push_back(kTwoPi * static_cast<double>(rev) + startAngle[stripe]);
        if (++stripe == nStripes) {
            stripe = 0;
            ++rev;
        }
    }
    return result;
}

} // namespace torsion::core
