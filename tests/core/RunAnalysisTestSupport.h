#pragma once
// Synthetic runs for the run-analysis tests (tst_runanalysis, tst_analyserun): a damper with known
// k, c (the ring motion is made from the casing motion with the inverse relation
// r = Z / (Z - I w^2), Z = k + j w c, of the damper area), written as pulse trains with the
// signal area's tape generator or as sampled channels.
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "SignalTestSupport.h"

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

// Inside torsion::core so that the core names need no qualification (no using-directive in a
// header).
namespace torsion::core::test_support {

constexpr double kPi = std::numbers::pi;

struct Harmonic
{
    double order;
    std::complex<double> casing_rad; ///< Phi_p = |Phi_p| e^{j psi}
};

/// A damper with frequency-independent k, c on a casing that vibrates in a few orders.
struct Truth
{
    double speed_rpm = 2000.0;
    double stiffness = 2.5e4;  ///< k [N m/rad]
    double damping = 150.0;    ///< c [N m s/rad]
    double inertia = 3.029e-2; ///< I [kg m^2]
    std::vector<Harmonic> harmonics{{4.5, std::polar(0.8e-3, 0.3)},
                                    {6.0, std::polar(1.2e-3, -1.1)},
                                    {9.0, std::polar(0.5e-3, 2.0)}};

    [[nodiscard]] double omega() const { return rpmToRadPerSecond(speed_rpm); }
    [[nodiscard]] std::complex<double> ratio(double order) const
    {
        return ringToCasingRatio(stiffness, damping, order * omega(), inertia);
    }
    /// theta(t) of casing (ring = false) or ring; the mean rotation is omega * t.
    [[nodiscard]] RotationFunction rotation(bool ring) const
    {
        std::vector<std::pair<double, std::complex<double>>> terms;
        for (const Harmonic &h : harmonics)
            terms.emplace_back(h.order, ring ? ratio(h.order) * h.casing_rad : h.casing_rad);
        const double w = omega();
        const double offset = ring ? 0.7 : 0.0; // the ring's tape starts elsewhere
        return {[=](double t) {
                    double a = w * t + offset;
                    for (const auto &[n, z] : terms)
                        a += std::real(z * std::polar(1.0, n * w * t));
                    return a;
                },
                [=](double t) {
                    double s = w;
                    for (const auto &[n, z] : terms)
                        s += std::real(std::complex<double>(0.0, n * w) * z *
                                       std::polar(1.0, n * w * t));
                    return s;
                }};
    }
};

inline Run pulseRun(const Truth &truth, double duration_s, int stripes, double jitter_s,
                    std::uint64_t seed = 1)
{
    SyntheticTapeOptions tape;
    tape.stripesPerRevolution = stripes;
    tape.buttJointError = 0.3;
    tape.stripeWidthStd = 0.0;
    tape.timingJitter_s = jitter_s;
    tape.seed = seed;
    Run run;
    run.metadata.setSourceFile("synthetic.csv");
    run.metadata.setNumber("pulses_per_rev_casing", stripes);
    run.metadata.setNumber("pulses_per_rev_ring", stripes);
    run.pulses.push_back(
        {"casing", synthesizePulses(truth.rotation(false), 0.0, duration_s, tape).edges_s});
    tape.seed = seed + 1000;
    run.pulses.push_back(
        {"ring", synthesizePulses(truth.rotation(true), 0.0, duration_s, tape).edges_s});
    run.validate();
    return run;
}

/// Sampled displacement channels (casing_rad, ring_rad) of the same motion.
inline Run sampledRun(const Truth &truth, double duration_s, double rate_Hz, double noise_rad)
{
    Run run;
    run.metadata.setSourceFile("sampled.csv");
    run.metadata.setNumber("speed_rpm", truth.speed_rpm);
    run.metadata.setNumber("ring_inertia_kg_m2", truth.inertia);
    const RotationFunction casing = truth.rotation(false);
    const RotationFunction ring = truth.rotation(true);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, noise_rad);
    run.sampled.push_back({"casing", SampledQuantity::Displacement_rad, {}});
    run.sampled.push_back({"ring", SampledQuantity::Displacement_rad, {}});
    const double w = truth.omega();
    for (double t = 0.0; t < duration_s; t += 1.0 / rate_Hz) {
        run.time_s.push_back(t);
        run.sampled[0].values.push_back(casing.angle_rad(t) - w * t + noise(rng));
        run.sampled[1].values.push_back(ring.angle_rad(t) - w * t - 0.7 + noise(rng));
    }
    return run;
}

inline std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const InputError &e) {
        return e.what();
    } catch (const std::exception &e) {
        return std::string("other exception: ") + e.what();
    }
    return "no error";
}

/// A two-channel run-up 1200 -> 2400 r/min in 6 s (120-stripe tapes): the casing carries order
/// 4.5 at a constant amplitude and order 6 through a resonance at 180 Hz; the ring follows each
/// with the damper's ratio r = Z / (Z - I w^2) at the instantaneous order frequency.
struct RunUpTruth
{
    Truth damper;
    torsion::test::RunUp casing;
    torsion::test::RunUp ring;
    double resonance_Hz = 180.0;

    RunUpTruth()
    {
        casing.omega0 = rpmToRadPerSecond(1200.0);
        casing.alpha = rpmToRadPerSecond(1200.0) / 6.0;
        casing.orders = {4.5, 6.0};
        const double fr = resonance_Hz;
        casing.amplitude = [fr](std::size_t k, double omega) {
            if (k == 0)
                return std::polar(2e-4, 0.5);
            const double x = 6.0 * omega / (2.0 * kPi * fr);
            return 1e-3 / std::complex<double>(1.0 - x * x, 0.3 * x);
        };
        ring = casing;
        const Truth d = damper;
        const auto c = casing.amplitude;
        const std::vector<double> orders = casing.orders;
        ring.amplitude = [d, c, orders](std::size_t k, double omega) {
            return ringToCasingRatio(d.stiffness, d.damping, orders[k] * omega, d.inertia) *
                   c(k, omega);
        };
    }
    /// Speed [r/min] of the largest order-6 casing amplitude: |1 - x^2 + 0.3 j x| is smallest at
    /// x^2 = 1 - 0.3^2 / 2.
    [[nodiscard]] double peakSpeed_rpm() const
    {
        return std::sqrt(1.0 - 0.045) * resonance_Hz * 60.0 / 6.0;
    }
    [[nodiscard]] Run run() const
    {
        SyntheticTapeOptions tape;
        tape.stripesPerRevolution = 120;
        tape.buttJointError = 0.2;
        Run r;
        r.metadata.setSourceFile("runup.csv");
        r.metadata.setNumber("pulses_per_rev_casing", 120);
        r.metadata.setNumber("pulses_per_rev_ring", 120);
        r.metadata.setNumber("ring_inertia_kg_m2", damper.inertia);
        const torsion::test::RunUp c = casing, g = ring;
        r.pulses.push_back(
            {"casing",
             synthesizePulses({[c](double t) { return c.theta(t); }, {}}, 0.0, 6.0, tape).edges_s});
        tape.seed = 2;
        r.pulses.push_back(
            {"ring",
             synthesizePulses({[g](double t) { return g.theta(t) + 0.7; }, {}}, 0.0, 6.0, tape)
                 .edges_s});
        r.validate();
        return r;
    }
};

/// Everything off but what a test asks for.
inline RunOutputs nothing()
{
    RunOutputs o;
    o.harmonics = false;
    o.tracks = false;
    o.identification = false;
    return o;
}

} // namespace torsion::core::test_support
