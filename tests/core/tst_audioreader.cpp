// The audio reader (libsndfile) against files written by two independent tools: libsndfile via
// python3-soundfile and sox (tests/data/tools/make_audio_hdf5_fixtures.py, outputs committed in
// tests/data/import/). Every sample is compared with the formula that generated it; integer PCM
// must read as code / 2^(N-1) exactly, float samples exactly as stored.

#include <TestCompare.h>

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QTest>

#include <algorithm>
#include <cstdint>

using namespace torsion::core;

namespace {

// --- the fixture script's formulas, evaluated independently ---------------------------------

std::int64_t code16(std::int64_t i, int c)
{
    if (i == 0)
        return c == 0 ? -32768 : 32767;
    if (i == 1)
        return c == 0 ? 32767 : -32768;
    return (i * 7919 + c * 12345) % 65536 - 32768;
}

std::int64_t code24(std::int64_t i, int c)
{
    if (i == 0)
        return -8388608;
    if (i == 1)
        return 8388607;
    return (i * 104729 + c * 999331) % 16777216 - 8388608;
}

double floatValue(std::int64_t i, int c)
{
    return c == 0 ? static_cast<double>(i - 500) / 64.0 : -3.0 + static_cast<double>(i) / 1024.0;
}

enum class Formula { Pcm16, Pcm24, Float };

double expected(Formula f, std::int64_t i, int c)
{
    switch (f) {
    case Formula::Pcm16:
        return static_cast<double>(code16(i, c)) / 32768.0;
    case Formula::Pcm24:
        return static_cast<double>(code24(i, c)) / 8388608.0;
    case Formula::Float:
        return floatValue(i, c);
    }
    return 0.0;
}

QString importFile(const char *name)
{
    return QStringLiteral(TORSION_TEST_DATA_DIR "/import/") + QString::fromLatin1(name);
}

const RunReader &audio()
{
    const RunReader *r = ReaderRegistry::instance().find("audio");
    if (!r)
        qFatal("no reader 'audio' registered");
    return *r;
}

QByteArray head(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.read(static_cast<qint64>(kSniffBytes));
}

int sniffFile(const RunReader &r, const QString &path, const char *name)
{
    const QByteArray h = head(path);
    return r.sniff(
        {reinterpret_cast<const std::byte *>(h.constData()), static_cast<std::size_t>(h.size())},
        name);
}

std::string prop(const std::vector<SourceProperty> &props, const std::string &key)
{
    for (const SourceProperty &p : props)
        if (p.key == key)
            return p.value;
    return "<absent>";
}

} // namespace

Q_DECLARE_METATYPE(Formula)

class TestAudioReader : public QObject
{
    Q_OBJECT

private slots:
    void loadedWithTheFirstAudioFile();
    void registered();
    void readsEveryValue_data();
    void readsEveryValue();
    void readsRequestedChannelsInOrder();
    void fileMetadata();
    void speakerPositions();
    void unknownChannelIsRefused();
    void sniff_data();
    void sniff();
    void registryDetectsAudio();
};

namespace {

/// Whether libsndfile is mapped into this process.
bool libsndfileMapped()
{
    QFile maps(QStringLiteral("/proc/self/maps"));
    return maps.open(QIODevice::ReadOnly) && maps.readAll().contains("libsndfile");
}

} // namespace

void TestAudioReader::loadedWithTheFirstAudioFile()
{
    // The library is loaded when an audio file is first read, not when the process starts
    // (SndFile.h); the registry names the reader without it.
    QVERIFY(!libsndfileMapped());
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("run7.wav"));
    QVERIFY(!libsndfileMapped());
    QCOMPARE(audio().listChannels(importFile("audio_pcm16_2ch.wav"), {}).channels.size(),
             std::size_t(2));
    QVERIFY(libsndfileMapped());
}

void TestAudioReader::registered()
{
    const RunReader &r = audio();
    QCOMPARE(r.displayName(), std::string("Audio (WAV, FLAC, ...) via libsndfile"));
    const std::vector<std::string> ext = r.extensions();
    for (const char *e : {"wav", "flac", "w64", "rf64", "aiff", "aif", "caf"})
        QVERIFY2(std::find(ext.begin(), ext.end(), e) != ext.end(), e);
    QVERIFY(ReaderRegistry::instance().hasKnownExtension("run7.FLAC"));
}

void TestAudioReader::readsEveryValue_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("channels");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("rate");
    QTest::addColumn<int>("bits");
    QTest::addColumn<Formula>("formula");
    QTest::addColumn<QString>("format");

    QTest::newRow("wav pcm16 (soundfile)")
        << importFile("audio_pcm16_2ch.wav") << 2 << 1000 << 8000 << 16 << Formula::Pcm16 << "WAV";
    QTest::newRow("wav pcm24 (soundfile)")
        << importFile("audio_pcm24_1ch.wav") << 1 << 600 << 48000 << 24 << Formula::Pcm24 << "WAV";
    QTest::newRow("wav float32 (soundfile)") << importFile("audio_float32_2ch.wav") << 2 << 1000
                                             << 10000 << 32 << Formula::Float << "WAV";
    QTest::newRow("flac 16 (soundfile)") << importFile("audio_pcm16_2ch.flac") << 2 << 2000 << 44100
                                         << 16 << Formula::Pcm16 << "FLAC";
    QTest::newRow("w64 16 (soundfile)")
        << importFile("audio_pcm16_1ch.w64") << 1 << 300 << 12000 << 16 << Formula::Pcm16 << "W64";
    QTest::newRow("rf64 16 (soundfile)") << importFile("audio_pcm16_1ch.rf64") << 1 << 300 << 12000
                                         << 16 << Formula::Pcm16 << "RF64";
    QTest::newRow("caf 24 (soundfile)")
        << importFile("audio_pcm24_1ch.caf") << 1 << 300 << 96000 << 24 << Formula::Pcm24 << "CAF";
    QTest::newRow("wav pcm16 (sox)") << importFile("audio_sox_pcm16_2ch.wav") << 2 << 500 << 16000
                                     << 16 << Formula::Pcm16 << "WAV";
    QTest::newRow("wavex pcm24 3ch (sox)") << importFile("audio_sox_pcm24_3ch.wav") << 3 << 400
                                           << 25600 << 24 << Formula::Pcm24 << "WAVEX";
    QTest::newRow("aiff pcm16 (sox)") << importFile("audio_sox_pcm16_2ch.aiff") << 2 << 500 << 16000
                                      << 16 << Formula::Pcm16 << "AIFF";
}

void TestAudioReader::readsEveryValue()
{
    QFETCH(QString, file);
    QFETCH(int, channels);
    QFETCH(int, frames);
    QFETCH(int, rate);
    QFETCH(int, bits);
    QFETCH(Formula, formula);
    QFETCH(QString, format);

    const ChannelCatalogue cat = audio().listChannels(file, {});
    QCOMPARE(cat.reader, std::string("audio"));
    QVERIFY(cat.warnings.empty());
    QCOMPARE(static_cast<int>(cat.channels.size()), channels);
    QVERIFY2(QString::fromStdString(prop(cat.metadata, "format")).startsWith(format),
             prop(cat.metadata, "format").c_str());
    QCOMPARE(prop(cat.metadata, "bits_per_sample"), std::to_string(bits));
    QCOMPARE(prop(cat.metadata, "sample_rate_Hz"), std::to_string(rate));
    QCOMPARE(prop(cat.metadata, "frames"), std::to_string(frames));
    for (int c = 0; c < channels; ++c) {
        const SourceChannel &ch = cat.channels[static_cast<std::size_t>(c)];
        QCOMPARE(ch.id, "ch" + std::to_string(c + 1));
        QCOMPARE(ch.name, ch.id);
        QVERIFY(ch.unit.empty());
        QCOMPARE(ch.samples, static_cast<std::int64_t>(frames));
        QVERIFY(ch.dt_s.has_value());
        TORSION_COMPARE_NEAR(*ch.dt_s, 1.0 / rate, 0.0, 1e-15);
        QCOMPARE(ch.start_s, 0.0);
        QCOMPARE(prop(ch.properties, "bits_per_sample"), std::to_string(bits));
        const std::string scale = prop(ch.properties, "value_scale");
        if (formula == Formula::Float)
            QVERIFY2(scale.find("as stored") != std::string::npos, scale.c_str());
        else
            QVERIFY2(scale.find("code / 2^" + std::to_string(bits - 1)) != std::string::npos,
                     scale.c_str());
    }

    const std::vector<ChannelData> data = audio().read(file, {}, {});
    QCOMPARE(static_cast<int>(data.size()), channels);
    for (int c = 0; c < channels; ++c) {
        const ChannelData &d = data[static_cast<std::size_t>(c)];
        QCOMPARE(d.id, "ch" + std::to_string(c + 1));
        QCOMPARE(static_cast<int>(d.values.size()), frames);
        QVERIFY(d.dt_s.has_value());
        QCOMPARE(*d.dt_s, *cat.channels[static_cast<std::size_t>(c)].dt_s);
        for (int i = 0; i < frames; ++i)
            TORSION_COMPARE_NEAR(d.values[static_cast<std::size_t>(i)], expected(formula, i, c),
                                 0.0, 0.0);
    }
    if (formula == Formula::Pcm16) {
        // Full scale: the most negative code is exactly -1, the most positive 1 - 2^-15.
        QCOMPARE(data[0].values[0], -1.0);
        QCOMPARE(data[0].values[1], 1.0 - 1.0 / 32768.0);
    }
}

void TestAudioReader::readsRequestedChannelsInOrder()
{
    const QString file = importFile("audio_sox_pcm24_3ch.wav");
    const std::vector<std::string> ids{"ch3", "ch1"};
    const std::vector<ChannelData> data = audio().read(file, ids, {});
    QCOMPARE(data.size(), std::size_t(2));
    QCOMPARE(data[0].id, std::string("ch3"));
    QCOMPARE(data[1].id, std::string("ch1"));
    for (int i = 0; i < 400; ++i) {
        TORSION_COMPARE_NEAR(data[0].values[static_cast<std::size_t>(i)],
                             expected(Formula::Pcm24, i, 2), 0.0, 0.0);
        TORSION_COMPARE_NEAR(data[1].values[static_cast<std::size_t>(i)],
                             expected(Formula::Pcm24, i, 0), 0.0, 0.0);
    }
}

void TestAudioReader::fileMetadata()
{
    const ChannelCatalogue cat = audio().listChannels(importFile("audio_pcm16_2ch.wav"), {});
    QCOMPARE(cat.property("title").value_or(""), std::string("run 7 casing/ring"));
    QCOMPARE(cat.property("comment").value_or(""), std::string("two-point, 60 stripes"));
    QCOMPARE(cat.property("artist").value_or(""), std::string("test bench 2"));
    QCOMPARE(cat.property("date").value_or(""), std::string("2026-12-17"));
    QVERIFY(QString::fromStdString(cat.property("software").value_or(""))
                .startsWith("soundfile fixture"));
    QCOMPARE(cat.property("subtype").value_or(""), std::string("Signed 16 bit PCM"));
    QCOMPARE(cat.property("channels").value_or(""), std::string("2"));

    const ChannelCatalogue flac = audio().listChannels(importFile("audio_pcm16_2ch.flac"), {});
    QCOMPARE(flac.property("title").value_or(""), std::string("flac fixture"));
    QVERIFY(!flac.property("comment"));
}

void TestAudioReader::speakerPositions()
{
    // soundfile writes a WAVE_FORMAT_EXTENSIBLE channel mask into RF64 (mono -> front centre);
    // a plain 16-bit WAV has no layout, so no property.
    const ChannelCatalogue rf64 = audio().listChannels(importFile("audio_pcm16_1ch.rf64"), {});
    QCOMPARE(prop(rf64.channels[0].properties, "speaker_position"), std::string("center"));
    const ChannelCatalogue wav = audio().listChannels(importFile("audio_pcm16_2ch.wav"), {});
    QCOMPARE(prop(wav.channels[0].properties, "speaker_position"), std::string("<absent>"));
}

void TestAudioReader::unknownChannelIsRefused()
{
    const QString file = importFile("audio_pcm16_2ch.wav");
    for (const std::string id :
         {"ch3", "ch0", "ch01", "casing", "ch", "ch9999999999", "ch99999999999999"}) {
        const std::vector<std::string> ids{id};
        try {
            (void)audio().read(file, ids, {});
            QFAIL(("accepted channel id " + id).c_str());
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().file), file);
            QCOMPARE(e.location().field, id);
            QVERIFY2(QString(e.what()).contains("ch1 to ch2"), e.what());
        }
    }
}

void TestAudioReader::sniff_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("score");
    const auto fileHead = [](const char *n) { return head(importFile(n)); };
    QTest::newRow("RIFF/WAVE") << fileHead("audio_pcm16_2ch.wav") << "x.dat" << 100;
    QTest::newRow("WAVEX (sox)") << fileHead("audio_sox_pcm24_3ch.wav") << "x" << 100;
    QTest::newRow("fLaC") << fileHead("audio_pcm16_2ch.flac") << "x.bin" << 100;
    QTest::newRow("W64 GUIDs") << fileHead("audio_pcm16_1ch.w64") << "x" << 100;
    QTest::newRow("RF64") << fileHead("audio_pcm16_1ch.rf64") << "x" << 100;
    QTest::newRow("FORM/AIFF") << fileHead("audio_sox_pcm16_2ch.aiff") << "x" << 100;
    QTest::newRow("caff") << fileHead("audio_pcm24_1ch.caf") << "x" << 100;
    QTest::newRow("HDF5 is not audio") << fileHead("hdf5_run.h5") << "run.h5" << 0;
    QTest::newRow("RIFF/AVI") << QByteArray("RIFF\x10\x00\x00\x00"
                                            "AVI LIST",
                                            16)
                              << "a.wav" << 0;
    QTest::newRow("extension only") << QByteArray("garbage") << "take3.WAV" << 20;
    QTest::newRow("text") << QByteArray("time_s,casing_rad\n") << "run.csv" << 0;
    QTest::newRow("empty") << QByteArray() << "x" << 0;
    QByteArray id3("ID3\x04\x00\x00\x00\x00\x00\x05", 10);
    id3 += QByteArray(5, '\0') + "fLaC";
    QTest::newRow("ID3 then fLaC") << id3 << "x" << 100;
}

void TestAudioReader::sniff()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, name);
    QFETCH(int, score);
    QCOMPARE(audio().sniff({reinterpret_cast<const std::byte *>(bytes.constData()),
                            static_cast<std::size_t>(bytes.size())},
                           name.toStdString()),
             score);
}

void TestAudioReader::registryDetectsAudio()
{
    for (const char *f : {"audio_pcm16_2ch.wav", "audio_pcm16_2ch.flac", "audio_pcm16_1ch.w64",
                          "audio_sox_pcm16_2ch.aiff", "audio_pcm24_1ch.caf"})
        QCOMPARE(ReaderRegistry::instance().detect(importFile(f)).name(), std::string("audio"));
    QCOMPARE(sniffFile(audio(), importFile("hdf5_matlab73.mat"), "hdf5_matlab73.mat"), 0);
}

QTEST_GUILESS_MAIN(TestAudioReader)
#include "tst_audioreader.moc"
