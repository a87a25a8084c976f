// The streaming JSON writer against Qt's own: numbers, strings, nested documents and the order
// tracks must read exactly as QJsonDocument::toJson(Indented) prints them (Qt is the truth here).

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/io/JsonText.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

using namespace torsion::core;

namespace {

/// Qt's text of one value, as an element of a compact array.
QByteArray qtText(const QJsonValue &v)
{
    const QByteArray a = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    return a.mid(1, a.size() - 2);
}

/// What `write` sends through a JsonTextWriter, captured in memory.
template <class Write> QByteArray written(Write write)
{
    char *data = nullptr;
    std::size_t size = 0;
    std::FILE *f = open_memstream(&data, &size);
    {
        JsonTextWriter w(f);
        write(w);
        w.finish();
    }
    std::fclose(f);
    QByteArray out(data, static_cast<qsizetype>(size));
    std::free(data);
    return out;
}

QJsonArray array(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(std::isfinite(x) ? QJsonValue(x) : QJsonValue());
    return a;
}

} // namespace

class TestJsonText : public QObject
{
    Q_OBJECT

private slots:
    void numbersAsQtWritesThem();
    void stringsAsQtEscapesThem();
    void documentsAsQtLaysThemOut();
    void streamedMemberSortedIn();
    void tracksAsTheirDocument_data();
    void tracksAsTheirDocument();
    void misuseIsRefused();
};

void TestJsonText::numbersAsQtWritesThem()
{
    std::vector<double> values = {0.0,
                                  -0.0,
                                  1.0,
                                  -7.0,
                                  0.5,
                                  1e-4,
                                  1.5e-4,
                                  1e-5,
                                  1e4,
                                  1e5,
                                  1.2e5,
                                  1e15,
                                  1e16,
                                  9007199254740992.0,
                                  9007199254740994.0,
                                  -9007199254740992.0,
                                  123456789012345678.0,
                                  1e21,
                                  1e100,
                                  1e-300,
                                  5e-324,
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::min(),
                                  0.1,
                                  1.0 / 3.0};
    std::mt19937_64 rng(20261223);
    for (int i = 0; i < 40000; ++i) {
        const std::uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        if (std::isfinite(d))
            values.push_back(d);
        const double e = std::ldexp(static_cast<double>(rng() % 1000000) / 1000.0,
                                    static_cast<int>(rng() % 140) - 70);
        values.push_back(e);
        values.push_back(-std::round(e));
        values.push_back(static_cast<double>(rng() % 100000) *
                         std::pow(10.0, static_cast<int>(rng() % 44) - 22));
    }
    int mismatches = 0;
    for (double d : values) {
        std::string mine;
        appendJsonNumber(mine, d);
        const QByteArray qt = qtText(QJsonValue(d));
        if (qt != QByteArray::fromStdString(mine) && ++mismatches <= 5)
            qWarning("%.17g: Qt %s, writer %s", d, qt.constData(), mine.c_str());
    }
    QCOMPARE(mismatches, 0);
    for (double d : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        std::string mine;
        appendJsonNumber(mine, d);
        QCOMPARE(QByteArray::fromStdString(mine), qtText(QJsonValue())); // null, as jsonNumber
    }
}

void TestJsonText::stringsAsQtEscapesThem()
{
    std::string all;
    for (int c = 1; c < 128; ++c)
        all += static_cast<char>(c);
    const std::vector<std::string> texts = {
        "", all, "a \"quoted\" \\ back\\slash", "tab\tnew\nline\r\n",
        "\xC2\xB0"
        "C, \xE6\x97\xA5\xE6\x9C\xAC (UTF-8), \xF0\x9F\x98\x80"};
    for (const std::string &s : texts) {
        std::string mine;
        appendJsonString(mine, s);
        QCOMPARE(QByteArray::fromStdString(mine), qtText(QString::fromStdString(s)));
    }
}

void TestJsonText::documentsAsQtLaysThemOut()
{
    const QJsonObject doc{
        {"b_empty_object", QJsonObject{}},
        {"a_empty_array", QJsonArray{}},
        {"nested", QJsonObject{{"list", QJsonArray{1, 2.5, QJsonArray{}, QJsonObject{{"x", true}}}},
                               {"null", QJsonValue()},
                               {"no", false},
                               {"big", QJsonValue(qint64(1) << 60)},
                               {"text", "line\n\"two\""}}},
        {"z", -0.25},
    };
    const QByteArray expected = QJsonDocument(doc).toJson(QJsonDocument::Indented);
    QCOMPARE(written([&](JsonTextWriter &w) { w.value(doc); }), expected);
    QCOMPARE(written([](JsonTextWriter &w) { w.value(QJsonObject{}); }),
             QJsonDocument(QJsonObject{}).toJson(QJsonDocument::Indented));
    // Built call by call, the same text.
    QCOMPARE(written([](JsonTextWriter &w) {
                 w.beginObject();
                 w.key("a");
                 w.numbers(std::vector<double>{1.0, 0.5});
                 w.key("b");
                 w.string("s");
                 w.endObject();
             }),
             QJsonDocument(QJsonObject{{"a", QJsonArray{1, 0.5}}, {"b", "s"}})
                 .toJson(QJsonDocument::Indented));
}

void TestJsonText::streamedMemberSortedIn()
{
    const QJsonObject members{{"b", 1}, {"d", QJsonArray{2, 3}}};
    for (const char *key : {"a", "c", "e"}) {
        QJsonObject all = members;
        all.insert(QLatin1String(key), QJsonArray{0.125, 4});
        const QByteArray got = written([&](JsonTextWriter &w) {
            w.objectWith(members, key, [&] { w.numbers(std::vector<double>{0.125, 4.0}); });
        });
        QCOMPARE(got, QJsonDocument(all).toJson(QJsonDocument::Indented));
    }
}

void TestJsonText::tracksAsTheirDocument_data()
{
    // Up to kJsonLaidOutInParallelUpTo_numbers, the second channel is laid out on a thread of
    // its own; above it, every channel is written as it is laid out.
    QTest::addColumn<int>("blocks");
    QTest::newRow("laid out in parallel") << 30000;
    QTest::newRow("laid out in turn") << 45000;
}

void TestJsonText::tracksAsTheirDocument()
{
    QFETCH(int, blocks);
    // Three channels given out of key order, an empty track, a NaN amplitude.
    RunTracks t;
    t.warnings = {"first warning", "second \"quoted\""};
    ChannelTracks ring{"ring", {}, {}};
    ring.tracks.push_back({1.5, {1000.0, 1012.5}, {1e-4, 2.5e-5}, {0.25, -3.0}, {1e-6, 2e-6}});
    ring.tracks.push_back({2.0, {}, {}, {}, {}});
    ChannelTracks casing{"casing", {}, {}};
    casing.tracks.push_back({4.5, {2000.0}, {std::nan("")}, {1.0}, {3e-7}});
    // Long tracks: the writer flushes its buffer many times within one array.
    for (const double order : {6.0, 7.5, 9.0}) {
        OrderTrack k{order, {}, {}, {}, {}};
        for (int b = 0; b < blocks; ++b) {
            k.speed_rpm.push_back(1000.0 + b / 15.0);
            k.amplitude_rad.push_back(1e-4 / (1.0 + b % 97));
            k.phase_rad.push_back(std::remainder(0.001 * b * order, 6.283185307179586));
            k.amplitudeStdErr_rad.push_back(1e-7 * (1 + b % 13));
        }
        casing.tracks.push_back(std::move(k));
    }
    ChannelTracks tacho{"tacho", {}, {}};
    tacho.tracks.push_back(
        {1.0, {1500.0, 1501.0, 1502.0}, {0.5, 0.25, 0.125}, {0.0, 1.0, 2.0}, {1e-3, 1e-3, 1e-3}});
    t.channels = {ring, tacho, casing};
    std::size_t numbers = 0;
    for (const ChannelTracks &c : t.channels)
        for (const OrderTrack &k : c.tracks)
            numbers += 4 * k.speed_rpm.size();
    QCOMPARE(numbers <= kJsonLaidOutInParallelUpTo_numbers, blocks == 30000);

    QJsonObject channels;
    for (const ChannelTracks &c : t.channels) {
        QJsonArray tracks;
        for (const OrderTrack &k : c.tracks)
            tracks.append(QJsonObject{{"order", k.order},
                                      {"speed_rpm", array(k.speed_rpm)},
                                      {"amplitude_rad", array(k.amplitude_rad)},
                                      {"phase_rad", array(k.phase_rad)},
                                      {"amplitude_stderr_rad", array(k.amplitudeStdErr_rad)}});
        channels.insert(QString::fromStdString(c.channel), tracks);
    }
    const QJsonObject extra{{"file", "run.csv"}, {"ring_inertia_kg_m2", 0.042}};
    QJsonObject expected = extra;
    expected.insert("channels", channels);
    expected.insert("warnings", QJsonArray{"first warning", "second \"quoted\""});
    QCOMPARE(written([&](JsonTextWriter &w) { writeTracksJson(w, t, extra); }),
             QJsonDocument(expected).toJson(QJsonDocument::Indented));
}

void TestJsonText::misuseIsRefused()
{
    char *data = nullptr;
    std::size_t size = 0;
    std::FILE *f = open_memstream(&data, &size);
    {
        JsonTextWriter w(f);
        QVERIFY_THROWS_EXCEPTION(std::logic_error, w.key("outside"));
        w.beginObject();
        QVERIFY_THROWS_EXCEPTION(std::logic_error, w.number(1.0)); // no key
        QVERIFY_THROWS_EXCEPTION(std::logic_error, w.endArray());
        QVERIFY_THROWS_EXCEPTION(std::logic_error, w.finish());
        w.key("k");
        QVERIFY_THROWS_EXCEPTION(std::logic_error, w.key("again"));
    }
    std::fclose(f);
    std::free(data);
}

QTEST_GUILESS_MAIN(TestJsonText)
#include "tst_jsontext.moc"
