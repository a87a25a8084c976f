// The repair pass of a pulse train pushed in pieces (PulseRepairPass) against the same train at
// hand (decodePulses): the same repaired edges, counts and warnings bit for bit, whatever the
// piece sizes, with the record's length known or not; and the same errors.

#include <torsion/core/Error.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/PulseGeometryPass.h>
#include <torsion/core/signal/PulseRepairPass.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "StreamTestSupport.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace torsion::core;

namespace {

using torsion::test::errorOf;
using torsion::test::runUp;
using torsion::test::sameBits;

enum Glitch { None = 0, Dropped = 1, Extra = 2, DroppedTwice = 4, NextToJoint = 8 };

std::vector<double> trainWith(int stripes, double joint, int glitches, double duration_s = 2.0)
{
    SyntheticTapeOptions o;
    o.stripesPerRevolution = stripes;
    o.buttJointError = joint;
    o.stripeWidthStd = 0.003;
    o.timingJitter_s = 5e-9;
    o.seed = 11;
    const SyntheticPulseTrain train = synthesizePulses(runUp(duration_s), 0.0, duration_s, o);
    std::vector<double> edges = train.edges_s;
    // Where stripe s is first found after a fraction of the record (positions in the generated
    // train; the glitches are applied from the end so that they do not move each other).
    auto at = [&](double fraction, int stripe) {
        auto k = static_cast<std::size_t>(fraction * static_cast<double>(train.edges_s.size()));
        while (train.stripeIndex[k] != stripe)
            ++k;
        return static_cast<std::ptrdiff_t>(k);
    };
    const int middle = stripes / 2;
    if (glitches & DroppedTwice) // two neighbours: an interval of three stripes
        edges.erase(edges.begin() + at(0.8, middle), edges.begin() + at(0.8, middle) + 2);
    if (glitches & Dropped)
        edges.erase(edges.begin() + at(0.6, middle));
    if (glitches & NextToJoint) // the end of the joint stripe
        edges.erase(edges.begin() + at(0.45, 1));
    if (glitches & Extra) {
        const auto k = static_cast<std::size_t>(at(0.35, middle));
        const double tx = edges[k] + 0.37 * (edges[k + 1] - edges[k]);
        edges.insert(edges.begin() + static_cast<std::ptrdiff_t>(k + 1), tx);
    }
    return edges;
}

/// The repair pass over `edges` pushed in pieces of `piece` edges.
PulseRepairSummary streamed(const std::vector<double> &edges, const PulseDecoderOptions &o,
                            std::size_t piece, bool lengthKnown, std::vector<double> &repaired)
{
    PulseRepairPass pass(o, lengthKnown ? edges.size() : 0, lengthKnown ? 0 : 4 * edges.size());
    repaired.clear();
    for (std::size_t at = 0; at < edges.size(); at += piece) {
        const std::size_t n = std::min(piece, edges.size() - at);
        pass.push(std::span<const double>(edges).subspan(at, n));
        // Taken as it comes, as a stream would.
        repaired.insert(repaired.end(), pass.repaired().begin(), pass.repaired().end());
        pass.repaired().clear();
    }
    pass.finish();
    repaired.insert(repaired.end(), pass.repaired().begin(), pass.repaired().end());
    return pass.summary();
}

void compareWarnings(const std::vector<SignalWarning> &a, const std::vector<SignalWarning> &b)
{
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QCOMPARE(a[k].index, b[k].index);
        QVERIFY(sameBits(a[k].time_s, b[k].time_s));
        QCOMPARE(a[k].message, b[k].message);
    }
}

/// A geometry pass's result against decodePulses()' on the whole record: all but the track.
void compareGeometry(const PulseDecodeResult &r, const PulseDecodeResult &whole)
{
    QVERIFY(r.track.time_s.empty());
    QVERIFY(sameBits(r.geometry.width_rad, whole.geometry.width_rad));
    QCOMPARE(r.jointFound, whole.jointFound);
    QVERIFY(sameBits(r.jointRelativeWidth, whole.jointRelativeWidth));
    QCOMPARE(r.revolutions, whole.revolutions);
    QVERIFY(sameBits(r.stripeWidthStd, whole.stripeWidthStd));
    QCOMPARE(r.missingEdgesInserted, whole.missingEdgesInserted);
    QCOMPARE(r.extraEdgesRemoved, whole.extraEdgesRemoved);
    QVERIFY(sameBits(r.track.tapeStdErrOrder1_rad, whole.track.tapeStdErrOrder1_rad));
    QCOMPARE(r.track.tapeStripesPerRevolution, whole.track.tapeStripesPerRevolution);
    compareWarnings(r.track.warnings, whole.track.warnings);
}

/// Options of the geometry cases: a StripeCorrection, or (correction < 0) a given geometry
/// whose stripe 0 is 30 % wider.
PulseDecoderOptions geometryOptions(int stripes, int correction)
{
    PulseDecoderOptions o;
    o.stripesPerRevolution = stripes;
    if (correction >= 0) {
        o.correction = static_cast<StripeCorrection>(correction);
    } else {
        StripeGeometry given;
        given.width_rad.assign(std::size_t(stripes), 2.0 * std::numbers::pi / stripes);
        given.width_rad[0] *= 1.3;
        o.geometry = given;
    }
    return o;
}

} // namespace

class TestPulseRepairPass : public QObject
{
    Q_OBJECT

private slots:
    void streamedEqualsWhole_data()
    {
        QTest::addColumn<int>("stripes");
        QTest::addColumn<double>("joint");
        QTest::addColumn<int>("glitches");
        QTest::addColumn<int>("repairs");
        QTest::newRow("360, clean") << 360 << 0.3 << int(None) << 0;
        QTest::newRow("360, no joint") << 360 << 0.0 << int(None) << 0;
        QTest::newRow("360, dropped + extra") << 360 << 0.3 << int(Dropped | Extra) << 2;
        QTest::newRow("360, small joint, dropped") << 360 << 0.08 << int(Dropped) << 1;
        QTest::newRow("360, two dropped in a row") << 360 << 0.3 << int(DroppedTwice) << 2;
        QTest::newRow("360, dropped next to the joint") << 360 << 0.3 << int(NextToJoint) << 1;
        QTest::newRow("60, everything")
            << 60 << -0.4 << int(Dropped | Extra | DroppedTwice | NextToJoint) << 5;
    }
    void streamedEqualsWhole()
    {
        QFETCH(int, stripes);
        QFETCH(double, joint);
        QFETCH(int, glitches);
        QFETCH(int, repairs);
        const std::vector<double> edges = trainWith(stripes, joint, glitches);
        PulseDecoderOptions o;
        o.stripesPerRevolution = stripes;
        PulseRepairPass whole(edges, o);
        const PulseRepairSummary &w = whole.summary();
        QCOMPARE(w.missingEdgesInserted + w.extraEdgesRemoved, repairs);
        QCOMPARE(w.warnings.size(), std::size_t(repairs) - (glitches & DroppedTwice ? 1 : 0));
        QCOMPARE(w.rawEdges, edges.size());
        QCOMPARE(w.repairedEdges, whole.repairedTrain().size());
        // Nothing repaired: the record is its own repaired train, not copied.
        QCOMPARE(whole.repaired().empty(), repairs == 0);
        if (repairs == 0)
            QCOMPARE(whole.repairedTrain().data(), edges.data());
        // The decoder's track is the repaired train.
        const PulseDecodeResult decoded = decodePulses(edges, o);
        QVERIFY(sameBits(decoded.track.time_s, whole.repairedTrain()));
        QCOMPARE(decoded.missingEdgesInserted, w.missingEdgesInserted);
        QCOMPARE(decoded.extraEdgesRemoved, w.extraEdgesRemoved);
        // Handed over, the edges give the same track; unrepaired, they are its times (their
        // very buffer, not a copy).
        std::vector<double> handed = edges;
        const double *const buffer = handed.data();
        const PulseDecodeResult taken = decodePulses(std::move(handed), o);
        QVERIFY(handed.empty()); // NOLINT(bugprone-use-after-move): the documented state
        QVERIFY(sameBits(taken.track.time_s, decoded.track.time_s));
        QVERIFY(sameBits(taken.track.angle_rad, decoded.track.angle_rad));
        QVERIFY(sameBits(taken.geometry.width_rad, decoded.geometry.width_rad));
        QCOMPARE(taken.track.warnings.size(), decoded.track.warnings.size());
        QCOMPARE(taken.track.time_s.data() == buffer, repairs == 0);

        for (const std::size_t piece :
             {std::size_t(1), std::size_t(5), std::size_t(997), std::size_t(70000), edges.size()}) {
            for (const bool lengthKnown : {true, false}) {
                std::vector<double> repaired;
                const PulseRepairSummary s = streamed(edges, o, piece, lengthKnown, repaired);
                const QByteArray what = QByteArray("pieces of ") + QByteArray::number(piece) +
                                        (lengthKnown ? ", length known" : ", length unknown");
                QVERIFY2(sameBits(repaired, whole.repairedTrain()), what.constData());
                QCOMPARE(s.repairedEdges, repaired.size());
                QCOMPARE(s.rawEdges, w.rawEdges);
                QCOMPARE(s.missingEdgesInserted, w.missingEdgesInserted);
                QCOMPARE(s.extraEdgesRemoved, w.extraEdgesRemoved);
                QCOMPARE(s.jointBig, w.jointBig);
                QVERIFY(std::memcmp(&s.jointRatio, &w.jointRatio, sizeof(double)) == 0);
                compareWarnings(s.warnings, w.warnings);
            }
        }
    }

    void streamedGeometryEqualsWhole_data()
    {
        QTest::addColumn<int>("stripes");
        QTest::addColumn<double>("joint");
        QTest::addColumn<int>("glitches");
        QTest::addColumn<int>("correction");
        const int local = int(StripeCorrection::Local);
        QTest::newRow("360, local") << 360 << 0.3 << int(None) << local;
        QTest::newRow("360, local, repaired") << 360 << 0.3 << int(Dropped | Extra) << local;
        QTest::newRow("360, no joint") << 360 << 0.0 << int(None) << local;
        QTest::newRow("360, per revolution")
            << 360 << 0.3 << int(Dropped) << int(StripeCorrection::PerRevolution);
        QTest::newRow("360, none") << 360 << 0.3 << int(None) << int(StripeCorrection::None);
        QTest::newRow("60, local, everything")
            << 60 << -0.4 << int(Dropped | Extra | DroppedTwice | NextToJoint) << local;
        QTest::newRow("60, given geometry") << 60 << 0.3 << int(Extra) << -1;
    }
    void streamedGeometryEqualsWhole()
    {
        QFETCH(int, stripes);
        QFETCH(double, joint);
        QFETCH(int, glitches);
        QFETCH(int, correction);
        const std::vector<double> edges = trainWith(stripes, joint, glitches);
        const PulseDecoderOptions o = geometryOptions(stripes, correction);
        const PulseDecodeResult whole = decodePulses(edges, o);
        PulseRepairPass repair(edges, o);
        const std::span<const double> train = repair.repairedTrain();
        for (const std::size_t piece : {std::size_t(1), std::size_t(641), train.size()}) {
            PulseGeometryPass pass(o, repair.summary());
            for (std::size_t at = 0; at < train.size(); at += piece)
                pass.push(
                    std::span<const double>(train).subspan(at, std::min(piece, train.size() - at)));
            pass.finish();
            QVERIFY(pass.complete());
            const PulseDecodeResult r = pass.result();
            compareGeometry(r, whole);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void geometryBesideTheRepairPass_data() { streamedGeometryEqualsWhole_data(); }
    void geometryBesideTheRepairPass()
    {
        // One read for both passes: the geometry starts on the repair pass's first output with
        // a guess of the repaired length (a count of a file's rows gives the raw one). It holds,
        // bit for bit, when the guess is the repaired length (nothing repaired, or as many
        // edges inserted as removed); settle() says when it is not, and the result is then
        // refused.
        QFETCH(int, stripes);
        QFETCH(double, joint);
        QFETCH(int, glitches);
        QFETCH(int, correction);
        const std::vector<double> edges = trainWith(stripes, joint, glitches);
        const PulseDecoderOptions o = geometryOptions(stripes, correction);
        const PulseDecodeResult whole = decodePulses(edges, o);
        const std::size_t repairedLength = edges.size() + std::size_t(whole.missingEdgesInserted) -
                                           std::size_t(whole.extraEdgesRemoved);
        for (const std::size_t count : {edges.size(), edges.size() + 1}) {
            PulseRepairPass repair(o, 0, edges.size());
            std::optional<PulseGeometryPass> geometry;
            const auto forward = [&] {
                std::vector<double> &out = repair.repaired();
                if (!geometry && !out.empty()) {
                    PulseRepairSummary guess = repair.summary();
                    guess.repairedEdges = count;
                    geometry.emplace(o, guess);
                }
                if (geometry)
                    geometry->push(out);
                out.clear();
            };
            for (std::size_t at = 0; at < edges.size(); at += 997) {
                repair.push(std::span<const double>(edges).subspan(
                    at, std::min<std::size_t>(997, edges.size() - at)));
                forward();
            }
            repair.finish();
            forward();
            QVERIFY(geometry.has_value());
            geometry->finish();
            geometry->settle(repair.summary());
            const bool holds = count == repairedLength;
            QCOMPARE(geometry->complete(), holds);
            if (!holds) {
                QVERIFY_THROWS_EXCEPTION(ComputationError, (void)geometry->result());
                continue;
            }
            compareGeometry(geometry->result(), whole);
        }
    }

    void geometryPassSaysWhenItsJointGuessFailed()
    {
        // The joint is told by the first 64 revolutions; a pass told another one finds the
        // record's own and says that it is not complete; told the right one, it is.
        const std::vector<double> edges = trainWith(60, 0.3, None, 8.0);
        PulseDecoderOptions o;
        o.stripesPerRevolution = 60;
        const PulseDecodeResult whole = decodePulses(edges, o);
        PulseRepairPass repair(edges, o);
        PulseGeometryPass guessed(o, repair.summary());
        guessed.push(repair.repairedTrain());
        guessed.finish();
        QVERIFY(guessed.complete());
        const std::size_t j0 = guessed.jointInterval();
        PulseGeometryPass wrong(o, repair.summary(), (j0 + 7) % 60);
        wrong.push(repair.repairedTrain());
        wrong.finish();
        QCOMPARE(wrong.jointInterval(), j0);
        QVERIFY(wrong.complete() == false);
        QVERIFY_THROWS_EXCEPTION(ComputationError, (void)wrong.result());
        PulseGeometryPass told(o, repair.summary(), j0);
        told.push(repair.repairedTrain());
        told.finish();
        QVERIFY(told.complete());
        QVERIFY(sameBits(told.result().geometry.width_rad, whole.geometry.width_rad));
    }

    void unrepairableIsTheSameError()
    {
        std::vector<double> edges = trainWith(60, 0.3, None, 4.0); // > 64 revolutions
        // 1.6 + 0.4 stripes: neither a joint nor a missing nor an extra edge.
        edges[500] += 0.6 * (edges[501] - edges[500]);
        PulseDecoderOptions o;
        o.stripesPerRevolution = 60;
        const std::string expected = errorOf([&] { (void)decodePulses(edges, o); });
        QVERIFY2(expected.find("edge 499") != std::string::npos, expected.c_str());
        for (const bool lengthKnown : {true, false}) {
            std::vector<double> repaired;
            QCOMPARE(errorOf([&] { (void)streamed(edges, o, 64, lengthKnown, repaired); }),
                     expected);
        }
        // Length unknown, the error waits for the end of the record (too many repairs before it
        // would come first); length known, it comes with the piece that shows it.
        PulseRepairPass known(o, edges.size());
        QVERIFY_THROWS_EXCEPTION(ComputationError, known.push(edges));
        PulseRepairPass unknown(o, 0);
        unknown.push(edges);
        QVERIFY_THROWS_EXCEPTION(ComputationError, unknown.finish());
    }

    void tooManyRepairsIsTheSameError()
    {
        // Every 500th edge dropped after the first 64 revolutions (where the joint is measured):
        // 10 repairs, over a budget of 5; an unrepairable interval after them, which the budget
        // error must precede.
        std::vector<double> edges = trainWith(60, 0.3, None, 8.0);
        QVERIFY(edges.size() > 14000);
        for (std::size_t k = 4000; k < 9000; k += 500)
            edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(k));
        edges[12000] += 0.6 * (edges[12001] - edges[12000]);
        PulseDecoderOptions o;
        o.stripesPerRevolution = 60;
        o.maxRepairFraction = 2e-4;
        const std::string expected = errorOf([&] { (void)decodePulses(edges, o); });
        QVERIFY2(expected.find("edges need repair") != std::string::npos, expected.c_str());
        for (const bool lengthKnown : {true, false}) {
            std::vector<double> repaired;
            QCOMPARE(errorOf([&] { (void)streamed(edges, o, 1000, lengthKnown, repaired); }),
                     expected);
        }
        // A bound on the record's length stops the pass as soon as the budget is surely spent.
        PulseRepairPass bounded(o, 0, edges.size());
        bounded.push(edges);
        QCOMPARE(errorOf([&] { bounded.finish(); }), expected);
    }

    void badEdgesNameTheirIndexInTheRecord()
    {
        PulseDecoderOptions o;
        o.stripesPerRevolution = 60;
        std::vector<double> edges(400);
        for (std::size_t i = 0; i < edges.size(); ++i)
            edges[i] = 1e-3 * static_cast<double>(i);
        edges[200] = edges[199];
        std::string expected;
        try {
            (void)decodePulses(edges, o);
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("edges_s[200]"));
            expected = e.what();
        }
        for (const std::size_t seam : {std::size_t(150), std::size_t(200)}) {
            PulseRepairPass pass(o, 0);
            pass.push(std::span<const double>(edges).first(seam));
            try {
                pass.push(std::span<const double>(edges).subspan(seam));
                QFAIL("expected InputError");
            } catch (const InputError &e) {
                QCOMPARE(e.location().field, std::string("edges_s[200]"));
                QCOMPARE(std::string(e.what()), expected);
            }
        }
        // Fewer than 3 revolutions: the same InputError, at the end of the record.
        PulseRepairPass few(o, 0);
        few.push(std::span<const double>(edges).first(100));
        const std::string fewWhole =
            errorOf([&] { (void)decodePulses(std::span<const double>(edges).first(100), o); });
        QVERIFY(!fewWhole.empty());
        QCOMPARE(errorOf([&] { few.finish(); }), fewWhole);
    }
};

QTEST_GUILESS_MAIN(TestPulseRepairPass)
#include "tst_pulserepairpass.moc"
