#pragma once
// Internals of the run analysis (analysis area only): the run's channels decoded once and
// resampled once, shared by the harmonics, the order tracks, the identification and the waveform.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/TorsionalDisplacement.h>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Throws AnalysisCancelled when a stop was requested.
void checkStop(const AnalysisControl &control);

/// Progress over one stage [from, to] of the whole analysis; reports never go backwards.
class StageProgress
{
public:
    StageProgress(const AnalysisControl &control, double from, double to)
        : m_control(control), m_from(from), m_to(to)
    {}
    /// Reports from + fraction (to - from), fraction clamped to [0, 1].
    void at(double fraction) const;

private:
    const AnalysisControl &m_control;
    double m_from;
    double m_to;
};

/// The requested orders (settings.orders or defaultOrders()); InputError for a bad one.
[[nodiscard]] std::vector<double> requestedOrders(const Run &run,
                                                  const RunAnalysisSettings &settings);
/// Angle of one engine cycle [rad]; InputError for a bad cycleRevolutions.
[[nodiscard]] double cycleAngle(const Run &run, const RunAnalysisSettings &settings);

/// Gives errors of the signal area (which know the channel data, not the run) the run's file
/// and the channel's name.
template <typename F> auto inChannel(const Run &run, const std::string &channel, F &&f)
{
    try {
        return f();
    } catch (const InputError &e) {
        InputLocation where = e.location();
        if (where.file.empty())
            where.file = run.sourceFile();
        where.field = where.field.empty() ? channel : channel + "." + where.field;
        throw InputError(where, e.message());
    } catch (const ComputationError &e) {
        throw ComputationError(run.sourceFile() + " (" + channel + "): " + e.what());
    }
}

/// Adds "<channel>: <message>" for each warning not already listed. The signal area passes a
/// channel's decoding warnings on through resampling and analysis (and prefixes the ring's in
/// two-channel results with "ring: "), so the same message arrives more than once.
void appendWarnings(std::vector<std::string> &out, const std::string &channel,
                    const std::vector<SignalWarning> &warnings,
                    const std::vector<std::string> &channelNames = {});
/// Appends the strings of `from` that `out` does not hold yet (order kept).
void mergeWarnings(std::vector<std::string> &out, const std::vector<std::string> &from);

/// One channel's rotation history, decoded once per analysis.
struct ChannelAngle
{
    std::string name;
    AngleTrack track;
};

/// Every analysable channel of a run, decoded once: casing and ring first (their errors are
/// fatal), then the others (skipped with a warning when they cannot be decoded). The pointers
/// point into `channels`, which is never resized after decodeRun() returns.
struct DecodedRun
{
    std::vector<ChannelAngle> channels;
    const ChannelAngle *casing = nullptr;
    const ChannelAngle *ring = nullptr;
    const ChannelAngle *reference = nullptr; ///< casing, else the first channel
    std::vector<std::string> warnings;       ///< decoding warnings, skipped channels
    [[nodiscard]] bool hasPair() const { return casing && ring; }
};

/// `takenEdges`, when given: the run's pulse edges taken from it (in run.pulses' order; the
/// run's own are empty), each handed to the decoder, which keeps them as its track's times.
[[nodiscard]] DecodedRun decodeRun(const Run &run, const RunAnalysisSettings &settings,
                                   const AnalysisControl &control, const StageProgress &progress,
                                   std::vector<std::vector<double>> *takenEdges = nullptr);

/// The decoded channels in the angle domain on the common reference, resampled once: casing and
/// ring together (two-point method) when the run has both, every other channel on its own.
struct ResampledRun
{
    ResampleOptions options;
    std::optional<TwoChannelAngleSignal> pair;
    /// Channels not in `pair`, in the order of DecodedRun::channels.
    std::vector<std::pair<std::string, AngleDomainSignal>> singles;
};

[[nodiscard]] ResampledRun resampleRun(const Run &run, const DecodedRun &decoded,
                                       const MeanRotation &reference,
                                       const ResampleOptions &options,
                                       const AnalysisControl &control);

/// Harmonics of a steady run from its resampled channels (whole engine cycles).
[[nodiscard]] RunHarmonics harmonicsOf(const Run &run, const DecodedRun &decoded,
                                       const ResampledRun &resampled,
                                       const HarmonicOptions &options,
                                       const AnalysisControl &control);

/// Order tracks of every resampled channel; `pair` receives the casing and ring estimates per
/// block (for the identification) when the run has both.
[[nodiscard]] RunTracks tracksOf(const Run &run, const DecodedRun &decoded,
                                 const ResampledRun &resampled, const TrackOptions &options,
                                 const AnalysisControl &control, const StageProgress &progress,
                                 std::optional<TwoChannelOrderTracks> &pair);

/// Why the run is not steady (its speed drifts by more than settings.steadySpeedTolerance between
/// its first and last engine cycle), nullopt when it is.
[[nodiscard]] std::optional<std::string> runUpReason(const MeanRotation &reference,
                                                     const RunAnalysisSettings &settings);

/// What the identification needs besides the harmonics / tracks.
struct IdentificationInput
{
    double ringInertia_kg_m2 = 0.0;
    /// Integer orders carry the tapes' stripe-width error: the casing or the ring is a pulse
    /// channel.
    bool tapes = false;
    IdentificationOptions options;
};

/// Eqs. 5-6 for one order at one speed from the casing and ring phasors (damper area), with
/// omega = 2 pi order speed / 60. `errorsKnown` false: the phasors carry no standard errors; the
/// point is then guarded by the relative-motion floor only and its uncertainty is NaN. A ring
/// locked so exactly that k, c cannot be formed gives NaN k, c and illConditioned.
[[nodiscard]] DamperPoint identifyPoint(double order, double speed_rpm,
                                        const PhasorEstimate &casing, const PhasorEstimate &ring,
                                        bool errorsKnown, const IdentificationInput &input);

/// Per requested order, from the casing and ring harmonics of a steady run.
[[nodiscard]] std::vector<DamperPoint> steadyPointsOf(const Run &run,
                                                      const RunAnalysisSettings &settings,
                                                      const RunHarmonics &harmonics,
                                                      const IdentificationInput &input);

/// Per requested order and block, from the casing and ring tracks.
[[nodiscard]] std::vector<IdentifiedTrack> trackPointsOf(const TwoChannelOrderTracks &tracks,
                                                         const IdentificationInput &input);

/// The block where the casing responds most (sum of its track amplitudes over the orders).
[[nodiscard]] std::size_t peakBlockOf(const RunTracks &tracks, const std::string &casingChannel);

/// Casing and ring on the casing's mean rotation, each about its mean over one engine cycle.
/// Reuses the analysis' resampled pair when it has the waveform's density, else resamples on
/// `casingRotation` (the casing's mean rotation at the analysis' cycle angle, at hand).
[[nodiscard]] RunWaveform waveformOf(const Run &run, const DecodedRun &decoded,
                                     const ResampledRun *resampled,
                                     const ResampleOptions &analysisOptions,
                                     const MeanRotation &casingRotation);

/// The resampling of the waveform of an analysis resampled with `analysis`: the resampler's
/// automatic density for order 24 (what the waveform view has always shown), or the analysis'
/// own when that is finer.
[[nodiscard]] ResampleOptions waveformOptions(const ResampleOptions &analysis);

/// The resampling, harmonic and track options of a run analysis.
[[nodiscard]] ResampleOptions resampleOptions(const RunAnalysisSettings &settings,
                                              double cycleAngle_rad,
                                              const std::vector<double> &orders);
[[nodiscard]] HarmonicOptions harmonicOptions(const RunAnalysisSettings &settings,
                                              const std::vector<double> &orders);
[[nodiscard]] TrackOptions trackOptions(const RunAnalysisSettings &settings,
                                        const RunOutputs &outputs,
                                        const std::vector<double> &orders);

/// The ring inertia and options of the identification, or nullopt (with `why`) when the run
/// cannot be identified and the caller did not require it.
[[nodiscard]] std::optional<IdentificationInput>
identificationInput(const Run &run, const RunAnalysisSettings &settings, bool required,
                    std::optional<ResolvedRingInertia> &inertia, std::string &why);

/// After result.tracks: their warnings, identification per block, the peak block and the
/// casing's grids.
void finishTracks(RunResult &result, const RunAnalysisSettings &settings, const RunOutputs &outputs,
                  const std::optional<TwoChannelOrderTracks> &pair,
                  const std::optional<IdentificationInput> &id);

/// The casing's and the ring's tracks from their two-channel estimates (appended to `result`,
/// with the estimates' warnings); `pair` receives the estimates.
void addPairTracks(RunTracks &result, const std::string &casing, const std::string &ring,
                   TwoChannelOrderTracks two, std::optional<TwoChannelOrderTracks> &pair);

} // namespace torsion::core::detail
