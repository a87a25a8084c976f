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
    const double h = 1e-7 * span;
    auto slope = [&](double x) {
        if (speed)
            return speed(x);
        return (theta(std::min(x + h, t1_s)) - theta(std::max(x - h, t0_s))) /
               (std::min(x + h, t1_s) - std::max(x - h, t0_s));
    };
    std::normal_distribution<double> jitter(0.0, options.timingJitter_s);
    for (;;) {
        const double a = kTwoPi * static_cast<double>(rev) + start[s];
        if (a > a1)
            break;
        // Bracket [lo, hi] with theta(lo) <= a <= theta(hi).
        double lo = tPrev, hi = tPrev;
        double step = std::max((a - theta(lo)) / std::max(omegaPrev, 1e-300), tolT);
        for (int k = 0; k < 200; ++k) {
            hi = std::min(t1_s, lo + 2.0 * step);
            if (theta(hi) >= a || hi >= t1_s)
                break;
            lo = hi;
            step *= 2.0;
        }
        double x = std::clamp(tPrev + (a - theta(tPrev)) / std::max(omegaPrev, 1e-300), lo, hi);
        for (int it = 0; it < 100; ++it) {
            const double f = theta(x) - a;
            if (f == 0.0)
                break;
            (f > 0.0 ? hi : lo) = x;
            const double fp = slope(x);
            double next = fp > 0.0 ? x - f / fp : 0.5 * (lo + hi);
            if (!(next >= lo && next <= hi))
                next = 0.5 * (lo + hi);
            const bool done = std::abs(next - x) <= tolT;
            x = next;
            if (done || hi - lo <= tolT)
                break;
        }
        if (x < tPrev)
            throw ComputationError("synthetic pulses: theta(t) is not increasing near t = " +
                                   std::to_string(x) + " s");
        omegaPrev = std::max(slope(x), 1e-12);
        tPrev = x;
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
