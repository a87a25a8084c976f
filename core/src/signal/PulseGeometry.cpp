// Steps 4-5 of the pulse decoder (PulseDecoder.h) on the repaired train: the joint over
// revolutions spread across the record, its schedule, and the stripe widths from per-stripe sums
// over the revolutions. GeometryEstimator takes the whole train or pieces of it in order and adds
// the same terms in the same order either way; PulseGeometryPass is the streamed one.
#include <torsion/core/signal/PulseGeometryPass.h>

#include "PulseRepair.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace torsion::core {

namespace detail {

constexpr double kTwoPiAngle = 2.0 * std::numbers::pi;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Stripe order below which width patterns are left alone (vibration band), see the header.
std::size_t protectedOrder(const PulseDecoderOptions &o)
{
    const auto n = static_cast<std::size_t>(o.stripesPerRevolution);
    std::size_t p = o.protectedOrder > 0 ? static_cast<std::size_t>(o.protectedOrder)
                                         : std::max<std::size_t>(24, n / 4);
    return std::min(p, n / 2 - 2);
}

// Revolutions r = 1 .. R-2 need the marks r-1, r, r+1; use an even count so that half-order
// vibration (alternating sign per revolution) cancels in the average.
std::size_t spectralRevolutions(std::size_t nInt, std::size_t j0, std::size_t N)
{
    const std::size_t marks = (nInt - j0) / N + 1; // revolution marks at j0 + k N
    std::size_t revs = marks >= 3 ? marks - 2 : 0;
    if (revs > 1 && revs % 2 == 1)
        --revs;
    return revs;
}

// One revolution of the spectral method: its intervals divided by those a constant-acceleration
// timing model through three consecutive revolution marks predicts. `t` points at the mark
// before the revolution; the revolution's edges are t[N] .. t[2 N].
void addSpectralRevolution(const double *t, std::size_t N, std::vector<double> &sum)
{
    const double invN = 1.0 / static_cast<double>(N);
    const double tm = t[0], t0 = t[N], tp = t[2 * N];
    const double b = 0.5 * (tp - tm), c = 0.5 * (tp - 2.0 * t0 + tm);
    for (std::size_t s = 0; s < N; ++s) {
        const double expected = b * invN + c * static_cast<double>(2 * s + 1) * invN * invN;
        sum[s] += (t[N + s + 1] - t[N + s]) / expected;
    }
}

// One revolution t[0] .. t[N] of the per-revolution average: intervals over the revolution.
void addPerRevolution(const double *t, std::size_t N, std::vector<double> &sum)
{
    const double T = t[N] - t[0];
    for (std::size_t s = 0; s < N; ++s)
        sum[s] += (t[s + 1] - t[s]) / T;
}

// Relative stripe widths (mean 1) by the spectral method of the header from the sums of `revs`
// revolutions: the joint as a single delta estimated from the stripe orders above `keep`; of
// everything else only the orders above `keep` are taken as tape errors.
struct SpectralGeometry
{
    std::vector<double> g; ///< relative widths, mean 1
    double sigma = 0.0;    ///< relative std of the random stripe errors (from orders > keep)
};

SpectralGeometry spectralGeometry(const std::vector<double> &sum, std::size_t revs, std::size_t N,
                                  std::size_t keep)
{
    const double invN = 1.0 / static_cast<double>(N);
    // Work with log ratios: an interval is (stripe width) x (1 / local speed), so the joint's
    // longer interval also carries a longer share of the vibration; in logs the two add and
    // the vibration stays a smooth, low-order pattern even at the joint.
    std::vector<double> delta(N);
    double mean = 0.0;
    for (std::size_t s = 0; s < N; ++s) {
        delta[s] = std::log(sum[s] / static_cast<double>(revs));
        mean += delta[s];
    }
    mean /= static_cast<double>(N);
    for (double &x : delta)
        x -= mean;
    // Real DFT over the stripes (N is small: direct evaluation with a recurrence-free table).
    std::vector<double> cosT(N), sinT(N);
    for (std::size_t m = 0; m < N; ++m) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(m) * invN;
        cosT[m] = std::cos(a);
        sinT[m] = std::sin(a);
    }
    const std::size_t half = N / 2;
    std::vector<double> re(half + 1, 0.0), im(half + 1, 0.0);
    for (std::size_t k = keep + 1; k <= half; ++k) {
        double a = 0.0, bb = 0.0;
        for (std::size_t s = 0; s < N; ++s) {
            const std::size_t m = (k * s) % N;
            a += delta[s] * cosT[m];
            bb -= delta[s] * sinT[m];
        }
        re[k] = a;
        im[k] = bb;
    }
    // The joint: a delta at stripe 0 has the flat real spectrum a; estimate a from the bins
    // above `keep` (the Nyquist bin of an even N counts half). What remains there is taken as
    // random stripe errors: white errors of relative std s give E|X_k|^2 = N s^2 per bin.
    double aSum = 0.0, wSum = 0.0;
    for (std::size_t k = keep + 1; k <= half; ++k) {
        const double w = (N % 2 == 0 && k == half) ? 0.5 : 1.0;
        aSum += w * re[k];
        wSum += w;
    }
    const double jointExcess = aSum / wSum;
    double power = 0.0;
    for (std::size_t k = keep + 1; k <= half; ++k) {
        const double w = (N % 2 == 0 && k == half) ? 0.5 : 1.0;
        re[k] -= jointExcess;
        power += w * (re[k] * re[k] + im[k] * im[k]);
    }
    SpectralGeometry out;
    out.sigma = std::sqrt(power / (std::max(wSum - 1.0, 1.0) * static_cast<double>(N)));
    // e = jointExcess * delta_0 + (high-pass part of delta - jointExcess * delta_0).
    std::vector<double> &g = out.g;
    g.assign(N, 0.0);
    for (std::size_t s = 0; s < N; ++s) {
        double v = 0.0;
        for (std::size_t k = keep + 1; k <= half; ++k) {
            const std::size_t m = (k * s) % N;
            const double w = (N % 2 == 0 && k == half) ? 1.0 : 2.0;
            v += w * (re[k] * cosT[m] - im[k] * sinT[m]);
        }
        g[s] = std::exp(v * invN + (s == 0 ? jointExcess : 0.0));
    }
    return out;
}

// Normalises the relative widths g to result.geometry (sum 2 pi), warns about the tape
// uncertainty of integer orders and returns the start angle of every stripe.
std::vector<double> storeGeometry(const std::vector<double> &g, double firstEdge_s, int N,
                                  PulseDecodeResult &result)
{
    const std::size_t nStripes = static_cast<std::size_t>(N);
    double total = 0.0;
    for (double gk : g)
        total += gk;
    result.geometry.width_rad.resize(nStripes);
    std::vector<double> startAngle(nStripes);
    double acc = 0.0;
    for (std::size_t s = 0; s < nStripes; ++s) {
        result.geometry.width_rad[s] = kTwoPi * g[s] / total;
        startAngle[s] = acc;
        acc += result.geometry.width_rad[s];
    }
    if (result.tapeGeometryStdErr_rad(1.0) > 1e-6)
        result.track.warnings.push_back(SignalWarning{
            -1, firstEdge_s,
            "stripe widths scatter by " + formatNumber(100.0 * result.stripeWidthStd) +
                " %; the slowly varying part of that scatter cannot be told apart from a "
                "vibration that repeats every revolution, so integer orders n carry a tape "
                "uncertainty of about " +
                formatNumber(result.tapeGeometryStdErr_rad(1.0)) +
                " / n rad (per component); half orders are not affected. Only a tape geometry "
                "measured on a motored (non-firing) record removes it, and this version cannot "
                "apply one to a run yet"});

    result.track.tapeStripesPerRevolution = N;
    result.track.tapeStdErrOrder1_rad =
        std::isfinite(result.stripeWidthStd) ? result.tapeGeometryStdErr_rad(1.0) : 0.0;
    return startAngle;
}

} // namespace

enum class Sums { None, PerRevolution, Spectral };

struct GeometryEstimator::Impl
{
    Impl(const PulseDecoderOptions &options, bool big, double ratio, std::size_t repairedEdges)
        : o(options), N(static_cast<std::size_t>(options.stripesPerRevolution)),
          thr(options.oddIntervalThreshold), jointBig(big), qj(ratio), expectedEdges(repairedEdges),
          nInt(repairedEdges > 0 ? repairedEdges - 1 : 0), jointRevs(nInt / N),
          use(std::min<std::size_t>(jointRevs, 256)), missAt(N, kNone), missTime(N, 0.0),
          sum(N, 0.0)
    {
        if (!o.geometry && o.correction == StripeCorrection::PerRevolution)
            sums = Sums::PerRevolution;
        else if (!o.geometry && o.correction == StripeCorrection::Local)
            sums = Sums::Spectral;
        if (jointRevs >= 2)
            rows.resize(N * use);
    }

    void startSums(std::size_t firstJoint)
    {
        j0 = firstJoint;
        j0Known = true;
        nextStart = j0;
        spectralRevs = spectralRevolutions(nInt, j0, N);
    }
    void process();

    PulseDecoderOptions o;
    std::size_t N;
    double thr;
    bool jointBig;
    double qj;
    std::size_t expectedEdges;
    std::size_t nInt; ///< intervals of the train (as announced, for a stream)
    // The joint: the ratios of `use` revolutions spread over the train.
    std::size_t jointRevs;
    std::size_t use;
    std::vector<double> rows;
    std::size_t nextSample = 0;
    JointEstimate joint;
    // Its schedule (jointBig): per residue, the first interval that is not the joint.
    std::vector<std::size_t> missAt;
    std::vector<double> missTime;
    std::size_t residue = 0;
    // The stripe sums, from the joint's first interval j0.
    Sums sums = Sums::None;
    std::vector<double> sum;
    std::size_t j0 = 0;
    bool j0Known = false;
    std::size_t nextStart = 0;    ///< per revolution: the next revolution's first edge
    std::size_t perRevs = 0;      ///< per revolution: revolutions summed
    std::size_t spectralRevs = 0; ///< spectral: revolutions to sum
    std::size_t nextRev = 1;      ///< spectral: the next revolution
    // A stream: its ratios, how far they were read, the edges seen.
    std::optional<LocalRatioStream> ratios;
    std::size_t qDone = 0;
    std::size_t edges = 0;
    double firstEdge = 0.0;
    bool ended = false;
};

// Reads what the stream's ratios and edges now allow: the joint's revolutions, the schedule, the
// guess of the joint from the first 64 revolutions (where the sums start), the revolutions of
// the sums; then lets the stream drop what no one reads again.
void GeometryEstimator::Impl::process()
{
    const std::size_t final = ratios->finalCount();
    while (nextSample < use) {
        const std::size_t from = sampledRevolution(nextSample, jointRevs, use) * N;
        if (from + N > final)
            break;
        const std::span<const double> q = ratios->ratios(from, N);
        for (std::size_t r = 0; r < N; ++r)
            rows[r * use + nextSample] = q[r];
        ++nextSample;
    }
    if (jointBig) {
        for (std::size_t i = qDone; i < final; ++i) {
            if (missAt[residue] == kNone && !(std::abs(ratios->q(i) - qj) < thr)) {
                missAt[residue] = i;
                missTime[residue] = ratios->edge(i);
            }
            if (++residue == N)
                residue = 0;
        }
    }
    qDone = final;
    if (!j0Known && (final >= 64 * N || ended)) {
        const std::size_t first = std::min(final, 64 * N);
        const JointEstimate guess =
            findJoint(ratios->ratios(0, first), 0, first, o.stripesPerRevolution, 64);
        startSums(guess.detected ? guess.residue : 0);
    }
    std::size_t keep = qDone;
    if (nextSample < use)
        keep = std::min(keep, sampledRevolution(nextSample, jointRevs, use) * N);
    if (!j0Known) {
        keep = 0;
    } else if (sums == Sums::Spectral) {
        const std::size_t have = ratios->edgeCount();
        for (; nextRev <= spectralRevs; ++nextRev) {
            const std::size_t e = j0 + nextRev * N;
            if (e + N > nInt || e + N >= have)
                break;
            addSpectralRevolution(ratios->edges(e - N, 2 * N + 1).data(), N, sum);
        }
        keep = std::min(keep, j0 + (nextRev - 1) * N);
    } else if (sums == Sums::PerRevolution) {
        const std::size_t have = ratios->edgeCount();
        for (; nextStart + N <= nInt && nextStart + N < have; nextStart += N, ++perRevs)
            addPerRevolution(ratios->edges(nextStart, N + 1).data(), N, sum);
        keep = std::min(keep, nextStart);
    }
    ratios->release(keep);
}

GeometryEstimator::GeometryEstimator(const PulseDecoderOptions &o, bool jointBig, double qj,
                                     std::size_t repairedEdges)
    : m(std::make_unique<Impl>(o, jointBig, qj, repairedEdges))
{}

GeometryEstimator::~GeometryEstimator() = default;

void GeometryEstimator::addWhole(std::span<const double> t, std::span<const double> q)
{
    Impl &d = *m;
    const std::size_t N = d.N;
    d.edges = t.size();
    d.firstEdge = t[0];
    d.ended = true;
    d.joint = findJoint(q, 0, d.nInt, d.o.stripesPerRevolution, 256);
    d.startSums(d.joint.detected ? d.joint.residue : 0);
    if (d.jointBig && d.joint.detected) {
        // Every joint occurrence must sit on the schedule.
        for (std::size_t i = d.j0; i < d.nInt; i += N)
            if (!(std::abs(q[i] - d.qj) < d.thr)) {
                d.missAt[d.j0] = i;
                d.missTime[d.j0] = t[i];
                break;
            }
    }
    if (d.sums == Sums::PerRevolution) {
        for (; d.nextStart + N <= d.nInt; d.nextStart += N, ++d.perRevs)
            addPerRevolution(&t[d.nextStart], N, d.sum);
    } else if (d.sums == Sums::Spectral) {
        for (; d.nextRev <= d.spectralRevs; ++d.nextRev) {
            const std::size_t e = d.j0 + d.nextRev * N;
            if (e + N > d.nInt)
                break;
            addSpectralRevolution(&t[e - N], N, d.sum);
        }
    }
}

void GeometryEstimator::setJointInterval(std::size_t j0)
{
    m->startSums(j0);
}

void GeometryEstimator::push(std::span<const double> t)
{
    if (t.empty())
        return;
    Impl &d = *m;
    if (!d.ratios)
        d.ratios.emplace(d.thr);
    if (d.edges == 0)
        d.firstEdge = t[0];
    d.edges += t.size();
    d.ratios->push(t);
    d.process();
}

void GeometryEstimator::finish()
{
    Impl &d = *m;
    if (!d.ratios)
        d.ratios.emplace(d.thr);
    d.ratios->finish();
    d.ended = true;
    d.process();
    if (d.nextSample == d.use && !d.rows.empty())
        d.joint = jointFromRows(d.rows, d.N, d.use, 0);
    d.ratios.reset();
}

bool GeometryEstimator::complete() const
{
    const Impl &d = *m;
    return d.edges == d.expectedEdges && d.nextSample == d.use && d.j0 == jointInterval();
}

std::size_t GeometryEstimator::edgeCount() const
{
    return m->edges;
}

std::size_t GeometryEstimator::jointInterval() const
{
    return m->joint.detected ? m->joint.residue : 0;
}

std::vector<double> GeometryEstimator::conclude(PulseDecodeResult &result, double firstEdge_s)
{
    const Impl &d = *m;
    const int N = d.o.stripesPerRevolution;
    const std::size_t nStripes = d.N;
    const PulseDecoderOptions &o = d.o;
    // --- 4. the joint (stripe 0) ---
    if (d.joint.detected) {
        result.jointFound = true;
        result.jointRelativeWidth = d.joint.ratio;
        if (d.jointBig && d.missAt[d.j0] != kNone)
            throw ComputationError("pulse train: the butt joint is missing from its place at " +
                                   edgeWhere(d.missAt[d.j0], d.missTime[d.j0]) +
                                   " (repaired numbering); the edge count between joints is "
                                   "wrong");
    } else {
        result.track.warnings.push_back(SignalWarning{
            -1, firstEdge_s,
            "pulse train: no butt joint recurring every " + std::to_string(N) +
                " intervals was found; stripe 0 is the first edge's stripe, so the angle origin "
                "(and order phases) refer to the first edge. If the tape has a joint, check "
                "pulses_per_rev"});
    }
    result.revolutions = static_cast<int>((d.nInt - d.j0) / nStripes);
    // --- 5. relative stripe widths: given, averaged per revolution, spectral or equal ---
    std::vector<double> g(nStripes, 1.0);
    if (o.geometry) {
        for (std::size_t s = 0; s < nStripes; ++s) {
            const double w = o.geometry->width_rad[s];
            if (!std::isfinite(w) || !(w > 0.0))
                throw InputError(InputLocation{{}, 0, 0, "geometry"},
                                 "stripe width " + std::to_string(s) + " is not positive");
            g[s] = w;
        }
    } else if (o.correction != StripeCorrection::None) {
        if (result.revolutions < o.minRevolutions)
            throw ComputationError("stripe geometry: " + std::to_string(result.revolutions) +
                                   " complete revolutions, at least " +
                                   std::to_string(o.minRevolutions) + " are needed to average");
        if (o.correction == StripeCorrection::PerRevolution) {
            for (std::size_t s = 0; s < nStripes; ++s)
                g[s] = d.sum[s] * static_cast<double>(N) / static_cast<double>(d.perRevs);
            result.track.warnings.push_back(SignalWarning{
                -1, firstEdge_s,
                "stripe geometry averaged per revolution: this also removes the "
                "revolution-synchronous (integer-order) part of the vibration averaged over "
                "the record; use it on a calibration record"});
        } else {
            SpectralGeometry sg =
                spectralGeometry(d.sum, d.spectralRevs, nStripes, protectedOrder(o));
            g = std::move(sg.g);
            result.stripeWidthStd = sg.sigma;
        }
    } else if (d.joint.detected) {
        g[0] = d.joint.ratio; // correction None: equal stripes, but the joint is too obvious
    }
    if (o.geometry || o.correction == StripeCorrection::PerRevolution) {
        result.stripeWidthStd = 0.0;
    } else if (o.correction == StripeCorrection::None) {
        result.stripeWidthStd = std::numeric_limits<double>::quiet_NaN();
    }
    return storeGeometry(g, firstEdge_s, N, result);
}

} // namespace detail

PulseGeometryPass::PulseGeometryPass(const PulseDecoderOptions &options,
                                     const PulseRepairSummary &repairs,
                                     std::optional<std::size_t> jointInterval)
    : m_options(options), m_repairs(repairs),
      m_estimator(std::make_unique<detail::GeometryEstimator>(
          options, repairs.jointBig, repairs.jointRatio, repairs.repairedEdges))
{
    if (jointInterval)
        m_estimator->setJointInterval(*jointInterval);
}

PulseGeometryPass::~PulseGeometryPass() = default;

void PulseGeometryPass::push(std::span<const double> repaired_s)
{
    if (!repaired_s.empty() && m_estimator->edgeCount() == 0)
        m_firstEdge = repaired_s.front();
    m_estimator->push(repaired_s);
}

void PulseGeometryPass::finish()
{
    m_estimator->finish();
}

void PulseGeometryPass::settle(const PulseRepairSummary &repairs)
{
    // Bit for bit: the estimator was made with the guess's width and length.
    m_guessHeld = m_guessHeld && repairs.repairedEdges == m_repairs.repairedEdges &&
                  repairs.jointBig == m_repairs.jointBig &&
                  std::bit_cast<std::uint64_t>(repairs.jointRatio) ==
                      std::bit_cast<std::uint64_t>(m_repairs.jointRatio);
    m_repairs = repairs;
}

bool PulseGeometryPass::complete() const
{
    return m_guessHeld && m_estimator->complete();
}

std::size_t PulseGeometryPass::jointInterval() const
{
    return m_estimator->jointInterval();
}

PulseDecodeResult PulseGeometryPass::result() const
{
    if (!complete())
        throw ComputationError("pulse geometry: the pass is not complete (a further pass with "
                               "the joint found is needed)");
    PulseDecodeResult result;
    result.missingEdgesInserted = m_repairs.missingEdgesInserted;
    result.extraEdgesRemoved = m_repairs.extraEdgesRemoved;
    result.track.warnings = m_repairs.warnings;
    (void)m_estimator->conclude(result, m_firstEdge);
    return result;
}

StripeAngles::StripeAngles(const StripeGeometry &geometry, std::size_t jointInterval)
{
    const std::size_t n = geometry.width_rad.size();
    m_start.resize(n);
    double acc = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
        m_start[s] = acc;
        acc += geometry.width_rad[s];
    }
    // Revolution of edge e: floor((e - j0) / N) + 1 when edges precede the first joint, so that
    // the first edge's angle lies in [0, 2 pi). Stripe and revolution counted, not divided.
    m_shift = jointInterval % n == 0 ? 0 : n - jointInterval % n;
    m_rev = m_shift / n;
    m_stripe = m_shift % n;
}

double StripeAngles::next()
{
    const double a = detail::kTwoPiAngle * static_cast<double>(m_rev) + m_start[m_stripe];
    if (++m_stripe == m_start.size()) {
        m_stripe = 0;
        ++m_rev;
    }
    return a;
}

double StripeAngles::at(std::size_t edge) const
{
    const std::size_t n = m_start.size();
    return detail::kTwoPiAngle * static_cast<double>((m_shift + edge) / n) +
           m_start[(m_shift + edge) % n];
}

} // namespace torsion::core
