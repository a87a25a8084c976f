#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/TorsionalDisplacement.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>

namespace torsion::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkStop(const AnalysisControl &control)
{
    if (control.stop.stop_requested())
        throw AnalysisCancelled();
}

void report(const AnalysisControl &control, double fraction)
{
    if (control.progress)
        control.progress(std::clamp(fraction, 0.0, 1.0));
}

std::vector<double> requestedOrders(const Run &run, const RunAnalysisSettings &settings)
{
    std::vector<double> orders = settings.orders.empty() ? defaultOrders() : settings.orders;
    for (double n : orders)
        if (!std::isfinite(n) || n <= 0.0)
            throw InputError({run.sourceFile(), 0, 0, "orders"},
                             "orders must be positive finite numbers");
    return orders;
}

double cycleAngle(const Run &run, const RunAnalysisSettings &settings)
{
    if (!std::isfinite(settings.cycleRevolutions) || settings.cycleRevolutions <= 0.0)
        throw InputError({run.sourceFile(), 0, 0, "cycleRevolutions"},
                         "revolutions per engine cycle must be positive (2 for a 4-stroke "
                         "engine)");
    return 2.0 * std::numbers::pi * settings.cycleRevolutions;
}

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
                    const std::vector<std::string> &channelNames = {})
{
    for (const SignalWarning &w : warnings) {
        std::string text = channel + ": " + w.message;
        for (const std::string &name : channelNames) {
            const std::string prefix = name + ": ";
            if (w.message.compare(0, prefix.size(), prefix) == 0)
                text = w.message;
        }
        if (std::find(out.begin(), out.end(), text) == out.end())
            out.push_back(std::move(text));
    }
}

struct ChannelAngle
{
    std::string name;
    AngleTrack track;
};

/// Rotation angle history of one channel, whatever the sensor recorded.
ChannelAngle angleTrackOf(const Run &run, const std::string &name,
                          const RunAnalysisSettings &settings)
{
    return inChannel(run, name, [&] {
        ChannelAngle c{name, {}};
        if (const PulseChannel *p = run.pulseChannel(name)) {
            PulseDecoderOptions options;
            options.stripesPerRevolution =
                run.metadata.requirePulsesPerRev(name, "decoding the pulse channel '" + name + "'");
            options.correction = settings.stripeCorrection;
            // The decoder's track carries the tape's integer-order uncertainty on to the
            // harmonic analysis (signal area), so the standard errors include it.
            c.track = decodePulses(p->edges_s, options).track;
            return c;
        }
        const SampledChannel *s = run.sampledChannel(name);
        switch (s->quantity) {
        case SampledQuantity::Speed_rad_s:
            c.track = angleFromSpeed(run.time_s, s->values, SpeedUnit::RadPerSecond);
            return c;
        case SampledQuantity::Speed_rpm:
            c.track = angleFromSpeed(run.time_s, s->values, SpeedUnit::Rpm);
            return c;
        case SampledQuantity::Displacement_rad:
            break;
        }
        const double speed_rpm = run.metadata.requireNumber(
            "speed_rpm", "turning the displacement channel '" + name + "' into a rotation angle");
        c.track = angleFromDisplacement(run.time_s, s->values, rpmToRadPerSecond(speed_rpm));
        return c;
    });
}

/// The analysable channels: casing and ring first (their errors are fatal), then the others
/// (skipped with a warning when they cannot be analysed). A `tacho` (one pulse per revolution)
/// carries no orders and is not analysed.
std::vector<ChannelAngle> angleTracks(const Run &run, const RunAnalysisSettings &settings,
                                      std::vector<std::string> &warnings,
                                      const AnalysisControl &control)
{
    std::vector<ChannelAngle> out;
    for (const std::string &name : {settings.casingChannel, settings.ringChannel}) {
        checkStop(control);
        if (run.hasChannel(name))
            out.push_back(angleTrackOf(run, name, settings));
    }
    for (const std::string &name : run.channelNames()) {
        if (name == settings.casingChannel || name == settings.ringChannel || name == "tacho")
            continue;
        checkStop(control);
        try {
            out.push_back(angleTrackOf(run, name, settings));
        } catch (const std::exception &e) {
            warnings.push_back("channel '" + name + "' not analysed: " + e.what());
        }
    }
    if (out.empty())
        throw InputError({run.sourceFile(), 0, 0, {}}, "no channel to analyse (expected '" +
                                                           settings.casingChannel + "' and '" +
                                                           settings.ringChannel + "')");
    for (const ChannelAngle &c : out)
        appendWarnings(warnings, c.name, c.track.warnings);
    return out;
}

ResampleOptions resampleOptions(const Run &run, const RunAnalysisSettings &settings,
                                const std::vector<double> &orders)
{
    ResampleOptions o;
    o.cycleAngle_rad = cycleAngle(run, settings);
    o.maxOrder = *std::max_element(orders.begin(), orders.end());
    if (settings.samplesPerRevolution > 0)
        o.samplesPerCycle = static_cast<int>(
            std::lround(settings.samplesPerRevolution * settings.cycleRevolutions));
    return o;
}

void checkSteady(const Run &run, const MeanRotation &reference, const RunAnalysisSettings &settings)
{
    const std::size_t n = reference.cycleCount();
    if (n < 2)
        return;
    const double first = reference.meanSpeed_rad_s(0, 1);
    const double last = reference.meanSpeed_rad_s(n - 1, n);
    const double mean = reference.meanSpeed_rad_s(0, n);
    if (std::abs(last - first) > settings.steadySpeedTolerance * mean)
        throw InputError({run.sourceFile(), 0, 0, "speed"},
                         "the speed changes from " + std::to_string(radPerSecondToRpm(first)) +
                             " to " + std::to_string(radPerSecondToRpm(last)) +
                             " r/min (more than " +
                             std::to_string(settings.steadySpeedTolerance * 100.0) +
                             " %): a run-up, analyse it with order tracks (track)");
}

OrderHarmonic toHarmonic(const OrderEstimate &e, double meanSpeed_rad_s)
{
    OrderHarmonic h;
    h.order = e.order;
    h.frequency_Hz = e.order * meanSpeed_rad_s / (2.0 * std::numbers::pi);
    h.amplitude_rad = e.amplitude_rad();
    h.phase_rad = e.phase_rad();
    h.amplitudeStdErr_rad = std::isfinite(e.componentStdErr_rad) ? e.amplitudeStdErr_rad() : kNaN;
    h.phaseStdErr_rad =
        std::isfinite(e.componentStdErr_rad) && h.amplitude_rad > 0.0 ? e.phaseStdErr_rad() : kNaN;
    return h;
}

ChannelHarmonics toChannel(const std::string &name, const std::vector<OrderEstimate> &estimates,
                           double meanSpeed_rad_s)
{
    ChannelHarmonics c{name, {}};
    for (const OrderEstimate &e : estimates)
        c.orders.push_back(toHarmonic(e, meanSpeed_rad_s));
    return c;
}

PhasorEstimate toPhasor(double amplitude, double phase, double amplitudeSe, double phaseSe)
{
    PhasorEstimate p;
    p.phasor_rad = std::polar(amplitude, phase);
    // Unknown errors (NaN) enter as 0 = "not supplied"; the damper area then guards the point
    // by its relative-motion floor only, and we report the uncertainty as unknown.
    p.magnitudeStdErr_rad = std::isfinite(amplitudeSe) ? amplitudeSe : 0.0;
    p.phaseStdErr_rad = std::isfinite(phaseSe) ? phaseSe : 0.0;
    return p;
}

double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// One order's identification from the casing and ring harmonics (Eqs. 5-6 in the damper area).
OrderIdentification identifyOrder(double order, double meanSpeed_rad_s, const PhasorEstimate &pc,
                                  const PhasorEstimate &pr, bool errorsKnown, double inertia,
                                  const IdentificationOptions &options)
{
    OrderIdentification r;
    r.order = order;
    r.speed_rpm = radPerSecondToRpm(meanSpeed_rad_s);
    const double omega = order * meanSpeed_rad_s;
    r.frequency_Hz = omega / (2.0 * std::numbers::pi);
    r.casingAmplitude_rad = std::abs(pc.phasor_rad);
    r.ringAmplitude_rad = std::abs(pr.phasor_rad);
    r.amplitudeRatio =
        r.casingAmplitude_rad > 0.0 ? r.ringAmplitude_rad / r.casingAmplitude_rad : kNaN;
    r.phaseLag_rad = wrapPi(std::arg(pc.phasor_rad) - std::arg(pr.phasor_rad));
    try {
        const DamperIdentification d = identifyDamper(pc, pr, omega, inertia, options);
        r.amplitudeRatio = d.ratio.amplitudeRatio;
        r.phaseLag_rad = d.ratio.phaseLag_rad;
        r.stiffness_Nm_per_rad = d.stiffness_Nm_per_rad;
        r.damping_Nms_per_rad = d.damping_Nms_per_rad;
        r.stiffnessStdErr_Nm_per_rad = errorsKnown ? d.stiffnessStdErr_Nm_per_rad : kNaN;
        r.dampingStdErr_Nms_per_rad = errorsKnown ? d.dampingStdErr_Nms_per_rad : kNaN;
        r.illConditioned = d.illConditioned;
        r.conditioningNote = d.conditioningNote;
        if (!errorsKnown) {
            r.conditioningNote += std::string(r.conditioningNote.empty() ? "" : "; ") +
                                  "no standard error available from the data";
        }
    } catch (const ComputationError &e) {
        // Exactly locked ring or a zero phasor: k and c cannot be formed. Report the measured
        // ratio and flag the point instead of failing the whole run.
        r.stiffness_Nm_per_rad = kNaN;
        r.damping_Nms_per_rad = kNaN;
        r.stiffnessStdErr_Nm_per_rad = kNaN;
        r.dampingStdErr_Nms_per_rad = kNaN;
        r.illConditioned = true;
        r.conditioningNote = e.what();
    }
    return r;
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

TrackOptions trackOptions(const RunAnalysisSettings &settings, const std::vector<double> &orders)
{
    TrackOptions t;
    t.orders = orders;
    t.blockRevolutions = settings.blockRevolutions;
    t.overlap = settings.overlap;
    t.window = settings.window == AnalysisWindow::Hann ? SpectralWindow::Hann
                                                       : SpectralWindow::Rectangular;
    t.computeMap = settings.computeOrderMap;
    return t;
}

ChannelTracks toChannelTracks(const std::string &name, const std::vector<double> &orders,
                              const std::vector<TrackBlock> &blocks,
                              const std::vector<OrderEstimate> &values, OrderMap map)
{
    ChannelTracks c{name, {}, std::move(map)};
    for (std::size_t k = 0; k < orders.size(); ++k) {
        OrderTrack t;
        t.order = orders[k];
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            const OrderEstimate &e = values[b * orders.size() + k];
            t.speed_rpm.push_back(blocks[b].speed_rpm);
            t.amplitude_rad.push_back(e.amplitude_rad());
            t.phase_rad.push_back(e.phase_rad());
            t.amplitudeStdErr_rad.push_back(
                std::isfinite(e.componentStdErr_rad) ? e.amplitudeStdErr_rad() : kNaN);
        }
        c.tracks.push_back(std::move(t));
    }
    return c;
}

const ChannelAngle *findTrack(const std::vector<ChannelAngle> &tracks, const std::string &name)
{
    for (const ChannelAngle &c : tracks)
        if (c.name == name)
            return &c;
    return nullptr;
}

/// The common reference: the casing channel's mean rotation, else the first channel's.
const ChannelAngle &referenceTrack(const std::vector<ChannelAngle> &tracks,
                                   const RunAnalysisSettings &settings)
{
    const ChannelAngle *casing = findTrack(tracks, settings.casingChannel);
    return casing ? *casing : tracks.front();
}

void requireDamperChannels(const Run &run, const RunAnalysisSettings &settings)
{
    for (const std::string &name : {settings.casingChannel, settings.ringChannel})
        if (!run.hasChannel(name))
            throw InputError({run.sourceFile(), 0, 0, name},
                             "missing channel '" + name +
                                 "' (identification needs both the casing and the ring)");
}

} // namespace

std::vector<double> defaultOrders()
{
    std::vector<double> orders;
    for (int i = 1; i <= 24; ++i)
        orders.push_back(0.5 * i);
    return orders;
}

RunHarmonics analyseHarmonics(const Run &run, const RunAnalysisSettings &settings,
                              const AnalysisControl &control)
{
    const std::vector<double> orders = requestedOrders(run, settings);
    RunHarmonics result;
    report(control, 0.0);
    const std::vector<ChannelAngle> tracks = angleTracks(run, settings, result.warnings, control);
    report(control, 0.4);
    checkStop(control);

    const ChannelAngle &ref = referenceTrack(tracks, settings);
    const MeanRotation reference = inChannel(
        run, ref.name, [&] { return MeanRotation(ref.track, cycleAngle(run, settings)); });
    checkSteady(run, reference, settings);
    const ResampleOptions ro = resampleOptions(run, settings, orders);
    const HarmonicOptions ho = harmonicOptions(settings, orders);

    const ChannelAngle *casing = findTrack(tracks, settings.casingChannel);
    const ChannelAngle *ring = findTrack(tracks, settings.ringChannel);
    bool speedSet = false;
    if (casing && ring) {
        const TwoChannelOrderSpectrum two = inChannel(run, casing->name + "+" + ring->name, [&] {
            return analyseOrdersTwoChannel(resampleTwoChannel(casing->track, ring->track, ro), ho);
        });
        result.speed_rpm = two.speed_rpm;
        result.cycles = static_cast<int>(two.cycles);
        result.analysed_s =
            static_cast<double>(two.cycles) * ro.cycleAngle_rad / two.meanSpeed_rad_s;
        result.channels.push_back(toChannel(casing->name, two.casing, two.meanSpeed_rad_s));
        result.channels.push_back(toChannel(ring->name, two.ring, two.meanSpeed_rad_s));
        appendWarnings(result.warnings, casing->name, two.warnings, {casing->name, ring->name});
        speedSet = true;
    }
    for (const ChannelAngle &c : tracks) {
        if (casing && ring && (&c == casing || &c == ring))
            continue;
        checkStop(control);
        const OrderSpectrum s = inChannel(run, c.name, [&] {
            return analyseOrders(&c == &ref ? resampleToAngle(c.track, ro)
                                            : resampleToAngle(c.track, reference, ro),
                                 ho);
        });
        if (!speedSet || &c == &ref) {
            result.speed_rpm = s.speed_rpm;
            result.cycles = static_cast<int>(s.cycles);
            result.analysed_s = s.endTime_s - s.startTime_s;
            speedSet = true;
        }
        result.channels.push_back(toChannel(c.name, s.orders, s.meanSpeed_rad_s));
        appendWarnings(result.warnings, c.name, s.warnings);
    }
    report(control, 1.0);
    return result;
}

RunIdentification identifyRun(const Run &run, const RunAnalysisSettings &settings,
                              const AnalysisControl &control)
{
    requireDamperChannels(run, settings);
    RunIdentification result;
    // Resolve the inertia before the (longer) signal analysis: a missing one is an input error.
    result.ringInertia = resolveRingInertia(run, settings.ringInertiaOverride_kg_m2);
    result.harmonics = analyseHarmonics(run, settings, control);
    result.speed_rpm = result.harmonics.speed_rpm;
    result.warnings = result.harmonics.warnings;
    const ChannelHarmonics *casing = nullptr;
    const ChannelHarmonics *ring = nullptr;
    for (const ChannelHarmonics &c : result.harmonics.channels) {
        if (c.channel == settings.casingChannel)
            casing = &c;
        if (c.channel == settings.ringChannel)
            ring = &c;
    }
    if (!casing || !ring)
        throw ComputationError(run.sourceFile() + ": casing or ring harmonics missing");
    const double meanSpeed = rpmToRadPerSecond(result.speed_rpm);
    for (std::size_t k = 0; k < casing->orders.size(); ++k) {
        const OrderHarmonic &p = casing->orders[k];
        const OrderHarmonic &d = ring->orders[k];
        const bool errorsKnown =
            std::isfinite(p.amplitudeStdErr_rad) && std::isfinite(d.amplitudeStdErr_rad) &&
            std::isfinite(p.phaseStdErr_rad) && std::isfinite(d.phaseStdErr_rad);
        result.orders.push_back(identifyOrder(
            p.order, meanSpeed,
            toPhasor(p.amplitude_rad, p.phase_rad, p.amplitudeStdErr_rad, p.phaseStdErr_rad),
            toPhasor(d.amplitude_rad, d.phase_rad, d.amplitudeStdErr_rad, d.phaseStdErr_rad),
            errorsKnown, result.ringInertia.inertia_kg_m2, settings.identification));
    }
    return result;
}

namespace {

/// Tracks of every channel; `twoChannel` receives the casing/ring tracks when both exist.
RunTracks computeTracks(const Run &run, const RunAnalysisSettings &settings,
                        const AnalysisControl &control,
                        std::optional<TwoChannelOrderTracks> *twoChannel)
{
    const std::vector<double> orders = requestedOrders(run, settings);
    RunTracks result;
    report(control, 0.0);
    const std::vector<ChannelAngle> tracks = angleTracks(run, settings, result.warnings, control);
    report(control, 0.4);
    checkStop(control);
    const ChannelAngle &ref = referenceTrack(tracks, settings);
    const MeanRotation reference = inChannel(
        run, ref.name, [&] { return MeanRotation(ref.track, cycleAngle(run, settings)); });
    const ResampleOptions ro = resampleOptions(run, settings, orders);
    const TrackOptions to = trackOptions(settings, orders);

    const ChannelAngle *casing = findTrack(tracks, settings.casingChannel);
    const ChannelAngle *ring = findTrack(tracks, settings.ringChannel);
    if (casing && ring) {
        TwoChannelOrderTracks two = inChannel(run, casing->name + "+" + ring->name, [&] {
            return trackOrdersTwoChannel(resampleTwoChannel(casing->track, ring->track, ro), to);
        });
        result.channels.push_back(
            toChannelTracks(casing->name, two.orders, two.blocks, two.casing, two.casingMap));
        result.channels.push_back(
            toChannelTracks(ring->name, two.orders, two.blocks, two.ring, two.ringMap));
        appendWarnings(result.warnings, casing->name, two.warnings, {casing->name, ring->name});
        if (twoChannel)
            *twoChannel = std::move(two);
    }
    const double share = 0.6 / static_cast<double>(tracks.size());
    double done = 0.4 + (casing && ring ? 2.0 * share : 0.0);
    report(control, done);
    for (const ChannelAngle &c : tracks) {
        if (casing && ring && (&c == casing || &c == ring))
            continue;
        checkStop(control);
        OrderTracks t = inChannel(run, c.name, [&] {
            return trackOrders(&c == &ref ? resampleToAngle(c.track, ro)
                                          : resampleToAngle(c.track, reference, ro),
                               to);
        });
        result.channels.push_back(
            toChannelTracks(c.name, t.orders, t.blocks, std::move(t.values), std::move(t.map)));
        appendWarnings(result.warnings, c.name, t.warnings);
        done += share;
        report(control, done);
    }
    report(control, 1.0);
    return result;
}

} // namespace

RunTracks trackRun(const Run &run, const RunAnalysisSettings &settings,
                   const AnalysisControl &control)
{
    return computeTracks(run, settings, control, nullptr);
}

RunTrackIdentification identifyTracks(const Run &run, const RunAnalysisSettings &settings,
                                      const AnalysisControl &control)
{
    requireDamperChannels(run, settings);
    RunTrackIdentification result;
    result.ringInertia = resolveRingInertia(run, settings.ringInertiaOverride_kg_m2);
    std::optional<TwoChannelOrderTracks> two;
    result.tracks = computeTracks(run, settings, control, &two);
    result.warnings = result.tracks.warnings;
    if (!two)
        throw ComputationError(run.sourceFile() + ": casing or ring tracks missing");
    for (std::size_t k = 0; k < two->orders.size(); ++k) {
        IdentifiedTrack t{two->orders[k], {}};
        for (std::size_t b = 0; b < two->blocks.size(); ++b) {
            const OrderEstimate &p = two->casingAt(b, k);
            const OrderEstimate &d = two->ringAt(b, k);
            const bool known =
                std::isfinite(p.componentStdErr_rad) && std::isfinite(d.componentStdErr_rad);
            const auto phasor = [&](const OrderEstimate &e) {
                return known ? PhasorEstimate::fromComponentStdErr(e.phasor_rad,
                                                                   e.componentStdErr_rad)
                             : toPhasor(e.amplitude_rad(), e.phase_rad(), kNaN, kNaN);
            };
            t.points.push_back(identifyOrder(t.order, two->blocks[b].meanSpeed_rad_s, phasor(p),
                                             phasor(d), known, result.ringInertia.inertia_kg_m2,
                                             settings.identification));
        }
        result.orders.push_back(std::move(t));
    }
    return result;
}

ResolvedRingInertia resolveRingInertia(const Run &run, std::optional<double> override_kg_m2)
{
    if (const auto fromMeta = run.metadata.ringInertia_kg_m2())
        return {*fromMeta, RingInertiaSource::Metadata};
    if (override_kg_m2) {
        if (!std::isfinite(*override_kg_m2) || *override_kg_m2 <= 0.0)
            throw InputError({run.sourceFile(), 0, 0, "ring_inertia_kg_m2"},
                             "the ring inertia override must be a positive number [kg m^2]");
        return {*override_kg_m2, RingInertiaSource::Override};
    }
    const auto id = run.metadata.ring();
    if (!id)
        throw InputError({run.sourceFile(), 0, 0, "ring_inertia_kg_m2"},
                         "missing metadata key 'ring_inertia_kg_m2' (needed for the "
                         "identification): give it in the run file, pass --ring-inertia, or "
                         "name a catalogue ring with 'ring'");
    try {
        return {DamperCatalogue::builtIn().ring(*id).inertia_kg_m2, RingInertiaSource::Catalogue};
    } catch (const InputError &e) {
        throw InputError({run.sourceFile(), 0, 0, "ring"}, e.message());
    }
}

} // namespace torsion::core
