// Audio files (WAV/BWF, RF64, W64, FLAC, AIFF, CAF) behind the registry, decoded by libsndfile
// (loaded with the first audio file read: SndFile.h).
//
// Channels: ids "ch1".."chN" in file order. libsndfile exposes no per-channel names, so the name
// is the id; a speaker position from a WAVE_FORMAT_EXTENSIBLE / CAF channel layout, when the file
// has one, is the channel property "speaker_position".
//
// What a value means (the import profile's per-channel scale turns it into a physical unit, i.e.
// the profile holds the calibration, e.g. rad per full scale):
//  - integer PCM (8/16/24/32 bit, also FLAC, ALAC and the A-law/mu-law/ADPCM codecs, which
//    libsndfile decodes to integers): value = code / 2^(N-1) for an N-bit signed code, so the most
//    negative code is exactly -1.0 and the most positive 1 - 2^-(N-1); unsigned 8-bit codes are
//    first centred (code - 128). Full scale of the recorder's input = 1.0.
//  - 32/64-bit floating point: the numbers as stored, not rescaled (they may exceed +-1).
// Unit: empty (the file has none). dt_s = 1 / sample rate; start_s = 0 (a BWF time reference is
// reported as the property "bwf_time_reference_samples", not applied).
// Perceptual codecs (Vorbis, Opus, MPEG layers I-III, GSM 6.10) are refused: their decoded samples
// are not the recorded waveform (band limiting, pre-echo, phase changes), so no amplitude or
// phase found in them would hold. Sample-wise codecs (A-law, mu-law, ADPCM) are read as decoded.
// A RIFF/RF64 data chunk that declares more bytes than the file holds (a recording cut short by
// a power loss or a full card) is read up to the last complete frame with a catalogue warning
// that says how many frames were declared and how many are present.

#include "io/readers/SndFile.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace torsion::core {

namespace {

namespace sndfile = detail::sndfile;

struct SndFileCloser
{
    void operator()(SNDFILE *f) const noexcept { sndfile::close(f); }
};
using SndFilePtr = std::unique_ptr<SNDFILE, SndFileCloser>;

[[noreturn]] void fail(const QString &path, const std::string &message)
{
    throw InputError({path.toStdString(), 0, 0, {}}, message);
}

/// libsndfile's name of a major format or subtype value ("WAV (Microsoft)", "Signed 16 bit PCM").
std::string formatName(int format)
{
    SF_FORMAT_INFO info{};
    info.format = format;
    if (sndfile::command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof info) != 0 || !info.name)
        return "0x" + QString::number(format, 16).toStdString();
    return info.name;
}

/// Bits per sample of a subtype as stored (0 when the codec has no fixed sample size).
int bitsPerSample(int subtype)
{
    switch (subtype) {
    case SF_FORMAT_PCM_S8:
    case SF_FORMAT_PCM_U8:
    case SF_FORMAT_ULAW:
    case SF_FORMAT_ALAW:
    case SF_FORMAT_DPCM_8:
        return 8;
    case SF_FORMAT_PCM_16:
    case SF_FORMAT_ALAC_16:
    case SF_FORMAT_DWVW_16:
    case SF_FORMAT_DPCM_16:
        return 16;
    case SF_FORMAT_ALAC_20:
        return 20;
    case SF_FORMAT_PCM_24:
    case SF_FORMAT_ALAC_24:
    case SF_FORMAT_DWVW_24:
        return 24;
    case SF_FORMAT_PCM_32:
    case SF_FORMAT_ALAC_32:
    case SF_FORMAT_FLOAT:
        return 32;
    case SF_FORMAT_DOUBLE:
        return 64;
    default:
        return 0;
    }
}

bool isFloat(int subtype)
{
    return subtype == SF_FORMAT_FLOAT || subtype == SF_FORMAT_DOUBLE;
}

bool isLossy(int major, int subtype)
{
    return major == SF_FORMAT_OGG || major == SF_FORMAT_MPEG || subtype == SF_FORMAT_VORBIS ||
           subtype == SF_FORMAT_OPUS || subtype == SF_FORMAT_MPEG_LAYER_I ||
           subtype == SF_FORMAT_MPEG_LAYER_II || subtype == SF_FORMAT_MPEG_LAYER_III ||
           subtype == SF_FORMAT_GSM610;
}

std::string valueScale(int subtype)
{
    if (isFloat(subtype))
        return "floating point as stored (not rescaled)";
    if (subtype == SF_FORMAT_PCM_U8)
        return "integer PCM normalised: (code - 128) / 128, full scale = 1";
    const int bits = bitsPerSample(subtype);
    if (bits > 0 && subtype != SF_FORMAT_ULAW && subtype != SF_FORMAT_ALAW &&
        subtype != SF_FORMAT_DPCM_8)
        return "integer PCM normalised: code / 2^" + std::to_string(bits - 1) + ", full scale = 1";
    return "decoded to 16-bit integers, normalised: code / 2^15, full scale = 1";
}

const char *speakerPosition(int position)
{
    switch (position) {
    case SF_CHANNEL_MAP_MONO:
        return "mono";
    case SF_CHANNEL_MAP_LEFT:
        return "left";
    case SF_CHANNEL_MAP_RIGHT:
        return "right";
    case SF_CHANNEL_MAP_CENTER:
        return "center";
    case SF_CHANNEL_MAP_FRONT_LEFT:
        return "front left";
    case SF_CHANNEL_MAP_FRONT_RIGHT:
        return "front right";
    case SF_CHANNEL_MAP_FRONT_CENTER:
        return "front center";
    case SF_CHANNEL_MAP_REAR_CENTER:
        return "rear center";
    case SF_CHANNEL_MAP_REAR_LEFT:
        return "rear left";
    case SF_CHANNEL_MAP_REAR_RIGHT:
        return "rear right";
    case SF_CHANNEL_MAP_LFE:
        return "low frequency";
    case SF_CHANNEL_MAP_SIDE_LEFT:
        return "side left";
    case SF_CHANNEL_MAP_SIDE_RIGHT:
        return "side right";
    default:
        return nullptr;
    }
}

/// Text of a fixed-size, possibly unterminated char field, trailing blanks and NULs removed.
std::string fixedText(const char *field, std::size_t size)
{
    std::size_t n = 0;
    while (n < size && field[n] != '\0')
        ++n;
    std::string s(field, n);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\n'))
        s.pop_back();
    return s;
}

std::uint32_t le32(const unsigned char *p)
{
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

std::uint64_t le64(const unsigned char *p)
{
    return std::uint64_t(le32(p)) | std::uint64_t(le32(p + 4)) << 32;
}

/// Bytes the 'data' chunk of a RIFF/RF64 WAVE file declares, from the chunk headers (RF64: the
/// ds64 chunk); nullopt when the file is not RIFF/RF64 or has no data chunk header.
std::optional<std::uint64_t> declaredWaveDataBytes(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    unsigned char riff[12];
    if (file.read(reinterpret_cast<char *>(riff), 12) != 12)
        return std::nullopt;
    const bool rf64 = std::memcmp(riff, "RF64", 4) == 0;
    if ((!rf64 && std::memcmp(riff, "RIFF", 4) != 0) || std::memcmp(riff + 8, "WAVE", 4) != 0)
        return std::nullopt;
    std::optional<std::uint64_t> ds64Data;
    qint64 pos = 12;
    // A recorder writes a handful of chunks (fmt, bext, LIST, ...) before 'data'.
    for (int chunk = 0; chunk < 256; ++chunk) {
        unsigned char head[8];
        if (!file.seek(pos) || file.read(reinterpret_cast<char *>(head), 8) != 8)
            return std::nullopt;
        const std::uint32_t size = le32(head + 4);
        if (std::memcmp(head, "ds64", 4) == 0 && size >= 24) {
            unsigned char body[24];
            if (file.read(reinterpret_cast<char *>(body), 24) != 24)
                return std::nullopt;
            ds64Data = le64(body + 8);
        }
        if (std::memcmp(head, "data", 4) == 0)
            return rf64 && size == 0xFFFFFFFFu && ds64Data ? *ds64Data : size;
        pos += 8 + static_cast<qint64>(size) + (size & 1u);
        if (pos > file.size())
            return std::nullopt;
    }
    return std::nullopt;
}

std::uint32_t be32(const unsigned char *p)
{
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
           std::uint32_t(p[3]);
}

/// Sample frames an AIFF/AIFF-C 'COMM' chunk declares (numSampleFrames); nullopt if not found.
std::optional<std::uint64_t> declaredAiffFrames(const QString &path)
{
    QFile file(path);
    unsigned char form[12];
    if (!file.open(QIODevice::ReadOnly) || file.read(reinterpret_cast<char *>(form), 12) != 12 ||
        std::memcmp(form, "FORM", 4) != 0)
        return std::nullopt;
    qint64 pos = 12;
    for (int chunk = 0; chunk < 256; ++chunk) {
        unsigned char head[14];
        if (!file.seek(pos) || file.read(reinterpret_cast<char *>(head), 14) < 8)
            return std::nullopt;
        const std::uint32_t size = be32(head + 4);
        if (std::memcmp(head, "COMM", 4) == 0 && size >= 18)
            return be32(head + 10);
        pos += 8 + static_cast<qint64>(size) + (size & 1u);
        if (pos > file.size())
            return std::nullopt;
    }
    return std::nullopt;
}

/// Bytes the 'data' chunk of a Sony Wave64 file declares (its 64-bit size less the 24-byte
/// chunk header); nullopt if not found.
std::optional<std::uint64_t> declaredW64DataBytes(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    qint64 pos = 40; // riff GUID, 64-bit size, wave GUID
    for (int chunk = 0; chunk < 256; ++chunk) {
        unsigned char head[24];
        if (!file.seek(pos) || file.read(reinterpret_cast<char *>(head), 24) != 24)
            return std::nullopt;
        const std::uint64_t size = le64(head + 16);
        if (std::memcmp(head, "data", 4) == 0)
            return size >= 24 ? size - 24 : 0;
        if (size < 24 || size > static_cast<std::uint64_t>(file.size()))
            return std::nullopt;
        pos += static_cast<qint64>((size + 7) & ~std::uint64_t(7));
    }
    return std::nullopt;
}

/// An audio file opened by libsndfile, checked for what the reader relies on.
struct AudioFile
{
    SndFilePtr handle;
    SF_INFO info{};
    int major = 0;
    int subtype = 0;
    std::int64_t fileSize_bytes = 0;
    std::vector<std::string> warnings;
};

AudioFile openAudio(const QString &path)
{
    QFileInfo fi(path);
    if (!fi.exists())
        fail(path, "cannot open file: it does not exist");
    {
        QFile probe(path);
        if (!probe.open(QIODevice::ReadOnly))
            fail(path, "cannot open file: " + probe.errorString().toStdString());
    }
    try {
        sndfile::load();
    } catch (const std::runtime_error &e) {
        fail(path, e.what());
    }
    AudioFile a;
    a.fileSize_bytes = fi.size();
    SNDFILE *raw = sndfile::open(QFile::encodeName(path).constData(), SFM_READ, &a.info);
    if (!raw)
        fail(path, std::string("not a readable audio file: libsndfile says \"") +
                       sndfile::strerror(nullptr) + "\"");
    a.handle.reset(raw);
    a.major = a.info.format & SF_FORMAT_TYPEMASK;
    a.subtype = a.info.format & SF_FORMAT_SUBMASK;
    const std::string kind = formatName(a.major) + " / " + formatName(a.subtype);
    if (a.info.channels <= 0)
        fail(path, "the header declares " + std::to_string(a.info.channels) +
                       " channels (expected at least 1)");
    if (a.info.samplerate <= 0)
        fail(path, "the header declares a sample rate of " + std::to_string(a.info.samplerate) +
                       " Hz (expected a positive rate)");
    if (a.info.frames < 0 || a.info.frames == SF_COUNT_MAX)
        fail(path, kind + ": the header gives no frame count (an unfinished stream?); "
                          "re-save the file with a complete header");
    if (isLossy(a.major, a.subtype))
        fail(path, kind + " is lossy compression: the decoded samples are not the recorded "
                          "waveform; record or convert to PCM, FLAC or float");
    // Lossless codecs cannot beat ~8192 frames per byte (a FLAC constant subframe of 65535
    // samples in 8 bytes); a larger count comes from a corrupt header.
    const double maxFrames =
        8192.0 * static_cast<double>(std::max<std::int64_t>(a.fileSize_bytes, 1));
    if (static_cast<double>(a.info.frames) > maxFrames)
        fail(path, kind + ": the header declares " + std::to_string(a.info.frames) +
                       " frames, more than a file of " + std::to_string(a.fileSize_bytes) +
                       " bytes can hold");
    if (!isFloat(a.subtype))
        sndfile::command(a.handle.get(), SFC_SET_NORM_DOUBLE, nullptr, SF_TRUE);
    else
        sndfile::command(a.handle.get(), SFC_SET_NORM_DOUBLE, nullptr, SF_FALSE);

    // libsndfile silently shortens a data chunk that runs past the end of the file (a recording
    // cut short): compare with what the header declares, for the PCM/float layouts recorders
    // write (a compressed stream that ends early fails in read() instead).
    const int bits = bitsPerSample(a.subtype);
    const bool plain = bits % 8 == 0 && bits > 0 && a.subtype != SF_FORMAT_ULAW &&
                       a.subtype != SF_FORMAT_ALAW && a.subtype != SF_FORMAT_DPCM_8 &&
                       a.subtype != SF_FORMAT_DPCM_16 && a.subtype != SF_FORMAT_DWVW_16 &&
                       a.subtype != SF_FORMAT_DWVW_24 &&
                       (a.subtype & 0xFFF0) != (SF_FORMAT_ALAC_16 & 0xFFF0);
    const std::uint64_t block = static_cast<std::uint64_t>(a.info.channels) * (bits / 8);
    std::optional<std::uint64_t> declaredBytes;
    std::optional<std::uint64_t> declaredFrames;
    if (plain &&
        (a.major == SF_FORMAT_WAV || a.major == SF_FORMAT_WAVEX || a.major == SF_FORMAT_RF64))
        declaredBytes = declaredWaveDataBytes(path);
    else if (plain && a.major == SF_FORMAT_W64)
        declaredBytes = declaredW64DataBytes(path);
    else if (plain && a.major == SF_FORMAT_AIFF)
        declaredFrames = declaredAiffFrames(path);
    if (declaredBytes)
        declaredFrames = *declaredBytes / block;
    const auto present = static_cast<std::uint64_t>(a.info.frames);
    if (declaredBytes && (*declaredBytes == 0 || *declaredBytes == 0xFFFFFFFFu) && present > 0)
        a.warnings.push_back("the data chunk size was never written (" +
                             std::to_string(*declaredBytes) +
                             " bytes declared, an unfinished recording): read the " +
                             std::to_string(present) + " complete frames present");
    else if (declaredFrames && *declaredFrames > present)
        a.warnings.push_back(
            "truncated data chunk: " +
            (declaredBytes ? std::to_string(*declaredBytes) + " bytes (" : std::string("(")) +
            std::to_string(*declaredFrames) + " frames) declared, the file ends after " +
            std::to_string(present) + " complete frames; read those");
    return a;
}

void setProperty(std::vector<SourceProperty> &props, std::string key, std::string value)
{
    if (!value.empty())
        props.push_back({std::move(key), std::move(value)});
}

ChannelCatalogue catalogueOf(const AudioFile &a, const QString &path)
{
    ChannelCatalogue cat;
    cat.reader = "audio";
    cat.file = path.toStdString();
    cat.warnings = a.warnings;
    SNDFILE *f = a.handle.get();

    static constexpr std::pair<int, const char *> kStrings[] = {
        {SF_STR_TITLE, "title"}, {SF_STR_COMMENT, "comment"},   {SF_STR_ARTIST, "artist"},
        {SF_STR_DATE, "date"},   {SF_STR_SOFTWARE, "software"}, {SF_STR_COPYRIGHT, "copyright"},
        {SF_STR_ALBUM, "album"}, {SF_STR_LICENSE, "license"},   {SF_STR_TRACKNUMBER, "tracknumber"},
        {SF_STR_GENRE, "genre"}};
    for (const auto &[type, key] : kStrings)
        if (const char *s = sndfile::getString(f, type))
            setProperty(cat.metadata, key, s);

    const std::string major = formatName(a.major);
    const std::string subtype = formatName(a.subtype);
    const int bits = bitsPerSample(a.subtype);
    cat.metadata.push_back({"format", major});
    cat.metadata.push_back({"subtype", subtype});
    if (bits > 0)
        cat.metadata.push_back({"bits_per_sample", std::to_string(bits)});
    cat.metadata.push_back({"sample_rate_Hz", std::to_string(a.info.samplerate)});
    cat.metadata.push_back({"channels", std::to_string(a.info.channels)});
    cat.metadata.push_back({"frames", std::to_string(a.info.frames)});
    cat.metadata.push_back({"value_scale", valueScale(a.subtype)});

    SF_BROADCAST_INFO bext{};
    if (sndfile::command(f, SFC_GET_BROADCAST_INFO, &bext, sizeof bext) == SF_TRUE) {
        setProperty(cat.metadata, "bwf_description",
                    fixedText(bext.description, sizeof bext.description));
        setProperty(cat.metadata, "bwf_originator",
                    fixedText(bext.originator, sizeof bext.originator));
        setProperty(cat.metadata, "bwf_originator_reference",
                    fixedText(bext.originator_reference, sizeof bext.originator_reference));
        setProperty(cat.metadata, "bwf_origination_date",
                    fixedText(bext.origination_date, sizeof bext.origination_date));
        setProperty(cat.metadata, "bwf_origination_time",
                    fixedText(bext.origination_time, sizeof bext.origination_time));
        const std::uint64_t ref =
            std::uint64_t(bext.time_reference_high) << 32 | bext.time_reference_low;
        cat.metadata.push_back({"bwf_time_reference_samples", std::to_string(ref)});
    }

    std::vector<int> map(static_cast<std::size_t>(a.info.channels), 0);
    const bool haveMap = sndfile::command(f, SFC_GET_CHANNEL_MAP_INFO, map.data(),
                                          static_cast<int>(map.size() * sizeof(int))) == SF_TRUE;

    const double dt_s = 1.0 / static_cast<double>(a.info.samplerate);
    for (int c = 0; c < a.info.channels; ++c) {
        SourceChannel ch;
        ch.id = "ch" + std::to_string(c + 1);
        ch.name = ch.id;
        ch.samples = a.info.frames;
        ch.dt_s = dt_s;
        ch.properties.push_back({"format", major});
        ch.properties.push_back({"subtype", subtype});
        if (bits > 0)
            ch.properties.push_back({"bits_per_sample", std::to_string(bits)});
        ch.properties.push_back({"sample_rate_Hz", std::to_string(a.info.samplerate)});
        ch.properties.push_back({"value_scale", valueScale(a.subtype)});
        if (haveMap)
            if (const char *pos = speakerPosition(map[static_cast<std::size_t>(c)]))
                ch.properties.push_back({"speaker_position", pos});
        cat.channels.push_back(std::move(ch));
    }
    return cat;
}

class AudioReader final : public RunReader
{
public:
    std::string name() const override { return "audio"; }
    std::string displayName() const override { return "Audio (WAV, FLAC, ...) via libsndfile"; }
    std::vector<std::string> extensions() const override
    {
        return {"wav", "bwf", "rf64", "w64", "flac", "aif", "aiff", "aifc", "caf"};
    }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const auto *p = reinterpret_cast<const unsigned char *>(head.data());
        const std::size_t n = head.size();
        const auto at = [&](std::size_t offset, const char *magic, std::size_t len) {
            return n >= offset + len && std::memcmp(p + offset, magic, len) == 0;
        };
        if ((at(0, "RIFF", 4) || at(0, "RIFX", 4) || at(0, "RF64", 4)) && at(8, "WAVE", 4))
            return 100;
        static constexpr unsigned char kW64Riff[16] = {0x72, 0x69, 0x66, 0x66, 0x2E, 0x91,
                                                       0xCF, 0x11, 0xA5, 0xD6, 0x28, 0xDB,
                                                       0x04, 0xC1, 0x00, 0x00};
        static constexpr unsigned char kW64Wave[16] = {0x77, 0x61, 0x76, 0x65, 0xF3, 0xAC,
                                                       0xD3, 0x11, 0x8C, 0xD1, 0x00, 0xC0,
                                                       0x4F, 0x8E, 0xDB, 0x8A};
        if (n >= 40 && std::memcmp(p, kW64Riff, 16) == 0 && std::memcmp(p + 24, kW64Wave, 16) == 0)
            return 100;
        if (at(0, "fLaC", 4))
            return 100;
        if (at(0, "FORM", 4) && (at(8, "AIFF", 4) || at(8, "AIFC", 4)))
            return 100;
        if (at(0, "caff", 4))
            return 100;
        // FLAC behind an ID3v2 tag (some taggers write one).
        if (at(0, "ID3", 3) && n >= 10) {
            const std::size_t tag =
                10 + (std::size_t(p[6] & 0x7F) << 21 | std::size_t(p[7] & 0x7F) << 14 |
                      std::size_t(p[8] & 0x7F) << 7 | std::size_t(p[9] & 0x7F));
            if (at(tag, "fLaC", 4))
                return 100;
        }
        if (at(0, "RIFF", 4) || at(0, "FORM", 4))
            return 0; // another RIFF/IFF file (AVI, 8SVX ...)
        const std::size_t dot = fileName.rfind('.');
        if (dot == std::string_view::npos)
            return 0;
        std::string ext(fileName.substr(dot + 1));
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const auto exts = extensions();
        return std::find(exts.begin(), exts.end(), ext) != exts.end() ? 20 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        const AudioFile a = openAudio(path);
        return catalogueOf(a, path);
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        AudioFile a = openAudio(path);
        const int channels = a.info.channels;
        std::vector<int> wanted;
        if (ids.empty()) {
            for (int c = 0; c < channels; ++c)
                wanted.push_back(c);
        } else {
            for (const std::string &id : ids) {
                int c = -1;
                // "ch" and 1 to 9 digits without a leading zero (fits an int).
                if (id.size() > 2 && id.size() <= 11 && id.compare(0, 2, "ch") == 0 &&
                    id.find_first_not_of("0123456789", 2) == std::string::npos && id[2] != '0')
                    c = std::stoi(id.substr(2)) - 1;
                if (c < 0 || c >= channels)
                    throw InputError({path.toStdString(), 0, 0, id},
                                     "no channel '" + id + "' in this file (it has ch1 to ch" +
                                         std::to_string(channels) + ")");
                wanted.push_back(c);
            }
        }

        const std::int64_t frames = a.info.frames;
        const double dt_s = 1.0 / static_cast<double>(a.info.samplerate);
        std::vector<ChannelData> out(wanted.size());
        // PCM frame counts come from the file size; a compressed count is only a claim until
        // decoded, so reserve no more than the file could hold uncompressed.
        const std::int64_t reserve =
            std::min<std::int64_t>(frames, 4 * a.fileSize_bytes / std::max(channels, 1) + 1);
        for (std::size_t k = 0; k < wanted.size(); ++k) {
            out[k].id = "ch" + std::to_string(wanted[k] + 1);
            out[k].dt_s = dt_s;
            out[k].values.reserve(static_cast<std::size_t>(reserve));
        }

        constexpr sf_count_t kBlockFrames = 8192;
        std::vector<double> block(static_cast<std::size_t>(kBlockFrames) *
                                  static_cast<std::size_t>(channels));
        std::int64_t done = 0;
        while (done < frames) {
            const sf_count_t want = std::min<sf_count_t>(kBlockFrames, frames - done);
            const sf_count_t got = sndfile::readfDouble(a.handle.get(), block.data(), want);
            if (got <= 0)
                break;
            for (std::size_t k = 0; k < wanted.size(); ++k) {
                std::vector<double> &v = out[k].values;
                const double *src = block.data() + wanted[k];
                for (sf_count_t i = 0; i < got; ++i, src += channels) {
                    if (!std::isfinite(*src))
                        throw InputError({path.toStdString(), 0, 0, out[k].id},
                                         "frame " + std::to_string(done + i) + " of " + out[k].id +
                                             " is " + (std::isnan(*src) ? "NaN" : "infinite") +
                                             ": expected a finite sample");
                    v.push_back(*src);
                }
            }
            done += got;
        }
        if (done != frames) {
            const int err = sndfile::error(a.handle.get());
            throw InputError(
                {path.toStdString(), 0, 0, {}},
                "libsndfile decoded " + std::to_string(done) + " of the " + std::to_string(frames) +
                    " frames the header declares" +
                    (err != SF_ERR_NO_ERROR
                         ? std::string(": \"") + sndfile::strerror(a.handle.get()) + "\""
                         : std::string(" (the audio data end early)")));
        }
        return out;
    }
};

} // namespace

std::unique_ptr<RunReader> makeAudioReader()
{
    return std::make_unique<AudioReader>();
}

} // namespace torsion::core
