#include <torsion/core/signal/PulseDecoder.h>

#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

namespace torsion::core {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::string fmt(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string where(std::size_t edge, double t)
{
    return "edge " + std::to_string(edge) + " (t = " + fmt(t) + " s)";
}

// The ratios q of the intervals to their local expectation: written once, so never zero-filled.
struct Ratios
{
    std::unique_ptr<double[]> data;
    std::size_t size = 0;
    std::size_t capacity = 0;

    void resize(std::size_t n)
    {
        if (n > capacity) {
            data = std::make_unique_for_overwrite<double[]>(n);
            capacity = n;
        }
        size = n;
    }
    [[nodiscard]] std::span<const double> view() const { return {data.get(), size}; }
};

// Ratio of every interval to its local expectation. Fast path: mean of the two intervals either
// side; where that is not clearly normal, or next to an odd interval, the median of the three
// either side (robust to one or two anomalies in the neighbourhood).
// Intervals are formed on the fly from the edge times (no interval array: fewer pages to touch
// on a 10^6-edge record). The fast path is one branch-free loop the compiler vectorises; the
// rare intervals that need the median are found by a scan afterwards (same values).
void localRatios(std::span<const double> edges, double threshold, Ratios &out)
{
    const std::size_t n = edges.size() - 1;
    auto d = [&](std::size_t i) { return edges[i + 1] - edges[i]; };
    out.resize(n);
    double *const q = out.data.get();
    auto median = [&](std::size_t i) {
        std::array<double, 6> v{};
        std::size_t m = 0;
        for (std::size_t k = 1; k <= 3; ++k) {
            if (i >= k)
                v[m++] = d(i - k);
            if (i + k < n)
                v[m++] = d(i + k);
        }
        for (std::size_t a = 1; a < m; ++a) // insertion sort of at most 6 values
            for (std::size_t b = a; b > 0 && v[b - 1] > v[b]; --b)
                std::swap(v[b - 1], v[b]);
        return m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
    };
    const double *const t = edges.data();
    for (std::size_t i = 2; i + 2 < n; ++i) {
        const double e = 0.25 * ((t[i - 1] - t[i - 2]) + (t[i] - t[i - 1]) + (t[i + 2] - t[i + 1]) +
                                 (t[i + 3] - t[i + 2]));
        q[i] = (t[i + 1] - t[i]) / e;
    }
    // The record's first and last two intervals have no neighbours on one side.
    for (std::size_t i = 0; i < std::min<std::size_t>(2, n); ++i)
        q[i] = d(i) / median(i);
    for (std::size_t i = std::max<std::size_t>(2, n - std::min<std::size_t>(2, n)); i < n; ++i)
        q[i] = d(i) / median(i);
    for (std::size_t i = 2; i + 2 < n; ++i)
        if (std::abs(q[i] - 1.0) > 0.5 * threshold)
            q[i] = d(i) / median(i);
    // Next to an odd interval the fast path may have been fooled: redo with the median.
    for (std::size_t i = 0; i < n; ++i) {
        if (std::abs(q[i] - 1.0) <= threshold)
            continue;
        const std::size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(n - 1, i + 3);
        for (std::size_t k = lo; k <= hi; ++k)
            if (k != i && std::abs(q[k] - 1.0) <= threshold)
                q[k] = d(k) / median(k);
    }
}

struct JointEstimate
{
    bool detected = false;
    std::size_t residue = 0; ///< interval index mod N of the joint
    double ratio = 1.0;      ///< q of the joint interval
};

// Residue class (mod N) whose median ratio deviates most from 1, over up to `maxRevs`
// revolutions spread across the record; a joint when it stands out of the other residues.
JointEstimate findJoint(std::span<const double> q, std::size_t firstInterval, std::size_t intervals,
                        int N, std::size_t maxRevs)
{
    JointEstimate j;
    const auto nStripes = static_cast<std::size_t>(N);
    const std::size_t revs = intervals / nStripes;
    if (revs < 2)
        return j;
    const std::size_t use = std::min(revs, maxRevs);
    // The chosen revolutions read one after the other (whole cache lines), each residue's
    // values gathered into a row of its own; the median of a row does not depend on the order.
    std::vector<double> rows(nStripes * use);
    for (std::size_t k = 0; k < use; ++k) {
        const std::size_t rev = use == revs ? k : k * revs / use;
        const double *revolution = q.data() + firstInterval + rev * nStripes;
        for (std::size_t r = 0; r < nStripes; ++r)
            rows[r * use + k] = revolution[r];
    }
    std::vector<double> med(nStripes);
    for (std::size_t r = 0; r < nStripes; ++r) {
        const auto row = rows.begin() + static_cast<std::ptrdiff_t>(r * use);
        std::nth_element(row, row + static_cast<std::ptrdiff_t>(use / 2),
                         row + static_cast<std::ptrdiff_t>(use));
        med[r] = row[static_cast<std::ptrdiff_t>(use / 2)];
    }
    std::size_t best = 0;
    for (std::size_t r = 1; r < med.size(); ++r)
        if (std::abs(med[r] - 1.0) > std::abs(med[best] - 1.0))
            best = r;
    std::vector<double> dev;
    for (std::size_t r = 0; r < med.size(); ++r)
        if (r != best)
            dev.push_back(std::abs(med[r] - 1.0));
    std::nth_element(dev.begin(), dev.begin() + static_cast<std::ptrdiff_t>(dev.size() / 2),
                     dev.end());
    const double typical = dev[dev.size() / 2];
    const double jump = std::abs(med[best] - 1.0);
    j.detected = jump > 0.03 && jump > 8.0 * typical;
    j.residue = (best + firstInterval) % static_cast<std::size_t>(N);
    j.ratio = med[best];
    return j;
}

// Stripe order below which width patterns are left alone (vibration band), see the header.
std::size_t protectedOrder(const PulseDecoderOptions &o)
{
    const auto n = static_cast<std::size_t>(o.stripesPerRevolution);
    std::size_t p = o.protectedOrder > 0 ? static_cast<std::size_t>(o.protectedOrder)
                                         : std::max<std::size_t>(24, n / 4);
    return std::min(p, n / 2 - 2);
}

// Relative stripe widths (mean 1) by the spectral method of the header: per-revolution
// averaged width ratios against a quadratic (constant-acceleration) timing model through three
// consecutive revolution marks; the joint as a single delta estimated from the stripe orders
// above `keep`; of everything else only the orders above `keep` are taken as tape errors.
struct SpectralGeometry
{
    std::vector<double> g; ///< relative widths, mean 1
    double sigma = 0.0;    ///< relative std of the random stripe errors (from orders > keep)
};

SpectralGeometry spectralGeometry(const std::vector<double> &t, std::size_t j0, std::size_t N,
                                  std::size_t keep)
{
    const std::size_t nInt = t.size() - 1;
    std::vector<double> sum(N, 0.0);
    // Revolutions r = 1 .. R-2 need the marks r-1, r, r+1; use an even count so that half-order
    // vibration (alternating sign per revolution) cancels in the average.
    const std::size_t marks = (nInt - j0) / N + 1; // revolution marks at j0 + k N
    std::size_t revs = marks >= 3 ? marks - 2 : 0;
    if (revs > 1 && revs % 2 == 1)
        --revs;
    const double invN = 1.0 / static_cast<double>(N);
    for (std::size_t r = 1; r <= revs; ++r) {
        const std::size_t e = j0 + r * N;
        if (e + N > nInt)
            break;
        const double tm = t[e - N], t0 = t[e], tp = t[e + N];
        const double b = 0.5 * (tp - tm), c = 0.5 * (tp - 2.0 * t0 + tm);
        for (std::size_t s = 0; s < N; ++s) {
            const double expected = b * invN + c * static_cast<double>(2 * s + 1) * invN * invN;
            sum[s] += (t[e + s + 1] - t[e + s]) / expected;
        }
    }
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

void validateDecoderInput(std::span<const double> edges_s, const PulseDecoderOptions &o)
{
    const int N = o.stripesPerRevolution;
    if (N < 4)
        throw InputError(InputLocation{{}, 0, 0, "pulses_per_rev"},
                         "expected at least 4 stripes per revolution, found " + std::to_string(N));
    if (!(o.oddIntervalThreshold > 0.05 && o.oddIntervalThreshold < 0.45))
        throw InputError(InputLocation{{}, 0, 0, "oddIntervalThreshold"},
                         "expected a threshold between 0.05 and 0.45");
    if (o.protectedOrder < 0 || (o.protectedOrder > 0 && 2 * o.protectedOrder + 4 > N))
        throw InputError(InputLocation{{}, 0, 0, "protectedOrder"},
                         "expected 0 (automatic) or 0 < protectedOrder <= stripes / 2 - 2");
    if (o.geometry && o.geometry->width_rad.size() != static_cast<std::size_t>(N))
        throw InputError(InputLocation{{}, 0, 0, "geometry"},
                         "the given stripe geometry has " +
                             std::to_string(o.geometry->width_rad.size()) + " stripes, expected " +
                             std::to_string(N));
    detail::requireIncreasing(edges_s, "edges_s");
    const std::size_t nStripes = static_cast<std::size_t>(N);
    if (edges_s.size() < 3 * nStripes + 1)
        throw InputError(InputLocation{{}, 0, 0, "edges_s"},
                         std::to_string(edges_s.size()) +
                             " edges are fewer than 3 revolutions of " + std::to_string(N) +
                             " stripes");
}

// Step 3 of decodePulses: walks the raw intervals with their ratios q to the local expectation
// and returns the repaired edge times (missing edges inserted, extra edges dropped); counts and
// warnings go into `result`. `jointBig` / `qj`: the joint is itself an odd interval of ratio qj.
std::vector<double> repairEdges(std::span<const double> edges_s, std::span<const double> q,
                                const PulseDecoderOptions &o, bool jointBig, double qj,
                                PulseDecodeResult &result)
{
    const double thr = o.oddIntervalThreshold;
    const std::size_t nStripes = static_cast<std::size_t>(o.stripesPerRevolution);
    const std::size_t nRaw = edges_s.size() - 1; // raw intervals
    auto d = [&](std::size_t i) { return edges_s[i + 1] - edges_s[i]; };
    std::vector<SignalWarning> &warnings = result.track.warnings;
    std::vector<double> t;
    t.reserve(edges_s.size() + 16);
    t.push_back(edges_s[0]);
    std::size_t repairs = 0;
    const std::size_t maxRepairs =
        static_cast<std::size_t>(o.maxRepairFraction * static_cast<double>(edges_s.size())) + 2;
    auto countRepair = [&](std::size_t edge) {
        if (++repairs > maxRepairs)
            throw ComputationError(
                "pulse train: more than " + std::to_string(maxRepairs) +
                " edges need repair (the last at " + where(edge, edges_s[edge]) +
                "); this is not a tape signal with a few glitches: check the sensor, the "
                "trigger level and pulses_per_rev");
    };
    auto isOdd = [&](std::size_t i) { return std::abs(q[i] - 1.0) > thr; };
    auto jointLike = [&](double r) { return jointBig && std::abs(r - qj) < 0.5 * thr; };
    // Raw index of the next joint-like odd interval after i (or npos).
    auto nextJointRaw = [&](std::size_t i) {
        for (std::size_t k = i + 1; k < q.size() && k < i + 2 * nStripes + 2; ++k)
            if (isOdd(k) && jointLike(q[k]))
                return k;
        return std::string::npos;
    };
    for (std::size_t i = 0; i < nRaw; ++i) {
        // Normal intervals (and the joint) keep their edges: copied a run at a time.
        std::size_t runEnd = i;
        while (runEnd < nRaw && (!isOdd(runEnd) || jointLike(q[runEnd])))
            ++runEnd;
        if (runEnd > i) {
            t.insert(t.end(), edges_s.begin() + static_cast<std::ptrdiff_t>(i + 1),
                     edges_s.begin() + static_cast<std::ptrdiff_t>(runEnd + 1));
            i = runEnd - 1;
            continue;
        }
        const double r = q[i];
        const double m = std::round(r);
        if (m >= 2.0 && m <= 4.0 && std::abs(r - m) < thr) {
            // (m - 1) missing edges of normal stripes: equal splits.
            const auto missing = static_cast<int>(m) - 1;
            for (int k = 1; k <= missing; ++k)
                t.push_back(edges_s[i] + d(i) * k / m);
            t.push_back(edges_s[i + 1]);
            for (int k = 0; k < missing; ++k)
                countRepair(i + 1);
            result.missingEdgesInserted += missing;
            warnings.push_back(SignalWarning{
                static_cast<std::int64_t>(i + 1), edges_s[i],
                "pulse train: " + std::to_string(missing) + " missing edge(s) inserted after " +
                    where(i, edges_s[i]) + " (interval " + fmt(r) + " x the local one)"});
            continue;
        }
        if (jointBig && std::abs(r - (1.0 + qj)) < thr) {
            // A missing edge next to the joint: which part comes first follows from the next
            // joint's distance (N - 1 raw intervals if the joint is the first part, N if second).
            const std::size_t nj = nextJointRaw(i);
            double frac;
            if (nj != std::string::npos && nj - i == nStripes - 1)
                frac = qj / (1.0 + qj);
            else if (nj != std::string::npos && nj - i == nStripes)
                frac = 1.0 / (1.0 + qj);
            else
                throw ComputationError("pulse train: interval after " + where(i, edges_s[i]) +
                                       " looks like the butt joint merged with a neighbour, but "
                                       "the next joint is not where the tape says it must be");
            t.push_back(edges_s[i] + frac * d(i));
            t.push_back(edges_s[i + 1]);
            countRepair(i + 1);
            ++result.missingEdgesInserted;
            warnings.push_back(
                SignalWarning{static_cast<std::int64_t>(i + 1), edges_s[i],
                              "pulse train: missing edge next to the butt joint inserted after " +
                                  where(i, edges_s[i])});
            continue;
        }
        if (i + 1 < nRaw && isOdd(i + 1)) {
            const double sum = r + q[i + 1];
            if (std::abs(sum - 1.0) < thr || jointLike(sum)) {
                // Spurious edge i + 1 splitting one stripe: drop it.
                t.push_back(edges_s[i + 2]);
                countRepair(i + 1);
                ++result.extraEdgesRemoved;
                warnings.push_back(SignalWarning{
                    static_cast<std::int64_t>(i + 1), edges_s[i + 1],
                    "pulse train: extra edge removed at " + where(i + 1, edges_s[i + 1]) +
                        " (it split one stripe into " + fmt(r) + " + " + fmt(q[i + 1]) + ")"});
                ++i;
                continue;
            }
        }
        throw ComputationError("pulse train: the interval after " + where(i, edges_s[i]) + " is " +
                               fmt(r) +
                               " x the local interval and cannot be explained by the butt joint, "
                               "a missing edge or an extra edge");
    }
    return t;
}

// Step 4 of decodePulses: the joint (stripe 0) on the repaired train `t`; `q` is the ratio
// buffer, refilled here. Returns the joint estimate; fills result.jointFound and
// jointRelativeWidth, or warns that there is no joint.
JointEstimate locateJoint(const std::vector<double> &t, Ratios &ratios,
                          const PulseDecoderOptions &o, bool jointBig, double qj,
                          PulseDecodeResult &result)
{
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
    const double thr = o.oddIntervalThreshold;
    const std::size_t nInt = t.size() - 1;
    // Unrepaired, the train is the raw one and its ratios are those already at hand.
    if (result.missingEdgesInserted > 0 || result.extraEdgesRemoved > 0)
        localRatios(t, thr, ratios); // reuses the buffer
    const std::span<const double> q = ratios.view();
    const JointEstimate joint = findJoint(q, 0, nInt, N, 256);
    if (joint.detected) {
        const std::size_t j0 = joint.residue;
        result.jointFound = true;
        result.jointRelativeWidth = joint.ratio;
        if (jointBig) {
            // Consistency: every joint occurrence must sit on the schedule.
            for (std::size_t i = j0; i < nInt; i += nStripes)
                if (!(std::abs(q[i] - qj) < thr))
                    throw ComputationError(
                        "pulse train: the butt joint is missing from its place at " +
                        where(i, t[i]) +
                        " (repaired numbering); the edge count between joints is wrong");
        }
    } else {
        result.track.warnings.push_back(SignalWarning{
            -1, t[0],
            "pulse train: no butt joint recurring every " + std::to_string(N) +
                " intervals was found; stripe 0 is the first edge's stripe, so the angle origin "
                "(and order phases) refer to the first edge. If the tape has a joint, check "
                "pulses_per_rev"});
    }
    return joint;
}

// Step 5 of decodePulses: relative stripe widths (given, averaged per revolution, spectral or
// equal) on the repaired train `t` with the joint at interval j0; sets result.stripeWidthStd.
std::vector<double> relativeStripeWidths(const std::vector<double> &t, std::size_t j0,
                                         const JointEstimate &joint, const PulseDecoderOptions &o,
                                         PulseDecodeResult &result)
{
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
    const std::size_t nInt = t.size() - 1;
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
            std::vector<double> sum(nStripes, 0.0);
            std::size_t revs = 0;
            for (std::size_t start = j0; start + nStripes <= nInt; start += nStripes, ++revs) {
                const double T = t[start + nStripes] - t[start];
                for (std::size_t s = 0; s < nStripes; ++s)
                    sum[s] += (t[start + s + 1] - t[start + s]) / T;
            }
            for (std::size_t s = 0; s < nStripes; ++s)
                g[s] = sum[s] * static_cast<double>(N) / static_cast<double>(revs);
            result.track.warnings.push_back(SignalWarning{
                -1, t[0],
                "stripe geometry averaged per revolution: this also removes the "
                "revolution-synchronous (integer-order) part of the vibration averaged over "
                "the record; use it on a calibration record"});
        } else {
            SpectralGeometry sg = spectralGeometry(t, j0, nStripes, protectedOrder(o));
            g = std::move(sg.g);
            result.stripeWidthStd = sg.sigma;
        }
    } else if (joint.detected) {
        g[0] = joint.ratio; // correction None: equal stripes, but the joint is too obvious
    }
    if (o.geometry || o.correction == StripeCorrection::PerRevolution) {
        result.stripeWidthStd = 0.0;
    } else if (o.correction == StripeCorrection::None) {
        result.stripeWidthStd = std::numeric_limits<double>::quiet_NaN();
    }
    return g;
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
            "stripe widths scatter by " + fmt(100.0 * result.stripeWidthStd) +
                " %; the slowly varying part of that scatter cannot be told apart from a "
                "vibration that repeats every revolution, so integer orders n carry a tape "
                "uncertainty of about " +
                fmt(result.tapeGeometryStdErr_rad(1.0)) +
                " / n rad (per component); half orders are not affected. Only a tape geometry "
                "measured on a motored (non-firing) record removes it, and this version cannot "
                "apply one to a run yet"});

    result.track.tapeStripesPerRevolution = N;
    result.track.tapeStdErrOrder1_rad =
        std::isfinite(result.stripeWidthStd) ? result.tapeGeometryStdErr_rad(1.0) : 0.0;
    return startAngle;
}

} // namespace

double PulseDecodeResult::tapeGeometryStdErr_rad(double order) const
{
    const auto n = static_cast<double>(geometry.width_rad.size());
    if (!(order > 0.0) || std::abs(order - std::round(order)) > 1e-9 || !(order < 0.5 * n))
        return 0.0;
    return std::sqrt(2.0) * stripeWidthStd / (order * std::sqrt(n));
}

PulseDecodeResult decodePulses(std::span<const double> edges_s, const PulseDecoderOptions &o)
{
    validateDecoderInput(edges_s, o);
    const int N = o.stripesPerRevolution;
    const std::size_t nStripes = static_cast<std::size_t>(N);
    const double thr = o.oddIntervalThreshold;

    PulseDecodeResult result;

    // --- 1. ratios to the local expectation on the raw train ---------------------------------
    const std::size_t nRaw = edges_s.size() - 1; // raw intervals
    Ratios q;
    localRatios(edges_s, thr, q);

    // --- 2. the joint's relative width (robust: residue medians over the first revolutions) ---
    const JointEstimate rawJoint =
        findJoint(q.view(), 0, std::min<std::size_t>(nRaw, 64 * nStripes), N, 64);
    const bool jointBig = rawJoint.detected && std::abs(rawJoint.ratio - 1.0) > thr;
    const double qj = rawJoint.ratio;

    // --- 3. repair walk ---------------------------------------------------------------------
    std::vector<double> t = repairEdges(edges_s, q.view(), o, jointBig, qj, result);
    if (t.size() < 3 * nStripes + 1)
        throw ComputationError("pulse train: fewer than 3 revolutions left after repairs");

    // --- 4. the joint (stripe 0) on the repaired train --------------------------------------
    const std::size_t nInt = t.size() - 1;
    const JointEstimate joint = locateJoint(t, q, o, jointBig, qj, result);
    const std::size_t j0 = joint.detected ? joint.residue : 0;
    result.revolutions = static_cast<int>((nInt - j0) / nStripes);

    // --- 5. stripe geometry -------------------------------------------------------------------
    const std::vector<double> g = relativeStripeWidths(t, j0, joint, o, result);
    const std::vector<double> startAngle = storeGeometry(g, t[0], N, result);
    q = {}; // no longer needed: the angles below can take its memory

    // --- 6. angle at every edge -------------------------------------------------------------
    result.track.time_s = std::move(t);
    // Revolution of edge e: floor((e - j0) / N) + 1 when edges precede the first joint, so that
    // the first edge's angle lies in [0, 2 pi). Stripe and revolution counted, not divided.
    const std::size_t shift = j0 % nStripes == 0 ? 0 : nStripes - j0 % nStripes;
    std::vector<double> &angle = result.track.angle_rad;
    angle.reserve(result.track.time_s.size());
    std::size_t rev = shift / nStripes, stripe = shift % nStripes;
    for (std::size_t e = 0; e < result.track.time_s.size(); ++e) {
        angle.push_back(kTwoPi * static_cast<double>(rev) + startAngle[stripe]);
        if (++stripe == nStripes) {
            stripe = 0;
            ++rev;
        }
    }
    return result;
}

} // namespace torsion::core
