// TDMS metadata parser: lead-ins, object lists, raw data indexes (plain, reused, DAQmx) and
// properties of every segment, into the runs of each channel (TdmsFormat.h). Never reads raw
// data: listing a 1 GB file seeks from lead-in to lead-in.
#include "../NumberText.h"
#include "TdmsFormat.h"

#include <QDateTime>
#include <QTimeZone>

#include <algorithm>
#include <unordered_map>

namespace torsion::core::tdms {

std::string isoText(const Stamp &t)
{
    constexpr std::int64_t k1904To1970_s = 2082844800;
    // Nanoseconds of the fraction, rounded: (fraction / 2^64) * 1e9 without 128-bit integers.
    const std::uint64_t hi = t.fraction >> 32;
    std::uint64_t ns = (hi * 1000000000ull + 0x80000000ull) >> 32;
    std::int64_t secs = t.seconds;
    if (ns >= 1000000000ull) {
        ns -= 1000000000ull;
        ++secs;
    }
    const bool inRange =
        secs > -k1904To1970_s - 62135596800LL + 86400 && secs < 253402300799LL + k1904To1970_s;
    if (!inRange)
        return std::to_string(t.seconds) + " s since 1904-01-01T00:00:00Z";
    const QDateTime dt = QDateTime::fromSecsSinceEpoch(secs - k1904To1970_s, QTimeZone::utc());
    std::string s = dt.toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss")).toStdString();
    if (ns != 0) {
        char buf[16];
        std::snprintf(buf, sizeof buf, ".%09llu", static_cast<unsigned long long>(ns));
        std::string f = buf;
        while (f.back() == '0')
            f.pop_back();
        s += f;
    }
    return s + "Z";
}

namespace {

/// Reads one segment's metadata with bounds checks; errors name the segment and byte offset.
class Cursor
{
public:
    Cursor(const std::vector<std::uint8_t> &bytes, bool bigEndian, std::string file, int segment,
           std::int64_t base)
        : m_bytes(bytes), m_be(bigEndian), m_file(std::move(file)), m_segment(segment), m_base(base)
    {}

    [[noreturn]] void fail(const std::string &what) const { failAt(position(), what); }
    [[noreturn]] void failAt(std::int64_t at, const std::string &what) const
    {
        throw InputError({m_file, 0, 0, {}}, "segment " + std::to_string(m_segment) + " at byte " +
                                                 std::to_string(at) + ": " + what);
    }
    [[nodiscard]] std::int64_t position() const
    {
        return m_base + static_cast<std::int64_t>(m_pos);
    }
    [[nodiscard]] std::size_t remaining() const { return m_bytes.size() - m_pos; }

    const std::uint8_t *take(std::size_t n, const char *what)
    {
        if (n > remaining())
            fail(std::string("metadata ends inside ") + what + " (" + std::to_string(n) +
                 " bytes expected, " + std::to_string(remaining()) +
                 " left before the raw data offset)");
        const std::uint8_t *p = m_bytes.data() + m_pos;
        m_pos += n;
        return p;
    }
    std::uint8_t u8(const char *what) { return *take(1, what); }
    std::uint32_t u32(const char *what) { return loadAs<std::uint32_t>(take(4, what), m_be); }
    std::uint64_t u64(const char *what) { return loadAs<std::uint64_t>(take(8, what), m_be); }
    std::string str(const char *what)
    {
        const std::uint32_t n = u32(what);
        if (n > remaining())
            fail(std::string(what) + ": string length " + std::to_string(n) + " exceeds the " +
                 std::to_string(remaining()) + " bytes left in the metadata");
        const std::uint8_t *p = take(n, what);
        return std::string(reinterpret_cast<const char *>(p), n);
    }
    [[nodiscard]] bool bigEndian() const { return m_be; }

private:
    const std::vector<std::uint8_t> &m_bytes;
    std::size_t m_pos = 0;
    bool m_be;
    std::string m_file;
    int m_segment;
    std::int64_t m_base;
};

/// Splits a TDMS object path into its quoted names ('' = one quote); nullopt when malformed.
std::optional<std::vector<std::string>> splitPath(std::string_view p)
{
    if (p == "/")
        return std::vector<std::string>{};
    std::vector<std::string> names;
    std::size_t i = 0;
    while (i < p.size()) {
        if (p[i] != '/' || i + 1 >= p.size() || p[i + 1] != '\'')
            return std::nullopt;
        i += 2;
        std::string name;
        for (;;) {
            if (i >= p.size())
                return std::nullopt;
            if (p[i] == '\'') {
                if (i + 1 < p.size() && p[i + 1] == '\'') {
                    name += '\'';
                    i += 2;
                    continue;
                }
                ++i;
                break;
            }
            name += p[i++];
        }
        names.push_back(std::move(name));
    }
    if (names.empty() || names.size() > 2)
        return std::nullopt;
    return names;
}

std::string propertyText(Cursor &c, std::uint32_t type, const std::string &name)
{
    const bool be = c.bigEndian();
    switch (type) {
    case 0x01:
        return std::to_string(static_cast<std::int8_t>(c.u8("an i8 property")));
    case 0x02:
        return std::to_string(loadAs<std::int16_t>(c.take(2, "an i16 property"), be));
    case 0x03:
        return std::to_string(loadAs<std::int32_t>(c.take(4, "an i32 property"), be));
    case 0x04:
        return std::to_string(loadAs<std::int64_t>(c.take(8, "an i64 property"), be));
    case 0x05:
        return std::to_string(c.u8("a u8 property"));
    case 0x06:
        return std::to_string(loadAs<std::uint16_t>(c.take(2, "a u16 property"), be));
    case 0x07:
        return std::to_string(c.u32("a u32 property"));
    case 0x08:
        return std::to_string(c.u64("a u64 property"));
    case 0x09:
    case 0x19:
        return detail::formatDouble(loadAs<float>(c.take(4, "a float property"), be));
    case 0x0A:
    case 0x1A:
        return detail::formatDouble(loadAs<double>(c.take(8, "a double property"), be));
    case kTdsString:
        return c.str("a string property");
    case 0x21:
        return c.u8("a boolean property") != 0 ? "true" : "false";
    case 0x44:
        return isoText(loadStamp(c.take(16, "a timestamp property"), be));
    case 0x08000C: {
        const std::uint8_t *p = c.take(8, "a complex property");
        return "(" + detail::formatDouble(loadAs<float>(p, be)) + "," +
               detail::formatDouble(loadAs<float>(p + 4, be)) + ")";
    }
    case 0x10000D: {
        const std::uint8_t *p = c.take(16, "a complex property");
        return "(" + detail::formatDouble(loadAs<double>(p, be)) + "," +
               detail::formatDouble(loadAs<double>(p + 8, be)) + ")";
    }
    default:
        c.fail("property '" + name + "' has unknown data type code " + hex(type) +
               " (expected a tdsDataType: integer, float, string, boolean, timestamp)");
    }
}

/// One entry of a segment's object list: the object and its index in this segment.
struct ListEntry
{
    std::size_t object = 0;
    bool hasData = false;
    RawIndex index;
};

class LayoutParser
{
public:
    explicit LayoutParser(BinFile &file) : m_file(file)
    {
        m_layout.file = file.path();
        m_layout.fileSize = file.size();
    }

    Layout parse()
    {
        const std::int64_t size = m_file.size();
        std::int64_t pos = 0;
        int segment = 0;
        while (pos < size) {
            ++segment;
            if (!parseSegment(segment, pos))
                break;
        }
        if (segment == 0)
            fail("empty file (expected a TDMS lead-in starting with 'TDSm')");
        for (Object &o : m_layout.objects)
            checkDaqmxStreams(o);
        return std::move(m_layout);
    }

private:
    [[noreturn]] void fail(const std::string &what) const
    {
        throw InputError({m_layout.file, 0, 0, {}}, what);
    }
    [[noreturn]] void failSegment(int segment, std::int64_t at, const std::string &what) const
    {
        fail("segment " + std::to_string(segment) + " at byte " + std::to_string(at) + ": " + what);
    }

    std::size_t objectFor(const std::string &path, const Cursor &c, std::int64_t at)
    {
        const auto it = m_byPath.find(path);
        if (it != m_byPath.end())
            return it->second;
        const auto names = splitPath(path);
        if (!names)
            c.failAt(at, "malformed object path '" + path +
                             "' (expected \"/\", \"/'group'\" or \"/'group'/'channel'\")");
        Object o;
        o.path = path;
        if (names->size() >= 1) {
            o.groupName = (*names)[0];
            o.group = names->size() == 1;
        }
        if (names->size() == 2) {
            o.channel = true;
            o.name = (*names)[1];
        }
        m_layout.objects.push_back(std::move(o));
        m_byPath.emplace(path, m_layout.objects.size() - 1);
        return m_layout.objects.size() - 1;
    }

    RawIndex readDaqmxIndex(Cursor &c, std::uint32_t header)
    {
        RawIndex idx;
        idx.daqmx = true;
        idx.dataType = c.u32("the DAQmx data type");
        if (idx.dataType != kTdsDaqmxRaw)
            c.fail("DAQmx raw data index with data type " + hex(idx.dataType) +
                   " (expected 0xFFFFFFFF, tdsTypeDAQmxRawData)");
        const std::uint32_t dim = c.u32("the array dimension");
        if (dim != 1)
            c.fail("array dimension " + std::to_string(dim) + " (expected 1)");
        idx.count = c.u64("the number of values");
        const std::uint32_t nScalers = c.u32("the number of DAQmx scalers");
        const std::size_t scalerBytes = header == kDaqmxDigitalLine ? 17 : 20;
        if (nScalers > c.remaining() / scalerBytes)
            c.fail("absurd DAQmx scaler count " + std::to_string(nScalers) + " (only " +
                   std::to_string(c.remaining()) + " metadata bytes left)");
        for (std::uint32_t k = 0; k < nScalers; ++k) {
            Scaler s;
            s.digital = header == kDaqmxDigitalLine;
            s.type = c.u32("a DAQmx scaler");
            s.buffer = c.u32("a DAQmx scaler");
            s.offset = c.u32("a DAQmx scaler");
            if (s.digital)
                (void)c.u8("a DAQmx scaler"); // sample format bitmap
            else
                (void)c.u32("a DAQmx scaler");
            s.scaleId = c.u32("a DAQmx scaler");
            if (!daqmxElem(s.type))
                c.fail("DAQmx scaler with unknown data type code " + std::to_string(s.type) +
                       " (expected 0..9: u8, i8, u16, i16, u32, i32, u64, i64, f32, f64)");
            idx.scalers.push_back(s);
        }
        const std::uint32_t nWidths = c.u32("the raw data width vector size");
        if (nWidths > c.remaining() / 4)
            c.fail("absurd raw data width count " + std::to_string(nWidths));
        for (std::uint32_t k = 0; k < nWidths; ++k)
            idx.widths.push_back(c.u32("the raw data width vector"));
        return idx;
    }

    RawIndex readIndex(Cursor &c, std::uint32_t length, std::int64_t at)
    {
        RawIndex idx;
        idx.dataType = c.u32("the raw data index");
        const std::optional<TdsType> t = tdsType(idx.dataType);
        if (!t)
            c.failAt(at, "unknown data type code " + hex(idx.dataType) +
                             " in the raw data index (expected a tdsDataType: 0x01-0x0A, 0x19, "
                             "0x1A, 0x20, 0x21, 0x44, 0x08000C, 0x10000D)");
        const std::uint32_t expected = idx.dataType == kTdsString ? 28 : 20;
        if (length != expected)
            c.failAt(at, "raw data index length " + std::to_string(length) + " (expected " +
                             std::to_string(expected) + " for " + t->name + ")");
        const std::uint32_t dim = c.u32("the raw data index");
        if (dim != 1)
            c.failAt(at, "array dimension " + std::to_string(dim) + " (expected 1)");
        idx.count = c.u64("the raw data index");
        if (idx.dataType == kTdsString)
            idx.bytes = c.u64("the raw data index");
        return idx;
    }

    void readMetadata(int segment, std::int64_t metaStart, const std::vector<std::uint8_t> &bytes,
                      bool be, bool newList)
    {
        Cursor c(bytes, be, m_layout.file, segment, metaStart);
        const std::uint32_t n = c.u32("the object count");
        if (n > c.remaining() / 12)
            c.fail("absurd object count " + std::to_string(n) + " (only " +
                   std::to_string(c.remaining()) + " metadata bytes left)");
        if (newList) {
            m_list.clear();
            std::fill(m_listPos.begin(), m_listPos.end(), -1);
        }
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::int64_t at = c.position();
            const std::string path = c.str("an object path");
            const std::size_t oi = objectFor(path, c, at);
            // Position in the object list by object (files with hundreds of channels and
            // thousands of segments must not search the list per object).
            if (m_listPos.size() <= oi)
                m_listPos.resize(oi + 1, -1);
            if (m_listPos[oi] < 0) {
                m_list.push_back({oi, false, {}});
                m_listPos[oi] = static_cast<std::ptrdiff_t>(m_list.size()) - 1;
            }
            ListEntry *entry = &m_list[static_cast<std::size_t>(m_listPos[oi])];
            const std::int64_t indexAt = c.position();
            const std::uint32_t header = c.u32("the raw data index");
            Object &o = m_layout.objects[oi];
            if (header == kNoRawData) {
                entry->hasData = false;
            } else {
                if (!o.channel)
                    c.failAt(indexAt, "object '" + path +
                                          "' is not a channel but has a raw data index "
                                          "(expected 0xFFFFFFFF)");
                if (header == kSameAsBefore) {
                    if (!o.lastIndex)
                        c.failAt(indexAt, "channel '" + path +
                                              "' reuses the previous raw data index "
                                              "(0x00000000) but has none before");
                    entry->index = *o.lastIndex;
                } else if (header == kDaqmxFormatChanging || header == kDaqmxDigitalLine ||
                           header == kDaqmxFormatChangingSwapped ||
                           header == kDaqmxDigitalLineSwapped) {
                    const std::uint32_t h =
                        (header == kDaqmxDigitalLine || header == kDaqmxDigitalLineSwapped)
                            ? kDaqmxDigitalLine
                            : kDaqmxFormatChanging;
                    entry->index = readDaqmxIndex(c, h);
                } else {
                    entry->index = readIndex(c, header, indexAt);
                }
                entry->hasData = true;
                const RawIndex &idx = entry->index;
                if (o.dataType && *o.dataType != idx.dataType)
                    c.failAt(indexAt, "channel '" + path + "' changes data type from " +
                                          hex(*o.dataType) + " to " + hex(idx.dataType) +
                                          " (expected one type per channel)");
                o.dataType = idx.dataType;
                o.daqmx = idx.daqmx;
                o.lastIndex = idx;
            }
            const std::uint32_t nProps = c.u32("the property count");
            if (nProps > c.remaining() / 9)
                c.fail("absurd property count " + std::to_string(nProps) + " for '" + path + "'");
            for (std::uint32_t p = 0; p < nProps; ++p) {
                std::string name = c.str("a property name");
                const std::uint32_t type = c.u32("a property type");
                std::string value = propertyText(c, type, name);
                m_layout.objects[oi].setProperty(std::move(name), std::move(value));
            }
        }
    }

    /// Adds the runs of one segment's raw data; `available` bytes of raw data are in the file.
    void addRawData(int segment, std::int64_t segStart, std::int64_t rawStart,
                    std::uint64_t declared, std::int64_t available, bool cut, bool openEnded)
    {
        std::vector<const ListEntry *> data;
        for (const ListEntry &e : m_list)
            if (e.hasData)
                data.push_back(&e);
        const std::int64_t fileSize = m_layout.fileSize;
        const bool daqmx = !data.empty() && data.front()->index.daqmx;
        for (const ListEntry *e : data)
            if (e->index.daqmx != daqmx)
                failSegment(segment, segStart,
                            "mixes DAQmx raw data and plain raw data (expected one kind per "
                            "segment)");
        const std::int64_t chunkSize = daqmx ? daqmxChunkSize(segment, segStart, data)
                                             : plainChunkSize(segment, segStart, data);
        if (chunkSize == 0) {
            if (declared > 0 && !openEnded)
                failSegment(segment, segStart,
                            std::to_string(declared) +
                                " bytes of raw data, but the raw data index declares no values");
            return;
        }
        if (!openEnded && declared % static_cast<std::uint64_t>(chunkSize) != 0)
            failSegment(segment, segStart,
                        "raw data of " + std::to_string(declared) +
                            " bytes is not a whole number of chunks of " +
                            std::to_string(chunkSize) + " bytes (from the raw data index)");
        const std::int64_t chunks = available / chunkSize;
        if (openEnded) {
            std::string w = "segment " + std::to_string(segment) + " at byte " +
                            std::to_string(segStart) +
                            ": next-segment offset 0xFFFFFFFFFFFFFFFF (file not closed by its "
                            "writer): read to the end of the file, " +
                            std::to_string(chunks) + " chunks";
            if (available % chunkSize != 0)
                w += ", a partial chunk of " + std::to_string(available % chunkSize) +
                     " bytes dropped";
            m_layout.warnings.push_back(w);
        } else if (cut) {
            m_layout.warnings.push_back(
                "segment " + std::to_string(segment) + " at byte " + std::to_string(segStart) +
                " truncated: " + std::to_string(chunks) + " of " +
                std::to_string(declared / static_cast<std::uint64_t>(chunkSize)) +
                " chunks intact (the file ends at byte " + std::to_string(fileSize) +
                ", the segment " + std::to_string(declared) + " bytes after byte " +
                std::to_string(rawStart) + ")");
        }
        if (chunks == 0)
            return;
        if (daqmx)
            addDaqmxRuns(data, rawStart, chunks, chunkSize, segment, segStart);
        else
            addPlainRuns(data, rawStart, chunks, chunkSize, segment, segStart);
    }

    /// Bytes of one chunk of DAQmx raw data; checks the channels agree on it and that every
    /// scaler lies inside the raw data width vector.
    std::int64_t daqmxChunkSize(int segment, std::int64_t segStart,
                                const std::vector<const ListEntry *> &data)
    {
        const std::int64_t fileSize = m_layout.fileSize;
        auto absurd = [&](std::uint64_t v) { return v > static_cast<std::uint64_t>(fileSize); };
        const RawIndex &first = data.front()->index;
        std::uint64_t width = 0;
        for (std::uint32_t w : first.widths)
            width += w;
        if (absurd(first.count) || absurd(width) ||
            (width > 0 && first.count > static_cast<std::uint64_t>(fileSize) / width))
            failSegment(segment, segStart,
                        "absurd DAQmx chunk: " + std::to_string(first.count) + " values of " +
                            std::to_string(width) + " bytes (file has " + std::to_string(fileSize) +
                            " bytes)");
        const auto chunkSize = static_cast<std::int64_t>(first.count * width);
        for (const ListEntry *e : data) {
            const Object &o = m_layout.objects[e->object];
            if (e->index.count != first.count || e->index.widths != first.widths)
                failSegment(segment, segStart,
                            "DAQmx channel '" + o.path +
                                "' disagrees with the segment's first DAQmx channel on the "
                                "values per chunk or raw data widths");
            for (const Scaler &s : e->index.scalers) {
                const int size = s.digital ? 1 : elemSize(*daqmxElem(s.type));
                const std::uint64_t byte = s.digital ? s.offset / 8 : s.offset;
                if (s.buffer >= first.widths.size() ||
                    byte + static_cast<std::uint64_t>(size) > first.widths[s.buffer])
                    failSegment(segment, segStart,
                                "DAQmx scaler of '" + o.path + "' (raw buffer " +
                                    std::to_string(s.buffer) + ", offset " +
                                    std::to_string(s.offset) +
                                    ") lies outside the raw data width vector");
            }
        }
        return chunkSize;
    }

    /// Bytes of one chunk of plain (interleaved or contiguous) raw data; refuses absurd counts
    /// and sizes, strings in interleaved data and interleaved channels of different counts.
    std::int64_t plainChunkSize(int segment, std::int64_t segStart,
                                const std::vector<const ListEntry *> &data)
    {
        const std::int64_t fileSize = m_layout.fileSize;
        auto absurd = [&](std::uint64_t v) { return v > static_cast<std::uint64_t>(fileSize); };
        std::int64_t chunkSize = 0;
        const bool interleaved = m_toc & kTocInterleavedData;
        for (const ListEntry *e : data) {
            const Object &o = m_layout.objects[e->object];
            const std::optional<TdsType> t = tdsType(e->index.dataType);
            const std::uint64_t n = e->index.count;
            if (absurd(n))
                failSegment(segment, segStart,
                            "absurd value count " + std::to_string(n) + " for '" + o.path +
                                "' (file has " + std::to_string(fileSize) + " bytes)");
            std::uint64_t bytes = n * static_cast<std::uint64_t>(t->size);
            if (e->index.dataType == kTdsString) {
                if (interleaved)
                    failSegment(segment, segStart,
                                "string channel '" + o.path +
                                    "' in interleaved data (expected contiguous data)");
                bytes = e->index.bytes;
            }
            if (absurd(bytes))
                failSegment(segment, segStart,
                            "absurd data size " + std::to_string(bytes) + " bytes for '" + o.path +
                                "'");
            if (interleaved && n != data.front()->index.count)
                failSegment(segment, segStart,
                            "interleaved channels with different value counts (" +
                                std::to_string(data.front()->index.count) + " and " +
                                std::to_string(n) + " for '" + o.path + "')");
            chunkSize += static_cast<std::int64_t>(bytes);
        }
        return chunkSize;
    }

    void addDaqmxRuns(const std::vector<const ListEntry *> &data, std::int64_t rawStart,
                      std::int64_t chunks, std::int64_t chunkSize, int segment,
                      std::int64_t segStart)
    {
        const bool be = m_bigEndian;
        const RawIndex &first = data.front()->index;
        std::vector<std::int64_t> bufferStart(first.widths.size(), 0);
        for (std::size_t b = 1; b < first.widths.size(); ++b)
            bufferStart[b] =
                bufferStart[b - 1] + static_cast<std::int64_t>(first.count * first.widths[b - 1]);
        for (const ListEntry *e : data) {
            Object &o = m_layout.objects[e->object];
            for (const Scaler &s : e->index.scalers) {
                ValueRun r;
                r.offset = rawStart + bufferStart[s.buffer] +
                           static_cast<std::int64_t>(s.digital ? s.offset / 8 : s.offset);
                r.count = static_cast<std::int64_t>(first.count);
                r.stride = first.widths[s.buffer];
                r.chunks = chunks;
                r.chunkStride = chunkSize;
                r.elem = *daqmxElem(s.type);
                r.bigEndian = be;
                r.bit = s.digital ? static_cast<int>(s.offset % 8) : -1;
                r.segment = segment;
                addRun(o, s.scaleId, r, segment, segStart);
            }
        }
    }

    void addPlainRuns(const std::vector<const ListEntry *> &data, std::int64_t rawStart,
                      std::int64_t chunks, std::int64_t chunkSize, int segment,
                      std::int64_t segStart)
    {
        const bool be = m_bigEndian;
        const bool interleaved = m_toc & kTocInterleavedData;
        std::int64_t row = 0;
        for (const ListEntry *e : data)
            row += tdsType(e->index.dataType)->size;
        std::int64_t offset = rawStart;
        for (const ListEntry *e : data) {
            Object &o = m_layout.objects[e->object];
            const TdsType t = *tdsType(e->index.dataType);
            const auto n = static_cast<std::int64_t>(e->index.count);
            if (t.elem && n > 0) {
                ValueRun r;
                r.offset = offset;
                r.count = n;
                r.stride = interleaved ? row : t.size;
                r.chunks = chunks;
                r.chunkStride = chunkSize;
                r.elem = *t.elem;
                r.bigEndian = be;
                r.segment = segment;
                addRun(o, 0, r, segment, segStart);
            } else if (n > 0) {
                // Strings and complex numbers are not read; count them for the catalogue.
                if (o.streams.empty())
                    o.streams.push_back({});
                o.streams.front().total += n * chunks;
            }
            if (interleaved)
                offset += t.size;
            else
                offset += e->index.dataType == kTdsString
                              ? static_cast<std::int64_t>(e->index.bytes)
                              : n * t.size;
        }
    }

    void addRun(Object &o, std::uint32_t scaleId, const ValueRun &r, int segment,
                std::int64_t segStart)
    {
        auto s = std::find_if(o.streams.begin(), o.streams.end(),
                              [&](const Stream &x) { return x.scaleId == scaleId; });
        if (s == o.streams.end()) {
            if (!o.streams.empty() && o.streams.front().total > 0)
                failSegment(segment, segStart,
                            "DAQmx channel '" + o.path + "' gains scaler " +
                                std::to_string(scaleId) +
                                " after earlier segments (expected the same scalers throughout)");
            o.streams.push_back({scaleId, {}, 0});
            s = o.streams.end() - 1;
        }
        s->runs.push_back(r);
        s->total += r.count * r.chunks;
    }

    void checkDaqmxStreams(const Object &o) const
    {
        for (const Stream &s : o.streams)
            if (s.total != o.streams.front().total)
                fail("DAQmx channel '" + o.path +
                     "': its scalers hold different numbers of values (" +
                     std::to_string(o.streams.front().total) + " and " + std::to_string(s.total) +
                     "; expected the same scalers in every segment)");
    }

    /// Parses the segment at `pos`; false when it was the last one (end or cut).
    bool parseSegment(int segment, std::int64_t &pos)
    {
        const std::int64_t size = m_layout.fileSize;
        const std::int64_t left = size - pos;
        if (left < kLeadInBytes) {
            if (segment == 1)
                fail("not a TDMS file: " + std::to_string(size) +
                     " bytes, shorter than a 28-byte lead-in");
            m_layout.warnings.push_back("segment " + std::to_string(segment) + " at byte " +
                                        std::to_string(pos) + " truncated: only " +
                                        std::to_string(left) + " of the 28 lead-in bytes, ignored");
            return false;
        }
        std::uint8_t lead[kLeadInBytes];
        m_file.readAt(pos, lead, kLeadInBytes);
        if (std::memcmp(lead, "TDSm", 4) != 0) {
            if (std::memcmp(lead, "TDSh", 4) == 0)
                failSegment(segment, pos,
                            "lead-in tag 'TDSh': this is a TDMS index file (.tdms_index); open "
                            "the .tdms data file instead");
            if (segment == 1)
                fail("not a TDMS file: expected the lead-in tag 'TDSm' at byte 0");
            failSegment(segment, pos,
                        "expected the lead-in tag 'TDSm' (the previous segment's "
                        "next-segment offset points elsewhere)");
        }
        m_toc = loadAs<std::uint32_t>(lead + 4, false);
        m_bigEndian = m_toc & kTocBigEndian;
        std::uint32_t version = loadAs<std::uint32_t>(lead + 8, m_bigEndian);
        bool offsetsBe = m_bigEndian;
        if (version != 4712 && version != 4713) {
            // Tolerate a writer that kept the lead-in little endian in a big-endian segment
            // (or the other way round): the version tells which order the lead-in uses.
            const std::uint32_t other = loadAs<std::uint32_t>(lead + 8, !m_bigEndian);
            if (other != 4712 && other != 4713)
                failSegment(segment, pos,
                            "file format version " + std::to_string(version) +
                                " (expected 4712 or 4713)");
            offsetsBe = !m_bigEndian;
        }
        const std::uint64_t next = loadAs<std::uint64_t>(lead + 12, offsetsBe);
        const std::uint64_t rawOffset = loadAs<std::uint64_t>(lead + 20, offsetsBe);
        const std::int64_t metaStart = pos + kLeadInBytes;
        const std::int64_t afterLead = size - metaStart;
        const bool openEnded = next == kOpenEnded;
        if (!openEnded && rawOffset > next)
            failSegment(segment, pos,
                        "raw data offset " + std::to_string(rawOffset) +
                            " is beyond the next-segment offset " + std::to_string(next) +
                            " (expected raw data offset <= next-segment offset)");
        if (rawOffset > static_cast<std::uint64_t>(afterLead))
            failSegment(segment, pos,
                        "lead-in raw data offset " + std::to_string(rawOffset) +
                            " points past the end of the file (the metadata would end " +
                            std::to_string(rawOffset) + " bytes after byte " +
                            std::to_string(metaStart) + ", the file has " + std::to_string(size) +
                            " bytes)");
        const std::int64_t rawStart = metaStart + static_cast<std::int64_t>(rawOffset);
        const bool cut = !openEnded && next > static_cast<std::uint64_t>(afterLead);
        if (m_toc & kTocMetaData) {
            std::vector<std::uint8_t> meta(static_cast<std::size_t>(rawOffset));
            m_file.readAt(metaStart, meta.data(), static_cast<std::int64_t>(meta.size()));
            readMetadata(segment, metaStart, meta, m_bigEndian, m_toc & kTocNewObjList);
        }
        const std::int64_t available = size - rawStart;
        const std::uint64_t declared =
            openEnded ? static_cast<std::uint64_t>(available) : next - rawOffset;
        const std::int64_t present =
            cut ? available : static_cast<std::int64_t>(declared); // not cut: declared <= available
        if (m_toc & kTocRawData)
            addRawData(segment, pos, rawStart, declared, present, cut, openEnded);
        if (openEnded || cut)
            return false;
        pos = metaStart + static_cast<std::int64_t>(next);
        return true;
    }

    BinFile &m_file;
    Layout m_layout;
    std::unordered_map<std::string, std::size_t> m_byPath;
    std::vector<ListEntry> m_list;
    std::vector<std::ptrdiff_t> m_listPos; ///< object index -> position in m_list, -1 if absent
    std::uint32_t m_toc = 0;
    bool m_bigEndian = false;
};

} // namespace

Layout parseLayout(BinFile &file)
{
    return LayoutParser(file).parse();
}

} // namespace torsion::core::tdms
