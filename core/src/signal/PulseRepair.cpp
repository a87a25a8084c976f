// Steps 1-3 of the pulse decoder (PulseDecoder.h) on a record at hand or streamed in pieces: the
// interval ratios (LocalRatioStream), the joint over the first revolutions and the repair walk
// (PulseRepairPass). One code path for both: the whole record is a stream that has ended.
#include <torsion/core/signal/PulseRepairPass.h>

#include "PulseRepair.h"
#include "SignalDetail.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

namespace torsion::core {

namespace detail {

std::string formatNumber(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string edgeWhere(std::size_t edge, double t)
{
    return "edge " + std::to_string(edge) + " (t = " + formatNumber(t) + " s)";
}

std::string tooManyRepairsMessage(std::size_t maxRepairs, const RepairSite &site)
{
    return "pulse train: more than " + std::to_string(maxRepairs) +
           " edges need repair (the last at " + edgeWhere(site.edge, site.time_s) +
           "); this is not a tape signal with a few glitches: check the sensor, the trigger "
           "level and pulses_per_rev";
}

namespace {

constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();

// The ratio arithmetic over a window of the record: edge k is t[k - base], the ratio of interval
// i is q[i - base]; n is the record's number of intervals, kUnknown while it is streaming (the
// callers then only ask for intervals whose neighbourhood has arrived, so n is never needed).
struct RatioKernel
{
    const double *t;
    double *q;
    std::size_t base;
    std::size_t n;
    double threshold;

    [[nodiscard]] double d(std::size_t i) const { return t[i - base + 1] - t[i - base]; }

    // Median of the three intervals either side (fewer at the ends of the record).
    [[nodiscard]] double median(std::size_t i) const
    {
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
    }

    // Ratios of intervals [from, to) from their neighbourhood. Fast path: mean of the two
    // intervals either side, one branch-free loop the compiler vectorises; the record's first
    // and last two intervals (no neighbours on one side) and the intervals that are not clearly
    // normal by the fast path get the median instead. Intervals are formed on the fly from the
    // edge times (no interval array: fewer pages to touch).
    void neighbourhood(std::size_t from, std::size_t to) const
    {
        const std::size_t fastFrom = std::clamp<std::size_t>(2, from, to);
        const std::size_t fastTo =
            std::clamp<std::size_t>(n == kUnknown ? to : (n >= 2 ? n - 2 : 0), fastFrom, to);
        for (std::size_t i = from; i < fastFrom; ++i)
            q[i - base] = d(i) / median(i);
        const double *const e = t;
        double *const r = q;
        for (std::size_t j = fastFrom - base; j < fastTo - base; ++j) {
            const double mean = 0.25 * ((e[j - 1] - e[j - 2]) + (e[j] - e[j - 1]) +
                                        (e[j + 2] - e[j + 1]) + (e[j + 3] - e[j + 2]));
            r[j] = (e[j + 1] - e[j]) / mean;
        }
        for (std::size_t i = fastTo; i < to; ++i)
            q[i - base] = d(i) / median(i);
        for (std::size_t i = fastFrom; i < fastTo; ++i)
            if (std::abs(q[i - base] - 1.0) > 0.5 * threshold)
                q[i - base] = d(i) / median(i);
    }

    // Next to an odd interval the fast path may have been fooled: redo its neighbours within 3
    // with the median. Sequential, in interval order: a redone neighbour may turn odd and be
    // looked at in turn, exactly as on the whole record.
    void nextToOdd(std::size_t from, std::size_t to) const
    {
        for (std::size_t i = from; i < to; ++i) {
            if (std::abs(q[i - base] - 1.0) <= threshold)
                continue;
            const std::size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(n - 1, i + 3);
            for (std::size_t k = lo; k <= hi; ++k)
                if (k != i && std::abs(q[k - base] - 1.0) <= threshold)
                    q[k - base] = d(k) / median(k);
        }
    }
};

} // namespace

LocalRatioStream::LocalRatioStream(double threshold) : m_threshold(threshold), m_owned(true) {}

LocalRatioStream::LocalRatioStream(std::span<const double> edges, double threshold)
    : m_threshold(threshold), m_owned(false), m_finished(true), m_edges(edges.size())
{
    const std::size_t n = edges.empty() ? 0 : edges.size() - 1;
    // Written once, so never zero-filled.
    m_borrowedQ = std::make_unique_for_overwrite<double[]>(std::max<std::size_t>(n, 1));
    m_t = edges.data();
    m_q = m_borrowedQ.get();
    const RatioKernel k{m_t, m_q, 0, n, m_threshold};
    k.neighbourhood(0, n);
    k.nextToOdd(0, n);
    m_phase1 = m_fixed = m_final = n;
}

void LocalRatioStream::repoint()
{
    m_t = m_ownEdges.data();
    m_q = m_ownQ.data();
}

void LocalRatioStream::push(std::span<const double> edges)
{
    if (edges.empty())
        return;
    m_ownEdges.insert(m_ownEdges.end(), edges.begin(), edges.end());
    m_ownQ.resize(m_ownEdges.size());
    repoint();
    m_edges += edges.size();
    // The neighbourhood of interval i reaches edge i + 4; the odd-neighbour check of i reaches
    // ratio i + 3, which is final three checks later.
    const std::size_t phase1End = m_edges >= 5 ? m_edges - 4 : 0;
    advance(phase1End, phase1End >= 3 ? phase1End - 3 : 0);
    m_final = m_fixed >= 3 ? m_fixed - 3 : 0;
}

void LocalRatioStream::finish()
{
    if (m_finished)
        return;
    m_finished = true;
    const std::size_t n = m_edges == 0 ? 0 : m_edges - 1;
    advance(n, n);
    m_final = n;
}

void LocalRatioStream::advance(std::size_t phase1End, std::size_t fixEnd)
{
    const std::size_t n = m_finished ? (m_edges == 0 ? 0 : m_edges - 1) : kUnknown;
    const RatioKernel k{m_t, m_q, m_base, n, m_threshold};
    if (phase1End > m_phase1)
        k.neighbourhood(m_phase1, phase1End);
    m_phase1 = std::max(m_phase1, phase1End);
    if (fixEnd > m_fixed)
        k.nextToOdd(m_fixed, fixEnd);
    m_fixed = std::max(m_fixed, fixEnd);
}

void LocalRatioStream::release(std::size_t index)
{
    if (!m_owned)
        return;
    // Still needed: the neighbourhoods of the intervals not done yet (3 edges back) and the
    // medians of the odd-neighbour checks to come (6 edges back).
    const std::size_t keep =
        std::min({index, m_phase1 >= 3 ? m_phase1 - 3 : 0, m_fixed >= 6 ? m_fixed - 6 : 0});
    if (keep <= m_base)
        return;
    const std::size_t drop = keep - m_base;
    // Moved down in large steps only: a window of a few revolutions stays, its copy is cheap.
    if (drop < (1u << 16) || drop < m_ownEdges.size() / 2)
        return;
    m_ownEdges.erase(m_ownEdges.begin(), m_ownEdges.begin() + static_cast<std::ptrdiff_t>(drop));
    m_ownQ.erase(m_ownQ.begin(), m_ownQ.begin() + static_cast<std::ptrdiff_t>(drop));
    m_base = keep;
    repoint();
}

JointEstimate findJoint(std::span<const double> q, std::size_t firstInterval, std::size_t intervals,
                        int N, std::size_t maxRevs)
{
    const auto nStripes = static_cast<std::size_t>(N);
    const std::size_t revs = intervals / nStripes;
    if (revs < 2)
        return {};
    const std::size_t use = std::min(revs, maxRevs);
    // The chosen revolutions read one after the other (whole cache lines), each residue's
    // values gathered into a row of its own; the median of a row does not depend on the order.
    std::vector<double> rows(nStripes * use);
    for (std::size_t k = 0; k < use; ++k) {
        const double *revolution =
            q.data() + firstInterval + sampledRevolution(k, revs, use) * nStripes;
        for (std::size_t r = 0; r < nStripes; ++r)
            rows[r * use + k] = revolution[r];
    }
    return jointFromRows(rows, nStripes, use, firstInterval);
}

JointEstimate jointFromRows(std::vector<double> &rows, std::size_t nStripes, std::size_t use,
                            std::size_t firstInterval)
{
    JointEstimate j;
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
    j.residue = (best + firstInterval) % nStripes;
    j.ratio = med[best];
    return j;
}

} // namespace detail

namespace {

using detail::edgeWhere;
using detail::formatNumber;
using detail::RepairSite;

void validateOptions(const PulseDecoderOptions &o)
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
}

void requireRevolutions(std::size_t edges, int N)
{
    if (edges < 3 * static_cast<std::size_t>(N) + 1)
        throw InputError(InputLocation{{}, 0, 0, "edges_s"},
                         std::to_string(edges) + " edges are fewer than 3 revolutions of " +
                             std::to_string(N) + " stripes");
}

std::size_t repairBudget(const PulseDecoderOptions &o, std::size_t edges)
{
    return static_cast<std::size_t>(o.maxRepairFraction * static_cast<double>(edges)) + 2;
}

} // namespace

struct PulseRepairPass::Impl
{
    Impl(const PulseDecoderOptions &options, std::size_t totalEdges, std::size_t edgesAtMost)
        : o(options), nStripes(static_cast<std::size_t>(options.stripesPerRevolution)),
          thr(options.oddIntervalThreshold), ratios(options.oddIntervalThreshold),
          expectedEdges(totalEdges), budgetKnown(totalEdges > 0),
          maxRepairs(totalEdges > 0 ? repairBudget(options, totalEdges) : 0),
          maxRepairsAtMost(edgesAtMost > 0 ? repairBudget(options, edgesAtMost)
                                           : std::numeric_limits<std::size_t>::max())
    {}
    Impl(std::span<const double> edges, const PulseDecoderOptions &options)
        : o(options), nStripes(static_cast<std::size_t>(options.stripesPerRevolution)),
          thr(options.oddIntervalThreshold), ratios(edges, options.oddIntervalThreshold),
          expectedEdges(edges.size()), budgetKnown(true),
          maxRepairs(repairBudget(options, edges.size())), edgeCount(edges.size()), whole(true),
          verbatim(true)
    {}

    void walk();
    void walkOdd(std::size_t i);
    void countRepair(std::size_t edge);
    /// Raw edges kept as they are: copied, unless the whole record is still its own repaired
    /// train (then only counted).
    void keep(std::span<const double> raw)
    {
        if (!verbatim)
            out.insert(out.end(), raw.begin(), raw.end());
        summary.repairedEdges += raw.size();
    }
    /// An edge of a repair (or a raw edge after one): the repaired train is a train of its own
    /// from here on, so the whole record's edges kept so far are copied into it first.
    void emit(double t)
    {
        if (verbatim) {
            out.reserve(edgeCount + 16);
            const std::span<const double> before = ratios.edges(0, summary.repairedEdges);
            out.assign(before.begin(), before.end());
            verbatim = false;
        }
        out.push_back(t);
        ++summary.repairedEdges;
    }
    [[nodiscard]] bool isOdd(std::size_t i) const { return std::abs(ratios.q(i) - 1.0) > thr; }
    [[nodiscard]] bool jointLike(double r) const
    {
        return jointBig && std::abs(r - qj) < 0.5 * thr;
    }
    void checkRepairedLength() const
    {
        if (summary.repairedEdges < 3 * nStripes + 1)
            throw ComputationError("pulse train: fewer than 3 revolutions left after repairs");
    }

    PulseDecoderOptions o;
    std::size_t nStripes;
    double thr;
    detail::LocalRatioStream ratios;
    std::size_t expectedEdges;
    bool budgetKnown;
    std::size_t maxRepairs;
    std::size_t maxRepairsAtMost = std::numeric_limits<std::size_t>::max();
    std::size_t edgeCount = 0;
    bool whole = false; ///< the whole record at hand
    /// The whole record at hand, nothing repaired so far: `out` stays empty, the repaired train
    /// is the record's first summary.repairedEdges edges.
    bool verbatim = false;
    double lastEdge = -std::numeric_limits<double>::infinity();
    std::size_t repairs = 0;
    std::vector<RepairSite> sites; ///< every repair while the budget is not known
    bool jointKnown = false;
    bool jointBig = false;
    double qj = 1.0;
    std::size_t next = 0; ///< next raw interval of the walk
    bool stopped = false; ///< the walk stopped (error kept, or surely over the budget)
    std::exception_ptr pending;
    std::vector<double> out;
    PulseRepairSummary summary;
};

void PulseRepairPass::Impl::countRepair(std::size_t edge)
{
    ++repairs;
    const RepairSite site{edge, ratios.edge(edge)};
    if (budgetKnown) {
        if (repairs > maxRepairs)
            throw ComputationError(detail::tooManyRepairsMessage(maxRepairs, site));
        return;
    }
    sites.push_back(site);
    if (repairs > maxRepairsAtMost)
        stopped = true; // over the budget whatever the record's length
}

// Walks the raw intervals whose ratios are final: normal intervals (and the joint) keep their
// edges, every other odd interval is explained as a missing or an extra edge (PulseDecoder.h,
// step 3). A stream waits for the ratios 2 N + 2 intervals ahead (the next joint's place).
void PulseRepairPass::Impl::walk()
{
    const bool ended = ratios.finished();
    const std::size_t avail = ratios.finalCount();
    if (!jointKnown) {
        // The joint's relative width (robust: residue medians over the first revolutions).
        const std::size_t first = 64 * nStripes;
        if (!ended && avail < first)
            return;
        const std::size_t intervals = std::min(avail, first);
        const detail::JointEstimate raw = detail::findJoint(ratios.ratios(0, intervals), 0,
                                                            intervals, o.stripesPerRevolution, 64);
        jointKnown = true;
        jointBig = raw.detected && std::abs(raw.ratio - 1.0) > thr;
        qj = raw.ratio;
        summary.jointBig = jointBig;
        summary.jointRatio = qj;
        keep(ratios.edges(0, 1));
    }
    const std::size_t lookahead = 2 * nStripes + 2;
    while (next < avail && !stopped) {
        const std::size_t i = next;
        if (!ended && i + lookahead > avail)
            break;
        // Normal intervals (and the joint) keep their edges: copied a run at a time.
        std::size_t runEnd = i;
        while (runEnd < avail && (!isOdd(runEnd) || jointLike(ratios.q(runEnd))))
            ++runEnd;
        if (runEnd > i) {
            keep(ratios.edges(i + 1, runEnd - i));
            next = runEnd;
            continue;
        }
        walkOdd(i);
    }
    ratios.release(next);
}

// One odd interval i that is not the joint: sets `next` past what it explained, or throws.
void PulseRepairPass::Impl::walkOdd(std::size_t i)
{
    const std::size_t nRaw = ratios.finished() ? ratios.finalCount() : ratios.finalCount() + 1;
    std::vector<SignalWarning> &warnings = summary.warnings;
    const double ti = ratios.edge(i), ti1 = ratios.edge(i + 1);
    const double di = ti1 - ti;
    const double r = ratios.q(i);
    const double spans = std::round(r); // normal intervals it spans
    next = i + 1;
    if (spans >= 2.0 && spans <= 4.0 && std::abs(r - spans) < thr) {
        // (spans - 1) missing edges of normal stripes: equal splits.
        const auto missing = static_cast<int>(spans) - 1;
        for (int k = 1; k <= missing; ++k)
            emit(ti + di * k / spans);
        emit(ti1);
        for (int k = 0; k < missing; ++k)
            countRepair(i + 1);
        summary.missingEdgesInserted += missing;
        warnings.push_back(SignalWarning{
            static_cast<std::int64_t>(i + 1), ti,
            "pulse train: " + std::to_string(missing) + " missing edge(s) inserted after " +
                edgeWhere(i, ti) + " (interval " + formatNumber(r) + " x the local one)"});
        return;
    }
    if (jointBig && std::abs(r - (1.0 + qj)) < thr) {
        // A missing edge next to the joint: which part comes first follows from the next
        // joint's distance (N - 1 raw intervals if the joint is the first part, N if second).
        std::size_t nj = std::string::npos;
        for (std::size_t k = i + 1; k < std::min(nRaw, i + 2 * nStripes + 2); ++k)
            if (isOdd(k) && jointLike(ratios.q(k))) {
                nj = k;
                break;
            }
        double frac;
        if (nj != std::string::npos && nj - i == nStripes - 1)
            frac = qj / (1.0 + qj);
        else if (nj != std::string::npos && nj - i == nStripes)
            frac = 1.0 / (1.0 + qj);
        else
            throw ComputationError("pulse train: interval after " + edgeWhere(i, ti) +
                                   " looks like the butt joint merged with a neighbour, but the "
                                   "next joint is not where the tape says it must be");
        emit(ti + frac * di);
        emit(ti1);
        countRepair(i + 1);
        ++summary.missingEdgesInserted;
        warnings.push_back(SignalWarning{
            static_cast<std::int64_t>(i + 1), ti,
            "pulse train: missing edge next to the butt joint inserted after " + edgeWhere(i, ti)});
        return;
    }
    if (i + 1 < nRaw && isOdd(i + 1)) {
        const double sum = r + ratios.q(i + 1);
        if (std::abs(sum - 1.0) < thr || jointLike(sum)) {
            // Spurious edge i + 1 splitting one stripe: drop it.
            emit(ratios.edge(i + 2));
            countRepair(i + 1);
            ++summary.extraEdgesRemoved;
            warnings.push_back(SignalWarning{static_cast<std::int64_t>(i + 1), ti1,
                                             "pulse train: extra edge removed at " +
                                                 edgeWhere(i + 1, ti1) +
                                                 " (it split one stripe into " + formatNumber(r) +
                                                 " + " + formatNumber(ratios.q(i + 1)) + ")"});
            next = i + 2;
            return;
        }
    }
    throw ComputationError("pulse train: the interval after " + edgeWhere(i, ti) + " is " +
                           formatNumber(r) +
                           " x the local interval and cannot be explained by the butt joint, a "
                           "missing edge or an extra edge");
}

PulseRepairPass::PulseRepairPass(const PulseDecoderOptions &options, std::size_t totalEdges,
                                 std::size_t edgesAtMost)
{
    validateOptions(options);
    m = std::make_unique<Impl>(options, totalEdges, edgesAtMost);
}

PulseRepairPass::PulseRepairPass(std::span<const double> edges_s,
                                 const PulseDecoderOptions &options)
{
    validateOptions(options);
    detail::requireIncreasing(edges_s, "edges_s");
    requireRevolutions(edges_s.size(), options.stripesPerRevolution);
    m = std::make_unique<Impl>(edges_s, options);
    m->summary.rawEdges = edges_s.size();
    m->walk();
    m->checkRepairedLength();
}

PulseRepairPass::~PulseRepairPass() = default;

void PulseRepairPass::push(std::span<const double> edges_s)
{
    detail::requireIncreasing(edges_s, "edges_s", m->edgeCount, m->lastEdge);
    if (edges_s.empty())
        return;
    m->edgeCount += edges_s.size();
    m->lastEdge = edges_s.back();
    m->summary.rawEdges = m->edgeCount;
    if (m->stopped)
        return; // only counted: what finish() throws is decided
    m->ratios.push(edges_s);
    try {
        m->walk();
    } catch (const ComputationError &) {
        if (m->budgetKnown)
            throw;
        // Too many repairs before this point would have been reported first: only the
        // record's length tells.
        m->pending = std::current_exception();
        m->stopped = true;
    }
}

void PulseRepairPass::finish()
{
    if (m->ratios.finished())
        return;
    requireRevolutions(m->edgeCount, m->o.stripesPerRevolution);
    if (m->expectedEdges > 0 && m->edgeCount != m->expectedEdges)
        throw InputError(InputLocation{{}, 0, 0, "edges_s"},
                         std::to_string(m->edgeCount) + " edges, " +
                             std::to_string(m->expectedEdges) +
                             " expected (the record changed between two passes)");
    if (!m->budgetKnown) {
        m->maxRepairs = repairBudget(m->o, m->edgeCount);
        m->budgetKnown = true;
        if (m->sites.size() > m->maxRepairs)
            throw ComputationError(
                detail::tooManyRepairsMessage(m->maxRepairs, m->sites[m->maxRepairs]));
        m->sites = {};
    }
    if (m->pending)
        std::rethrow_exception(m->pending);
    if (m->stopped)
        throw std::logic_error("PulseRepairPass: the record has more edges than edgesAtMost");
    m->ratios.finish();
    m->walk();
    m->checkRepairedLength();
}

std::vector<double> &PulseRepairPass::repaired()
{
    return m->out;
}

std::span<const double> PulseRepairPass::repairedTrain() const
{
    if (!m->whole)
        return {};
    return m->verbatim ? m->ratios.edges(0, m->edgeCount) : std::span<const double>(m->out);
}

const PulseRepairSummary &PulseRepairPass::summary() const
{
    return m->summary;
}

std::span<const double> PulseRepairPass::rawRatios() const
{
    if (!m->whole)
        return {};
    return m->ratios.ratios(0, m->edgeCount - 1);
}

} // namespace torsion::core
