#pragma once
// AngleTrack: the common representation of a measured rotation, whatever the sensor gave
// (stripe edge times, sampled angular speed, sampled torsional displacement).
//
// Angle convention (all of core/signal): theta [rad] is the unwrapped rotation angle of the part
// carrying the tape / sensor, increasing with time, radians inside. For a pulse channel the
// origin theta = 0 is the tape's reference mark (the leading edge of the butt-joint stripe) in
// the revolution that contains the first edge; for sampled inputs the origin is given by the
// caller (default: theta = 0 at the first sample).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace torsion::core {

/// A diagnostic that accompanies a result: the result is usable, but something was repaired or
/// assumed. Never dropped silently: every function that can repair input returns its warnings.
struct SignalWarning
{
    std::int64_t index = -1; ///< sample / edge index in the caller's input, -1 = not applicable
    double time_s = 0.0;     ///< time of the event [s] (NaN when not applicable)
    std::string message;     ///< human-readable, complete sentence
};

/// A monotonic rotation history: time_s strictly increasing, angle_rad strictly increasing
/// (the part turns forwards). Both vectors have the same length (>= 2 for any analysis).
struct AngleTrack
{
    std::vector<double> time_s;    ///< [s], strictly increasing
    std::vector<double> angle_rad; ///< unwrapped rotation angle theta(t) [rad]
    std::vector<SignalWarning> warnings;
    /// Pulse channels: systematic standard error that the uncorrectable part of the tape's
    /// random stripe errors adds to integer order n, times n [rad per component] (see
    /// PulseDecodeResult::tapeGeometryStdErr_rad); 0 = none (sampled inputs, calibrated tape).
    double tapeStdErrOrder1_rad = 0.0;
    int tapeStripesPerRevolution = 0; ///< N of the tape (orders >= N/2 are not usable), 0 = none

    [[nodiscard]] std::size_t size() const noexcept { return time_s.size(); }
    [[nodiscard]] bool empty() const noexcept { return time_s.empty(); }
};

/// Unit of a sampled angular-speed signal.
enum class SpeedUnit { RadPerSecond, Rpm };

/// Integrates sampled angular speed Omega(t) to theta(t) = theta0 + integral Omega dt.
/// Integration: piecewise cubic Hermite through the samples (derivatives from three-point
/// differences), i.e. fourth-order accurate, so the amplitude of a sampled order is not
/// attenuated the way the trapezoidal rule attenuates it (1 - (omega dt)^2/12).
/// Throws InputError (field "time_s"/"speed", index) when sizes differ, fewer than 2 samples,
/// time not strictly increasing, a value is not finite, or the speed is not strictly positive
/// (the track must be monotonic). Pure, thread-safe.
[[nodiscard]] AngleTrack angleFromSpeed(std::span<const double> time_s,
                                        std::span<const double> speed, SpeedUnit unit,
                                        double startAngle_rad = 0.0);

/// Builds theta(t) = startAngle + meanSpeed * (t - t0) + phi(t) from a sampled torsional
/// displacement phi [rad] and a known mean speed (e.g. the run's `speed_rpm` metadata).
/// Throws InputError when sizes differ, time is not strictly increasing, a value is not finite,
/// meanSpeed_rad_s <= 0, or the resulting angle is not strictly increasing (the displacement
/// would make the part turn backwards: mean speed too small for the data). Pure, thread-safe.
[[nodiscard]] AngleTrack angleFromDisplacement(std::span<const double> time_s,
                                               std::span<const double> displacement_rad,
                                               double meanSpeed_rad_s, double startAngle_rad = 0.0);

/// rpm <-> rad/s.
[[nodiscard]] constexpr double rpmToRadPerSecond(double rpm) noexcept
{
    return rpm * 0.10471975511965977; // 2 pi / 60
}
[[nodiscard]] constexpr double radPerSecondToRpm(double omega) noexcept
{
    return omega * 9.549296585513721; // 60 / (2 pi)
}

} // namespace torsion::core
