#pragma once
// Mean rotation and drift-free torsional displacement (DOMAIN.md section 2, steps 2-3).
//
// Mean rotation theta_m of a channel: let T_k be the times at which the measured angle passes
// the cycle boundaries theta = k * cycleAngle (whole engine cycles, 4 pi for a 4-stroke engine;
// found by cubic interpolation of the track). theta_m is the smooth curve through the points
// (T_k, k * cycleAngle): the inverse t_m(theta) is a piecewise cubic Hermite in theta with
// slopes from five-point differences of the knots (exact for constant speed, fourth-order
// accurate for a smoothly changing one), so a run-up's changing speed is removed cycle by cycle
// and never leaks a parabola into the orders. Because the knots are one whole cycle apart, every
// half order has the same phase at each knot: the displacement at the knots is a constant (DC),
// i.e. forcing phi(T_k) to the knot value only removes the order-0 term.
//
// phi(t) = theta(t) - theta_m(t) (the drift-free torsional displacement of Eq. step 3).
// Thread-safety: immutable after construction, all members const: safe to share.

#include <torsion/core/signal/AngleTrack.h>

#include <cstddef>
#include <numbers>
#include <span>
#include <vector>

namespace torsion::core {

/// The mean rotation of a reference channel, defined over its whole cycles.
class MeanRotation
{
public:
    /// Builds from a track covering at least 2 whole cycles. cycleAngle_rad = 4 pi for a
    /// 4-stroke engine (half orders), 2 pi for a 2-stroke. Throws InputError for a track that is
    /// not strictly increasing and ComputationError for fewer than 2 whole cycles.
    MeanRotation(const AngleTrack &track, double cycleAngle_rad = 4.0 * std::numbers::pi);

    [[nodiscard]] double cycleAngle_rad() const noexcept { return m_cycleAngle; }
    /// First and last cycle-boundary angle covered (multiples of cycleAngle) [rad].
    [[nodiscard]] double firstBoundary_rad() const noexcept { return m_firstBoundary; }
    [[nodiscard]] double lastBoundary_rad() const noexcept
    {
        return m_firstBoundary + m_cycleAngle * static_cast<double>(m_knots_s.size() - 1);
    }
    /// Number of whole cycles covered.
    [[nodiscard]] std::size_t cycleCount() const noexcept { return m_knots_s.size() - 1; }
    /// Knot times T_k [s]: theta = firstBoundary + k * cycleAngle.
    [[nodiscard]] const std::vector<double> &boundaryTimes_s() const noexcept { return m_knots_s; }

    /// Time at which the mean rotation reaches angle theta_m [s]; theta_m must lie within
    /// [firstBoundary, lastBoundary].
    [[nodiscard]] double timeAt(double meanAngle_rad) const;
    /// theta_m at time t [rad] (Newton on the Hermite cubic); t within [T_0, T_last].
    [[nodiscard]] double angleAt(double time_s) const;
    /// Mean speed over whole cycles [first, last] (indices into the boundaries) [rad/s].
    [[nodiscard]] double meanSpeed_rad_s(std::size_t firstCycle, std::size_t lastCycle) const;

private:
    double m_cycleAngle;
    double m_firstBoundary = 0.0;
    std::vector<double> m_knots_s; ///< T_k
    std::vector<double> m_slope;   ///< dt/dtheta at the knots [s/rad]
};

/// phi(t) at the track's own samples inside the whole cycles [T_0, T_last].
struct DisplacementTrack
{
    std::vector<double> time_s;
    std::vector<double> displacement_rad; ///< phi = theta - theta_m [rad]
    double meanSpeed_rad_s = 0.0;         ///< over all whole cycles
};

/// Drift-free torsional displacement of `track` relative to its own mean rotation.
[[nodiscard]] DisplacementTrack
torsionalDisplacement(const AngleTrack &track, double cycleAngle_rad = 4.0 * std::numbers::pi);

/// Displacement of `track` relative to the mean rotation of another (reference) channel.
[[nodiscard]] DisplacementTrack torsionalDisplacement(const AngleTrack &track,
                                                      const MeanRotation &reference);

/// Value of a monotonic angle track at time t by four-point Lagrange (cubic) interpolation
/// (points i-1 .. i+2 around the interval; fourth-order accurate). `hint` is an index
/// to start the search from (returns the interval used, for sequential calls). t must lie in
/// [time_s.front(), time_s.back()].
[[nodiscard]] double interpolateAngle(const AngleTrack &track, double time_s, std::size_t &hint);

} // namespace torsion::core
