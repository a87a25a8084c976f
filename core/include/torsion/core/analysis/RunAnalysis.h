#pragma once
// RunAnalysis: the one core call, analyseRun(), that turns a loaded Run into everything it yields
// (harmonics per order, damper identification per order and per speed block, run-up order tracks,
// the waveform and the order-map / Campbell grids of the views). The GUI, torsionbench-cli and the
// campaign analysis all call it; it holds no state. analyseHarmonics(), identifyRun() and
// trackRun() are thin wrappers that ask it for one part.
//
// Chain (DOMAIN.md sections 2-3): per channel, pulses / speed / displacement -> angle track on a
// common reference (signal area) -> angle-domain resampling over whole engine cycles -> FFTW
// harmonic analysis per order with standard errors -> per order identification (Eqs. 5-6, damper
// area) with first-order uncertainty and an ill-conditioning flag.
//
// Lives in its own area folder `analysis` because it depends on io, signal and damper (it is the
// only place that knows all three); its sources have their own block in core/CMakeLists.txt.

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

/// Typed overrides of a run's metadata. For each value the precedence is: the override, then
/// the run's metadata, then the built-in catalogue (the ring inertia of the run's `ring` id,
/// the nominal viscosity and density of its `fluid` id). They are never written into the run.
struct RunOverrides
{
    std::optional<double> ringInertia_kg_m2;
    std::optional<double> kinematicViscosity_m2_s;
    std::optional<double> temperature_K;
};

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
    /// Values that replace what the run's metadata says (campaign entry, --ring-inertia, GUI).
    RunOverrides overrides;
    /// Channel names of the damper casing and the inertia ring.
    std::string casingChannel = "casing";
    std::string ringChannel = "ring";
    /// A run whose mean speed changes by more than this fraction between its first and last
    /// engine cycles is a run-up: analyseRun() gives it no harmonics (RunResult::steadyNote, or
    /// an InputError with RunOutputs::requireSteady, as analyseHarmonics()/identifyRun() do).
    double steadySpeedTolerance = 0.05;
    /// Stripe-geometry correction of pulse channels (signal area, PulseDecoder.h).
    StripeCorrection stripeCorrection = StripeCorrection::Local;
    /// Standard errors of steady-run harmonics: residual noise floor or block-to-block scatter
    /// (signal area, OrderAnalysis.h).
    StdErrEstimator stdErrEstimator = StdErrEstimator::NoiseFloor;
    /// Conditioning thresholds and ring-inertia uncertainty of the identification (damper area).
    IdentificationOptions identification;
    /// Order tracks: also compute the order map (order x speed amplitude grid) of every channel
    /// (always computed when RunOutputs::orderMap or ::campbell asks for the casing's grids).
    bool computeOrderMap = true;
};

/// The orders analysed when RunAnalysisSettings::orders is empty: 0.5, 1.0, ..., 12.0.
[[nodiscard]] std::vector<double> defaultOrders();

struct RunWaveform;

/// Progress and cancellation for long analyses (many runs in parallel from QtConcurrent).
struct AnalysisControl
{
    /// Request to stop; checked between stages and blocks. Throws AnalysisCancelled.
    std::stop_token stop;
    /// Called with a fraction 0..1 from the calling thread; may be empty. Must be thread-safe if
    /// the same callback is shared by concurrent analyses.
    std::function<void(double fraction)> progress;
    /// Threads one run's analysis may use for its channels (decoding, resampling, tracks):
    /// 1 = the calling thread only (campaigns, which analyse several runs at once); 0 = one per
    /// core. The results do not depend on it.
    int threads = 1;
    /// analyseRunFile() with RunOutputs::waveform: called on the calling thread whenever the
    /// waveform's casing_rad and ring_rad grew (by the same samples; time_s may be ahead of
    /// them by up to half a cycle), with the waveform so far,
    /// and once more when it is complete. Samples are only appended, never changed, so a view
    /// can build its level of detail while the file is read. May be empty.
    std::function<void(const RunWaveform &soFar)> waveformGrown;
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
    double frequency_Hz = 0.0;        ///< order * mean speed
    double amplitude_rad = 0.0;       ///< |Phi_n| [rad]
    double phase_rad = 0.0;           ///< psi_n, in (-pi, pi]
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

/// The one k/c result of the project: the damper identified at one order of one steady run or
/// one speed block of a run-up (Eqs. 5-6 of DOMAIN.md). The campaign's points
/// (CampaignOrderPoint) add their comparisons to it; the views map it; damperPointToJson()
/// is its one JSON form.
struct DamperPoint
{
    double order = 0.0;
    double speed_rpm = 0.0;
    double frequency_Hz = 0.0;
    double casingAmplitude_rad = 0.0;        ///< |Phi_p|
    double ringAmplitude_rad = 0.0;          ///< |Phi_d|
    double amplitudeRatio = 0.0;             ///< M = |Phi_d| / |Phi_p|
    double phaseLag_rad = 0.0;               ///< theta, Phi_d / Phi_p = M exp(-j theta)
    double stiffness_Nm_per_rad = 0.0;       ///< k
    double damping_Nms_per_rad = 0.0;        ///< c
    double stiffnessStdErr_Nm_per_rad = 0.0; ///< 1-sigma, first-order; NaN = unknown
    double dampingStdErr_Nms_per_rad = 0.0;  ///< 1-sigma, first-order; NaN = unknown
    /// True when D = 1 - 2 M cos(theta) + M^2 is so small that the relative uncertainty of k or
    /// c exceeds the damper area's documented threshold: do not report k, c as confident values.
    /// Also true when k, c could not be formed at all (ring exactly locked: then k, c are NaN).
    bool illConditioned = false;
    /// Why it is ill-conditioned, in the damper area's words ("" otherwise): the text every
    /// table and tooltip shows.
    std::string conditioningNote;
    /// An integer order measured with striped tapes: it carries the tapes' uncorrectable
    /// low-order stripe-width error (revolution-synchronous, see signal/PulseDecoder.h), which
    /// is NOT in the stated uncertainty. Half orders are immune.
    bool tapeLimited = false;
};

/// Identification of a steady run.
struct RunIdentification
{
    double speed_rpm = 0.0;
    ResolvedRingInertia ringInertia;
    RunHarmonics harmonics;          ///< the harmonics it was computed from
    std::vector<DamperPoint> orders; ///< in the order of the requested orders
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
    std::vector<DamperPoint> points; ///< per block, increasing time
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

/// What analyseRun() computes. Whatever is asked, each channel is decoded once and resampled
/// once; the parts below share that.
struct RunOutputs
{
    /// Steady runs: harmonics over the whole engine cycles (and, with `identification`, k and c
    /// per order from them). A run-up gets none: RunResult::steadyNote says why.
    bool harmonics = true;
    /// Refuse a run-up (InputError "... a run-up, analyse it with order tracks") instead of
    /// noting it in steadyNote: `orders` and `identify` of the CLI.
    bool requireSteady = false;
    /// Order tracks per block of every channel (and, with `identification`, k and c per order
    /// and block). The order map and the Campbell grid compute the tracks whatever this says.
    bool tracks = true;
    /// k and c per order (steady) and per order and block (tracks). Needs the casing and ring
    /// channels and a ring inertia; `requireIdentification` makes their absence an InputError,
    /// else it is a warning and the identification is left empty.
    bool identification = true;
    bool requireIdentification = false;
    /// The casing and ring displacement on the casing's mean rotation, each about its mean over
    /// one engine cycle (RunWaveform). Needs both channels, else a warning and no waveform.
    bool waveform = false;
    /// The casing's order map (order x speed) and its Campbell regrid (frequency x speed).
    bool orderMap = false;
    bool campbell = false;
};

/// Casing and ring on one angle grid (the casing's mean rotation), for the waveform view. Each
/// channel is shown about its mean over one engine cycle: the constant part is only the tape's
/// angle origin, and the slow drift of a run-up would otherwise wander through the plot; every
/// engine order passes unchanged. Sampled like the analysis (signal/AngleResampler.h) with at
/// least the resampler's automatic density for order 24.
struct RunWaveform
{
    std::vector<double> time_s;
    std::vector<double> casing_rad;
    std::vector<double> ring_rad;
    bool cycleMeanRemoved = true;
    /// The samples are equally spaced in the mean rotation angle, from a cycle boundary: the
    /// angle is these two numbers, not a third record as long as the others.
    double startAngle_rad = 0.0;
    double angleStep_rad = 0.0;

    /// Mean rotation angle of sample j [rad].
    [[nodiscard]] double crankAngle_rad(std::size_t j) const
    {
        return startAngle_rad + angleStep_rad * static_cast<double>(j);
    }
};

/// An amplitude grid over speed for the order-map and Campbell views: column c is the speed
/// block speed_rpm[c] (ascending), row r the value y = yMin + r (yMax - yMin) / (rows - 1)
/// (an order, or a frequency in Hz). NaN marks a cell the data does not cover.
struct AmplitudeGrid
{
    std::vector<double> speed_rpm;
    double yMin = 0.0;
    double yMax = 0.0;
    std::size_t rows = 0;
    std::vector<double> amplitude_rad; ///< [row * speed_rpm.size() + column]

    [[nodiscard]] std::size_t columns() const { return speed_rpm.size(); }
    [[nodiscard]] bool empty() const { return rows == 0 || speed_rpm.empty(); }
};

/// The fluid state a run was measured with (RunOverrides precedence); 0 = unknown.
struct RunFluid
{
    double kinematicViscosity_m2_s = 0.0;
    double density_kg_m3 = 0.0;
    double temperature_K = 0.0;
};

/// Everything one run yields, from one decoding of each channel.
struct RunResult
{
    std::string file;                               ///< the run's source file
    bool steady = false;                            ///< harmonics were computed
    std::string steadyNote;                         ///< why not ("" when steady or not requested)
    std::optional<RunHarmonics> harmonics;          ///< steady runs (outputs.harmonics)
    std::vector<DamperPoint> steadyPoints;          ///< per requested order, from `harmonics`
    RunTracks tracks;                               ///< every angle-capable channel
    std::vector<IdentifiedTrack> identified;        ///< per requested order, per block
    std::optional<ResolvedRingInertia> ringInertia; ///< nullopt: no identification
    RunFluid fluid;
    RunWaveform waveform; ///< outputs.waveform
    /// The block where the casing responds most (sum over the tracked orders): the block the
    /// order-spectrum view shows. 0 when there is no block.
    std::size_t peakBlock = 0;
    AmplitudeGrid orderMap; ///< casing, y = order (outputs.orderMap)
    AmplitudeGrid campbell; ///< casing, y = frequency [Hz] (outputs.campbell)
    std::vector<std::string> warnings;
};

/// The one run analysis: decodes each channel once, then harmonics (steady runs), order tracks,
/// identification per order and per block, waveform and grids as `outputs` asks. Reports
/// progress and stops through `control` only (throws AnalysisCancelled). Throws InputError /
/// ComputationError for what the run cannot give. Pure and thread-safe. The CLI commands, the
/// campaign analysis and the GUI all call it.
[[nodiscard]] RunResult analyseRun(const Run &run, const RunAnalysisSettings &settings,
                                   const RunOutputs &outputs = {},
                                   const AnalysisControl &control = {});
/// The same for a run the caller no longer needs: the decoder takes its pulse edges instead of
/// copying them, so a pulse run's edges are held once (the CLI's one-run commands). The same
/// results; the run is left with its metadata and channel names and no edges.
[[nodiscard]] RunResult analyseRun(Run &&run, const RunAnalysisSettings &settings,
                                   const RunOutputs &outputs = {},
                                   const AnalysisControl &control = {});

/// The order map of one channel on the views' grid (y = order).
[[nodiscard]] AmplitudeGrid orderGrid(const OrderMap &map);
/// The same map on a frequency axis from 0 to the highest order at the highest speed, `rows`
/// rows: cell (speed, f) holds the map's bin nearest to order 60 f / speed.
[[nodiscard]] AmplitudeGrid campbellGrid(const OrderMap &map, std::size_t rows = 400);

/// Kinematic viscosity, density and temperature of the run's fluid (RunOverrides precedence:
/// override, metadata, catalogue entry of the run's `fluid` id; 0 when none gives a value).
[[nodiscard]] RunFluid resolveFluid(const Run &run, const RunOverrides &overrides);

/// Ring inertia for identification, in this order of precedence: `override_kg_m2`, then the
/// run's `ring_inertia_kg_m2` metadata, then the built-in catalogue entry of the run's `ring`
/// id. Throws InputError naming the run's file when none applies or the ring id is not in the
/// catalogue (the message lists the known ids). Thread-safe.
[[nodiscard]] ResolvedRingInertia resolveRingInertia(const Run &run,
                                                     std::optional<double> override_kg_m2);

} // namespace torsion::core
