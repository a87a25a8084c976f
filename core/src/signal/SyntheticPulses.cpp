#include <torsion/core/signal/SyntheticPulses.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>

namespace torsion::core {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void validate(const SyntheticTapeOptions &o, double t0, double t1)
{
    auto bad = [](const char *field, const std::string &msg) {
        return InputError(InputLocation{{}, 0, 0, field}, msg);
    };
    if (o.stripesPerRevolution < 4)
        throw bad("stripesPerRevolution", "expected at least 4 stripes");
    if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
        throw bad("t1_s", "expected finite times with t1 > t0");
    if (!std::isfinite(o.buttJointError) || !(std::abs(o.buttJointError) < 0.9))
        throw bad("buttJointError", "expected |buttJointError| < 0.9");
    if (!std::isfinite(o.stripeWidthStd) || o.stripeWidthStd < 0.0 || !(o.stripeWidthStd < 0.2))
        throw bad("stripeWidthStd", "expected 0 <= stripeWidthStd < 0.2");
    if (!std::isfinite(o.timingJitter_s) || o.timingJitter_s < 0.0)
        throw bad("timingJitter_s", "expected a non-negative jitter");
}

} // namespace

SyntheticPulseTrain synthesizePulses(const RotationFunction &rotation, double t0_s, double t1_s,
                                     const SyntheticTapeOptions &options)
{
    validate(options, t0_s, t1_s);
    if (!rotation.angle_rad)
        throw InputError(InputLocation{{}, 0, 0, "rotation"}, "no angle function given");
    const int N = options.stripesPerRevolution;
    const auto nS = static_cast<std::size_t>(N);
    std::mt19937_64 rng(options.seed);
    std::normal_distribution<double> normal(0.0, 1.0);

    SyntheticPulseTrain out;
    // Stripe widths: joint first, the others scaled to close the circle exactly.
    const double nominal = kTwoPi / N;
    std::vector<double> &w = out.geometry.width_rad;
    w.resize(nS);
    w[0] = nominal * (1.0 + options.buttJointError);
    double rest = 0.0;
    for (std::size_t s = 1; s < nS; ++s) {
        w[s] = nominal * (1.0 + options.stripeWidthStd * normal(rng));
        rest += w[s];
    }
    const double scale = (kTwoPi - w[0]) / rest;
    std::vector<double> start(nS, 0.0);
    for (std::size_t s = 1; s < nS; ++s) {
        w[s] *= scale;
        start[s] = start[s - 1] + w[s - 1];
    }

    const auto &theta = rotation.angle_rad;
    const auto &speed = rotation.speed_rad_s;
    const double a0 = theta(t0_s), a1 = theta(t1_s);
    if (!std::isfinite(a0) || !std::isfinite(a1) || !(a1 > a0))
        throw ComputationError("synthetic pulses: theta(t) does not increase over [t0, t1]");
    auto rev = static_cast<long long>(std::floor(a0 / kTwoPi));
    std::size_t s = 0;
    while (s < nS && kTwoPi * static_cast<double>(rev) + start[s] < a0)
        ++s;
    if (s == nS) {
        s = 0;
        ++rev;
    }
    const double span = t1_s - t0_s;
    double tPrev = t0_s;
    double omegaPrev = (a1 - a0) / span;
    const double tolT = 1e-15 * std::max(std::abs(t0_s), std::abs(t1_s)) + 1e-16 * span;
    std::normal_distribution<double> jitter(0.0, options.timingJitter_s);
    double thPrev = a0; // theta(tPrev)
    for (;;) {
        const double a = kTwoPi * static_cast<double>(rev) + start[s];
        if (a > a1)
            break;
        // Root of theta(x) = a after tPrev: Newton (analytic speed) or secant on the bracket,
        // started from the chord slope of the previous edge; bisection when a step leaves the
        // bracket. theta is nearly linear over one stripe, so two or three evaluations suffice.
        double lo = tPrev, flo = thPrev - a, hi = t1_s, fhi = 0.0;
        bool haveHi = false;
        double x = tPrev + (a - thPrev) / omegaPrev;
        const double tolA = 4e-16 * std::max(1.0, std::abs(a));
        for (int it = 0; it < 200; ++it) {
            if (haveHi ? !(x > lo && x < hi) : !(x > lo))
                x = haveHi ? 0.5 * (lo + hi) : lo + std::max(tolT, 0.5 * (a - thPrev) / omegaPrev);
            x = std::min(x, t1_s);
            const double fx = theta(x) - a;
            if (fx <= 0.0) {
                lo = x;
                flo = fx;
            } else {
                hi = x;
                fhi = fx;
                haveHi = true;
            }
            if (std::abs(fx) <= tolA || (haveHi && hi - lo <= tolT))
                break;
            double slopeEst = omegaPrev;
            if (speed)
                slopeEst = speed(x);
            else if (haveHi)
                slopeEst = (fhi - flo) / (hi - lo);
            const double next = slopeEst > 0.0 ? x - fx / slopeEst : 0.5 * (lo + hi);
            if (std::abs(next - x) <= tolT) {
                x = next;
                break;
            }
            x = next;
        }
        if (!(x > tPrev) && !out.edges_s.empty())
            throw ComputationError("synthetic pulses: theta(t) is not increasing near t = " +
                                   std::to_string(x) + " s");
        omegaPrev = speed ? speed(x) : (x > tPrev ? (a - thPrev) / (x - tPrev) : omegaPrev);
        if (!(omegaPrev > 0.0) || !std::isfinite(omegaPrev))
            throw ComputationError("synthetic pulses: theta(t) is not increasing near t = " +
                                   std::to_string(x) + " s");
        tPrev = x;
        thPrev = a;
        out.edges_s.push_back(x);
        out.stripeIndex.push_back(static_cast<int>(s));
        if (++s == nS) {
            s = 0;
            ++rev;
        }
    }
    if (options.timingJitter_s > 0.0) {
        for (double &e : out.edges_s)
            e += jitter(rng);
        for (std::size_t i = 1; i < out.edges_s.size(); ++i)
            if (!(out.edges_s[i] > out.edges_s[i - 1]))
                out.edges_s[i] = std::nextafter(out.edges_s[i - 1], 1e300);
    }
    return out;
}

SyntheticPulseTrain synthesizePulses(const AngleTrack &track, const SyntheticTapeOptions &options)
{
    detail::requireValidTrack(track);
    auto hint = std::make_shared<std::size_t>(0);
    const AngleTrack *p = &track;
    RotationFunction f;
    f.angle_rad = [p, hint](double t) {
        const std::span<const double> ts(p->time_s), ys(p->angle_rad);
        const double tc = std::clamp(t, ts.front(), ts.back());
        *hint = detail::locate(ts, tc, *hint);
        return detail::lagrange4(ts, ys, *hint, tc);
    };
    return synthesizePulses(f, track.time_s.front(), track.time_s.back(), options);
}

} // namespace torsion::core
