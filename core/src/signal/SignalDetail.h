#pragma once
// Internal helpers of the signal area (not installed, not public API).

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/AngleTrack.h>

#include "FiniteIncreasing.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace torsion::core::detail {

[[nodiscard]] inline InputError badInput(const std::string &field, std::size_t index,
                                         const std::string &message)
{
    return InputError(InputLocation{{}, 0, 0, field + "[" + std::to_string(index) + "]"}, message);
}

/// Throws InputError unless t is finite and strictly increasing. A piece of a longer record:
/// `offset` is the index of t[0] in the record (the index errors name) and t[0] must exceed
/// `previous`, the value before it (-inf: none).
inline void requireIncreasing(std::span<const double> t, const char *field, std::size_t offset = 0,
                              double previous = -std::numeric_limits<double>::infinity())
{
    if (finiteAndIncreasing(t, previous))
        return;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]))
            throw badInput(field, offset + i,
                           "expected a finite number, found " + std::to_string(t[i]));
        const double before = i > 0 ? t[i - 1] : previous;
        if ((i > 0 || std::isfinite(previous)) && !(t[i] > before))
            throw badInput(field, offset + i,
                           "expected strictly increasing values, found " + std::to_string(t[i]) +
                               " after " + std::to_string(before));
    }
}

/// Throws InputError unless the track is a valid monotonic rotation history with >= 2 samples.
inline void requireValidTrack(const AngleTrack &track)
{
    if (track.time_s.size() != track.angle_rad.size())
        throw InputError(InputLocation{{}, 0, 0, "angle_rad"},
                         "angle track: " + std::to_string(track.angle_rad.size()) + " angles for " +
                             std::to_string(track.time_s.size()) + " times");
    if (track.time_s.size() < 2)
        throw InputError(InputLocation{{}, 0, 0, "time_s"},
                         "angle track: at least 2 samples are needed");
    requireIncreasing(track.time_s, "time_s");
    requireIncreasing(track.angle_rad, "angle_rad");
}

/// Index i with t[i] <= x < t[i+1] (clamped to [0, n-2]); starts the search at hint, which
/// makes sequential lookups O(1) amortised.
[[nodiscard]] inline std::size_t locate(std::span<const double> t, double x, std::size_t hint)
{
    const std::size_t n = t.size();
    if (hint > n - 2)
        hint = n - 2;
    if (t[hint] <= x) {
        // Walk forwards a few steps, then bisect.
        for (int step = 0; step < 8; ++step) {
            if (hint + 1 >= n - 1 || x < t[hint + 1])
                return hint;
            ++hint;
        }
        std::size_t lo = hint, hi = n - 1;
        while (hi - lo > 1) {
            const std::size_t mid = lo + (hi - lo) / 2;
            (t[mid] <= x ? lo : hi) = mid;
        }
        return lo;
    }
    std::size_t lo = 0, hi = hint;
    while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        (t[mid] <= x ? lo : hi) = mid;
    }
    return lo;
}

/// Four-point Lagrange interpolation of y(x) around interval i (points i-1 .. i+2, shifted
/// inside the data at the ends): fourth-order accurate on non-uniform abscissae.
[[nodiscard]] inline double lagrange4(std::span<const double> x, std::span<const double> y,
                                      std::size_t i, double xq)
{
    const std::size_t n = x.size();
    if (n < 4) {
        const double s = (xq - x[i]) / (x[i + 1] - x[i]);
        return y[i] + s * (y[i + 1] - y[i]);
    }
    std::size_t k = i == 0 ? 0 : i - 1;
    if (k + 3 >= n)
        k = n - 4;
    const double x0 = x[k] - xq, x1 = x[k + 1] - xq, x2 = x[k + 2] - xq, x3 = x[k + 3] - xq;
    // Work relative to y at the interval start: keeps the angle's large offset out of the
    // products (unwrapped angles reach 1e4 rad).
    const double yr = y[i];
    const double y0 = y[k] - yr, y1 = y[k + 1] - yr, y2 = y[k + 2] - yr, y3 = y[k + 3] - yr;
    const double d01 = x[k] - x[k + 1], d02 = x[k] - x[k + 2], d03 = x[k] - x[k + 3];
    const double d12 = x[k + 1] - x[k + 2], d13 = x[k + 1] - x[k + 3];
    const double d23 = x[k + 2] - x[k + 3];
    const double l0 = -(x1 * x2 * x3) / (d01 * d02 * d03);
    const double l1 = (x0 * x2 * x3) / (d01 * d12 * d13);
    const double l2 = -(x0 * x1 * x3) / (d02 * d12 * d23);
    const double l3 = (x0 * x1 * x2) / (d03 * d13 * d23);
    return yr + (l0 * y0 + l1 * y1 + l2 * y2 + l3 * y3);
}

/// Time at which an angle track (t, y) reaches angle a: the interval by bisection, then Newton on
/// the four-point Lagrange interpolant. A window of a record gives the record's value when it
/// holds the interval and two samples either side of it (or reaches the record's ends).
[[nodiscard]] double timeOfAngle(std::span<const double> t, std::span<const double> y, double a);
/// dt/dtheta at knot k of `count` cycle-boundary knots T spaced h apart (MeanRotation): needs
/// T[k - 2] .. T[k + 2] as far as they exist, and the first and last five knots at the ends.
[[nodiscard]] double knotSlope(const std::vector<double> &T, std::size_t k, std::size_t count,
                               double h);
/// ComputationError unless the slope at a knot is positive.
void requireSlope(double slope, double knot_s);
/// MeanRotation::timeAt on knots T and slopes (as far as filled) of `count` knots.
[[nodiscard]] double hermiteTime(std::span<const double> T, std::span<const double> slope,
                                 std::size_t count, double firstBoundary, double cycleAngle,
                                 double meanAngle_rad);

/// MeanRotation's ComputationError unless a track from angle a0 to a1 (times t0, t1) covers 2
/// whole cycles.
void requireWholeCycles(double a0, double a1, double t0, double t1, double cycleAngle_rad);
/// The resampler's samples per cycle (ResampleOptions rule; InputError for a bad choice).
[[nodiscard]] int resolveSamplesPerCycle(const ResampleOptions &options);
/// InputError unless a track of `samples` over [front, back] angle carries orders up to
/// maxOrder (below half its samples per revolution).
void requireDensity(std::size_t samples, double frontAngle_rad, double backAngle_rad,
                    double maxOrder, const char *what);
/// The resampler's error for tracks without a whole cycle in common.
[[nodiscard]] ComputationError noCommonCycle(double tFront, double tBack);
/// The resampler's note on partial cycles at the ends of a track, when there are any.
[[nodiscard]] std::optional<SignalWarning> truncationNote(double tStart, double tEnd,
                                                          double trackFront_s, double trackBack_s,
                                                          std::size_t cycles);

} // namespace torsion::core::detail
