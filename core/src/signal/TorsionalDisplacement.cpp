#include <torsion/core/signal/TorsionalDisplacement.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace torsion::core {

double interpolateAngle(const AngleTrack &track, double time_s, std::size_t &hint)
{
    const std::span<const double> t(track.time_s), y(track.angle_rad);
    hint = detail::locate(t, time_s, hint);
    return detail::lagrange4(t, y, hint, time_s);
}

namespace detail {

// Locate the edge interval by bisection on the angles, then Newton on the Lagrange interpolant.
double timeOfAngle(std::span<const double> t, std::span<const double> y, double a)
{
    const std::size_t i = locate(y, a, 0);
    // Initial guess linear, then secant/Newton on the four-point interpolant; bracketed.
    double lo = t[i], hi = t[i + 1];
    double x = t[i] + (a - y[i]) / (y[i + 1] - y[i]) * (t[i + 1] - t[i]);
    x = std::clamp(x, lo, hi);
    for (int it = 0; it < 30; ++it) {
        const double f = lagrange4(t, y, i, x) - a;
        if (f > 0.0)
            hi = x;
        else
            lo = x;
        const double eps = 1e-7 * (t[i + 1] - t[i]);
        const double fp = (lagrange4(t, y, i, x + eps) - lagrange4(t, y, i, x - eps)) / (2.0 * eps);
        double next = fp > 0.0 ? x - f / fp : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x)) + 1e-18) {
            x = next;
            break;
        }
        x = next;
    }
    return x;
}

// dt/dtheta at the knots: five-point centred differences (fourth order) inside, three-point
// one-sided / centred near the ends. The knots are equally spaced in angle.
double knotSlope(const std::vector<double> &T, std::size_t k, std::size_t count, double h)
{
    if (count == 2)
        return (T[1] - T[0]) / h;
    if (count >= 5 && k < 2) {
        // Fourth-order one-sided five-point formulas at the first two knots...
        return k == 0 ? (-25.0 * T[0] + 48.0 * T[1] - 36.0 * T[2] + 16.0 * T[3] - 3.0 * T[4]) /
                            (12.0 * h)
                      : (-3.0 * T[0] - 10.0 * T[1] + 18.0 * T[2] - 6.0 * T[3] + T[4]) / (12.0 * h);
    }
    if (count >= 5 && k + 2 >= count) {
        // ... and their mirror images at the last two.
        const std::size_t e = count - 1;
        return k == e
                   ? (25.0 * T[e] - 48.0 * T[e - 1] + 36.0 * T[e - 2] - 16.0 * T[e - 3] +
                      3.0 * T[e - 4]) /
                         (12.0 * h)
                   : (3.0 * T[e] + 10.0 * T[e - 1] - 18.0 * T[e - 2] + 6.0 * T[e - 3] - T[e - 4]) /
                         (12.0 * h);
    }
    if (k >= 2 && k + 2 < count)
        return (T[k - 2] - 8.0 * T[k - 1] + 8.0 * T[k + 1] - T[k + 2]) / (12.0 * h);
    if (k == 0)
        return (-3.0 * T[0] + 4.0 * T[1] - T[2]) / (2.0 * h);
    if (k == count - 1)
        return (3.0 * T[k] - 4.0 * T[k - 1] + T[k - 2]) / (2.0 * h);
    return (T[k + 1] - T[k - 1]) / (2.0 * h);
}

void requireWholeCycles(double a0, double a1, double t0, double t1, double cycleAngle_rad)
{
    const double kFirst = std::ceil(a0 / cycleAngle_rad - 1e-12);
    const double kLast = std::floor(a1 / cycleAngle_rad + 1e-12);
    if (kLast - kFirst < 2.0)
        throw ComputationError("mean rotation: the record covers " +
                               std::to_string((a1 - a0) / cycleAngle_rad) +
                               " engine cycles from t = " + std::to_string(t0) + " s to " +
                               std::to_string(t1) + " s; at least 2 whole cycles are needed");
}

void requireSlope(double slope, double knot_s)
{
    if (!(slope > 0.0))
        throw ComputationError(
            "mean rotation: the speed is not positive near t = " + std::to_string(knot_s) + " s");
}

double hermiteTime(std::span<const double> T, std::span<const double> slope, std::size_t count,
                   double firstBoundary, double cycleAngle, double meanAngle_rad)
{
    const double u = (meanAngle_rad - firstBoundary) / cycleAngle;
    const double last = static_cast<double>(count - 1);
    if (!(u >= -1e-9 && u <= last + 1e-9))
        throw InputError(InputLocation{{}, 0, 0, "meanAngle_rad"},
                         "mean angle " + std::to_string(meanAngle_rad) +
                             " rad lies outside the whole cycles of the record");
    auto k = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, last - 1.0));
    const double s = u - static_cast<double>(k);
    const double h = cycleAngle;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
                 h11 = s3 - s2;
    return h00 * T[k] + h10 * h * slope[k] + h01 * T[k + 1] + h11 * h * slope[k + 1];
}

} // namespace detail

MeanRotation::MeanRotation(const AngleTrack &track, double cycleAngle_rad)
    : m_cycleAngle(cycleAngle_rad)
{
    if (!std::isfinite(cycleAngle_rad) || !(cycleAngle_rad > 0.0))
        throw InputError(InputLocation{{}, 0, 0, "cycleAngle_rad"},
                         "expected a positive cycle angle (4 pi for a 4-stroke engine)");
    detail::requireValidTrack(track);
    const double a0 = track.angle_rad.front(), a1 = track.angle_rad.back();
    detail::requireWholeCycles(a0, a1, track.time_s.front(), track.time_s.back(), cycleAngle_rad);
    const double kFirst = std::ceil(a0 / cycleAngle_rad - 1e-12);
    const double kLast = std::floor(a1 / cycleAngle_rad + 1e-12);
    m_firstBoundary = kFirst * cycleAngle_rad;
    const auto count = static_cast<std::size_t>(kLast - kFirst) + 1;
    m_knots_s.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
        const double a =
            std::clamp(m_firstBoundary + static_cast<double>(k) * cycleAngle_rad, a0, a1);
        m_knots_s[k] = detail::timeOfAngle(track.time_s, track.angle_rad, a);
    }
    m_slope.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
        m_slope[k] = detail::knotSlope(m_knots_s, k, count, cycleAngle_rad);
        detail::requireSlope(m_slope[k], m_knots_s[k]);
    }
}

double MeanRotation::timeAt(double meanAngle_rad) const
{
    return detail::hermiteTime(m_knots_s, m_slope, m_knots_s.size(), m_firstBoundary, m_cycleAngle,
                               meanAngle_rad);
}

double MeanRotation::angleAt(double time_s) const
{
    const std::vector<double> &T = m_knots_s;
    if (!(time_s >= T.front() - 1e-12 && time_s <= T.back() + 1e-12))
        throw InputError(InputLocation{{}, 0, 0, "time_s"},
                         "time " + std::to_string(time_s) +
                             " s lies outside the whole cycles of the reference");
    const std::size_t k = detail::locate(T, time_s, 0);
    const double a0 = m_firstBoundary + static_cast<double>(k) * m_cycleAngle;
    // Newton on t_m(a) = time_s, starting from linear interpolation; t_m is monotonic.
    double a = a0 + (time_s - T[k]) / (T[k + 1] - T[k]) * m_cycleAngle;
    for (int it = 0; it < 20; ++it) {
        const double s = std::clamp((a - a0) / m_cycleAngle, 0.0, 1.0);
        const double s2 = s * s;
        const double f = timeAt(a0 + s * m_cycleAngle) - time_s;
        // d t / d a of the Hermite cubic.
        const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
                     d11 = 3 * s2 - 2 * s;
        const double dt =
            (d00 * T[k] + d01 * T[k + 1]) / m_cycleAngle + d10 * m_slope[k] + d11 * m_slope[k + 1];
        const double step = f / dt;
        a -= step;
        if (std::abs(step) < 1e-14 * m_cycleAngle)
            break;
    }
    return a;
}

double MeanRotation::meanSpeed_rad_s(std::size_t firstCycle, std::size_t lastCycle) const
{
    if (!(lastCycle > firstCycle) || lastCycle >= m_knots_s.size())
        throw InputError(InputLocation{{}, 0, 0, "cycle"}, "invalid cycle range");
    return m_cycleAngle * static_cast<double>(lastCycle - firstCycle) /
           (m_knots_s[lastCycle] - m_knots_s[firstCycle]);
}

DisplacementTrack torsionalDisplacement(const AngleTrack &track, const MeanRotation &reference)
{
    detail::requireValidTrack(track);
    DisplacementTrack out;
    const std::vector<double> &T = reference.boundaryTimes_s();
    out.meanSpeed_rad_s = reference.meanSpeed_rad_s(0, T.size() - 1);
    for (std::size_t i = 0; i < track.size(); ++i) {
        const double t = track.time_s[i];
        if (t < T.front() || t > T.back())
            continue;
        out.time_s.push_back(t);
        out.displacement_rad.push_back(track.angle_rad[i] - reference.angleAt(t));
    }
    return out;
}

DisplacementTrack torsionalDisplacement(const AngleTrack &track, double cycleAngle_rad)
{
    return torsionalDisplacement(track, MeanRotation(track, cycleAngle_rad));
}

} // namespace torsion::core
