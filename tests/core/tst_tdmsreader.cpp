// The NI TDMS reader ("tdms" in the registry) against files built byte by byte in the test from
// NI's published description (tests/common/TdmsTestWriter.h, written independently of the
// reader): every value is compared with the number the test wrote.

#include <TdmsTestWriter.h>
#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>

using namespace torsion::core;
namespace tw = torsion::test::tdms;

namespace {

const RunReader &reader()
{
    const RunReader *r = ReaderRegistry::instance().find("tdms");
    if (!r)
        qFatal("no reader 'tdms' registered");
    return *r;
}

/// Writes the segments to a file in `dir` and returns its path.
QString writeTdms(const QTemporaryDir &dir, const std::vector<tw::Segment> &segments,
                  const QString &name = QStringLiteral("t.tdms"))
{
    const QString p = dir.filePath(name);
    if (!tw::writeFile(p, tw::fileBytes(segments)))
        qFatal("cannot write %s", qPrintable(p));
    return p;
}

const ChannelData *dataOf(const std::vector<ChannelData> &all, const std::string &id)
{
    for (const ChannelData &d : all)
        if (d.id == id)
            return &d;
    return nullptr;
}

bool hasWarning(const ChannelCatalogue &cat, const QString &fragment)
{
    for (const std::string &w : cat.warnings)
        if (QString::fromStdString(w).contains(fragment))
            return true;
    return false;
}

std::string propertyOf(const SourceChannel &c, const std::string &key)
{
    for (const SourceProperty &p : c.properties)
        if (p.key == key)
            return p.value;
    return "<absent>";
}

#define COMPARE_VALUES(actual, expected, atol, rtol)                                               \
    do {                                                                                           \
        const std::vector<double> a_ = (actual);                                                   \
        const std::vector<double> e_ = (expected);                                                 \
        QCOMPARE(a_.size(), e_.size());                                                            \
        for (std::size_t i_ = 0; i_ < e_.size(); ++i_)                                             \
            TORSION_COMPARE_NEAR(a_[i_], e_[i_], atol, rtol);                                      \
    } while (false)

/// Raw bytes of `values` as type `type` (one channel, contiguous).
void putAs(tw::Bytes &b, std::uint32_t type, double v)
{
    switch (type) {
    case tw::I8:
        b.put(static_cast<std::int8_t>(v));
        break;
    case tw::I16:
        b.put(static_cast<std::int16_t>(v));
        break;
    case tw::I32:
        b.put(static_cast<std::int32_t>(v));
        break;
    case tw::I64:
        b.put(static_cast<std::int64_t>(v));
        break;
    case tw::U8:
    case tw::Bool:
        b.put(static_cast<std::uint8_t>(v));
        break;
    case tw::U16:
        b.put(static_cast<std::uint16_t>(v));
        break;
    case tw::U32:
        b.put(static_cast<std::uint32_t>(v));
        break;
    case tw::U64:
        b.put(static_cast<std::uint64_t>(v));
        break;
    case tw::F32:
        b.put(static_cast<float>(v));
        break;
    default:
        b.put(v);
        break;
    }
}

} // namespace

class TestTdmsReader : public QObject
{
    Q_OBJECT

private slots:
    void registered();
    void sniffConfidence_data();
    void sniffConfidence();
    void numericTypes_data();
    void numericTypes();
    void indexReuseAcrossSegments();
    void incrementalMetadata();
    void severalChunksPerSegment_data();
    void severalChunksPerSegment();
    void waveformAndMetadata();
    void propertyTypes_data();
    void propertyTypes();
    void timestampChannel();
    void idsAndTextChannels();
    void daqmxScalesAndDigitalLines();
    void nonDaqmxScalingStatus();
    void truncatedLastSegment();
    void openEndedLastSegment();
    void preview();
    void badFiles_data();
    void badFiles();
    void unsupportedScaleFailsOnRead();
    void nonFiniteValueRefused();
};

void TestTdmsReader::registered()
{
    const RunReader &r = reader();
    QCOMPARE(QString::fromStdString(r.displayName()), QStringLiteral("NI TDMS"));
    QCOMPARE(r.extensions(), std::vector<std::string>{"tdms"});
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("run.TDMS"));
    QTemporaryDir dir;
    tw::Segment s;
    s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "c"}), tw::F64, 1)};
    s.raw = tw::Bytes().put(1.5).data();
    const QString p = writeTdms(dir, {s}, QStringLiteral("no-extension.bin"));
    QCOMPARE(QString::fromStdString(ReaderRegistry::instance().detect(p).name()),
             QStringLiteral("tdms"));
}

void TestTdmsReader::sniffConfidence_data()
{
    QTest::addColumn<QByteArray>("head");
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<int>("expected");
    tw::Segment s;
    s.objects = {tw::noData(tw::path({}))};
    const std::vector<std::uint8_t> ok = tw::segmentBytes(s);
    const QByteArray good(reinterpret_cast<const char *>(ok.data()), static_cast<int>(ok.size()));
    s.toc |= tw::BigEndian;
    const std::vector<std::uint8_t> okBe = tw::segmentBytes(s);
    s.version = 4711;
    const std::vector<std::uint8_t> badVersion = tw::segmentBytes(s);
    QTest::newRow("lead-in 4713") << good << "x.dat" << 100;
    QTest::newRow("lead-in big endian")
        << QByteArray(reinterpret_cast<const char *>(okBe.data()), static_cast<int>(okBe.size()))
        << "x.dat" << 100;
    QTest::newRow("tag, odd version")
        << QByteArray(reinterpret_cast<const char *>(badVersion.data()),
                      static_cast<int>(badVersion.size()))
        << "x.tdms" << 60;
    QTest::newRow("index file") << QByteArray("TDSh\x0e\0\0\0", 8) << "x.tdms_index" << 50;
    QTest::newRow("extension only") << QByteArray("time,speed\n") << "run.tdms" << 20;
    QTest::newRow("extension only, upper case") << QByteArray("abc") << "RUN.TDMS" << 20;
    QTest::newRow("nothing") << QByteArray("time,speed\n") << "run.csv" << 0;
    QTest::newRow("empty") << QByteArray() << "run.dat" << 0;
}

void TestTdmsReader::sniffConfidence()
{
    QFETCH(QByteArray, head);
    QFETCH(QString, fileName);
    QFETCH(int, expected);
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte *>(head.constData()),
                                           static_cast<std::size_t>(head.size()));
    QCOMPARE(reader().sniff(bytes, fileName.toStdString()), expected);
}

void TestTdmsReader::numericTypes_data()
{
    QTest::addColumn<quint32>("type");
    QTest::addColumn<bool>("bigEndian");
    QTest::addColumn<bool>("interleaved");
    QTest::addColumn<std::vector<double>>("values");
    const struct
    {
        const char *name;
        std::uint32_t type;
        std::vector<double> values;
    } types[] = {
        {"i8", tw::I8, {-128, -1, 0, 127}},
        {"i16", tw::I16, {-32768, -2, 1, 32767}},
        {"i32", tw::I32, {-2147483648.0, -3, 5, 2147483647.0}},
        {"i64", tw::I64, {-9007199254740992.0, -7, 11, 9007199254740992.0}},
        {"u8", tw::U8, {0, 1, 200, 255}},
        {"u16", tw::U16, {0, 2, 40000, 65535}},
        {"u32", tw::U32, {0, 3, 3000000000.0, 4294967295.0}},
        {"u64", tw::U64, {0, 4, 1e15, 18446744073709549568.0}},
        {"f32", tw::F32, {-1.5, 0.25, 3.0e38f, 1.0e-40f}},
        {"f64", tw::F64, {-1e308, 0.1, 1.0 / 3.0, 5e-324}},
        {"bool", tw::Bool, {0, 1, 1, 0}},
    };
    for (const auto &t : types)
        for (bool be : {false, true})
            for (bool il : {false, true})
                QTest::newRow(qPrintable(
                    QStringLiteral("%1 %2 %3")
                        .arg(t.name, be ? "BE" : "LE", il ? "interleaved" : "contiguous")))
                    << t.type << be << il << t.values;
}

void TestTdmsReader::numericTypes()
{
    QFETCH(quint32, type);
    QFETCH(bool, bigEndian);
    QFETCH(bool, interleaved);
    QFETCH(std::vector<double>, values);
    // Channel "x" of the type under test next to an f64 channel "y" (= 10 * index).
    tw::Segment s;
    s.toc = tw::MetaData | tw::NewObjList | tw::RawData | (bigEndian ? tw::BigEndian : 0u) |
            (interleaved ? tw::Interleaved : 0u);
    const auto n = static_cast<std::uint64_t>(values.size());
    s.objects = {tw::noData(tw::path({})), tw::noData(tw::path({"g"})),
                 tw::plain(tw::path({"g", "x"}), type, n),
                 tw::plain(tw::path({"g", "y"}), tw::F64, n)};
    tw::Bytes raw(bigEndian);
    if (interleaved) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            putAs(raw, type, values[i]);
            raw.put(10.0 * static_cast<double>(i));
        }
    } else {
        for (double v : values)
            putAs(raw, type, v);
        for (std::size_t i = 0; i < values.size(); ++i)
            raw.put(10.0 * static_cast<double>(i));
    }
    s.raw = raw.data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.channels.size(), std::size_t{2});
    QCOMPARE(cat.channels[0].samples, static_cast<std::int64_t>(values.size()));
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    QCOMPARE(data.size(), std::size_t{2});
    COMPARE_VALUES(data[0].values, values, 0.0, 0.0);
    COMPARE_VALUES(data[1].values, (std::vector<double>{0, 10, 20, 30}), 0.0, 0.0);
}

void TestTdmsReader::indexReuseAcrossSegments()
{
    // Segment 1 full index; segment 2 metadata with index 0x00000000 ("same as before") and a
    // changed property; segment 3 no metadata at all (kTocMetaData clear: everything as before).
    const std::string a = tw::path({"g", "a"});
    const std::string b = tw::path({"g", "b"});
    tw::Segment s1;
    s1.objects = {tw::noData(tw::path({})), tw::noData(tw::path({"g"})),
                  tw::plain(a, tw::I32, 2, {tw::Property::str("unit_string", "deg")}),
                  tw::plain(b, tw::F64, 2)};
    s1.raw = tw::Bytes().put(std::int32_t{1}).put(std::int32_t{2}).put(0.5).put(1.5).data();
    tw::Segment s2;
    s2.toc = tw::MetaData | tw::RawData;
    s2.objects = {tw::reuse(a, {tw::Property::str("unit_string", "rad")}), tw::reuse(b)};
    s2.raw = tw::Bytes().put(std::int32_t{3}).put(std::int32_t{4}).put(2.5).put(3.5).data();
    tw::Segment s3;
    s3.toc = tw::RawData;
    s3.raw = tw::Bytes().put(std::int32_t{5}).put(std::int32_t{6}).put(4.5).put(5.5).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s1, s2, s3});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.channels.size(), std::size_t{2});
    QCOMPARE(cat.channels[0].samples, std::int64_t{6});
    QCOMPARE(cat.channels[0].unit, std::string("rad")); // the later segment's value
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    COMPARE_VALUES(dataOf(data, "a")->values, (std::vector<double>{1, 2, 3, 4, 5, 6}), 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "b")->values, (std::vector<double>{0.5, 1.5, 2.5, 3.5, 4.5, 5.5}),
                   0.0, 0.0);
}

void TestTdmsReader::incrementalMetadata()
{
    // Segment 1: a, b. Segment 2 (no new object list): b has no data this time (0xFFFFFFFF), a
    // is not mentioned (keeps its index). Segment 3 (no new object list): only the new channel
    // c is listed; a keeps its index, b keeps "no data". Segment 4: new object list with c only.
    const std::string a = tw::path({"g", "a"});
    const std::string b = tw::path({"g", "b"});
    const std::string c = tw::path({"h", "c"});
    tw::Segment s1;
    s1.objects = {tw::noData(tw::path({})), tw::noData(tw::path({"g"})), tw::plain(a, tw::I16, 2),
                  tw::plain(b, tw::U8, 3)};
    s1.raw = tw::Bytes()
                 .put(std::int16_t{1})
                 .put(std::int16_t{2})
                 .put(std::uint8_t{7})
                 .put(std::uint8_t{8})
                 .put(std::uint8_t{9})
                 .data();
    tw::Segment s2;
    s2.toc = tw::MetaData | tw::RawData;
    s2.objects = {tw::noData(b)};
    s2.raw = tw::Bytes().put(std::int16_t{3}).put(std::int16_t{4}).data();
    tw::Segment s3;
    s3.toc = tw::MetaData | tw::RawData;
    s3.objects = {tw::noData(tw::path({"h"})), tw::plain(c, tw::F32, 1)};
    s3.raw = tw::Bytes().put(std::int16_t{5}).put(std::int16_t{6}).put(0.25f).data();
    tw::Segment s4;
    s4.toc = tw::MetaData | tw::NewObjList | tw::RawData;
    s4.objects = {tw::reuse(c)};
    s4.raw = tw::Bytes().put(0.75f).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s1, s2, s3, s4});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.channels.size(), std::size_t{3});
    QCOMPARE(cat.find("c")->group, std::string("h"));
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    COMPARE_VALUES(dataOf(data, "a")->values, (std::vector<double>{1, 2, 3, 4, 5, 6}), 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "b")->values, (std::vector<double>{7, 8, 9}), 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "c")->values, (std::vector<double>{0.25, 0.75}), 0.0, 0.0);
    QCOMPARE(cat.find("a")->samples, std::int64_t{6});
    QCOMPARE(cat.find("b")->samples, std::int64_t{3});
    QCOMPARE(cat.find("c")->samples, std::int64_t{2});
}

void TestTdmsReader::severalChunksPerSegment_data()
{
    QTest::addColumn<bool>("interleaved");
    QTest::addColumn<bool>("bigEndian");
    QTest::addColumn<int>("perChunk");
    QTest::addColumn<int>("chunks");
    for (bool il : {false, true})
        for (bool be : {false, true}) {
            const QString tag =
                QStringLiteral("%1 %2").arg(il ? "interleaved" : "contiguous", be ? "BE" : "LE");
            QTest::newRow(qPrintable(tag + " 3x4")) << il << be << 4 << 3;
            // Large chunks take the reader's bulk path; many small ones its windowed path.
            QTest::newRow(qPrintable(tag + " 2x5000")) << il << be << 5000 << 2;
            QTest::newRow(qPrintable(tag + " 3000x1")) << il << be << 1 << 3000;
        }
}

void TestTdmsReader::severalChunksPerSegment()
{
    QFETCH(bool, interleaved);
    QFETCH(bool, bigEndian);
    QFETCH(int, perChunk);
    QFETCH(int, chunks);
    // The index says perChunk values per channel; the raw data hold `chunks` such chunks.
    tw::Segment s;
    s.toc = tw::MetaData | tw::NewObjList | tw::RawData | (bigEndian ? tw::BigEndian : 0u) |
            (interleaved ? tw::Interleaved : 0u);
    const auto n = static_cast<std::uint64_t>(perChunk);
    s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "u"}), tw::U16, n),
                 tw::plain(tw::path({"g", "d"}), tw::F64, n)};
    tw::Bytes raw(bigEndian);
    std::vector<double> u, d;
    for (int c = 0; c < chunks; ++c) {
        std::vector<double> uc, dc;
        for (int i = 0; i < perChunk; ++i) {
            const int k = c * perChunk + i;
            uc.push_back(static_cast<double>(k % 65536));
            dc.push_back(0.5 * k - 3.0);
        }
        if (interleaved) {
            for (int i = 0; i < perChunk; ++i)
                raw.put(static_cast<std::uint16_t>(uc[static_cast<std::size_t>(i)]))
                    .put(dc[static_cast<std::size_t>(i)]);
        } else {
            for (double x : uc)
                raw.put(static_cast<std::uint16_t>(x));
            for (double x : dc)
                raw.put(x);
        }
        u.insert(u.end(), uc.begin(), uc.end());
        d.insert(d.end(), dc.begin(), dc.end());
    }
    s.raw = raw.data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s, s}); // the same segment twice
    std::vector<double> u2 = u, d2 = d;
    u2.insert(u2.end(), u.begin(), u.end());
    d2.insert(d2.end(), d.begin(), d.end());
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.find("u")->samples, static_cast<std::int64_t>(u2.size()));
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    COMPARE_VALUES(dataOf(data, "u")->values, u2, 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "d")->values, d2, 0.0, 0.0);
    // Only d, by id: the same values.
    const std::vector<std::string> ids{"d"};
    COMPARE_VALUES(reader().read(p, ids, {}).front().values, d2, 0.0, 0.0);
}

void TestTdmsReader::waveformAndMetadata()
{
    const tw::Timestamp start{1704067200 + tw::kSeconds1904To1970,
                              0x8000000000000000ull}; // 2024-01-01T00:00:00.5Z
    tw::Segment s;
    s.objects = {
        tw::noData(tw::path({}),
                   {tw::Property::str("name", "run 7"), tw::Property::str("author", "bench")}),
        tw::noData(tw::path({"Measured Data"}), {tw::Property::str("description", "run-up")}),
        tw::plain(
            tw::path({"Measured Data", "casing"}), tw::F64, 3,
            {tw::Property::f64("wf_increment", 1e-4), tw::Property::f64("wf_start_offset", 0.25),
             tw::Property::time("wf_start_time", start), tw::Property::str("wf_xunit_string", "s"),
             tw::Property::str("unit_string", "deg"),
             tw::Property::str("NI_ChannelName", "Dev1/ai0")})};
    s.raw = tw::Bytes().put(0.1).put(0.2).put(0.3).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.reader, std::string("tdms"));
    QCOMPARE(cat.property("name").value_or("?"), std::string("run 7"));
    QCOMPARE(cat.property("author").value_or("?"), std::string("bench"));
    QCOMPARE(cat.property("Measured Data/description").value_or("?"), std::string("run-up"));
    const SourceChannel &c = cat.channels.at(0);
    QCOMPARE(c.id, std::string("casing"));
    QCOMPARE(c.group, std::string("Measured Data"));
    QCOMPARE(c.unit, std::string("deg"));
    QCOMPARE(c.guess, QuantityGuess::AngularDisplacement);
    QVERIFY(c.dt_s.has_value());
    TORSION_COMPARE_NEAR(*c.dt_s, 1e-4, 0.0, 0.0);
    TORSION_COMPARE_NEAR(c.start_s, 0.25, 0.0, 0.0);
    QCOMPARE(propertyOf(c, "wf_start_time"), std::string("2024-01-01T00:00:00.5Z"));
    QCOMPARE(propertyOf(c, "NI_ChannelName"), std::string("Dev1/ai0"));
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    QVERIFY(data.at(0).dt_s.has_value());
    TORSION_COMPARE_NEAR(*data[0].dt_s, 1e-4, 0.0, 0.0);
    TORSION_COMPARE_NEAR(data[0].start_s, 0.25, 0.0, 0.0);
}

void TestTdmsReader::propertyTypes_data()
{
    QTest::addColumn<int>("which");
    QTest::addColumn<bool>("bigEndian");
    QTest::addColumn<QString>("expected");
    const char *texts[] = {"-5",
                           "-300",
                           "-70000",
                           "-5000000000",
                           "250",
                           "65000",
                           "4000000000",
                           "18000000000000000000",
                           "0.5",
                           "0.1",
                           "text ''q''",
                           "true",
                           "1904-01-01T00:00:01.25Z"};
    for (bool be : {false, true})
        for (int i = 0; i < 13; ++i)
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(i).arg(be ? "BE" : "LE")))
                << i << be << QString::fromUtf8(texts[i]);
}

void TestTdmsReader::propertyTypes()
{
    QFETCH(int, which);
    QFETCH(bool, bigEndian);
    QFETCH(QString, expected);
    const tw::Property props[] = {
        tw::Property::of("p", tw::I8, -5),
        tw::Property::of("p", tw::I16, -300),
        tw::Property::of("p", tw::I32, -70000),
        tw::Property::of("p", tw::I64, -5000000000),
        {"p", tw::U8, std::uint64_t{250}},
        {"p", tw::U16, std::uint64_t{65000}},
        {"p", tw::U32, std::uint64_t{4000000000u}},
        {"p", tw::U64, std::uint64_t{18000000000000000000ull}},
        {"p", tw::F32, 0.5},
        tw::Property::f64("p", 0.1),
        tw::Property::str("p", "text ''q''"),
        tw::Property::of("p", tw::Bool, 1),
        tw::Property::time("p", {1, 0x4000000000000000ull}),
    };
    tw::Segment s;
    s.toc |= bigEndian ? tw::BigEndian : 0u;
    s.objects = {tw::noData(tw::path({}), {props[which]}),
                 tw::plain(tw::path({"g", "c"}), tw::I8, 1, {props[which]})};
    s.raw = {std::uint8_t{3}};
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(QString::fromStdString(cat.property("p").value_or("<absent>")), expected);
    QCOMPARE(QString::fromStdString(propertyOf(cat.channels.at(0), "p")), expected);
}

void TestTdmsReader::timestampChannel()
{
    for (bool be : {false, true}) {
        tw::Segment s;
        s.toc |= be ? tw::BigEndian : 0u;
        s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "t"}), tw::Time, 3)};
        // 2026-12-17T00:00:00Z + 0, + 1.5 s, + 3.25 s (fractions exact in binary).
        const std::int64_t t0 = 1797465600 + tw::kSeconds1904To1970;
        s.raw = tw::Bytes(be)
                    .time({t0, 0})
                    .time({t0 + 1, 0x8000000000000000ull})
                    .time({t0 + 3, 0x4000000000000000ull})
                    .data();
        QTemporaryDir dir;
        const QString p = writeTdms(dir, {s});
        const ChannelCatalogue cat = reader().listChannels(p, {});
        const SourceChannel &c = cat.channels.at(0);
        QCOMPARE(c.unit, std::string("s"));
        QCOMPARE(c.guess, QuantityGuess::Time);
        QCOMPARE(propertyOf(c, "time_zero"), std::string("2026-12-17T00:00:00Z"));
        COMPARE_VALUES(reader().read(p, {}, {}).at(0).values, (std::vector<double>{0, 1.5, 3.25}),
                       0.0, 0.0);
    }
}

void TestTdmsReader::idsAndTextChannels()
{
    // "speed" in two groups -> "group/speed"; "ring" unique -> "ring"; a string channel is not
    // listed (warning) and reading it by id is a clear error.
    tw::Segment s;
    tw::Object text = tw::plain(tw::path({"A", "note"}), tw::String, 2);
    tw::Bytes strings;
    strings.put(std::uint32_t{2}).put(std::uint32_t{5});
    const std::string chars = "ababc";
    for (char ch : chars)
        strings.put(static_cast<std::uint8_t>(ch));
    text.stringBytes = strings.data().size();
    s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"A", "speed"}), tw::F64, 1), text,
                 tw::plain(tw::path({"B", "speed"}), tw::F64, 1),
                 tw::plain(tw::path({"B", "ring"}), tw::F64, 1)};
    s.raw = tw::Bytes().put(1.0).raw(strings.data()).put(2.0).put(3.0).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.channels.size(), std::size_t{3});
    QCOMPARE(cat.channels[0].id, std::string("A/speed"));
    QCOMPARE(cat.channels[1].id, std::string("B/speed"));
    QCOMPARE(cat.channels[2].id, std::string("ring"));
    QVERIFY(hasWarning(cat, QStringLiteral("/'A'/'note'")));
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    COMPARE_VALUES(dataOf(data, "B/speed")->values, (std::vector<double>{2.0}), 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "ring")->values, (std::vector<double>{3.0}), 0.0, 0.0);
    const std::vector<std::string> textId{"note"};
    try {
        (void)reader().read(p, textId, {});
        QFAIL("read a string channel as numbers");
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains("tdsTypeString"), e.what());
    }
    const std::vector<std::string> unknown{"speed"}; // ambiguous name
    QVERIFY_THROWS_EXCEPTION(InputError, (void)reader().read(p, unknown, {}));
}

void TestTdmsReader::daqmxScalesAndDigitalLines()
{
    // Segment 1: DAQmx format-changing scalers, one raw buffer of width 8 per sample:
    //   bytes 0-1 i16 -> channel "lin" (NI_Scale[1] Linear on scaler 0),
    //   bytes 2-5 i32 -> channel "poly" (NI_Scale[1] Polynomial on scaler 0, NI_Scale[2] Linear
    //   on scale 1: chained), bytes 6-7 unused. Two chunks of 3 samples.
    // Segment 2: DAQmx digital line scalers on a 1-byte buffer: lines 0 and 2 -> "line0",
    //   "line2" (no scales: 0/1 values).
    using tw::Property;
    tw::Object lin;
    lin.path = tw::path({"dev", "lin"});
    lin.index = tw::Object::Index::Daqmx;
    lin.count = 3;
    lin.scalers = {{tw::DI16, 0, 0, 0, 0}};
    lin.widths = {8};
    lin.properties = {Property::str("NI_Scaling_Status", "unscaled"),
                      Property::u32("NI_Number_Of_Scales", 2),
                      Property::str("NI_Scale[1]_Scale_Type", "Linear"),
                      Property::f64("NI_Scale[1]_Linear_Slope", 0.5),
                      Property::f64("NI_Scale[1]_Linear_Y_Intercept", -1.0),
                      Property::u32("NI_Scale[1]_Linear_Input_Source", 0),
                      Property::str("unit_string", "V")};
    tw::Object poly = lin;
    poly.path = tw::path({"dev", "poly"});
    poly.scalers = {{tw::DI32, 0, 2, 0, 0}};
    poly.properties = {Property::u32("NI_Number_Of_Scales", 3),
                       Property::str("NI_Scale[1]_Scale_Type", "Polynomial"),
                       Property::u32("NI_Scale[1]_Polynomial_Coefficients_Size", 3),
                       Property::f64("NI_Scale[1]_Polynomial_Coefficients[0]", 1.0),
                       Property::f64("NI_Scale[1]_Polynomial_Coefficients[1]", 2.0),
                       Property::f64("NI_Scale[1]_Polynomial_Coefficients[2]", 0.25),
                       Property::u32("NI_Scale[1]_Polynomial_Input_Source", 0),
                       Property::str("NI_Scale[2]_Scale_Type", "Linear"),
                       Property::f64("NI_Scale[2]_Linear_Slope", 10.0),
                       Property::f64("NI_Scale[2]_Linear_Y_Intercept", 0.0),
                       Property::u32("NI_Scale[2]_Linear_Input_Source", 1),
                       Property::str("unit_string", "rpm")};
    tw::Segment s1;
    s1.toc = tw::MetaData | tw::NewObjList | tw::RawData | tw::DaqmxRawData;
    s1.objects = {tw::noData(tw::path({})), tw::noData(tw::path({"dev"})), lin, poly};
    const std::int16_t rawLin[] = {100, -100, 0, 32767, -32768, 7};
    const std::int32_t rawPoly[] = {0, 1, -2, 10, 1000, -7};
    tw::Bytes r1;
    for (int i = 0; i < 6; ++i)
        r1.put(rawLin[i]).put(rawPoly[i]).put(std::uint16_t{0xABCD});
    s1.raw = r1.data();

    tw::Object l0;
    l0.path = tw::path({"dio", "line0"});
    l0.index = tw::Object::Index::DaqmxDigital;
    l0.count = 4;
    l0.scalers = {{tw::DU8, 0, 0, 0, 0}};
    l0.widths = {1};
    tw::Object l2 = l0;
    l2.path = tw::path({"dio", "line2"});
    l2.scalers = {{tw::DU8, 0, 2, 0, 0}};
    tw::Segment s2;
    s2.toc = tw::MetaData | tw::NewObjList | tw::RawData | tw::DaqmxRawData;
    s2.objects = {tw::noData(tw::path({"dio"})), l0, l2};
    s2.raw = {0b101, 0b001, 0b100, 0b010};

    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s1, s2});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QCOMPARE(cat.channels.size(), std::size_t{4});
    QCOMPARE(cat.find("lin")->samples, std::int64_t{6});
    QCOMPARE(cat.find("lin")->unit, std::string("V"));
    QCOMPARE(cat.find("line2")->samples, std::int64_t{4});
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    std::vector<double> lv, pv;
    for (int i = 0; i < 6; ++i) {
        lv.push_back(0.5 * rawLin[i] - 1.0);
        const double x = rawPoly[i];
        pv.push_back(10.0 * (1.0 + 2.0 * x + 0.25 * x * x));
    }
    COMPARE_VALUES(dataOf(data, "lin")->values, lv, 0.0, 1e-15);
    COMPARE_VALUES(dataOf(data, "poly")->values, pv, 0.0, 1e-15);
    COMPARE_VALUES(dataOf(data, "line0")->values, (std::vector<double>{1, 1, 0, 0}), 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "line2")->values, (std::vector<double>{1, 0, 1, 0}), 0.0, 0.0);
}

void TestTdmsReader::nonDaqmxScalingStatus()
{
    // A plain channel with a Linear scale: applied when NI_Scaling_Status is "unscaled", left
    // alone when the data are already scaled.
    for (const char *status : {"unscaled", "scaled"}) {
        tw::Segment s;
        s.objects = {
            tw::noData(tw::path({})),
            tw::plain(tw::path({"g", "c"}), tw::I16, 2,
                      {tw::Property::str("NI_Scaling_Status", status),
                       tw::Property::u32("NI_Number_Of_Scales", 1),
                       tw::Property::str("NI_Scale[0]_Scale_Type", "Linear"),
                       tw::Property::f64("NI_Scale[0]_Linear_Slope", 2.0),
                       tw::Property::f64("NI_Scale[0]_Linear_Y_Intercept", 1.0),
                       tw::Property::u32("NI_Scale[0]_Linear_Input_Source", 0xFFFFFFFFu)})};
        s.raw = tw::Bytes().put(std::int16_t{3}).put(std::int16_t{-4}).data();
        QTemporaryDir dir;
        const QString p = writeTdms(dir, {s});
        const std::vector<double> expected = std::string(status) == "unscaled"
                                                 ? std::vector<double>{7, -7}
                                                 : std::vector<double>{3, -4};
        COMPARE_VALUES(reader().read(p, {}, {}).at(0).values, expected, 0.0, 0.0);
    }
}

void TestTdmsReader::truncatedLastSegment()
{
    // Three segments of 2 chunks x 2 values (i32 "a", f64 "b"); the file ends 5 bytes into the
    // second chunk of segment 3: chunk 1 of segment 3 is kept, the rest dropped with a warning.
    const std::string a = tw::path({"g", "a"});
    const std::string b = tw::path({"g", "b"});
    std::vector<tw::Segment> segs;
    std::vector<double> av, bv;
    for (int k = 0; k < 3; ++k) {
        tw::Segment s;
        s.toc = k == 0 ? (tw::MetaData | tw::NewObjList | tw::RawData) : tw::RawData;
        if (k == 0)
            s.objects = {tw::noData(tw::path({})), tw::plain(a, tw::I32, 2),
                         tw::plain(b, tw::F64, 2)};
        tw::Bytes raw;
        for (int c = 0; c < 2; ++c) {
            const int base = 4 * k + 2 * c;
            raw.put(std::int32_t{base}).put(std::int32_t{base + 1});
            raw.put(base * 0.5).put((base + 1) * 0.5);
            if (k < 2 || c == 0) {
                av.insert(av.end(), {double(base), double(base + 1)});
                bv.insert(bv.end(), {base * 0.5, (base + 1) * 0.5});
            }
        }
        s.raw = raw.data();
        segs.push_back(s);
    }
    std::vector<std::uint8_t> bytes = tw::fileBytes(segs);
    bytes.resize(bytes.size() - 24 + 5); // the second chunk of segment 3 is 24 bytes
    QTemporaryDir dir;
    const QString p = dir.filePath(QStringLiteral("cut.tdms"));
    QVERIFY(tw::writeFile(p, bytes));
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QVERIFY2(hasWarning(cat, QStringLiteral("segment 3")), "no warning naming segment 3");
    QVERIFY(hasWarning(cat, QStringLiteral("1 of 2 chunks intact")));
    QCOMPARE(cat.find("a")->samples, std::int64_t{10});
    const std::vector<ChannelData> data = reader().read(p, {}, {});
    COMPARE_VALUES(dataOf(data, "a")->values, av, 0.0, 0.0);
    COMPARE_VALUES(dataOf(data, "b")->values, bv, 0.0, 0.0);
}

void TestTdmsReader::openEndedLastSegment()
{
    // Next-segment offset 0xFFFFFFFFFFFFFFFF: the writer never closed the file. The segment
    // runs to the end of the file (3 chunks of 1 value here).
    tw::Segment s1;
    s1.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "x"}), tw::F64, 1)};
    s1.raw = tw::Bytes().put(1.0).data();
    tw::Segment s2;
    s2.toc = tw::RawData;
    s2.nextOffset = 0xFFFFFFFFFFFFFFFFull;
    s2.raw = tw::Bytes().put(2.0).put(3.0).put(4.0).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s1, s2});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QVERIFY(hasWarning(cat, QStringLiteral("0xFFFFFFFFFFFFFFFF")));
    QVERIFY(hasWarning(cat, QStringLiteral("segment 2")));
    COMPARE_VALUES(reader().read(p, {}, {}).at(0).values, (std::vector<double>{1, 2, 3, 4}), 0.0,
                   0.0);
}

void TestTdmsReader::preview()
{
    tw::Segment s;
    s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "x"}), tw::I32, 5000)};
    tw::Bytes raw;
    double sum = 0.0;
    for (int i = 0; i < 5000; ++i) {
        raw.put(std::int32_t{i * 3 - 7});
        sum += i * 3 - 7;
    }
    s.raw = raw.data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s, s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    const std::vector<ChannelPreview> big = reader().preview(p, cat, {}, 3, 1 << 20);
    QCOMPARE(big.size(), std::size_t{1});
    COMPARE_VALUES(big[0].first, (std::vector<double>{-7, -4, -1}), 0.0, 0.0);
    QVERIFY(big[0].last.has_value());
    TORSION_COMPARE_NEAR(*big[0].last, 4999 * 3 - 7, 0.0, 0.0);
    QVERIFY(big[0].mean.has_value());
    TORSION_COMPARE_NEAR(*big[0].mean, sum / 5000.0, 0.0, 1e-15);
    const std::vector<ChannelPreview> small = reader().preview(p, cat, {}, 2, 1000);
    QVERIFY(!small[0].mean.has_value()); // 40 000 bytes of data > the limit
    QVERIFY(small[0].last.has_value());
    COMPARE_VALUES(small[0].first, (std::vector<double>{-7, -4}), 0.0, 0.0);
}

void TestTdmsReader::badFiles_data()
{
    QTest::addColumn<std::vector<std::uint8_t>>("bytes");
    QTest::addColumn<QStringList>("fragments");
    const std::string c = tw::path({"g", "c"});
    auto good = [&] {
        tw::Segment s;
        s.objects = {tw::noData(tw::path({})), tw::plain(c, tw::F64, 2)};
        s.raw = tw::Bytes().put(1.0).put(2.0).data();
        return s;
    };
    {
        tw::Segment s = good();
        s.rawOffset = 1u << 20;
        s.nextOffset = 1u << 21;
        QTest::newRow("raw offset past end")
            << tw::fileBytes({s})
            << QStringList{"segment 1 at byte 0", "raw data offset", "past the end of the file"};
    }
    {
        tw::Segment s = good();
        s.rawOffset = 100;
        s.nextOffset = 50;
        QTest::newRow("raw offset beyond next")
            << tw::fileBytes({s}) << QStringList{"segment 1", "beyond the next-segment offset"};
    }
    {
        std::vector<std::uint8_t> b = tw::fileBytes({good()});
        const std::size_t second = b.size();
        b.insert(b.end(), b.begin(), b.end());
        b[second] = 'X';
        QTest::newRow("bad tag in segment 2")
            << b << QStringList{"segment 2 at byte " + QString::number(second), "'TDSm'"};
    }
    {
        tw::Segment s = good();
        s.version = 4711;
        QTest::newRow("bad version")
            << tw::fileBytes({s}) << QStringList{"version 4711", "4712 or 4713"};
    }
    {
        tw::Segment s = good();
        s.objects[1].type = 0x77;
        QTest::newRow("unknown type code")
            << tw::fileBytes({s}) << QStringList{"segment 1", "unknown data type code 0x77"};
    }
    {
        tw::Segment s = good();
        s.objects[1].count = 1ull << 60;
        QTest::newRow("absurd count") << tw::fileBytes({s}) << QStringList{"absurd value count"};
    }
    {
        tw::Segment s = good();
        s.raw.push_back(0);
        QTest::newRow("raw size not whole chunks")
            << tw::fileBytes({s}) << QStringList{"17 bytes", "whole number of chunks of 16"};
    }
    {
        tw::Segment s = good();
        s.objects[1] = tw::reuse(c);
        QTest::newRow("reuse without index")
            << tw::fileBytes({s}) << QStringList{"reuses the previous raw data index"};
    }
    {
        tw::Segment s = good();
        s.objects[1].path = "/'g'/c";
        QTest::newRow("malformed path")
            << tw::fileBytes({s}) << QStringList{"malformed object path"};
    }
    {
        tw::Segment s = good();
        s.objects[1].dimension = 2;
        QTest::newRow("dimension 2") << tw::fileBytes({s}) << QStringList{"array dimension 2"};
    }
    {
        tw::Segment s = good();
        s.tag = "TDSh";
        QTest::newRow("index file") << tw::fileBytes({s}) << QStringList{"index file"};
    }
    {
        tw::Segment s = good();
        s.objects[0].properties = {tw::Property::of("p", 0x55, 1)};
        QTest::newRow("unknown property type")
            << tw::fileBytes({s}) << QStringList{"property 'p'", "unknown data type code 0x55"};
    }
    {
        tw::Segment s = good();
        s.raw.clear();
        s.rawOffset = 4;
        s.nextOffset = 4;
        // metadata cut to 4 bytes: object count says 2, nothing follows
        QTest::newRow("metadata cut")
            << tw::fileBytes({s}) << QStringList{"segment 1", "object count"};
    }
    QTest::newRow("too short") << std::vector<std::uint8_t>{'T', 'D', 'S', 'm'}
                               << QStringList{"shorter than a 28-byte lead-in"};
}

void TestTdmsReader::badFiles()
{
    QFETCH(std::vector<std::uint8_t>, bytes);
    QFETCH(QStringList, fragments);
    QTemporaryDir dir;
    const QString p = dir.filePath(QStringLiteral("bad.tdms"));
    QVERIFY(tw::writeFile(p, bytes));
    try {
        (void)reader().listChannels(p, {});
        (void)reader().read(p, {}, {});
        QFAIL("accepted a file that must be refused");
    } catch (const InputError &e) {
        const QString m = QString::fromStdString(e.what());
        QCOMPARE(QString::fromStdString(e.location().file), p);
        QVERIFY2(m.contains(p), qPrintable(m));
        for (const QString &f : fragments)
            QVERIFY2(m.contains(f), qPrintable("lacks '" + f + "': " + m));
    }
}

void TestTdmsReader::unsupportedScaleFailsOnRead()
{
    tw::Segment s;
    s.objects = {tw::noData(tw::path({})),
                 tw::plain(tw::path({"g", "temp"}), tw::F64, 1,
                           {tw::Property::str("NI_Scaling_Status", "unscaled"),
                            tw::Property::u32("NI_Number_Of_Scales", 1),
                            tw::Property::str("NI_Scale[0]_Scale_Type", "Thermocouple")})};
    s.raw = tw::Bytes().put(1.0).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    const ChannelCatalogue cat = reader().listChannels(p, {});
    QVERIFY(hasWarning(cat, QStringLiteral("Thermocouple")));
    try {
        (void)reader().read(p, {}, {});
        QFAIL("read a channel with an unsupported scale");
    } catch (const InputError &e) {
        const QString m = e.what();
        QVERIFY2(m.contains("/'g'/'temp'") && m.contains("NI_Scale[0]") &&
                     m.contains("Thermocouple") && m.contains("not supported"),
                 qPrintable(m));
    }
}

void TestTdmsReader::nonFiniteValueRefused()
{
    tw::Segment s;
    s.objects = {tw::noData(tw::path({})), tw::plain(tw::path({"g", "x"}), tw::F64, 3)};
    s.raw = tw::Bytes().put(1.0).put(std::nan("")).put(2.0).data();
    QTemporaryDir dir;
    const QString p = writeTdms(dir, {s});
    try {
        (void)reader().read(p, {}, {});
        QFAIL("returned a NaN");
    } catch (const InputError &e) {
        QVERIFY2(QString(e.what()).contains("value 1 is not finite"), e.what());
    }
}

QTEST_GUILESS_MAIN(TestTdmsReader)
#include "tst_tdmsreader.moc"
