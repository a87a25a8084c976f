#include <torsion/core/signal/AngleResampler.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <bit>
#include <cmath>
#include <exception>
#include <numbers>
#include <optional>
#include <string>
#include <thread>

namespace torsion::core {

int chooseSamplesPerCycle(double maxOrder, double cycleAngle_rad)
{
    if (!std::isfinite(maxOrder) || !(maxOrder > 0.0))
        throw InputError(InputLocation{{}, 0, 0, "maxOrder"}, "expected a positive highest order");
    const double revsPerCycle = cycleAngle_rad / (2.0 * std::numbers::pi);
    const double needed = 8.0 * maxOrder * revsPerCycle;
    if (needed > 1 << 20)
        throw InputError(InputLocation{{}, 0, 0, "maxOrder"},
                         "highest order " + std::to_string(maxOrder) + " is unreasonably high");
    const auto n = std::bit_ceil(static_cast<unsigned>(std::ceil(needed)));
    return static_cast<int>(std::max(16u, n));
}

namespace detail {

int resolveSamplesPerCycle(const ResampleOptions &options)
{
    if (!std::isfinite(options.cycleAngle_rad) || !(options.cycleAngle_rad > 0.0))
        throw InputError(InputLocation{{}, 0, 0, "cycleAngle_rad"},
                         "expected a positive cycle angle (4 pi for a 4-stroke engine)");
    if (options.samplesPerCycle == 0)
        return chooseSamplesPerCycle(options.maxOrder, options.cycleAngle_rad);
    if (options.samplesPerCycle < 4 ||
        !std::has_single_bit(static_cast<unsigned>(options.samplesPerCycle)))
        throw InputError(InputLocation{{}, 0, 0, "samplesPerCycle"},
                         "expected a power of two >= 4 samples per cycle, found " +
                             std::to_string(options.samplesPerCycle));
    const double revsPerCycle = options.cycleAngle_rad / (2.0 * std::numbers::pi);
    const double nyquistOrder = 0.5 * options.samplesPerCycle / revsPerCycle;
    if (!(options.maxOrder < nyquistOrder))
        throw InputError(InputLocation{{}, 0, 0, "samplesPerCycle"},
                         std::to_string(options.samplesPerCycle) +
                             " samples per cycle put the Nyquist limit at order " +
                             std::to_string(nyquistOrder) + ", not above the highest order " +
                             std::to_string(options.maxOrder));
    return options.samplesPerCycle;
}

// A track sampled (or striped) N times per revolution carries orders below N / 2 only: asking
// for more would alias silently.
void requireDensity(std::size_t samples, double frontAngle_rad, double backAngle_rad,
                    double maxOrder, const char *what)
{
    const double revs = (backAngle_rad - frontAngle_rad) / (2.0 * std::numbers::pi);
    const double perRev = static_cast<double>(samples - 1) / revs;
    if (!(maxOrder < 0.5 * perRev))
        throw InputError(InputLocation{{}, 0, 0, "maxOrder"},
                         std::string(what) + " has about " + std::to_string(perRev) +
                             " samples (stripes) per revolution: the highest usable order is " +
                             std::to_string(0.5 * perRev) + ", below the requested " +
                             std::to_string(maxOrder));
}

ComputationError noCommonCycle(double tFront, double tBack)
{
    return ComputationError("angle resampling: the channels have no whole engine cycle in "
                            "common (from t = " +
                            std::to_string(tFront) + " s to " + std::to_string(tBack) + " s)");
}

std::optional<SignalWarning> truncationNote(double tStart, double tEnd, double trackFront_s,
                                            double trackBack_s, std::size_t cycles)
{
    const double unused = (tStart - trackFront_s) + (trackBack_s - tEnd);
    if (!(unused > 1e-9 * (tEnd - tStart)))
        return std::nullopt;
    return SignalWarning{-1, tStart,
                         "only whole engine cycles are analysed: " + std::to_string(cycles) +
                             " cycles from t = " + std::to_string(tStart) + " s to " +
                             std::to_string(tEnd) + " s; " + std::to_string(unused) +
                             " s of partial cycles at the ends of the record are not used"};
}

} // namespace detail

namespace {

using detail::resolveSamplesPerCycle;

void requireDensity(const AngleTrack &track, double maxOrder, const char *what)
{
    detail::requireDensity(track.size(), track.angle_rad.front(), track.angle_rad.back(), maxOrder,
                           what);
}

// A signal resampled on a given reference has the reference's cycle.
void requireReferenceCycle(const ResampleOptions &options, const MeanRotation &reference)
{
    if (std::abs(options.cycleAngle_rad - reference.cycleAngle_rad()) >
        1e-12 * reference.cycleAngle_rad())
        throw InputError(InputLocation{{}, 0, 0, "cycleAngle_rad"},
                         "the options' cycle angle differs from the reference's");
}

// Fills time_s (reference instants over cycles [kBegin, kEnd)) of `out`; `parallel`: the second
// half on a second thread (every instant is computed on its own: the same values).
void fillInstants(const MeanRotation &ref, std::size_t kBegin, std::size_t kEnd, int perCycle,
                  AngleDomainSignal &out, bool parallel = false)
{
    const double step = ref.cycleAngle_rad() / perCycle;
    const std::size_t n = (kEnd - kBegin) * static_cast<std::size_t>(perCycle);
    out.time_s.resize(n);
    const double a0 = ref.firstBoundary_rad() + static_cast<double>(kBegin) * ref.cycleAngle_rad();
    out.startAngle_rad = a0;
    out.endTime_s = ref.boundaryTimes_s()[kEnd];
    const auto fill = [&](std::size_t from, std::size_t to) {
        for (std::size_t j = from; j < to; ++j)
            out.time_s[j] = ref.timeAt(a0 + static_cast<double>(j) * step);
    };
    if (!parallel) {
        fill(0, n);
        return;
    }
    const std::jthread second(fill, n / 2, n);
    fill(0, n / 2);
}

void fillDisplacement(const AngleTrack &track, AngleDomainSignal &out)
{
    out.tapeStdErrOrder1_rad = track.tapeStdErrOrder1_rad;
    out.tapeStripesPerRevolution = track.tapeStripesPerRevolution;
    const std::span<const double> t(track.time_s), y(track.angle_rad);
    const double step = out.cycleAngle_rad / out.samplesPerCycle;
    out.displacement_rad.resize(out.time_s.size());
    std::size_t hint = 0;
    for (std::size_t j = 0; j < out.time_s.size(); ++j) {
        const double tj = out.time_s[j];
        hint = detail::locate(t, tj, hint);
        out.displacement_rad[j] = detail::lagrange4(t, y, hint, tj) -
                                  (out.startAngle_rad + static_cast<double>(j) * step);
    }
}

// Whole reference cycles [kBegin, kEnd) whose boundary times lie inside [tFront, tBack].
std::pair<std::size_t, std::size_t> cyclesInside(const MeanRotation &ref, double tFront,
                                                 double tBack)
{
    const std::vector<double> &T = ref.boundaryTimes_s();
    std::size_t kBegin = 0;
    while (kBegin < T.size() && T[kBegin] < tFront)
        ++kBegin;
    std::size_t kEnd = T.size();
    while (kEnd > kBegin && T[kEnd - 1] > tBack)
        --kEnd;
    // kEnd is one past the last usable boundary: cycles are [kBegin, kEnd - 1).
    if (kEnd <= kBegin + 1)
        throw detail::noCommonCycle(tFront, tBack);
    return {kBegin, kEnd - 1};
}

void noteTruncation(const AngleTrack &track, const MeanRotation &ref, std::size_t kEnd,
                    AngleDomainSignal &out)
{
    if (auto note =
            detail::truncationNote(out.time_s.front(), ref.boundaryTimes_s()[kEnd],
                                   track.time_s.front(), track.time_s.back(), out.cycleCount()))
        out.warnings.push_back(std::move(*note));
}

} // namespace

AngleDomainSignal resampleToAngle(const AngleTrack &track, const MeanRotation &reference,
                                  const ResampleOptions &options)
{
    detail::requireValidTrack(track);
    const int perCycle = resolveSamplesPerCycle(options);
    requireReferenceCycle(options, reference);
    requireDensity(track, options.maxOrder, "the angle track");
    AngleDomainSignal out;
    out.cycleAngle_rad = reference.cycleAngle_rad();
    out.samplesPerCycle = perCycle;
    const auto [kBegin, kEnd] = cyclesInside(reference, track.time_s.front(), track.time_s.back());
    fillInstants(reference, kBegin, kEnd, perCycle, out);
    fillDisplacement(track, out);
    noteTruncation(track, reference, kEnd, out);
    out.warnings.insert(out.warnings.begin(), track.warnings.begin(), track.warnings.end());
    return out;
}

AngleDomainSignal resampleToAngle(const AngleTrack &track, const ResampleOptions &options)
{
    (void)resolveSamplesPerCycle(options); // validate before the heavier work
    const MeanRotation reference(track, options.cycleAngle_rad);
    return resampleToAngle(track, reference, options);
}

namespace {

/// resampleTwoChannel() on `given` (null: the casing's own mean rotation).
TwoChannelAngleSignal twoChannel(const AngleTrack &casing, const AngleTrack &ring,
                                 const MeanRotation *given, const ResampleOptions &options)
{
    // The checks, in this order of their errors: the ring's track, the options, the casing's
    // track and density, the ring's density. Parallel, the ring's track (two passes over its
    // edges) is checked on a second thread meanwhile.
    std::exception_ptr ringError, casingError;
    int perCycle = 0;
    {
        const auto checkRing = [&] {
            try {
                detail::requireValidTrack(ring);
            } catch (...) {
                ringError = std::current_exception();
            }
        };
        std::optional<std::jthread> second;
        if (options.parallel)
            second.emplace(checkRing);
        else
            checkRing();
        try {
            if (!ringError) {
                perCycle = resolveSamplesPerCycle(options);
                if (given)
                    requireReferenceCycle(options, *given);
                detail::requireValidTrack(casing);
                requireDensity(casing, options.maxOrder, "the casing track");
            }
        } catch (...) {
            casingError = std::current_exception();
        }
    }
    if (ringError)
        std::rethrow_exception(ringError);
    if (casingError)
        std::rethrow_exception(casingError);
    requireDensity(ring, options.maxOrder, "the ring track");
    std::optional<MeanRotation> own;
    const MeanRotation &reference = given ? *given : own.emplace(casing, options.cycleAngle_rad);
    const double tFront = std::max(casing.time_s.front(), ring.time_s.front());
    const double tBack = std::min(casing.time_s.back(), ring.time_s.back());
    const auto [kBegin, kEnd] = cyclesInside(reference, tFront, tBack);

    TwoChannelAngleSignal out;
    out.casing.cycleAngle_rad = reference.cycleAngle_rad();
    out.casing.samplesPerCycle = perCycle;
    fillInstants(reference, kBegin, kEnd, perCycle, out.casing, options.parallel);
    out.ring.cycleAngle_rad = out.casing.cycleAngle_rad;
    out.ring.samplesPerCycle = perCycle;
    out.ring.startAngle_rad = out.casing.startAngle_rad;
    out.ring.endTime_s = out.casing.endTime_s;
    const auto ringSide = [&] {
        out.ring.time_s = out.casing.time_s;
        fillDisplacement(ring, out.ring);
    };
    if (options.parallel) {
        const std::jthread second(ringSide);
        fillDisplacement(casing, out.casing);
    } else {
        fillDisplacement(casing, out.casing);
        ringSide();
    }
    noteTruncation(casing, reference, kEnd, out.casing);
    noteTruncation(ring, reference, kEnd, out.ring);
    out.casing.warnings.insert(out.casing.warnings.begin(), casing.warnings.begin(),
                               casing.warnings.end());
    out.ring.warnings.insert(out.ring.warnings.begin(), ring.warnings.begin(), ring.warnings.end());
    return out;
}

} // namespace

TwoChannelAngleSignal resampleTwoChannel(const AngleTrack &casing, const AngleTrack &ring,
                                         const ResampleOptions &options)
{
    return twoChannel(casing, ring, nullptr, options);
}

TwoChannelAngleSignal resampleTwoChannel(const AngleTrack &casing, const AngleTrack &ring,
                                         const MeanRotation &reference,
                                         const ResampleOptions &options)
{
    return twoChannel(casing, ring, &reference, options);
}

} // namespace torsion::core
