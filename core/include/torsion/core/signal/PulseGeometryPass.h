#pragma once
// The second pass of a pulse channel decoded in pieces (steps 4-5 of PulseDecoder.h), fed the
// repaired edges of the first pass (PulseRepairPass) in order: the butt joint over revolutions
// spread across the record and its schedule, and the stripe widths from per-stripe sums over the
// revolutions. It keeps a window of a few revolutions and the sums, never the record.
// decodePulses() does the same arithmetic in the same order on the whole record, so the results
// are the same bit for bit.
//
// The stripe sums start at the joint, which the whole record decides: the pass starts them at
// the joint its first 64 revolutions show and says at the end whether that held (complete());
// it does unless the joint is unclear at the start. When not, a further pass with
// jointInterval() set gives the result.
//
// The pass may also run beside the repair pass that feeds it (one read of a file for both): it
// is then made with a guessed summary (the joint's width, which the repair pass knows before its
// first repaired edge, and the record's length as a count of the file's rows says) and settle()
// gives it the repair pass's final summary; complete() says whether the guess held.
// Thread-safety: one object per thread.

#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/PulseRepairPass.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace torsion::core {

namespace detail {
class GeometryEstimator;
}

class PulseGeometryPass
{
public:
    /// `repairs`: what the repair pass found over the whole record (its joint width, its
    /// counts; its warnings lead the result's). `jointInterval`: the joint's first interval
    /// when a pass before found it (see the header).
    PulseGeometryPass(const PulseDecoderOptions &options, const PulseRepairSummary &repairs,
                      std::optional<std::size_t> jointInterval = std::nullopt);
    ~PulseGeometryPass();
    PulseGeometryPass(const PulseGeometryPass &) = delete;
    PulseGeometryPass &operator=(const PulseGeometryPass &) = delete;

    /// The repaired edges [s], in order, in pieces of any size.
    void push(std::span<const double> repaired_s);
    void finish();
    /// The repair pass's final summary, for a pass made with a guessed one (see the header):
    /// its counts and warnings go into result(); a length or a joint width other than the
    /// guess makes the pass incomplete.
    void settle(const PulseRepairSummary &repairs);

    /// After finish(): false when the sums started at another joint than the record's (then
    /// pass again with jointInterval()), or the record had another length than `repairs` said,
    /// or settle() gave another length or joint width than the guess.
    [[nodiscard]] bool complete() const;
    /// The joint's first interval (repaired numbering) found over the whole record, 0 without.
    [[nodiscard]] std::size_t jointInterval() const;

    /// After a complete pass: what decodePulses() returns but the angle track (track.time_s and
    /// angle_rad empty; the warnings, tape fields and geometry set). Throws what decodePulses()
    /// throws for the joint and the geometry.
    [[nodiscard]] PulseDecodeResult result() const;

private:
    PulseDecoderOptions m_options;
    PulseRepairSummary m_repairs;
    bool m_guessHeld = true; ///< settle() found what the pass was made with
    double m_firstEdge = 0.0;
    std::unique_ptr<detail::GeometryEstimator> m_estimator;
};

/// The angle [rad] of every edge of a decoded train (PulseDecoder.h step 6): stripe start
/// angles from the geometry's widths, counted from the joint's first interval; the first edge's
/// angle lies in [0, 2 pi). What decodePulses() assigns, edge by edge.
class StripeAngles
{
public:
    StripeAngles(const StripeGeometry &geometry, std::size_t jointInterval);
    /// The next edge's angle (the first call gives edge 0's).
    [[nodiscard]] double next();
    /// Edge e's angle.
    [[nodiscard]] double at(std::size_t edge) const;

private:
    std::vector<double> m_start;
    std::size_t m_shift = 0;
    std::size_t m_rev = 0;
    std::size_t m_stripe = 0;
};

} // namespace torsion::core
