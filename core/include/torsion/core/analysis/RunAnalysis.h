#pragma once
// RunAnalysis: the one core call that turns a loaded Run into analysis results (harmonics per
// order, damper identification per order, run-up order tracks). The GUI, torsionbench-cli and the
// campaign analysis all call these functions; they hold no state.
//
// Chain (DOMAIN.md sections 2-3): per channel, pulses / speed / displacement -> angle track on a
// common reference (signal area) -> angle-domain resampling over whole engine cycles -> FFTW
// harmonic analysis per order with standard errors -> per order identification (Eqs. 5-6, damper
// area) with first-order uncertainty and an ill-conditioning flag.
//
// Lives in its own area folder `analysis` because it depends on io, signal and damper (it is the
// only place that knows all three); its sources are listed in the io block of core/CMakeLists.txt.

#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/io/Run.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/PulseDecoder.h>

#include <functional>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

namespace torsion::core {

/// Window applied to each run-up track block (steady runs use whole engine cycles, where the
/// orders fall on exact bins and no window is needed).
enum class AnalysisWindow { Rectangular, Hann };

/// Settings of a run analysis. Defaults suit a 4-stroke engine measured with striped tapes.
struct RunAnalysisSettings
{
    /// Engine orders to analyse (multiples of the mean shaft speed); empty = all half orders
    /// 0.5, 1.0, ..., 12.0 (defaultOrders()).
    std::vector<double> orders;
    /// Revolutions per engine cycle: 2 for a 4-stroke engine (half orders on exact bins).
    double cycleRevolutions = 2.0;
    /// Angle-domain samples per revolution; 0 = automatic (from the stripe count / sample rate,
    /// at least 4 x the highest order).
    int samplesPerRevolution = 0;
    /// Run-up tracks: block length in revolutions (rounded to whole engine cycles).
    double blockRevolutions = 8.0;
    /// Run-up tracks: fractional overlap of consecutive blocks, 0 <= overlap < 1.
    double overlap = 0.5;
    /// Run-up tracks: window per block.
    AnalysisWindow window = AnalysisWindow::Hann;
    /// Ring inertia given on the command line / in the GUI; used only when the run's metadata
    /// has no `ringInertia_kg_m2` (see resolveRingInertia()).
    std::optional<double> ringInertiaOverride_kg_m2;
    /// Channel names of the damper casing and the inertia ring.
    std::string casingChannel = "casing";
    std::string ringChannel = "ring";
    /// A run whose mean speed changes by more than this fraction between its first and last
    /// engine cycles is a run-up: analyseHarmonics()/identifyRun() refuse it (use trackRun()).
    double steadySpeedTolerance = 0.05;
    /// Stripe-geometry correction of pulse channels (signal area, PulseDecoder.h).
    StripeCorrection stripeCorrection = StripeCorrection::Local;
    /// Standard errors of steady-run harmonics: residual noise floor or block-to-block scatter
    /// (signal area, OrderAnalysis.h).
    StdErrEstimator stdErrEstimator = StdErrEstimator::NoiseFloor;
    /// Conditioning thresholds and ring-inertia uncertainty of the identification (damper area).
    IdentificationOptions identification;
    /// trackRun(): also compute the order map (order x speed amplitude grid) of every channel.
    bool computeOrderMap = true;
};

/// The orders analysed when RunAnalysisSettings::orders is empty: 0.5, 1.0, ..., 12.0.
[[nodiscard]] std::vector<double> defaultOrders();

/// Progress and cancellation for long analyses (many runs in parallel from QtConcurrent).
struct AnalysisControl
{
    /// Request to stop; checked between stages and blocks. Throws AnalysisCancelled.
    std::stop_token stop;
    /// Called with a fraction 0..1 from the calling thread; may be empty. Must be thread-safe if
    /// the same callback is shared by concurrent analyses.
    std::function<void(double fraction)> progress;
};

/// Thrown when AnalysisControl::stop was requested.
class AnalysisCancelled : public std::runtime_error
{
public:
    AnalysisCancelled() : std::runtime_error("analysis cancelled") {}
};

/// One order of one channel. Phase convention: the channel's torsional displacement is
/// `phi(t) = sum amplitude_rad * cos(order * theta_ref(t) + phase_rad)` where theta_ref is the
/// mean rotation angle of the common reference (the casing channel when the run has one, else
/// the first analysable channel), so phases of different channels of one run are directly
/// comparable. A 1-pulse/rev `tacho` channel is not analysed (it carries no orders).
/// Standard errors are NaN when the data gives no estimate (too few noise bins / blocks).
struct OrderHarmonic
{
    double order = 0.0;
    double frequency_Hz = 0.0;          ///< order * mean speed
    double amplitude_rad = 0.0;         ///< |Phi_n| [rad]
    double phase_rad = 0.0;             ///< psi_n, in (-pi, pi]
    double amplitudeStdErr_rad = 0.0; ///< standard error of amplitude_rad
    double phaseStdErr_rad = 0.0;     ///< standard error of phase_rad
};

struct ChannelHarmonics
{
    std::string channel;
    std::vector<OrderHarmonic> orders; ///< in the order of the requested orders
};

/// Harmonic analysis of a steady run.
struct RunHarmonics
{
    double speed_rpm = 0.0;                 ///< mean speed over the analysed whole cycles
    double analysed_s = 0.0;                ///< duration of the analysed whole cycles [s]
    int cycles = 0;                         ///< whole engine cycles analysed
    std::vector<ChannelHarmonics> channels; ///< every angle-capable channel of the run
    std::vector<std::string> warnings;      ///< e.g. corrected stripe edges, truncated length
};

/// Damper identification of one order (Eqs. 5-6 of DOMAIN.md).
struct OrderIdentification
{
    double order = 0.0;
    double speed_rpm = 0.0;
    double frequency_Hz = 0.0;
    double casingAmplitude_rad = 0.0;             ///< |Phi_p|
    double ringAmplitude_rad = 0.0;               ///< |Phi_d|
    double amplitudeRatio = 0.0;                  ///< M = |Phi_d| / |Phi_p|
    double phaseLag_rad = 0.0;                    ///< theta, Phi_d / Phi_p = M exp(-j theta)
    double stiffness_Nm_per_rad = 0.0;            ///< k
    double damping_Nms_per_rad = 0.0;             ///< c
    double stiffnessStdErr_Nm_per_rad = 0.0; ///< 1-sigma, first-order; NaN = unknown
    double dampingStdErr_Nms_per_rad = 0.0;  ///< 1-sigma, first-order; NaN = unknown
    /// True when D = 1 - 2 M cos(theta) + M^2 is so small that the relative uncertainty of k or
    /// c exceeds the damper area's documented threshold: do not report k, c as confident values.
    /// Also true when k, c could not be formed at all (ring exactly locked: then k, c are NaN).
    bool illConditioned = false;
    std::string conditioningNote; ///< why it is ill-conditioned ("" otherwise)
};

/// Identification of a steady run.
struct RunIdentification
{
    double speed_rpm = 0.0;
    ResolvedRingInertia ringInertia;
    RunHarmonics harmonics;                  ///< the harmonics it was computed from
    std::vector<OrderIdentification> orders; ///< in the order of the requested orders
    std::vector<std::string> warnings;
};

/// One order's track through a run-up (one point per block).
struct OrderTrack
{
    double order = 0.0;
    std::vector<double> speed_rpm; ///< mean speed of each block
    std::vector<double> amplitude_rad;
    std::vector<double> phase_rad; ///< same convention as OrderHarmonic
    std::vector<double> amplitudeStdErr_rad;
};

struct ChannelTracks
{
    std::string channel;
    std::vector<OrderTrack> tracks; ///< in the order of the requested orders
    OrderMap map;                   ///< empty unless settings.computeOrderMap
};

/// Order tracks of a run-up (also works on a steady run: all blocks at about one speed).
struct RunTracks
{
    std::vector<ChannelTracks> channels;
    std::vector<std::string> warnings;
};

/// Identification along the tracks of a run-up: per order, one point per block.
struct IdentifiedTrack
{
    double order = 0.0;
    std::vector<OrderIdentification> points; ///< per block, increasing time
};

struct RunTrackIdentification
{
    ResolvedRingInertia ringInertia;
    RunTracks tracks;
    std::vector<IdentifiedTrack> orders; ///< in the order of the requested orders
    std::vector<std::string> warnings;
};

/// Harmonic analysis of a steady run: every channel that yields an angle track (pulses,
/// displacement, speed), on a common reference, over the largest whole number of engine cycles.
/// Throws InputError (missing pulses_per_rev_<channel>, too short, run-up, ...) or
/// ComputationError. Pure and thread-safe.
[[nodiscard]] RunHarmonics analyseHarmonics(const Run &run, const RunAnalysisSettings &settings,
                                            const AnalysisControl &control = {});

/// Identification per order of a steady run: needs the casing and ring channels and a ring
/// inertia (resolveRingInertia). Pure and thread-safe.
[[nodiscard]] RunIdentification identifyRun(const Run &run, const RunAnalysisSettings &settings,
                                            const AnalysisControl &control = {});

/// Order tracks of every angle-capable channel (blocks of settings.blockRevolutions with
/// settings.overlap and settings.window). Pure and thread-safe.
[[nodiscard]] RunTracks trackRun(const Run &run, const RunAnalysisSettings &settings,
                                 const AnalysisControl &control = {});

/// Identification per block and order of a run-up (casing and ring tracks on the common
/// reference; uncertainties from each block's noise floor). Pure and thread-safe.
[[nodiscard]] RunTrackIdentification identifyTracks(const Run &run,
                                                    const RunAnalysisSettings &settings,
                                                    const AnalysisControl &control = {});

/// Ring inertia for identification, in this order of precedence: the run's
/// `ringInertia_kg_m2` metadata, then `override_kg_m2`, then the built-in catalogue entry of
/// the run's `ring` id. Throws InputError naming the run's file when none applies or the ring id
/// is not in the catalogue (the message lists the known ids). Thread-safe.
[[nodiscard]] ResolvedRingInertia resolveRingInertia(const Run &run,
                                                     std::optional<double> override_kg_m2);

} // namespace torsion::core
