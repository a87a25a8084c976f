#pragma once
// Synthetic rotations with known order content for the signal-area tests. The truth is computed
// here, independently of the code under test (closed forms and a bisection root).

#include <torsion/core/signal/AngleTrack.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace torsion::test {

struct Harmonic
{
    double order = 0.0;
    double amplitude_rad = 0.0;
    double phase_rad = 0.0;
};

/// phi(t) = sum A_n cos(n * Omega * t + psi_n).
[[nodiscard]] inline double steadyPhi(const std::vector<Harmonic> &h, double omega, double t)
{
    double phi = 0.0;
    for (const Harmonic &x : h)
        phi += x.amplitude_rad * std::cos(x.order * omega * t + x.phase_rad);
    return phi;
}

/// Time T0 near level/Omega at which theta(t) = Omega t + phi(t) passes `level` (bisection).
[[nodiscard]] inline double steadyZeroCrossing(const std::vector<Harmonic> &h, double omega,
                                               double level = 0.0)
{
    double lo = (level - 0.5) / omega, hi = (level + 0.5) / omega; // |phi| < 0.5 rad assumed
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (omega * mid + steadyPhi(h, omega, mid) > level ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

/// The phasor the analysis must report under the convention
/// phi = sum |Phi_n| cos(n theta_m + psi_n), theta_m = Omega (t - T0): psi_n = psi + n Omega T0.
[[nodiscard]] inline std::complex<double> steadyTruth(const Harmonic &x, double omega, double t0)
{
    return std::polar(x.amplitude_rad, x.phase_rad + x.order * omega * t0);
}

/// Sampled steady rotation theta_i = Omega t_i + phi(t_i) (+ white noise sigma), samplesPerRev
/// samples per revolution over [0, duration].
[[nodiscard]] inline core::AngleTrack steadyTrack(const std::vector<Harmonic> &h, double omega,
                                                  double duration_s, int samplesPerRev,
                                                  double noise_rad = 0.0, std::uint64_t seed = 1)
{
    core::AngleTrack track;
    const double dt = 2.0 * std::numbers::pi / omega / samplesPerRev;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, noise_rad > 0.0 ? noise_rad : 1.0);
    for (double t = 0.0; t <= duration_s; t += dt) {
        track.time_s.push_back(t);
        double a = omega * t + steadyPhi(h, omega, t);
        if (noise_rad > 0.0)
            a += normal(rng);
        track.angle_rad.push_back(a);
    }
    return track;
}

/// Run-up: theta0(t) = Omega0 t + alpha t^2 / 2 plus order-locked vibration whose complex
/// amplitude depends on the instantaneous speed: phi = sum Re(P_n(Omega(t)) e^{j n theta0}).
struct RunUp
{
    double omega0 = 0.0; ///< rad/s at t = 0
    double alpha = 0.0;  ///< rad/s^2
    std::vector<double> orders;
    /// Complex amplitude of order k at speed Omega.
    std::function<std::complex<double>(std::size_t k, double omega)> amplitude;

    [[nodiscard]] double theta0(double t) const { return omega0 * t + 0.5 * alpha * t * t; }
    [[nodiscard]] double speed(double t) const { return omega0 + alpha * t; }
    [[nodiscard]] double phi(double t) const
    {
        const double th = theta0(t), om = speed(t);
        double p = 0.0;
        for (std::size_t k = 0; k < orders.size(); ++k)
            p += std::real(amplitude(k, om) * std::polar(1.0, orders[k] * th));
        return p;
    }
    [[nodiscard]] double theta(double t) const { return theta0(t) + phi(t); }
};

} // namespace torsion::test
