// Two angle tracks pushed in pieces -> the casing's mean rotation knot by knot -> the common
// sample instants -> both displacements (ResampleStream.h). Every number comes from the functions
// the whole-track path uses (timeOfAngle, knotSlope, hermiteTime, locate, lagrange4) on windows
// that hold what they read.
#include <torsion/core/signal/ResampleStream.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace torsion::core {

namespace {

// A window of one track: samples [base, base + t.size()) of `total`.
struct TrackWindow
{
    std::vector<double> t;
    std::vector<double> y;
    std::size_t base = 0;
    std::size_t total = 0;
    std::size_t hint = 0; ///< interval of the last interpolation (record index)

    [[nodiscard]] bool ended() const { return base + t.size() == total; }
    [[nodiscard]] std::span<const double> times() const { return t; }
    [[nodiscard]] std::span<const double> angles() const { return y; }
    void push(std::span<const double> time_s, std::span<const double> angle_rad)
    {
        if (time_s.size() != angle_rad.size() || base + t.size() + time_s.size() > total)
            throw InputError(InputLocation{{}, 0, 0, "angle_rad"},
                             "angle track stream: more samples than announced, or times and "
                             "angles of different lengths");
        t.insert(t.end(), time_s.begin(), time_s.end());
        y.insert(y.end(), angle_rad.begin(), angle_rad.end());
    }
    /// Interpolation at x needs the interval, two samples after it and four in all (or the
    /// record's end).
    [[nodiscard]] bool holds(std::span<const double> v, double x) const
    {
        return ended() || (v.size() >= 4 && v[v.size() - 2] > x);
    }
    void drop(std::size_t keepFrom)
    {
        if (keepFrom <= base + (1u << 14) || keepFrom - base < t.size() / 2)
            return;
        const auto n = static_cast<std::ptrdiff_t>(keepFrom - base);
        t.erase(t.begin(), t.begin() + n);
        y.erase(y.begin(), y.begin() + n);
        base = keepFrom;
    }
};

} // namespace

struct TwoChannelResampleStream::Impl
{
    TrackSummary casingSummary, ringSummary;
    int perCycle = 0;
    double cycle = 0.0;
    double step = 0.0;
    TrackWindow casing, ring;
    // The casing's mean rotation: knots T_k at the cycle boundaries, their slopes.
    double firstBoundary = 0.0;
    std::size_t count = 0;
    std::vector<double> knots, slopes;
    std::size_t knotBracket = 0; ///< casing interval of the last knot
    double tFront = 0.0, tBack = 0.0;
    std::optional<std::size_t> kBegin, kEndLoop; ///< usable knots [kBegin, kEndLoop)
    // The resampled signal: samples j = 0, 1, ... from boundary kBegin; a window of them.
    double startAngle = 0.0;
    std::size_t nextSample = 0;
    std::size_t sampleBase = 0;
    std::vector<double> sampleTime, casingPhi, ringPhi;
    double firstInstant = 0.0;
    Sink sink;

    void advance(bool atEnd);
    void addKnots();
    void addSamples();
};

void TwoChannelResampleStream::Impl::addKnots()
{
    const double a0 = casingSummary.frontAngle_rad, a1 = casingSummary.backAngle_rad;
    while (knots.size() < count) {
        const double a =
            std::clamp(firstBoundary + static_cast<double>(knots.size()) * cycle, a0, a1);
        if (!casing.holds(casing.angles(), a))
            break;
        knotBracket = casing.base + detail::locate(casing.angles(), a, 0);
        knots.push_back(detail::timeOfAngle(casing.times(), casing.angles(), a));
        const std::size_t k = knots.size() - 1;
        if (!kBegin && knots[k] >= tFront) {
            kBegin = k;
            startAngle = firstBoundary + static_cast<double>(k) * cycle;
        }
        if (kBegin && !kEndLoop && knots[k] > tBack)
            kEndLoop = k;
    }
    // Slope k reads the knots k - 2 .. k + 2 (the first and last five at the ends).
    while (slopes.size() < count &&
           knots.size() >= std::min(count, std::max<std::size_t>(slopes.size() + 3, 5))) {
        const std::size_t k = slopes.size();
        slopes.push_back(detail::knotSlope(knots, k, count, cycle));
        detail::requireSlope(slopes[k], knots[k]);
    }
}

void TwoChannelResampleStream::Impl::addSamples()
{
    if (!kBegin)
        return;
    const std::size_t usable = kEndLoop ? *kEndLoop : knots.size();
    const auto P = static_cast<std::size_t>(perCycle);
    const std::size_t first = nextSample;
    while (true) {
        const std::size_t c = *kBegin + nextSample / P; // the sample's cycle
        if (!(c + 1 < usable && c + 1 < slopes.size()))
            break;
        const double theta = startAngle + static_cast<double>(nextSample) * step;
        const double tj = detail::hermiteTime(knots, slopes, count, firstBoundary, cycle, theta);
        if (!casing.holds(casing.times(), tj) || !ring.holds(ring.times(), tj))
            break;
        double phi[2];
        TrackWindow *tracks[2] = {&casing, &ring};
        for (int k = 0; k < 2; ++k) {
            TrackWindow &w = *tracks[k];
            const std::size_t i = detail::locate(w.times(), tj, w.hint - w.base);
            w.hint = w.base + i;
            phi[k] = detail::lagrange4(w.times(), w.angles(), i, tj) -
                     (startAngle + static_cast<double>(nextSample) * step);
        }
        if (nextSample == 0)
            firstInstant = tj;
        sampleTime.push_back(tj);
        casingPhi.push_back(phi[0]);
        ringPhi.push_back(phi[1]);
        ++nextSample;
    }
    // Kept: the interval of the next interpolation and one sample before it; the casing also
    // the bracket of its next knot.
    const auto keep = [](std::size_t i) { return i >= 2 ? i - 2 : 0; };
    casing.drop(keep(std::min(casing.hint, knotBracket)));
    ring.drop(keep(ring.hint));
    if (sink && nextSample > first) {
        const std::size_t at = first - sampleBase, n = nextSample - first;
        sink(first, std::span<const double>(sampleTime).subspan(at, n),
             std::span<const double>(casingPhi).subspan(at, n),
             std::span<const double>(ringPhi).subspan(at, n));
    }
}

void TwoChannelResampleStream::Impl::advance(bool atEnd)
{
    addKnots();
    if (atEnd && kBegin && !kEndLoop)
        kEndLoop = knots.size(); // every knot from kBegin is inside
    addSamples();
}

TwoChannelResampleStream::TwoChannelResampleStream(const TrackSummary &casing,
                                                   const TrackSummary &ring,
                                                   const ResampleOptions &options)
    : m(std::make_unique<Impl>())
{
    Impl &d = *m;
    d.casingSummary = casing;
    d.ringSummary = ring;
    // The checks of resampleTwoChannel(), in its order.
    for (const TrackSummary *s : {&ring, &casing}) {
        if (s->samples < 2)
            throw InputError(InputLocation{{}, 0, 0, "time_s"},
                             "angle track: at least 2 samples are needed");
        if (s == &ring)
            d.perCycle = detail::resolveSamplesPerCycle(options);
    }
    detail::requireDensity(casing.samples, casing.frontAngle_rad, casing.backAngle_rad,
                           options.maxOrder, "the casing track");
    detail::requireDensity(ring.samples, ring.frontAngle_rad, ring.backAngle_rad, options.maxOrder,
                           "the ring track");
    // The casing's mean rotation (MeanRotation's checks).
    d.cycle = options.cycleAngle_rad;
    detail::requireWholeCycles(casing.frontAngle_rad, casing.backAngle_rad, casing.frontTime_s,
                               casing.backTime_s, d.cycle);
    const double kFirst = std::ceil(casing.frontAngle_rad / d.cycle - 1e-12);
    const double kLast = std::floor(casing.backAngle_rad / d.cycle + 1e-12);
    d.firstBoundary = kFirst * d.cycle;
    d.count = static_cast<std::size_t>(kLast - kFirst) + 1;
    d.step = d.cycle / d.perCycle;
    d.tFront = std::max(casing.frontTime_s, ring.frontTime_s);
    d.tBack = std::min(casing.backTime_s, ring.backTime_s);
    d.casing.total = casing.samples;
    d.ring.total = ring.samples;
}

TwoChannelResampleStream::~TwoChannelResampleStream() = default;

void TwoChannelResampleStream::setSink(Sink sink)
{
    m->sink = std::move(sink);
}

void TwoChannelResampleStream::pushCasing(std::span<const double> time_s,
                                          std::span<const double> angle_rad)
{
    m->casing.push(time_s, angle_rad);
    m->advance(false);
}

void TwoChannelResampleStream::pushRing(std::span<const double> time_s,
                                        std::span<const double> angle_rad)
{
    m->ring.push(time_s, angle_rad);
    m->advance(false);
}

void TwoChannelResampleStream::end()
{
    if (!m->casing.ended() || !m->ring.ended())
        throw InputError(InputLocation{{}, 0, 0, "angle_rad"},
                         "angle track stream: fewer samples than announced");
    m->advance(true);
}

std::size_t TwoChannelResampleStream::wholeCycles() const
{
    const std::size_t kBegin = m->kBegin ? *m->kBegin : m->knots.size();
    const std::size_t kEndLoop = m->kEndLoop ? *m->kEndLoop : kBegin;
    if (kEndLoop <= kBegin + 1)
        throw detail::noCommonCycle(m->tFront, m->tBack);
    return kEndLoop - 1 - kBegin;
}

std::size_t TwoChannelResampleStream::windowBase() const
{
    return m->sampleBase;
}

std::size_t TwoChannelResampleStream::made() const
{
    return m->nextSample;
}

std::span<const double> TwoChannelResampleStream::time_s() const
{
    return m->sampleTime;
}

std::span<const double> TwoChannelResampleStream::casing_rad() const
{
    return m->casingPhi;
}

std::span<const double> TwoChannelResampleStream::ring_rad() const
{
    return m->ringPhi;
}

void TwoChannelResampleStream::release(std::size_t keepFrom)
{
    Impl &d = *m;
    if (keepFrom > d.sampleBase + 4096 && keepFrom - d.sampleBase > d.sampleTime.size() / 2) {
        const auto n = static_cast<std::ptrdiff_t>(keepFrom - d.sampleBase);
        d.sampleTime.erase(d.sampleTime.begin(), d.sampleTime.begin() + n);
        d.casingPhi.erase(d.casingPhi.begin(), d.casingPhi.begin() + n);
        d.ringPhi.erase(d.ringPhi.begin(), d.ringPhi.begin() + n);
        d.sampleBase = keepFrom;
    }
}

int TwoChannelResampleStream::samplesPerCycle() const
{
    return m->perCycle;
}

double TwoChannelResampleStream::cycleAngle_rad() const
{
    return m->cycle;
}

bool TwoChannelResampleStream::started() const
{
    return m->kBegin.has_value();
}

double TwoChannelResampleStream::startAngle_rad() const
{
    return m->startAngle;
}

double TwoChannelResampleStream::firstInstant_s() const
{
    return m->firstInstant;
}

double TwoChannelResampleStream::endTime_s() const
{
    return m->knots[*m->kEndLoop - 1];
}

std::size_t TwoChannelResampleStream::maxSamples() const
{
    return (m->count - 1) * static_cast<std::size_t>(m->perCycle);
}

const TrackSummary &TwoChannelResampleStream::casing() const
{
    return m->casingSummary;
}

const TrackSummary &TwoChannelResampleStream::ring() const
{
    return m->ringSummary;
}

} // namespace torsion::core
