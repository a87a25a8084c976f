#pragma once
// The first pass of a pulse channel decoded in pieces (steps 1-3 of PulseDecoder.h): the ratios
// of the intervals to their local expectation, the joint's width over the first revolutions and
// the repair walk (missing edges inserted, extra edges removed), on a record that arrives in
// pieces of any size, e.g. while a file is read block by block. It keeps a window of a few
// revolutions, never the record. decodePulses() runs the same pass on the whole record at hand,
// so a streamed record gives the same repaired edges, counts and warnings bit for bit.
//
// What the later steps need from the whole record (the joint on the repaired train, the stripe
// widths) is not computed here.
// Thread-safety: one object per thread.

#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/PulseDecoder.h>

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace torsion::core {

/// What the repair pass found.
struct PulseRepairSummary
{
    std::size_t rawEdges = 0;      ///< edges as recorded
    std::size_t repairedEdges = 0; ///< edges after the repairs
    int missingEdgesInserted = 0;
    int extraEdgesRemoved = 0;
    /// The joint's ratio to the local expectation (median over the first 64 revolutions of the
    /// raw train) and whether it is itself an odd interval (|ratio - 1| > oddIntervalThreshold).
    bool jointBig = false;
    double jointRatio = 1.0;
    std::vector<SignalWarning> warnings; ///< one per repair, in time order
};

class PulseRepairPass
{
public:
    /// A record pushed in pieces. `totalEdges`: its number of edges when known (a second pass
    /// over a file), 0 when not; then the repair budget (options.maxRepairFraction of the edges)
    /// is settled in finish(), and `edgesAtMost` (> 0: an upper bound of the record's edges, e.g.
    /// a file's size over its shortest row) bounds the repairs the pass keeps until then.
    /// Throws InputError for bad options (as decodePulses()).
    PulseRepairPass(const PulseDecoderOptions &options, std::size_t totalEdges,
                    std::size_t edgesAtMost = 0);
    /// The whole record at hand (not copied; must outlive the pass): validated as decodePulses()
    /// validates it and repaired on construction; finish() is not needed.
    PulseRepairPass(std::span<const double> edges_s, const PulseDecoderOptions &options);
    ~PulseRepairPass();
    PulseRepairPass(const PulseRepairPass &) = delete;
    PulseRepairPass &operator=(const PulseRepairPass &) = delete;

    /// Appends edge times [s]. Throws InputError (field "edges_s", the index in the record) for a
    /// time that is not finite or not above the previous one. With a known `totalEdges` an
    /// anomaly that cannot be repaired is a ComputationError here, as in decodePulses(); with an
    /// unknown one it is kept and thrown by finish() (an error of the repair budget, which only
    /// the record's length decides, may come first then).
    void push(std::span<const double> edges_s);
    /// End of the record: repairs the last intervals. Throws what decodePulses() throws for the
    /// record: InputError for fewer than 3 revolutions of edges, ComputationError for an anomaly
    /// that cannot be repaired, too many repairs or fewer than 3 revolutions left after them.
    void finish();

    /// Repaired edge times [s] produced so far, in order, that the caller has not cleared: a
    /// stream takes them and clears the vector as it goes. After the whole record at hand it
    /// holds the whole repaired train, or nothing when nothing was repaired: that record is its
    /// own repaired train and is not copied (repairedTrain()).
    [[nodiscard]] std::vector<double> &repaired();
    /// The whole record at hand: its repaired train (the record itself when nothing was
    /// repaired). Empty for a record pushed in pieces.
    [[nodiscard]] std::span<const double> repairedTrain() const;
    [[nodiscard]] const PulseRepairSummary &summary() const;
    /// The whole record at hand: the ratios of its raw intervals to their local expectation
    /// (decodePulses() looks for the joint in them when nothing was repaired). Empty for a
    /// record pushed in pieces.
    [[nodiscard]] std::span<const double> rawRatios() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace torsion::core
