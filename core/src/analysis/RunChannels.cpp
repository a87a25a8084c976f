// The run's channels decoded once and resampled once (analysis area): everything the run
// analysis computes starts from these.
#include "analysis/AnalysisDetail.h"

#include <torsion/core/signal/PulseDecoder.h>

#include "ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <optional>

namespace torsion::core::detail {

void checkStop(const AnalysisControl &control)
{
    if (control.stop.stop_requested())
        throw AnalysisCancelled();
}

void StageProgress::at(double fraction) const
{
    if (m_control.progress)
        m_control.progress(
            std::clamp(m_from + std::clamp(fraction, 0.0, 1.0) * (m_to - m_from), 0.0, 1.0));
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

void appendWarnings(std::vector<std::string> &out, const std::string &channel,
                    const std::vector<SignalWarning> &warnings,
                    const std::vector<std::string> &channelNames)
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

void mergeWarnings(std::vector<std::string> &out, const std::vector<std::string> &from)
{
    for (const std::string &w : from)
        if (std::find(out.begin(), out.end(), w) == out.end())
            out.push_back(w);
}

namespace {

/// Rotation angle history of one channel, whatever the sensor recorded. `taken`: the pulse
/// channels' edges taken from the run (decodeRun()), or null.
ChannelAngle angleTrackOf(const Run &run, const std::string &name,
                          const RunAnalysisSettings &settings,
                          std::vector<std::vector<double>> *taken)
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
            if (taken)
                c.track = decodePulses(
                              std::move((*taken)[static_cast<std::size_t>(p - run.pulses.data())]),
                              options)
                              .track;
            else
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

const ChannelAngle *findChannel(const std::vector<ChannelAngle> &channels, const std::string &name)
{
    for (const ChannelAngle &c : channels)
        if (c.name == name)
            return &c;
    return nullptr;
}

} // namespace

DecodedRun decodeRun(const Run &run, const RunAnalysisSettings &settings,
                     const AnalysisControl &control, const StageProgress &progress,
                     std::vector<std::vector<double>> *takenEdges)
{
    DecodedRun out;
    std::vector<std::string> names;
    for (const std::string &name : {settings.casingChannel, settings.ringChannel})
        if (run.hasChannel(name) && std::find(names.begin(), names.end(), name) == names.end())
            names.push_back(name);
    const std::size_t fatal = names.size();
    // A `tacho` (one pulse per revolution) carries no orders and is not analysed.
    for (const std::string &name : run.channelNames())
        if (name != settings.casingChannel && name != settings.ringChannel && name != "tacho")
            names.push_back(name);

    progress.at(0.0);
    // The channels are independent: decoded on up to control.threads threads, then taken in
    // their order, so that errors and warnings are the same as one after the other.
    std::vector<std::optional<ChannelAngle>> angles(names.size());
    std::vector<std::exception_ptr> failures(names.size());
    parallelFor(
        names.size(), control.threads,
        [&](std::size_t i) {
            try {
                angles[i] = angleTrackOf(run, names[i], settings, takenEdges);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        },
        control.stop);
    checkStop(control);
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (failures[i]) {
            if (i < fatal)
                std::rethrow_exception(failures[i]);
            try {
                std::rethrow_exception(failures[i]);
            } catch (const std::exception &e) {
                out.warnings.push_back("channel '" + names[i] + "' not analysed: " + e.what());
            }
        } else {
            out.channels.push_back(std::move(*angles[i]));
        }
    }
    progress.at(1.0);
    if (out.channels.empty())
        throw InputError({run.sourceFile(), 0, 0, {}}, "no channel to analyse (expected '" +
                                                           settings.casingChannel + "' and '" +
                                                           settings.ringChannel + "')");
    for (const ChannelAngle &c : out.channels)
        appendWarnings(out.warnings, c.name, c.track.warnings);
    out.casing = findChannel(out.channels, settings.casingChannel);
    out.ring = findChannel(out.channels, settings.ringChannel);
    out.reference = out.casing ? out.casing : &out.channels.front();
    return out;
}

ResampledRun resampleRun(const Run &run, const DecodedRun &decoded, const MeanRotation &reference,
                         const ResampleOptions &options, const AnalysisControl &control)
{
    ResampledRun out;
    out.options = options;
    if (decoded.hasPair()) {
        ResampleOptions twoChannel = options;
        twoChannel.parallel = control.threads != 1;
        out.pair = inChannel(run, decoded.casing->name + "+" + decoded.ring->name, [&] {
            // The reference is the casing's mean rotation when the run has a pair.
            return resampleTwoChannel(decoded.casing->track, decoded.ring->track, reference,
                                      twoChannel);
        });
    }
    for (const ChannelAngle &c : decoded.channels) {
        if (decoded.hasPair() && (&c == decoded.casing || &c == decoded.ring))
            continue;
        checkStop(control);
        out.singles.emplace_back(c.name, inChannel(run, c.name, [&] {
                                     return &c == decoded.reference
                                                ? resampleToAngle(c.track, options)
                                                : resampleToAngle(c.track, reference, options);
                                 }));
    }
    return out;
}

std::optional<std::string> runUpReason(const MeanRotation &reference,
                                       const RunAnalysisSettings &settings)
{
    const std::size_t n = reference.cycleCount();
    if (n < 2)
        return std::nullopt;
    const double first = reference.meanSpeed_rad_s(0, 1);
    const double last = reference.meanSpeed_rad_s(n - 1, n);
    const double mean = reference.meanSpeed_rad_s(0, n);
    if (std::abs(last - first) <= settings.steadySpeedTolerance * mean)
        return std::nullopt;
    return "the speed changes from " + std::to_string(radPerSecondToRpm(first)) + " to " +
           std::to_string(radPerSecondToRpm(last)) + " r/min (more than " +
           std::to_string(settings.steadySpeedTolerance * 100.0) +
           " %): a run-up, analyse it with order tracks (track)";
}

} // namespace torsion::core::detail
