#pragma once
// Synthetic zebra-tape edge times from a known rotation theta(t): the generator used by the
// tests, the benchmark and the campaign's synthetic measurements. Deterministic for a seed.
//
// Tape model (the inverse of PulseDecoder): N stripes, stripe 0 is the butt joint of width
// (1 + buttJointError) * 2 pi / N; every other stripe has width (1 + e_s) * 2 pi / N with e_s
// drawn N(0, stripeWidthStd^2); then all widths except the joint are scaled so that the widths
// add up to exactly 2 pi. Stripe s starts at A_s = sum_{i<s} w_i (A_0 = 0). An edge is emitted
// at every time t in [t0, t1] with theta(t) = A_s + 2 pi r, plus timing jitter N(0, jitter^2)
// (jittered times are kept strictly increasing).
//
// Root finding: each edge time is bracketed and found by safeguarded Newton (bisection fallback;
// uses speed(t) when given, else a secant slope) to |dt| < 1e-12 s relative to the time scale.
// theta must be strictly increasing on [t0, t1].

#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/PulseDecoder.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace torsion::core {

struct SyntheticTapeOptions
{
    int stripesPerRevolution = 360;
    double buttJointError = 0.0; ///< relative width error of stripe 0, e.g. 0.3 = 30 % wider
    double stripeWidthStd = 0.0; ///< std of the relative width error of the other stripes
    double timingJitter_s = 0.0; ///< std of the white time-stamp noise [s]
    std::uint64_t seed = 1;      ///< seeds the stripe errors and the jitter (std::mt19937_64)
};

/// A known rotation: theta(t) [rad], strictly increasing; speed(t) = dtheta/dt [rad/s] is
/// optional (faster root finding; must be consistent with angle when given).
struct RotationFunction
{
    std::function<double(double)> angle_rad;
    std::function<double(double)> speed_rad_s;
};

struct SyntheticPulseTrain
{
    std::vector<double> edges_s;  ///< edge times [s], strictly increasing
    StripeGeometry geometry;      ///< the true stripe widths used (stripe 0 = joint)
    std::vector<int> stripeIndex; ///< stripe s of every edge (edge at A_s + 2 pi r)
};

/// Edge times of a tape on a part rotating as `rotation` over [t0_s, t1_s].
/// Throws InputError for N < 4, t1 <= t0, non-finite options, |buttJointError| >= 0.9 or
/// stripeWidthStd >= 0.2; ComputationError when theta is found not increasing.
[[nodiscard]] SyntheticPulseTrain synthesizePulses(const RotationFunction &rotation, double t0_s,
                                                   double t1_s,
                                                   const SyntheticTapeOptions &options);

/// The same for a sampled rotation history (interpolated by four-point Lagrange (cubic)
/// between samples; edges only inside [track.time_s.front(), track.time_s.back()]).
[[nodiscard]] SyntheticPulseTrain synthesizePulses(const AngleTrack &track,
                                                   const SyntheticTapeOptions &options);

} // namespace torsion::core
