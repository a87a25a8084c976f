// Two angle tracks pushed in pieces (TwoChannelTrackStream) against resampleTwoChannel() +
// trackOrdersTwoChannel() on the whole tracks: the same blocks, order estimates, order maps and
// warnings bit for bit, whatever the pieces and their interleaving.

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/OrderTrackStream.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "StreamTestSupport.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using namespace torsion::core;

namespace {

using torsion::test::runUp;
using torsion::test::sameBits;

AngleTrack decoded(double amplitude, double phase, double t0, std::uint64_t seed)
{
    SyntheticTapeOptions o;
    o.stripesPerRevolution = 120;
    o.buttJointError = 0.3;
    o.stripeWidthStd = 0.003;
    o.timingJitter_s = 5e-9;
    o.seed = seed;
    PulseDecoderOptions po;
    po.stripesPerRevolution = 120;
    return decodePulses(synthesizePulses(runUp(4.0, amplitude, phase), t0, 4.0, o).edges_s, po)
        .track;
}

TrackSummary summaryOf(const AngleTrack &t)
{
    TrackSummary s;
    s.samples = t.size();
    s.frontTime_s = t.time_s.front();
    s.backTime_s = t.time_s.back();
    s.frontAngle_rad = t.angle_rad.front();
    s.backAngle_rad = t.angle_rad.back();
    s.warnings = t.warnings;
    s.tapeStdErrOrder1_rad = t.tapeStdErrOrder1_rad;
    s.tapeStripesPerRevolution = t.tapeStripesPerRevolution;
    return s;
}

void compareEstimates(const std::vector<OrderEstimate> &a, const std::vector<OrderEstimate> &b)
{
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QVERIFY(sameBits(a[k].order, b[k].order));
        QVERIFY(sameBits(a[k].phasor_rad.real(), b[k].phasor_rad.real()));
        QVERIFY(sameBits(a[k].phasor_rad.imag(), b[k].phasor_rad.imag()));
        QVERIFY(sameBits(a[k].componentStdErr_rad, b[k].componentStdErr_rad));
    }
}

void compareMaps(const OrderMap &a, const OrderMap &b)
{
    QVERIFY(sameBits(a.orders, b.orders));
    QVERIFY(sameBits(a.speed_rpm, b.speed_rpm));
    QVERIFY(sameBits(a.time_s, b.time_s));
    QVERIFY(sameBits(a.amplitude_rad, b.amplitude_rad));
    QVERIFY(sameBits(a.phase_rad, b.phase_rad));
}

} // namespace

class TestOrderTrackStream : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        try {
            m_casing = decoded(1e-3, 0.0, 0.0, 1);
            m_ring = decoded(1.1e-3, -0.1, 0.003, 2); // starts later: partial cycles at the start
        } catch (const std::exception &e) {
            QFAIL(e.what());
        }
    }

    void streamedEqualsWhole_data()
    {
        QTest::addColumn<int>("casingPiece");
        QTest::addColumn<int>("ringPiece");
        QTest::addColumn<bool>("map");
        QTest::newRow("1 / 1") << 1 << 1 << true;
        QTest::newRow("5 / 3") << 5 << 3 << true;
        QTest::newRow("1000 / 77") << 1000 << 77 << true;
        QTest::newRow("casing whole first") << 0 << 1 << false;
        QTest::newRow("ring whole first") << 1 << 0 << true;
    }
    void streamedEqualsWhole()
    {
        QFETCH(int, casingPiece);
        QFETCH(int, ringPiece);
        QFETCH(bool, map);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        TrackOptions to;
        to.computeMap = map;
        const TwoChannelOrderTracks whole =
            trackOrdersTwoChannel(resampleTwoChannel(m_casing, m_ring, ro), to);
        TwoChannelTrackStream stream(summaryOf(m_casing), summaryOf(m_ring), ro, to);
        // Pieces of the given sizes, interleaved; 0: that track whole after the other.
        std::size_t c = 0, r = 0;
        const std::size_t nc = m_casing.size(), nr = m_ring.size();
        auto pushCasing = [&](std::size_t n) {
            n = std::min(n, nc - c);
            stream.pushCasing(std::span<const double>(m_casing.time_s).subspan(c, n),
                              std::span<const double>(m_casing.angle_rad).subspan(c, n));
            c += n;
        };
        auto pushRing = [&](std::size_t n) {
            n = std::min(n, nr - r);
            stream.pushRing(std::span<const double>(m_ring.time_s).subspan(r, n),
                            std::span<const double>(m_ring.angle_rad).subspan(r, n));
            r += n;
        };
        if (casingPiece == 0)
            pushCasing(nc);
        if (ringPiece == 0)
            pushRing(nr);
        while (c < nc || r < nr) {
            if (casingPiece > 0)
                pushCasing(std::size_t(casingPiece));
            if (ringPiece > 0)
                pushRing(std::size_t(ringPiece));
        }
        const TwoChannelOrderTracks s = stream.finish();
        QVERIFY(sameBits(s.orders, whole.orders));
        QCOMPARE(s.blocks.size(), whole.blocks.size());
        QVERIFY(s.blocks.size() > 20);
        for (std::size_t b = 0; b < s.blocks.size(); ++b) {
            QCOMPARE(s.blocks[b].firstSample, whole.blocks[b].firstSample);
            QCOMPARE(s.blocks[b].samples, whole.blocks[b].samples);
            QVERIFY(sameBits(s.blocks[b].startTime_s, whole.blocks[b].startTime_s));
            QVERIFY(sameBits(s.blocks[b].endTime_s, whole.blocks[b].endTime_s));
            QVERIFY(sameBits(s.blocks[b].centreTime_s, whole.blocks[b].centreTime_s));
            QVERIFY(sameBits(s.blocks[b].meanSpeed_rad_s, whole.blocks[b].meanSpeed_rad_s));
        }
        compareEstimates(s.casing, whole.casing);
        compareEstimates(s.ring, whole.ring);
        compareMaps(s.casingMap, whole.casingMap);
        compareMaps(s.ringMap, whole.ringMap);
        QCOMPARE(s.warnings.size(), whole.warnings.size());
        for (std::size_t k = 0; k < s.warnings.size(); ++k)
            QCOMPARE(s.warnings[k].message, whole.warnings[k].message);
    }

    void errorsOfTheWholeTracks()
    {
        // Too short for one block of 40 revolutions: trackOrdersTwoChannel's error.
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        TrackOptions to;
        to.blockRevolutions = 400.0;
        std::string expected;
        try {
            (void)trackOrdersTwoChannel(resampleTwoChannel(m_casing, m_ring, ro), to);
        } catch (const ComputationError &e) {
            expected = e.what();
        }
        QVERIFY(!expected.empty());
        TwoChannelTrackStream stream(summaryOf(m_casing), summaryOf(m_ring), ro, to);
        stream.pushCasing(m_casing.time_s, m_casing.angle_rad);
        stream.pushRing(m_ring.time_s, m_ring.angle_rad);
        try {
            (void)stream.finish();
            QFAIL("expected ComputationError");
        } catch (const ComputationError &e) {
            QCOMPARE(std::string(e.what()), expected);
        }
        // Orders above what the tape carries: the same InputError on construction.
        ro.maxOrder = 70.0;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)resampleTwoChannel(m_casing, m_ring, ro));
        QVERIFY_THROWS_EXCEPTION(
            InputError, TwoChannelTrackStream(summaryOf(m_casing), summaryOf(m_ring), ro, to));
    }

    void resampledOnTheCasingRotationEqualsOwn()
    {
        // The casing's mean rotation at hand, the ring checked and interpolated on a second
        // thread: the same signal, bit for bit, and the same first error.
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const TwoChannelAngleSignal own = resampleTwoChannel(m_casing, m_ring, ro);
        const MeanRotation rotation(m_casing, ro.cycleAngle_rad);
        for (const bool parallel : {false, true}) {
            ro.parallel = parallel;
            for (const bool given : {false, true}) {
                const TwoChannelAngleSignal s =
                    given ? resampleTwoChannel(m_casing, m_ring, rotation, ro)
                          : resampleTwoChannel(m_casing, m_ring, ro);
                for (const auto &[a, b] :
                     {std::pair{&s.casing, &own.casing}, std::pair{&s.ring, &own.ring}}) {
                    QVERIFY(sameBits(a->time_s, b->time_s));
                    QVERIFY(sameBits(a->displacement_rad, b->displacement_rad));
                    QVERIFY(sameBits(a->startAngle_rad, b->startAngle_rad));
                    QVERIFY(sameBits(a->endTime_s, b->endTime_s));
                    QCOMPARE(a->samplesPerCycle, b->samplesPerCycle);
                    QCOMPARE(a->warnings.size(), b->warnings.size());
                }
            }
            // Both tracks bad: the ring's error comes first, as it always did.
            AngleTrack badCasing = m_casing, badRing = m_ring;
            badCasing.time_s[10] = badCasing.time_s[9];
            badRing.angle_rad[20] = badRing.angle_rad[19];
            const auto messageOf = [&](const AngleTrack &c, const AngleTrack &r) {
                try {
                    (void)resampleTwoChannel(c, r, rotation, ro);
                } catch (const InputError &e) {
                    return std::string(e.what());
                }
                return std::string("no error");
            };
            const std::string both = messageOf(badCasing, badRing);
            QVERIFY2(both.find("angle_rad[20]") != std::string::npos, both.c_str());
            const std::string casingOnly = messageOf(badCasing, m_ring);
            QVERIFY2(casingOnly.find("time_s[10]") != std::string::npos, casingOnly.c_str());
        }
        // A reference of another cycle angle is refused.
        ro.cycleAngle_rad = 2.0 * std::numbers::pi;
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 (void)resampleTwoChannel(m_casing, m_ring, rotation, ro));
    }

private:
    AngleTrack m_casing;
    AngleTrack m_ring;
};

QTEST_GUILESS_MAIN(TestOrderTrackStream)
#include "tst_ordertrackstream.moc"
