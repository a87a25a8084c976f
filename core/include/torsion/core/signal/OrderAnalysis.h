#pragma once
// Harmonic (order) analysis of angle-domain signals with FFTW: steady-run spectra and run-up
// order tracks / order maps, for one channel or for casing + ring on a common reference.
//
// Convention (DOMAIN.md section 2, step 4): the displacement is
//     phi(t) = sum_n |Phi_n| cos(n * theta_m(t) + psi_n),   Phi_n = |Phi_n| e^{j psi_n}
// with theta_m the reference's mean rotation angle (absolute: theta_m = 0 at the reference's
// angle origin, see AngleTrack.h; the mean rotation passes each cycle boundary k * cycleAngle
// when the measured reference angle does, see MeanRotation); for a steady run
// theta_m = Omega_mean * (t - T_0) with T_0 the instant the reference passes its angle origin,
// which is DOMAIN's phi = sum Phi_n cos(n Omega_mean t + psi_n) with t counted from T_0. |Phi_n|
// [rad] is the single-sided amplitude, psi_n in (-pi, pi]. Blocks always start on a cycle boundary
// (a multiple of the cycle angle), so n * theta_m at a block start is a multiple of 2 pi for every
// half order and the DFT phase is psi_n directly, comparable between blocks and channels.
// Estimator: Phi_n = 2 X_b / sum_j w_j at the exact bin b = n K cycleAngle / (2 pi) of a block
// of K cycles (w = window; rectangular or periodic Hann).
//
// Standard error (componentStdErr_rad: the standard deviation of Re Phi_n and of Im Phi_n each,
// the noise taken as circular; then sd|Phi_n| ~ s and sd psi_n ~ s / |Phi_n|, see
// PhasorEstimate::fromComponentStdErr in the damper area):
//  * NoiseFloor (default): the residual spectrum. In a block of K cycles with K >= 2 the bins
//    between the order bins carry no order content; the mean of |2 X_b / sum w|^2 over those
//    "noise bins" within +-noiseHalfBand_orders of the order (bins adjacent to an order bin
//    excluded for the Hann window, whose main lobe spans +-1 bin; bins below order 0.5 excluded,
//    they carry the drift) estimates E|dPhi|^2 of the order bin, assuming the noise spectrum is
//    locally flat. s = sqrt(mean / 2). Leakage from a non-stationary block (run-up) raises the
//    floor: the error bar grows honestly. At least 4 noise bins are required, else s = NaN and a
//    warning (e.g. one-cycle blocks have no noise bins).
//  * BlockScatter (steady runs): the record's whole cycles are cut into blocks of
//    scatterBlockCycles; Phi_n is the mean of the blocks' phasors, s = sqrt(sum |Phi_i - mean|^2
//    / (2 m (m - 1))) for m >= 4 blocks. Captures non-white and non-stationary disturbances
//    (e.g. cycle-to-cycle combustion variation) that a flat floor misses.
//  * Pulse channels, integer orders: the tape-geometry uncertainty of the channel
//    (AngleDomainSignal::tapeStdErrOrder1_rad / n, see PulseDecoder.h) is added in quadrature
//    to either estimate: it is a systematic error of the record that neither the noise floor
//    nor the block scatter can see. Half orders and sampled inputs carry none.
// Thread-safety: pure functions; FFTs through RealFft (thread-safe plan cache).

#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/AngleTrack.h>

#include <complex>
#include <cstddef>
#include <vector>

namespace torsion::core {

enum class SpectralWindow { Rectangular, Hann };
enum class StdErrEstimator { NoiseFloor, BlockScatter };

/// Half orders 0.5, 1.0, ..., maxOrder.
[[nodiscard]] std::vector<double> halfOrders(double maxOrder);

/// One order of one channel.
struct OrderEstimate
{
    double order = 0.0;
    std::complex<double> phasor_rad;  ///< Phi_n = |Phi_n| e^{j psi_n} [rad]
    double componentStdErr_rad = 0.0; ///< s: sd of Re and of Im of Phi_n [rad]; NaN = unknown

    [[nodiscard]] double amplitude_rad() const noexcept { return std::abs(phasor_rad); }
    [[nodiscard]] double phase_rad() const noexcept { return std::arg(phasor_rad); }
    [[nodiscard]] double amplitudeStdErr_rad() const noexcept { return componentStdErr_rad; }
    [[nodiscard]] double phaseStdErr_rad() const noexcept
    {
        return componentStdErr_rad / std::abs(phasor_rad);
    }
};

struct HarmonicOptions
{
    std::vector<double> orders; ///< empty = halfOrders(24) (capped at the Nyquist order)
    SpectralWindow window = SpectralWindow::Rectangular;
    StdErrEstimator stdErr = StdErrEstimator::NoiseFloor;
    int scatterBlockCycles = 4;        ///< BlockScatter: cycles per block
    double noiseHalfBand_orders = 2.0; ///< NoiseFloor: neighbourhood of an order [orders]
};

/// Steady-run spectrum over all whole cycles of the signal (partial cycles were already
/// dropped by the resampler; warnings say how much of the record was used).
struct OrderSpectrum
{
    double meanSpeed_rad_s = 0.0; ///< mean rotation speed over the analysed cycles
    double speed_rpm = 0.0;
    std::size_t cycles = 0;            ///< whole cycles analysed
    double startTime_s = 0.0;          ///< first analysed instant
    double endTime_s = 0.0;            ///< end of the last analysed cycle
    std::vector<OrderEstimate> orders; ///< in the order requested
    std::vector<SignalWarning> warnings;
};

/// Throws InputError for an order that is not on an exact bin (n * cycleAngle / 2 pi not a
/// multiple of 1/K), negative, or at/above the Nyquist order; ComputationError for an empty
/// signal.
[[nodiscard]] OrderSpectrum analyseOrders(const AngleDomainSignal &signal,
                                          const HarmonicOptions &options = {});

struct TwoChannelOrderSpectrum
{
    double meanSpeed_rad_s = 0.0;
    double speed_rpm = 0.0;
    std::size_t cycles = 0;
    std::vector<OrderEstimate> casing; ///< in the order requested
    std::vector<OrderEstimate> ring;   ///< same orders, same reference
    std::vector<SignalWarning> warnings;
};

/// Both channels of a TwoChannelAngleSignal (same instants, same reference).
[[nodiscard]] TwoChannelOrderSpectrum analyseOrdersTwoChannel(const TwoChannelAngleSignal &signal,
                                                              const HarmonicOptions &options = {});

/// Run-up analysis settings.
struct TrackOptions
{
    std::vector<double> orders;    ///< empty = halfOrders(12)
    double blockRevolutions = 8.0; ///< block length, rounded to whole cycles (>= 1 cycle)
    double overlap = 0.5;          ///< fraction of a block shared with the next, [0, 1)
    SpectralWindow window = SpectralWindow::Hann;
    double noiseHalfBand_orders = 2.0;
    bool computeMap = true; ///< also fill the order map
    /// trackOrdersTwoChannel: track the ring on a second thread (results identical).
    bool parallel = false;
    double mapMaxOrder = 0.0; ///< highest order of the map; 0 = max(orders)
};

/// One analysis block: whole cycles [firstSample, firstSample + samples).
struct TrackBlock
{
    std::size_t firstSample = 0;
    std::size_t samples = 0;
    double startTime_s = 0.0;
    double endTime_s = 0.0;
    double centreTime_s = 0.0;    ///< time of the block's middle sample
    double meanSpeed_rad_s = 0.0; ///< cycleAngle * cycles / (end - start)
    double speed_rpm = 0.0;
};

/// Order x speed amplitude grid (Campbell / waterfall): every DFT bin 0 .. mapMaxOrder of every
/// block. amplitude_rad[block * orders.size() + bin] = |2 X_bin / sum w| [rad]; phase_rad, same
/// layout, the bin's psi referenced to the absolute mean angle like OrderEstimate (the block's
/// start angle times the bin's order removed), so a bin's phase is comparable between blocks
/// for any bin order, not only for the half orders that fall on cycle boundaries.
struct OrderMap
{
    std::vector<double> orders;    ///< bin orders 0, 1/B, 2/B, ... (B revolutions per block)
    std::vector<double> speed_rpm; ///< per block
    std::vector<double> time_s;    ///< per block (centre)
    std::vector<double> amplitude_rad;
    std::vector<double> phase_rad; ///< in (-pi, pi]

    [[nodiscard]] std::size_t blockCount() const noexcept { return speed_rpm.size(); }
    [[nodiscard]] std::size_t binCount() const noexcept { return orders.size(); }
    [[nodiscard]] double at(std::size_t block, std::size_t bin) const
    {
        return amplitude_rad[block * orders.size() + bin];
    }
    [[nodiscard]] double phaseAt(std::size_t block, std::size_t bin) const
    {
        return phase_rad[block * orders.size() + bin];
    }
};

/// Order tracks of one channel: values[block * orders.size() + k].
struct OrderTracks
{
    std::vector<double> orders;
    std::vector<TrackBlock> blocks;
    std::vector<OrderEstimate> values;
    OrderMap map;
    std::vector<SignalWarning> warnings;

    [[nodiscard]] const OrderEstimate &at(std::size_t block, std::size_t k) const
    {
        return values[block * orders.size() + k];
    }
};

/// Run-up order tracks + map of one channel. Throws InputError for bad options (overlap,
/// orders off the block's bins, above Nyquist) and ComputationError when the signal is shorter
/// than one block.
[[nodiscard]] OrderTracks trackOrders(const AngleDomainSignal &signal,
                                      const TrackOptions &options = {});

/// Casing and ring per block and order on the common reference (for the damper
/// identification per block): casing/ring[block * orders.size() + k].
struct TwoChannelOrderTracks
{
    std::vector<double> orders;
    std::vector<TrackBlock> blocks; ///< speed_rpm, meanSpeed_rad_s (omega of order n = n * it)
    std::vector<OrderEstimate> casing;
    std::vector<OrderEstimate> ring;
    OrderMap casingMap;
    OrderMap ringMap;
    std::vector<SignalWarning> warnings;

    [[nodiscard]] const OrderEstimate &casingAt(std::size_t block, std::size_t k) const
    {
        return casing[block * orders.size() + k];
    }
    [[nodiscard]] const OrderEstimate &ringAt(std::size_t block, std::size_t k) const
    {
        return ring[block * orders.size() + k];
    }
};

[[nodiscard]] TwoChannelOrderTracks trackOrdersTwoChannel(const TwoChannelAngleSignal &signal,
                                                          const TrackOptions &options = {});

} // namespace torsion::core
