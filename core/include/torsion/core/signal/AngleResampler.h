#pragma once
// Angle-domain resampling (computed order tracking) over whole engine cycles.
//
// Sample j is taken at the instant t_j at which the REFERENCE channel's mean rotation reaches
// theta_m = firstBoundary + j * cycleAngle / samplesPerCycle (see MeanRotation), for the whole
// cycles only (a record that is not a whole number of cycles loses its partial cycles at both
// ends). Each channel's displacement at those instants is phi(t_j) = theta(t_j) - theta_m(t_j),
// theta(t_j) by four-point Lagrange (cubic) interpolation of the channel's own angle track. Over K
// whole cycles order n (per revolution) completes exactly n * K * cycleAngle / (2 pi) periods, so
// every half order of a 4-stroke engine (cycleAngle = 4 pi) lands on the exact DFT bin 2 n K.
//
// Two-point method: casing and ring are resampled at the SAME instants t_j, both relative to the
// SAME mean rotation (the reference, normally the casing), so arg(Phi_ring) - arg(Phi_casing) is
// the physical phase lag. The ring's constant angle offset (its own tape origin) goes to order 0.
// Thread-safety: pure functions.

#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/TorsionalDisplacement.h>

#include <numbers>
#include <span>
#include <vector>

namespace torsion::core {

struct ResampleOptions
{
    double cycleAngle_rad = 4.0 * std::numbers::pi; ///< 4 pi: 4-stroke (half orders)
    /// Samples per cycle; 0 = automatic: the smallest power of two >= 8 * maxOrder *
    /// cycleAngle / (2 pi) (Nyquist at twice the highest order, at least 16). Otherwise it must
    /// be a power of two with Nyquist above maxOrder.
    int samplesPerCycle = 0;
    double maxOrder = 24.0; ///< highest order the caller will ask for (per revolution)
    /// resampleTwoChannel: check and interpolate the ring on a second thread, and share the
    /// instants between two (results identical).
    bool parallel = false;
};

/// One channel in the angle domain.
struct AngleDomainSignal
{
    double cycleAngle_rad = 4.0 * std::numbers::pi;
    int samplesPerCycle = 0;
    double startAngle_rad = 0.0;          ///< theta_m of sample 0 (a multiple of cycleAngle)
    double endTime_s = 0.0;               ///< instant the last cycle ends (next boundary) [s]
    std::vector<double> time_s;           ///< t_j, sample instants [s]
    std::vector<double> displacement_rad; ///< phi(t_j) [rad], relative to the reference
    std::vector<SignalWarning> warnings;
    double tapeStdErrOrder1_rad = 0.0; ///< copied from the channel's AngleTrack
    int tapeStripesPerRevolution = 0;  ///< copied from the channel's AngleTrack

    [[nodiscard]] std::size_t cycleCount() const noexcept
    {
        return samplesPerCycle > 0 ? time_s.size() / static_cast<std::size_t>(samplesPerCycle) : 0;
    }
    /// Angular step between samples [rad].
    [[nodiscard]] double angleStep_rad() const noexcept { return cycleAngle_rad / samplesPerCycle; }
};

/// Casing and ring on the common reference (casing's mean rotation): identical time_s.
struct TwoChannelAngleSignal
{
    AngleDomainSignal casing;
    AngleDomainSignal ring;
};

/// Samples per cycle chosen by the automatic rule of ResampleOptions.
[[nodiscard]] int chooseSamplesPerCycle(double maxOrder, double cycleAngle_rad);

/// One channel, relative to its own mean rotation. Throws InputError for bad options (e.g. a
/// samplesPerCycle that is not a power of two or whose Nyquist order is below maxOrder) and
/// ComputationError for fewer than 1 whole cycle.
[[nodiscard]] AngleDomainSignal resampleToAngle(const AngleTrack &track,
                                                const ResampleOptions &options = {});

/// `track` relative to a given reference mean rotation, at the reference's instants, over the
/// whole reference cycles inside the track's time span.
[[nodiscard]] AngleDomainSignal resampleToAngle(const AngleTrack &track,
                                                const MeanRotation &reference,
                                                const ResampleOptions &options = {});

/// Two-point method: both channels at the same instants on the casing's mean rotation, over the
/// whole casing cycles during which both channels have data. The common sample instants are in
/// both results' time_s.
[[nodiscard]] TwoChannelAngleSignal resampleTwoChannel(const AngleTrack &casing,
                                                       const AngleTrack &ring,
                                                       const ResampleOptions &options = {});
/// The same on a given reference mean rotation (its cycle angle must be the options'):
/// MeanRotation(casing, options.cycleAngle_rad), already at hand, gives exactly the result
/// above without building it again.
[[nodiscard]] TwoChannelAngleSignal resampleTwoChannel(const AngleTrack &casing,
                                                       const AngleTrack &ring,
                                                       const MeanRotation &reference,
                                                       const ResampleOptions &options = {});

/// An angle-domain signal minus its mean over one engine cycle: a moving average of exactly
/// `samplesPerCycle` consecutive samples, centred (the window of sample j starts at
/// j - samplesPerCycle / 2), and near the ends the first or last whole cycle. Every harmonic of
/// the cycle (orders k * 2 pi / cycleAngle, the half orders of a 4-stroke engine) sums to zero
/// over one cycle and passes unchanged; order 0 and drift much slower than one cycle are removed
/// (a drift d leaves about -(N^2 / 24) d'' for a window of N samples). For showing waveforms;
/// the order analysis removes the mean per block itself. With fewer samples than one cycle the
/// plain mean is removed. samplesPerCycle < 1 is an InputError. The window sums are taken about
/// the first value and made afresh every cycle (a running update in between), so a record can
/// also be given in pieces: CycleMeanStream (CycleMeanStream.h) gives the same bits.
[[nodiscard]] std::vector<double> removeCycleMean(std::span<const double> values,
                                                  int samplesPerCycle);

} // namespace torsion::core
