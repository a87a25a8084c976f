#pragma once
// Internals of the pulse decoder (signal area, not installed): the ratios of the intervals to
// their local expectation and the repair walk (steps 1-3 of PulseDecoder.h), written so that the
// whole record (decodePulses) and a record streamed in pieces (PulseRepairPass) run the same
// arithmetic in the same order and give the same numbers bit for bit.
//
// Every ratio depends on the edges a few intervals either side only, and the repair walk looks
// at most 2 N + 2 intervals ahead: a stream keeps a window of the record, never all of it.

#include <torsion/core/signal/PulseDecoder.h>

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace torsion::core::detail {

/// The ratios q_i = dt_i / (local expectation) of a pulse train (PulseDecoder.h, step 1),
/// over the whole record at hand or over a record pushed in pieces. Indices are global (edge k
/// of the record, interval i between edges i and i + 1). A ratio is final once the edges
/// several intervals after it have arrived (or the record ended); only final ratios may be read.
class LocalRatioStream
{
public:
    /// Streamed: edges arrive through push(); the stream keeps a window of them.
    explicit LocalRatioStream(double threshold);
    /// The whole record at hand (not copied, must outlive the stream): every ratio is final
    /// after construction.
    LocalRatioStream(std::span<const double> edges, double threshold);

    /// Appends edges (strictly increasing, validated by the caller) and finalises what it can.
    void push(std::span<const double> edges);
    /// End of the record: the last ratios (one-sided neighbourhoods) become final.
    void finish();

    [[nodiscard]] bool finished() const noexcept { return m_finished; }
    /// Edges received so far.
    [[nodiscard]] std::size_t edgeCount() const noexcept { return m_edges; }
    /// Intervals [0, finalCount()) have their final ratio.
    [[nodiscard]] std::size_t finalCount() const noexcept { return m_final; }
    /// Ratio of interval i and time of edge k; i and k must be kept (>= released()) and i final.
    [[nodiscard]] double q(std::size_t i) const { return m_q[i - m_base]; }
    [[nodiscard]] double edge(std::size_t k) const { return m_t[k - m_base]; }
    /// Contiguous final ratios [from, from + count) (all kept).
    [[nodiscard]] std::span<const double> ratios(std::size_t from, std::size_t count) const
    {
        return {m_q + (from - m_base), count};
    }
    /// Contiguous edges [from, from + count) (all kept).
    [[nodiscard]] std::span<const double> edges(std::size_t from, std::size_t count) const
    {
        return {m_t + (from - m_base), count};
    }
    /// The caller no longer reads intervals or edges below `index`: a stream may drop them.
    void release(std::size_t index);

private:
    void advance(std::size_t phase1End, std::size_t fixEnd);
    void repoint();

    double m_threshold;
    bool m_owned;
    bool m_finished = false;
    std::vector<double> m_ownEdges; ///< streamed: edges [m_base, m_edges)
    std::vector<double> m_ownQ;     ///< ratios of the same indices (slot of the last edge unused)
    std::unique_ptr<double[]> m_borrowedQ; ///< the whole record's ratios
    const double *m_t = nullptr;           ///< edge m_base
    double *m_q = nullptr;                 ///< ratio of interval m_base
    std::size_t m_base = 0;
    std::size_t m_edges = 0;
    std::size_t m_phase1 = 0; ///< first interval without its neighbourhood ratio
    std::size_t m_fixed = 0;  ///< first interval whose odd-neighbour check has not run
    std::size_t m_final = 0;
};

/// The butt joint as the residue class (interval index mod N) whose median ratio stands out
/// (PulseDecoder.h, step 2).
struct JointEstimate
{
    bool detected = false;
    std::size_t residue = 0; ///< interval index mod N of the joint
    double ratio = 1.0;      ///< q of the joint interval
};

/// Residue class whose median ratio deviates most from 1, over up to `maxRevs` revolutions
/// spread across `intervals` intervals of `q` from `firstInterval`.
[[nodiscard]] JointEstimate findJoint(std::span<const double> q, std::size_t firstInterval,
                                      std::size_t intervals, int N, std::size_t maxRevs);

/// The revolution findJoint() reads as the k-th of `use` spread over `revs`.
[[nodiscard]] inline std::size_t sampledRevolution(std::size_t k, std::size_t revs, std::size_t use)
{
    return use == revs ? k : k * revs / use;
}

/// findJoint()'s decision from the gathered ratios: rows[r * use + k] is the ratio of residue r in
/// the k-th revolution read (reordered here).
[[nodiscard]] JointEstimate jointFromRows(std::vector<double> &rows, std::size_t nStripes,
                                          std::size_t use, std::size_t firstInterval);

/// One repair: the raw edge it is reported at and that edge's time.
struct RepairSite
{
    std::size_t edge = 0;
    double time_s = 0.0;
};

[[nodiscard]] std::string formatNumber(double v);
/// "edge K (t = T s)", as every decoder message names an edge.
[[nodiscard]] std::string edgeWhere(std::size_t edge, double t);

/// The message of a record that needs more than `maxRepairs` repairs, `site` the first too many.
[[nodiscard]] std::string tooManyRepairsMessage(std::size_t maxRepairs, const RepairSite &site);

/// Steps 4-5 of PulseDecoder.h on the repaired train: the joint over revolutions spread across
/// the record and its schedule, then the stripe widths from per-stripe sums over the
/// revolutions. Fed the whole train (decodePulses) or pieces of it in order (PulseGeometryPass);
/// both add the same terms in the same order.
class GeometryEstimator
{
public:
    /// `repairedEdges`: the train's length (the joint is looked for in revolutions spread over
    /// it); `jointBig`, `qj`: the joint found by the repair pass.
    GeometryEstimator(const PulseDecoderOptions &o, bool jointBig, double qj,
                      std::size_t repairedEdges);
    ~GeometryEstimator();

    /// The whole train `t` and the ratios `q` of its intervals.
    void addWhole(std::span<const double> t, std::span<const double> q);
    /// A piece of the train (the ratios are computed here). The stripe sums start from the joint
    /// that the first 64 revolutions show, unless `jointInterval` was set.
    void push(std::span<const double> t);
    void finish();
    /// The stripe sums of a stream are to start at this interval (a second pass that knows it).
    void setJointInterval(std::size_t j0);

    /// After finish(): whether the stream held what was assumed: the announced length and the
    /// joint of the first revolutions. When not, a second pass with the length and
    /// jointInterval() now known gives the result.
    [[nodiscard]] bool complete() const;
    [[nodiscard]] std::size_t edgeCount() const;
    /// The first interval of the joint found over the whole train (0 without a joint).
    [[nodiscard]] std::size_t jointInterval() const;
    /// Joint, revolutions, geometry, stripe scatter, tape fields and warnings into `result`;
    /// returns the start angle of every stripe. Throws what decodePulses() throws for them.
    [[nodiscard]] std::vector<double> conclude(PulseDecodeResult &result, double firstEdge_s);

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core::detail
