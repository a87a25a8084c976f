// analyseRun: the one run analysis. Decodes each channel once, resamples it once, and derives
// from that everything the run yields (harmonics, tracks, identification, waveform, grids). The
// older entry points are thin wrappers that ask it for their part.
#include "analysis/AnalysisDetail.h"

#include <algorithm>
#include <cmath>

namespace torsion::core {

using detail::StageProgress;

namespace detail {

ResampleOptions resampleOptions(const RunAnalysisSettings &settings, double cycleAngle_rad,
                                const std::vector<double> &orders)
{
    ResampleOptions o;
    o.cycleAngle_rad = cycleAngle_rad;
    o.maxOrder = *std::max_element(orders.begin(), orders.end());
    if (settings.samplesPerRevolution > 0)
        o.samplesPerCycle = static_cast<int>(
            std::lround(settings.samplesPerRevolution * settings.cycleRevolutions));
    return o;
}

HarmonicOptions harmonicOptions(const RunAnalysisSettings &settings,
                                const std::vector<double> &orders)
{
    HarmonicOptions h;
    h.orders = orders;
    h.window = SpectralWindow::Rectangular;
    h.stdErr = settings.stdErrEstimator;
    return h;
}

TrackOptions trackOptions(const RunAnalysisSettings &settings, const RunOutputs &outputs,
                          const std::vector<double> &orders)
{
    TrackOptions t;
    t.orders = orders;
    t.blockRevolutions = settings.blockRevolutions;
    t.overlap = settings.overlap;
    t.window = settings.window == AnalysisWindow::Hann ? SpectralWindow::Hann
                                                       : SpectralWindow::Rectangular;
    t.computeMap = settings.computeOrderMap || outputs.orderMap || outputs.campbell;
    return t;
}

std::optional<IdentificationInput>
identificationInput(const Run &run, const RunAnalysisSettings &settings, bool required,
                    std::optional<ResolvedRingInertia> &inertia, std::string &why)
{
    try {
        for (const std::string &name : {settings.casingChannel, settings.ringChannel})
            if (!run.hasChannel(name))
                throw InputError({run.sourceFile(), 0, 0, name},
                                 "missing channel '" + name +
                                     "' (identification needs both the casing and the ring)");
        inertia = resolveRingInertia(run, settings.overrides.ringInertia_kg_m2);
    } catch (const InputError &e) {
        if (required)
            throw;
        inertia.reset();
        why = std::string("no identification: ") + e.what();
        return std::nullopt;
    }
    IdentificationInput in;
    in.ringInertia_kg_m2 = inertia->inertia_kg_m2;
    in.tapes = run.pulseChannel(settings.casingChannel) || run.pulseChannel(settings.ringChannel);
    in.options = settings.identification;
    return in;
}

namespace {

const OrderMap *casingMap(const RunTracks &tracks, const std::string &casingChannel)
{
    for (const ChannelTracks &c : tracks.channels)
        if (c.channel == casingChannel)
            return &c.map;
    return nullptr;
}

} // namespace

void finishTracks(RunResult &result, const RunAnalysisSettings &settings, const RunOutputs &outputs,
                  const std::optional<TwoChannelOrderTracks> &pair,
                  const std::optional<IdentificationInput> &id)
{
    mergeWarnings(result.warnings, result.tracks.warnings);
    if (id && outputs.tracks && pair)
        result.identified = trackPointsOf(*pair, *id);
    result.peakBlock = peakBlockOf(result.tracks, settings.casingChannel);
    if (const OrderMap *map = casingMap(result.tracks, settings.casingChannel)) {
        if (outputs.orderMap)
            result.orderMap = orderGrid(*map);
        if (outputs.campbell)
            result.campbell = campbellGrid(*map);
    }
}

} // namespace detail

namespace {

// Progress: decoding, resampling, harmonics, tracks, the rest (fractions of the whole call).
constexpr double kDecoded = 0.4;
constexpr double kResampled = 0.5;
constexpr double kTracked = 0.95;

/// Tracks, their identification, the peak block and the casing's grids.
void addTracks(RunResult &result, const Run &run, const RunAnalysisSettings &settings,
               const RunOutputs &outputs, const detail::DecodedRun &decoded,
               const detail::ResampledRun &resampled, const std::vector<double> &orders,
               const std::optional<detail::IdentificationInput> &id, const AnalysisControl &control,
               const StageProgress &progress)
{
    std::optional<TwoChannelOrderTracks> pair;
    TrackOptions options = detail::trackOptions(settings, outputs, orders);
    options.parallel = control.threads != 1;
    result.tracks = detail::tracksOf(run, decoded, resampled, options, control, progress, pair);
    detail::finishTracks(result, settings, outputs, pair, id);
}

} // namespace

std::vector<double> defaultOrders()
{
    std::vector<double> orders;
    for (int i = 1; i <= 24; ++i)
        orders.push_back(0.5 * i);
    return orders;
}

namespace {

/// analyseRun(); `takenEdges` as detail::decodeRun() takes them.
RunResult analyse(const Run &run, const RunAnalysisSettings &settings, const RunOutputs &outputs,
                  const AnalysisControl &control, std::vector<std::vector<double>> *takenEdges)
{
    RunResult result;
    result.file = run.sourceFile();
    const std::vector<double> orders = detail::requestedOrders(run, settings);
    const double cycle = detail::cycleAngle(run, settings);
    const bool wantTracks = outputs.tracks || outputs.orderMap || outputs.campbell;
    result.fluid = resolveFluid(run, settings.overrides);
    // The inertia before the (longer) signal analysis: a missing one is an input error.
    std::string noIdentification;
    std::optional<detail::IdentificationInput> id;
    if (outputs.identification && (outputs.harmonics || outputs.tracks))
        id = detail::identificationInput(run, settings, outputs.requireIdentification,
                                         result.ringInertia, noIdentification);

    const detail::DecodedRun decoded = detail::decodeRun(
        run, settings, control, StageProgress(control, 0.0, kDecoded), takenEdges);
    result.warnings = decoded.warnings;
    detail::checkStop(control);
    const MeanRotation reference = detail::inChannel(run, decoded.reference->name, [&] {
        return MeanRotation(decoded.reference->track, cycle);
    });
    bool steady = false;
    if (outputs.harmonics) {
        if (const auto why = detail::runUpReason(reference, settings)) {
            if (outputs.requireSteady)
                throw InputError({run.sourceFile(), 0, 0, "speed"}, *why);
            result.steadyNote = *why;
        } else {
            steady = true;
        }
    }

    const ResampleOptions ro = detail::resampleOptions(settings, cycle, orders);
    std::optional<detail::ResampledRun> resampled;
    if (steady || wantTracks)
        resampled = detail::resampleRun(run, decoded, reference, ro, control);
    const StageProgress stages(control, 0.0, 1.0);
    stages.at(kResampled);

    if (steady) {
        detail::checkStop(control);
        result.harmonics = detail::harmonicsOf(run, decoded, *resampled,
                                               detail::harmonicOptions(settings, orders), control);
        result.steady = true;
        detail::mergeWarnings(result.warnings, result.harmonics->warnings);
        if (id)
            result.steadyPoints = detail::steadyPointsOf(run, settings, *result.harmonics, *id);
    }
    const double harmonicsEnd = wantTracks ? kResampled + 0.1 : kTracked;
    stages.at(harmonicsEnd);

    if (wantTracks)
        addTracks(result, run, settings, outputs, decoded, *resampled, orders, id, control,
                  StageProgress(control, harmonicsEnd, kTracked));

    if (outputs.waveform) {
        detail::checkStop(control);
        if (decoded.hasPair())
            result.waveform =
                detail::waveformOf(run, decoded, resampled ? &*resampled : nullptr, ro, reference);
        else
            result.warnings.push_back("no waveform: the run needs both the '" +
                                      settings.casingChannel + "' and the '" +
                                      settings.ringChannel + "' channel");
    }
    if (!noIdentification.empty())
        result.warnings.push_back(noIdentification);
    stages.at(1.0);
    return result;
}

} // namespace

RunResult analyseRun(const Run &run, const RunAnalysisSettings &settings, const RunOutputs &outputs,
                     const AnalysisControl &control)
{
    return analyse(run, settings, outputs, control, nullptr);
}

RunResult analyseRun(Run &&run, const RunAnalysisSettings &settings, const RunOutputs &outputs,
                     const AnalysisControl &control)
{
    // Only the decoder reads the edges: it takes them, and the rest reads the run's metadata.
    std::vector<std::vector<double>> edges;
    edges.reserve(run.pulses.size());
    for (PulseChannel &c : run.pulses)
        edges.push_back(std::move(c.edges_s));
    return analyse(run, settings, outputs, control, &edges);
}

RunHarmonics analyseHarmonics(const Run &run, const RunAnalysisSettings &settings,
                              const AnalysisControl &control)
{
    RunOutputs outputs;
    outputs.requireSteady = true;
    outputs.tracks = false;
    outputs.identification = false;
    return std::move(*analyseRun(run, settings, outputs, control).harmonics);
}

RunIdentification identifyRun(const Run &run, const RunAnalysisSettings &settings,
                              const AnalysisControl &control)
{
    RunOutputs outputs;
    outputs.requireSteady = true;
    outputs.tracks = false;
    outputs.requireIdentification = true;
    RunResult r = analyseRun(run, settings, outputs, control);
    RunIdentification id;
    id.speed_rpm = r.harmonics->speed_rpm;
    id.ringInertia = *r.ringInertia;
    id.warnings = r.harmonics->warnings;
    id.harmonics = std::move(*r.harmonics);
    id.orders = std::move(r.steadyPoints);
    return id;
}

RunTracks trackRun(const Run &run, const RunAnalysisSettings &settings,
                   const AnalysisControl &control)
{
    RunOutputs outputs;
    outputs.harmonics = false;
    outputs.identification = false;
    return std::move(analyseRun(run, settings, outputs, control).tracks);
}

} // namespace torsion::core
