#include <torsion/core/signal/AngleTrack.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <cmath>
#include <string>

namespace torsion::core {

AngleTrack angleFromSpeed(std::span<const double> time_s, std::span<const double> speed,
                          SpeedUnit unit, double startAngle_rad)
{
    if (time_s.size() != speed.size())
        throw InputError(InputLocation{{}, 0, 0, "speed"},
                         std::to_string(speed.size()) + " speed samples for " +
                             std::to_string(time_s.size()) + " time samples");
    if (time_s.size() < 2)
        throw InputError(InputLocation{{}, 0, 0, "time_s"}, "at least 2 samples are needed");
    if (!std::isfinite(startAngle_rad))
        throw InputError(InputLocation{{}, 0, 0, "startAngle_rad"}, "expected a finite angle");
    detail::requireIncreasing(time_s, "time_s");
    const double scale = unit == SpeedUnit::Rpm ? rpmToRadPerSecond(1.0) : 1.0;
    const std::size_t n = time_s.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(speed[i]))
            throw detail::badInput("speed", i, "expected a finite number");
        if (!(speed[i] > 0.0))
            throw detail::badInput("speed", i,
                                   "expected a positive speed (the angle must increase), found " +
                                       std::to_string(speed[i]));
    }
    // Three-point (non-uniform) derivative of the speed at every sample.
    auto derivative = [&](std::size_t i) {
        if (n == 2)
            return (speed[1] - speed[0]) / (time_s[1] - time_s[0]);
        if (i == 0 || i == n - 1) {
            // One-sided three-point formula.
            const std::size_t a = i == 0 ? 0 : n - 3;
            const double h1 = time_s[a + 1] - time_s[a], h2 = time_s[a + 2] - time_s[a + 1];
            const double s1 = (speed[a + 1] - speed[a]) / h1;
            const double s2 = (speed[a + 2] - speed[a + 1]) / h2;
            if (i == 0)
                return s1 - h1 * (s2 - s1) / (h1 + h2);
            return s2 + h2 * (s2 - s1) / (h1 + h2);
        }
        const double h0 = time_s[i] - time_s[i - 1], h1 = time_s[i + 1] - time_s[i];
        const double s0 = (speed[i] - speed[i - 1]) / h0, s1 = (speed[i + 1] - speed[i]) / h1;
        return (h1 * s0 + h0 * s1) / (h0 + h1);
    };
    AngleTrack track;
    track.time_s.assign(time_s.begin(), time_s.end());
    track.angle_rad.resize(n);
    track.angle_rad[0] = startAngle_rad;
    double dPrev = derivative(0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double h = time_s[i + 1] - time_s[i];
        const double dNext = derivative(i + 1);
        // Exact integral of the cubic Hermite interpolant of the speed over [t_i, t_i+1].
        const double inc = h * 0.5 * (speed[i] + speed[i + 1]) + h * h / 12.0 * (dPrev - dNext);
        track.angle_rad[i + 1] = track.angle_rad[i] + scale * inc;
        dPrev = dNext;
    }
    return track;
}

AngleTrack angleFromDisplacement(std::span<const double> time_s,
                                 std::span<const double> displacement_rad, double meanSpeed_rad_s,
                                 double startAngle_rad)
{
    if (time_s.size() != displacement_rad.size())
        throw InputError(InputLocation{{}, 0, 0, "displacement_rad"},
                         std::to_string(displacement_rad.size()) + " displacement samples for " +
                             std::to_string(time_s.size()) + " time samples");
    if (time_s.size() < 2)
        throw InputError(InputLocation{{}, 0, 0, "time_s"}, "at least 2 samples are needed");
    if (!std::isfinite(meanSpeed_rad_s) || !(meanSpeed_rad_s > 0.0))
        throw InputError(InputLocation{{}, 0, 0, "speed_rpm"},
                         "a positive, finite mean speed is needed to turn a displacement into a "
                         "rotation angle");
    detail::requireIncreasing(time_s, "time_s");
    AngleTrack track;
    track.time_s.assign(time_s.begin(), time_s.end());
    track.angle_rad.resize(time_s.size());
    const double t0 = time_s[0];
    for (std::size_t i = 0; i < time_s.size(); ++i) {
        if (!std::isfinite(displacement_rad[i]))
            throw detail::badInput("displacement_rad", i, "expected a finite number");
        track.angle_rad[i] =
            startAngle_rad + meanSpeed_rad_s * (time_s[i] - t0) + displacement_rad[i];
        if (i > 0 && !(track.angle_rad[i] > track.angle_rad[i - 1]))
            throw detail::badInput(
                "displacement_rad", i,
                "the displacement makes the rotation angle decrease at t = " +
                    std::to_string(time_s[i]) +
                    " s: the mean speed is too low for this displacement (or wrong units)");
    }
    return track;
}

} // namespace torsion::core
