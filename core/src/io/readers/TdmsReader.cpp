// NI TDMS (TDM Streaming, file format versions 4712 and 4713) behind the reader registry, written
// from NI's published description of the TDMS internal structure and of DAQmx raw data.
//
// Decisions where the description leaves room (see also the `///` notes below):
//  - The lead-in's ToC mask is read little-endian (the flag that says "big endian" lives in it);
//    version, next-segment and raw-data offsets, metadata and raw data in the segment's order.
//  - A next-segment offset of 0xFFFFFFFFFFFFFFFF (writer did not close the file) means "to the end
//    of the file", with a catalogue warning. A segment whose metadata is complete but whose raw
//    data the file cuts short keeps its whole chunks (warning naming the segment). A raw-data
//    offset past the end of the file (metadata cut or a lying lead-in) is an InputError.
//  - String and complex channels are not listed (catalogue warning); read() of one by id is an
//    InputError saying it holds text / complex numbers.
//  - Timestamp channels are given in seconds since the channel's first sample (exact integer
//    arithmetic, no loss at 1904-epoch magnitudes); property "time_zero" holds that first sample
//    as ISO 8601 UTC text.
//  - File properties -> catalogue metadata with their own key; group properties -> metadata as
//    "<group name>/<property name>"; channel properties -> channel properties, file order, a later
//    segment's value replacing an earlier one in place.
//  - Ids: the channel name when no other channel object of the file has it, else "group/name";
//    the TDMS path when even that collides.
//  - NI_Scale chains: applied to DAQmx channels always, to other channels when
//    NI_Scaling_Status is "unscaled". Final scale = NI_Scale[NI_Number_Of_Scales - 1]; a scale
//    without a Scale_Type is the DAQmx scaler with that scale id. Linear and Polynomial only.
//  - DAQmx digital line scaler: bit (raw bit offset % 8) of the byte at (raw bit offset / 8) in
//    the scaler's raw buffer stride. Several raw buffers (one per device) follow one another in a
//    chunk: buffer b starts after count x width[k] bytes of every buffer k < b. DAQmx and plain
//    raw data in one segment are refused.
//  - A raw data index length must be exactly 20 (28 for strings); array dimension must be 1.
//  - Incremental metadata: an object listed with 0xFFFFFFFF in a segment without kTocNewObjList
//    stays in the object list without data in that segment (and in following segments without
//    metadata); objects not listed keep their index; new objects are appended in file order.
//  - A channel keeps one tdsDataType throughout; a change is an InputError.
//  - wf_increment becomes dt_s only when wf_xunit_string is absent, empty or "s".
//  - NaN / infinite samples are refused (InputError naming the channel and sample index): the
//    rest of TorsionBench relies on finite samples.
#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QDateTime>
#include <QFile>
#include <QTimeZone>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace torsion::core {

namespace {

constexpr std::uint32_t kTocMetaData = 1u << 1;
constexpr std::uint32_t kTocNewObjList = 1u << 2;
constexpr std::uint32_t kTocRawData = 1u << 3;
constexpr std::uint32_t kTocInterleavedData = 1u << 5;
constexpr std::uint32_t kTocBigEndian = 1u << 6;
constexpr std::int64_t kLeadInBytes = 28;
constexpr std::uint64_t kOpenEnded = 0xFFFFFFFFFFFFFFFFull;
constexpr std::uint32_t kNoRawData = 0xFFFFFFFFu;
constexpr std::uint32_t kSameAsBefore = 0u;
// DAQmx raw data index headers: NI writes them as the bytes 69 12 00 00 / 69 13 00 00.
constexpr std::uint32_t kDaqmxFormatChanging = 0x00001269u;
constexpr std::uint32_t kDaqmxDigitalLine = 0x00001369u;
// The same headers read as 0x69120000 / 0x69130000 (a big-endian segment, or a writer taking NI's
// hexadecimal spelling literally): accepted too.
constexpr std::uint32_t kDaqmxFormatChangingSwapped = 0x69120000u;
constexpr std::uint32_t kDaqmxDigitalLineSwapped = 0x69130000u;
constexpr std::uint32_t kTdsString = 0x20;
constexpr std::uint32_t kTdsDaqmxRaw = 0xFFFFFFFFu;
constexpr std::uint32_t kRawInputSource = 0xFFFFFFFFu;
/// Largest block read at once for strided (interleaved, DAQmx) data.
constexpr std::int64_t kWindowBytes = 16 << 20;

/// The numeric element types the reader converts to double.
enum class Elem { I8, I16, I32, I64, U8, U16, U32, U64, F32, F64, Bool, Time };

int elemSize(Elem e)
{
    switch (e) {
    case Elem::I8:
    case Elem::U8:
    case Elem::Bool:
        return 1;
    case Elem::I16:
    case Elem::U16:
        return 2;
    case Elem::I32:
    case Elem::U32:
    case Elem::F32:
        return 4;
    case Elem::I64:
    case Elem::U64:
    case Elem::F64:
        return 8;
    case Elem::Time:
        return 16;
    }
    return 1;
}

/// What a tdsDataType code holds.
struct TdsType
{
    const char *name;
    int size; ///< bytes per value; 0 for strings (sized by the index)
    std::optional<Elem> elem;
    bool complex = false;
};

std::optional<TdsType> tdsType(std::uint32_t code)
{
    switch (code) {
    case 0x01:
        return TdsType{"tdsTypeI8", 1, Elem::I8};
    case 0x02:
        return TdsType{"tdsTypeI16", 2, Elem::I16};
    case 0x03:
        return TdsType{"tdsTypeI32", 4, Elem::I32};
    case 0x04:
        return TdsType{"tdsTypeI64", 8, Elem::I64};
    case 0x05:
        return TdsType{"tdsTypeU8", 1, Elem::U8};
    case 0x06:
        return TdsType{"tdsTypeU16", 2, Elem::U16};
    case 0x07:
        return TdsType{"tdsTypeU32", 4, Elem::U32};
    case 0x08:
        return TdsType{"tdsTypeU64", 8, Elem::U64};
    case 0x09:
        return TdsType{"tdsTypeSingleFloat", 4, Elem::F32};
    case 0x0A:
        return TdsType{"tdsTypeDoubleFloat", 8, Elem::F64};
    case 0x19: // same bytes as single/double; the unit is a property
        return TdsType{"tdsTypeSingleFloatWithUnit", 4, Elem::F32};
    case 0x1A:
        return TdsType{"tdsTypeDoubleFloatWithUnit", 8, Elem::F64};
    case kTdsString:
        return TdsType{"tdsTypeString", 0, std::nullopt};
    case 0x21:
        return TdsType{"tdsTypeBoolean", 1, Elem::Bool};
    case 0x44:
        return TdsType{"tdsTypeTimeStamp", 16, Elem::Time};
    case 0x08000C:
        return TdsType{"tdsTypeComplexSingleFloat", 8, std::nullopt, true};
    case 0x10000D:
        return TdsType{"tdsTypeComplexDoubleFloat", 16, std::nullopt, true};
    default:
        return std::nullopt;
    }
}

/// The DAQmx scaler's own data type enumeration (not tdsDataType).
std::optional<Elem> daqmxElem(std::uint32_t code)
{
    static constexpr Elem table[] = {Elem::U8,  Elem::I8,  Elem::U16, Elem::I16, Elem::U32,
                                     Elem::I32, Elem::U64, Elem::I64, Elem::F32, Elem::F64};
    if (code < std::size(table))
        return table[code];
    return std::nullopt;
}

std::string hex(std::uint64_t v)
{
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(v));
    return buf;
}

template <typename T> T loadAs(const std::uint8_t *p, bool bigEndian)
{
    using U = std::conditional_t<
        sizeof(T) == 1, std::uint8_t,
        std::conditional_t<sizeof(T) == 2, std::uint16_t,
                           std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
    U u;
    std::memcpy(&u, p, sizeof u);
    if constexpr (sizeof(U) == 2) {
        if (bigEndian)
            u = __builtin_bswap16(u);
    } else if constexpr (sizeof(U) == 4) {
        if (bigEndian)
            u = __builtin_bswap32(u);
    } else if constexpr (sizeof(U) == 8) {
        if (bigEndian)
            u = __builtin_bswap64(u);
    }
    return std::bit_cast<T>(u);
}

/// A TDMS timestamp: whole seconds since 1904-01-01 00:00 UTC and 2^-64 fractions.
struct Stamp
{
    std::int64_t seconds = 0;
    std::uint64_t fraction = 0;
};

Stamp loadStamp(const std::uint8_t *p, bool bigEndian)
{
    // Little endian: fractions then seconds; big endian: the 128-bit value, seconds first.
    if (bigEndian)
        return {loadAs<std::int64_t>(p, true), loadAs<std::uint64_t>(p + 8, true)};
    return {loadAs<std::int64_t>(p + 8, false), loadAs<std::uint64_t>(p, false)};
}

double secondsBetween(const Stamp &t, const Stamp &origin)
{
    // Whole seconds as integers first: no loss at 1904-epoch magnitudes (~4e9 s).
    const double whole = static_cast<double>(static_cast<std::int64_t>(
        static_cast<std::uint64_t>(t.seconds) - static_cast<std::uint64_t>(origin.seconds)));
    const double frac =
        (static_cast<double>(t.fraction) - static_cast<double>(origin.fraction)) * 0x1p-64;
    return whole + frac;
}

/// ISO 8601 UTC text of a timestamp, nanosecond resolution, trailing zeros trimmed.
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

/// Converts `n` values of element type `e` at `src` (successive values `stride` bytes apart).
/// `bit` >= 0: digital line, value = that bit of the first byte of each value.
void convert(const std::uint8_t *src, std::int64_t stride, Elem e, bool be, int bit,
             const Stamp &origin, double *dst, std::int64_t n)
{
    if (bit >= 0) {
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = static_cast<double>((src[i * stride] >> bit) & 1u);
        return;
    }
    auto loop = [&](auto tag) {
        using T = decltype(tag);
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = static_cast<double>(loadAs<T>(src + i * stride, be));
    };
    switch (e) {
    case Elem::I8:
        return loop(std::int8_t{});
    case Elem::I16:
        return loop(std::int16_t{});
    case Elem::I32:
        return loop(std::int32_t{});
    case Elem::I64:
        return loop(std::int64_t{});
    case Elem::U8:
        return loop(std::uint8_t{});
    case Elem::U16:
        return loop(std::uint16_t{});
    case Elem::U32:
        return loop(std::uint32_t{});
    case Elem::U64:
        return loop(std::uint64_t{});
    case Elem::F32:
        return loop(float{});
    case Elem::F64:
        return loop(double{});
    case Elem::Bool:
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = src[i * stride] != 0 ? 1.0 : 0.0;
        return;
    case Elem::Time:
        for (std::int64_t i = 0; i < n; ++i)
            dst[i] = secondsBetween(loadStamp(src + i * stride, be), origin);
        return;
    }
}

// --- file layout ------------------------------------------------------------------------------

/// Values of one channel (or one DAQmx scaler of it) in one segment: `chunks` chunks of `count`
/// values; value i of chunk c starts at offset + c * chunkStride + i * stride.
struct Run
{
    std::int64_t offset = 0;
    std::int64_t count = 0;
    std::int64_t stride = 0;
    std::int64_t chunks = 0;
    std::int64_t chunkStride = 0;
    Elem elem = Elem::F64;
    bool bigEndian = false;
    int bit = -1;
    int segment = 0;
};

/// The values of a channel (plain data) or of one DAQmx scaler (by scale id), in file order.
struct Stream
{
    std::uint32_t scaleId = 0;
    std::vector<Run> runs;
    std::int64_t total = 0;
};

struct Scaler
{
    std::uint32_t type = 0;
    std::uint32_t buffer = 0;
    std::uint32_t offset = 0; ///< byte offset, or bit offset for a digital line scaler
    bool digital = false;
    std::uint32_t scaleId = 0;
};

struct RawIndex
{
    std::uint32_t dataType = 0;
    std::uint64_t count = 0;
    std::uint64_t bytes = 0; ///< strings only: total size of the chunk's string data
    bool daqmx = false;
    std::vector<Scaler> scalers;
    std::vector<std::uint32_t> widths;
};

struct Object
{
    std::string path;
    bool channel = false;
    bool group = false;
    std::string groupName;
    std::string name;
    std::vector<SourceProperty> properties;
    std::optional<RawIndex> lastIndex;
    std::optional<std::uint32_t> dataType;
    bool daqmx = false;
    std::vector<Stream> streams;

    [[nodiscard]] const std::string *property(std::string_view key) const
    {
        for (const SourceProperty &p : properties)
            if (p.key == key)
                return &p.value;
        return nullptr;
    }
    void setProperty(std::string key, std::string value)
    {
        for (SourceProperty &p : properties)
            if (p.key == key) {
                p.value = std::move(value);
                return;
            }
        properties.push_back({std::move(key), std::move(value)});
    }
};

struct Layout
{
    std::string file;
    std::int64_t fileSize = 0;
    std::vector<Object> objects;
    std::vector<std::string> warnings;
};

/// The file, opened unbuffered: bulk reads go straight into the caller's memory.
class BinFile
{
public:
    explicit BinFile(const QString &path) : m_file(path), m_path(path.toStdString())
    {
        if (!m_file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
            throw InputError({m_path, 0, 0, {}},
                             "cannot open file: " + m_file.errorString().toStdString());
        m_size = m_file.size();
    }
    [[nodiscard]] std::int64_t size() const { return m_size; }
    [[nodiscard]] const std::string &path() const { return m_path; }
    void readAt(std::int64_t offset, void *dst, std::int64_t n)
    {
        if (offset < 0 || n < 0 || offset > m_size || n > m_size - offset || !m_file.seek(offset) ||
            m_file.read(static_cast<char *>(dst), n) != n)
            throw InputError({m_path, 0, 0, {}},
                             "cannot read " + std::to_string(n) + " bytes at byte " +
                                 std::to_string(offset) +
                                 " (the file changed or shrank since it was listed?)");
    }

private:
    QFile m_file;
    std::string m_path;
    std::int64_t m_size = 0;
};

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
        std::int64_t chunkSize = 0;
        const bool daqmx = !data.empty() && data.front()->index.daqmx;
        for (const ListEntry *e : data)
            if (e->index.daqmx != daqmx)
                failSegment(segment, segStart,
                            "mixes DAQmx raw data and plain raw data (expected one kind per "
                            "segment)");
        const bool be = m_bigEndian;
        auto absurd = [&](std::uint64_t v) { return v > static_cast<std::uint64_t>(fileSize); };
        if (daqmx) {
            const RawIndex &first = data.front()->index;
            std::uint64_t width = 0;
            for (std::uint32_t w : first.widths)
                width += w;
            if (absurd(first.count) || absurd(width) ||
                (width > 0 && first.count > static_cast<std::uint64_t>(fileSize) / width))
                failSegment(segment, segStart,
                            "absurd DAQmx chunk: " + std::to_string(first.count) + " values of " +
                                std::to_string(width) + " bytes (file has " +
                                std::to_string(fileSize) + " bytes)");
            chunkSize = static_cast<std::int64_t>(first.count * width);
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
        } else {
            const bool interleaved = m_toc & kTocInterleavedData;
            std::int64_t row = 0;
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
                                "absurd data size " + std::to_string(bytes) + " bytes for '" +
                                    o.path + "'");
                if (interleaved && n != data.front()->index.count)
                    failSegment(segment, segStart,
                                "interleaved channels with different value counts (" +
                                    std::to_string(data.front()->index.count) + " and " +
                                    std::to_string(n) + " for '" + o.path + "')");
                chunkSize += static_cast<std::int64_t>(bytes);
                row += t->size;
            }
        }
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
        if (daqmx) {
            const RawIndex &first = data.front()->index;
            std::vector<std::int64_t> bufferStart(first.widths.size(), 0);
            for (std::size_t b = 1; b < first.widths.size(); ++b)
                bufferStart[b] = bufferStart[b - 1] +
                                 static_cast<std::int64_t>(first.count * first.widths[b - 1]);
            for (const ListEntry *e : data) {
                Object &o = m_layout.objects[e->object];
                for (const Scaler &s : e->index.scalers) {
                    Run r;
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
            return;
        }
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
                Run r;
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

    void addRun(Object &o, std::uint32_t scaleId, const Run &r, int segment, std::int64_t segStart)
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

// --- values -----------------------------------------------------------------------------------

/// Reserves `n` values; for large channels asks Linux for transparent huge pages, so that the
/// first touch of the output costs one page fault per 2 MiB instead of one per 4 KiB (the
/// dominant cost of reading a large file from the page cache). A hint only.
void reserveLarge(std::vector<double> &v, std::int64_t n)
{
    v.reserve(static_cast<std::size_t>(n));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = 2u << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + static_cast<std::uintptr_t>(n) * sizeof(double);
    const std::uintptr_t lo = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t hi = end & ~(kHuge - 1);
    if (n >= (1 << 20) && hi > lo)
        (void)madvise(reinterpret_cast<void *>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

/// Reads values [first, first + n) of `stream` into `out` (converted to double).
void readStream(BinFile &f, const Stream &stream, std::int64_t first, std::int64_t n,
                const Stamp &origin, std::vector<double> &out)
{
    // Values are appended piece by piece (at most kPieceValues at once), so that the vector's
    // fresh pages are touched once, while the piece is in cache, and never zero-filled in bulk.
    constexpr std::int64_t kPieceValues = 1 << 17;
    std::vector<std::uint8_t> window;
    std::int64_t runStart = 0; // flat index of the run's first value
    for (const Run &r : stream.runs) {
        const std::int64_t runTotal = r.count * r.chunks;
        const std::int64_t lo = std::max(first, runStart);
        const std::int64_t hi = std::min(first + n, runStart + runTotal);
        runStart += runTotal;
        if (lo >= hi)
            continue;
        const int size = elemSize(r.elem);
        const bool packed = r.bit < 0 && r.stride == size;
        auto at = [&](std::int64_t k) { // file byte of value k of this run
            return r.offset + (k / r.count) * r.chunkStride + (k % r.count) * r.stride;
        };
        std::int64_t k = lo - (runStart - runTotal);
        const std::int64_t kEnd = hi - (runStart - runTotal);
        while (k < kEnd) {
            const std::int64_t inChunk = r.count - k % r.count;
            if (packed && size <= 8 && std::min(inChunk, kEnd - k) >= 2048) {
                // One bulk read into the tail of the destination, converted front to back in
                // place (a value is never overwritten before it is converted).
                const std::int64_t m = std::min({inChunk, kEnd - k, kPieceValues});
                const std::size_t old = out.size();
                out.resize(old + static_cast<std::size_t>(m));
                double *dst = out.data() + old;
                auto *bytes = reinterpret_cast<std::uint8_t *>(dst);
                std::uint8_t *raw = bytes + m * (8 - size);
                f.readAt(at(k), raw, m * size);
                if (r.elem == Elem::F64 && !r.bigEndian) {
                    // already doubles in place
                } else {
                    convert(raw, size, r.elem, r.bigEndian, -1, origin, dst, m);
                }
                k += m;
                continue;
            }
            // Windowed gather: whole chunks when they are small, pieces of a chunk otherwise.
            std::int64_t m;
            if (r.count * r.stride > kWindowBytes)
                m = std::min(
                    {inChunk, kEnd - k, std::max<std::int64_t>(1, kWindowBytes / r.stride)});
            else
                m = std::min(kEnd - k,
                             inChunk + std::max<std::int64_t>(0, kWindowBytes / r.chunkStride - 1) *
                                           r.count);
            m = std::min(m, kPieceValues);
            const std::size_t old = out.size();
            out.resize(old + static_cast<std::size_t>(m));
            double *dst = out.data() + old;
            const std::int64_t spanStart = at(k);
            const std::int64_t spanEnd = at(k + m - 1) + (r.bit >= 0 ? 1 : size);
            window.resize(static_cast<std::size_t>(spanEnd - spanStart));
            f.readAt(spanStart, window.data(), spanEnd - spanStart);
            std::int64_t j = 0;
            while (j < m) {
                const std::int64_t c = (k + j) / r.count;
                const std::int64_t i = (k + j) % r.count;
                const std::int64_t len = std::min(m - j, r.count - i);
                const std::uint8_t *src =
                    window.data() + (r.offset + c * r.chunkStride + i * r.stride - spanStart);
                convert(src, r.stride, r.elem, r.bigEndian, r.bit, origin, dst + j, len);
                j += len;
            }
            k += m;
        }
    }
}

/// One scale of an NI_Scale chain.
struct Scale
{
    enum class Kind { Scaler, Linear, Polynomial } kind = Kind::Linear;
    double slope = 1.0;
    double intercept = 0.0;
    std::vector<double> coefficients;
    std::int64_t input = -1; ///< -1: raw data
};

std::optional<double> numberProperty(const Object &o, const std::string &key)
{
    const std::string *v = o.property(key);
    double x = 0.0;
    if (!v || detail::parseDouble(*v, x) != detail::NumberStatus::Ok)
        return std::nullopt;
    return x;
}

/// The channel's scale chain; empty when no scaling applies. Sets `problem` (and returns empty)
/// when the chain cannot be applied.
std::vector<Scale> scaleChain(const Object &o, std::string &problem)
{
    problem.clear();
    const std::string *countText = o.property("NI_Number_Of_Scales");
    if (!countText)
        return {};
    if (!o.daqmx) {
        const std::string *status = o.property("NI_Scaling_Status");
        if (!status || *status != "unscaled")
            return {};
    }
    const std::optional<double> count = numberProperty(o, "NI_Number_Of_Scales");
    if (!count || *count < 1 || *count > 1000 || *count != std::floor(*count)) {
        problem = "NI_Number_Of_Scales '" + *countText + "' (expected a whole number 1..1000)";
        return {};
    }
    std::vector<Scale> chain(static_cast<std::size_t>(*count));
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const std::string prefix = "NI_Scale[" + std::to_string(k) + "]_";
        const std::string *type = o.property(prefix + "Scale_Type");
        Scale &s = chain[k];
        auto inputOf = [&](const std::string &key) -> bool {
            const std::optional<double> v = numberProperty(o, key);
            if (!v) {
                s.input = -1;
                return true;
            }
            if (*v < 0 || *v == static_cast<double>(kRawInputSource)) {
                s.input = -1;
                return true;
            }
            if (*v != std::floor(*v) || *v >= static_cast<double>(chain.size())) {
                problem = key + " = " + detail::formatDouble(*v) + " (expected a scale index < " +
                          std::to_string(chain.size()) + " or 4294967295 for raw data)";
                return false;
            }
            s.input = static_cast<std::int64_t>(*v);
            return true;
        };
        if (!type) {
            const bool hasScaler = std::any_of(o.streams.begin(), o.streams.end(),
                                               [&](const Stream &x) { return x.scaleId == k; });
            if (!o.daqmx || !hasScaler) {
                problem = "NI_Scale[" + std::to_string(k) + "] has no Scale_Type" +
                          (o.daqmx ? " and no DAQmx scaler has scale id " + std::to_string(k) : "");
                return {};
            }
            s.kind = Scale::Kind::Scaler;
            s.input = static_cast<std::int64_t>(k);
        } else if (*type == "Linear") {
            s.kind = Scale::Kind::Linear;
            const auto slope = numberProperty(o, prefix + "Linear_Slope");
            const auto icpt = numberProperty(o, prefix + "Linear_Y_Intercept");
            if (!slope || !icpt) {
                problem = "NI_Scale[" + std::to_string(k) +
                          "] (Linear) lacks a numeric Linear_Slope or Linear_Y_Intercept";
                return {};
            }
            s.slope = *slope;
            s.intercept = *icpt;
            if (!inputOf(prefix + "Linear_Input_Source"))
                return {};
        } else if (*type == "Polynomial") {
            s.kind = Scale::Kind::Polynomial;
            const auto n = numberProperty(o, prefix + "Polynomial_Coefficients_Size");
            if (!n || *n < 1 || *n > 64 || *n != std::floor(*n)) {
                problem = "NI_Scale[" + std::to_string(k) +
                          "] (Polynomial) lacks Polynomial_Coefficients_Size 1..64";
                return {};
            }
            for (int i = 0; i < static_cast<int>(*n); ++i) {
                const auto ci = numberProperty(o, prefix + "Polynomial_Coefficients[" +
                                                      std::to_string(i) + "]");
                if (!ci) {
                    problem = "NI_Scale[" + std::to_string(k) + "] lacks Polynomial_Coefficients[" +
                              std::to_string(i) + "]";
                    return {};
                }
                s.coefficients.push_back(*ci);
            }
            if (!inputOf(prefix + "Polynomial_Input_Source"))
                return {};
        } else {
            problem = "NI_Scale[" + std::to_string(k) + "]_Scale_Type '" + *type +
                      "' is not supported (supported: Linear, Polynomial)";
            return {};
        }
    }
    // Cycles: follow every chain at most chain.size() steps.
    for (std::size_t k = 0; k < chain.size(); ++k) {
        std::int64_t at = static_cast<std::int64_t>(k);
        std::size_t steps = 0;
        while (at >= 0 && chain[static_cast<std::size_t>(at)].kind != Scale::Kind::Scaler) {
            at = chain[static_cast<std::size_t>(at)].input;
            if (++steps > chain.size()) {
                problem = "NI_Scale input sources form a cycle through NI_Scale[" +
                          std::to_string(k) + "]";
                return {};
            }
        }
        if (at < 0 && o.daqmx && o.streams.size() != 1) {
            problem = "NI_Scale[" + std::to_string(k) +
                      "] takes raw data, but the DAQmx channel has " +
                      std::to_string(o.streams.size()) + " scalers (expected a scale id)";
            return {};
        }
    }
    return chain;
}

/// A listed (numeric) channel of the layout.
struct Listed
{
    std::size_t object = 0;
    std::string id;
};

bool readable(const Object &o)
{
    if (!o.channel)
        return false;
    if (!o.dataType)
        return true; // a channel without data: listed with 0 samples
    if (o.daqmx)
        return true;
    const std::optional<TdsType> t = tdsType(*o.dataType);
    return t && t->elem;
}

std::vector<Listed> listedChannels(const Layout &L)
{
    std::map<std::string, int> nameCount;
    for (const Object &o : L.objects)
        if (o.channel)
            ++nameCount[o.name];
    std::vector<Listed> out;
    std::map<std::string, int> idCount;
    for (std::size_t i = 0; i < L.objects.size(); ++i) {
        const Object &o = L.objects[i];
        if (!o.channel)
            continue;
        const std::string id = nameCount[o.name] == 1 ? o.name : o.groupName + "/" + o.name;
        ++idCount[id];
        out.push_back({i, id});
    }
    for (Listed &l : out)
        if (idCount[l.id] > 1)
            l.id = L.objects[l.object].path;
    return out;
}

std::int64_t totalOf(const Object &o)
{
    return o.streams.empty() ? 0 : o.streams.front().total;
}

class ValueReader
{
public:
    ValueReader(BinFile &f, const Layout &L) : m_file(f), m_layout(L) {}

    /// The first timestamp of a timestamp channel (origin of its seconds).
    Stamp origin(const Object &o)
    {
        if (!o.dataType || *o.dataType != 0x44 || o.streams.empty() ||
            o.streams.front().runs.empty())
            return {};
        const Run &r = o.streams.front().runs.front();
        std::uint8_t b[16];
        m_file.readAt(r.offset, b, 16);
        return loadStamp(b, r.bigEndian);
    }

    /// Values [first, first + n) of channel `o` in its scaled unit; InputError for values that
    /// are not finite or a scale chain that cannot be applied.
    std::vector<double> values(const Object &o, const std::string &id, std::int64_t first,
                               std::int64_t n)
    {
        std::string problem;
        const std::vector<Scale> chain = scaleChain(o, problem);
        if (!problem.empty())
            throw InputError({m_layout.file, 0, 0, id},
                             "channel '" + o.path + "': " + problem + "; cannot give its values");
        std::vector<double> out;
        if (n <= 0)
            return out;
        // Every value occupies at least one byte of the file (a digital line: one stride).
        if (first < 0 || n > m_layout.fileSize || first > totalOf(o) - n)
            throw InputError({m_layout.file, 0, 0, id},
                             "channel '" + o.path + "': values " + std::to_string(first) + ".." +
                                 std::to_string(first + n) + " requested, the index gives " +
                                 std::to_string(totalOf(o)) + " in a file of " +
                                 std::to_string(m_layout.fileSize) + " bytes");
        const Stamp t0 = origin(o);
        if (chain.empty()) {
            reserveLarge(out, n);
            if (!o.streams.empty())
                readStream(m_file, o.streams.front(), first, n, t0, out);
        } else {
            std::map<std::int64_t, std::vector<double>> memo; // scale index (-1 raw) -> values
            out =
                evaluate(o, chain, static_cast<std::int64_t>(chain.size()) - 1, first, n, t0, memo);
        }
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!std::isfinite(out[i]))
                throw InputError({m_layout.file, 0, 0, id},
                                 "channel '" + o.path + "': value " +
                                     std::to_string(first + static_cast<std::int64_t>(i)) +
                                     " is not finite (" + (std::isnan(out[i]) ? "NaN" : "inf") +
                                     "); expected finite samples");
        return out;
    }

private:
    std::vector<double> streamValues(const Object &o, const Stream &s, std::int64_t first,
                                     std::int64_t n, const Stamp &t0)
    {
        std::vector<double> v;
        reserveLarge(v, n);
        readStream(m_file, s, first, n, t0, v);
        (void)o;
        return v;
    }

    std::vector<double> evaluate(const Object &o, const std::vector<Scale> &chain, std::int64_t k,
                                 std::int64_t first, std::int64_t n, const Stamp &t0,
                                 std::map<std::int64_t, std::vector<double>> &memo)
    {
        if (const auto it = memo.find(k); it != memo.end())
            return it->second;
        std::vector<double> v;
        if (k < 0) {
            v = streamValues(o, o.streams.front(), first, n, t0);
        } else {
            const Scale &s = chain[static_cast<std::size_t>(k)];
            if (s.kind == Scale::Kind::Scaler) {
                const auto st =
                    std::find_if(o.streams.begin(), o.streams.end(), [&](const Stream &x) {
                        return x.scaleId == static_cast<std::uint32_t>(k);
                    });
                v = streamValues(o, *st, first, n, t0);
            } else {
                v = evaluate(o, chain, s.input, first, n, t0, memo);
                if (s.kind == Scale::Kind::Linear) {
                    for (double &x : v)
                        x = s.slope * x + s.intercept;
                } else {
                    for (double &x : v) {
                        double y = 0.0;
                        for (auto c = s.coefficients.rbegin(); c != s.coefficients.rend(); ++c)
                            y = y * x + *c;
                        x = y;
                    }
                }
            }
        }
        memo[k] = v;
        return v;
    }

    BinFile &m_file;
    const Layout &m_layout;
};

QuantityGuess guessOf(const std::string &unit, bool timestamp)
{
    if (timestamp)
        return QuantityGuess::Time;
    const std::optional<UnitInfo> u = findUnit(unit);
    if (!u)
        return QuantityGuess::Unknown;
    switch (u->dimension) {
    case Dimension::Time:
        return QuantityGuess::Time;
    case Dimension::Angle:
        return QuantityGuess::AngularDisplacement;
    case Dimension::AngularSpeed:
        return QuantityGuess::AngularSpeed;
    default:
        return QuantityGuess::Unknown;
    }
}

class TdmsReader final : public RunReader
{
public:
    std::string name() const override { return "tdms"; }
    std::string displayName() const override { return "NI TDMS"; }
    std::vector<std::string> extensions() const override { return {"tdms"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const auto *p = reinterpret_cast<const std::uint8_t *>(head.data());
        if (head.size() >= 12 && std::memcmp(p, "TDSm", 4) == 0) {
            const bool be = loadAs<std::uint32_t>(p + 4, false) & kTocBigEndian;
            const std::uint32_t v = loadAs<std::uint32_t>(p + 8, be);
            const std::uint32_t w = loadAs<std::uint32_t>(p + 8, !be);
            return (v == 4712 || v == 4713 || w == 4712 || w == 4713) ? 100 : 60;
        }
        if (head.size() >= 4 && std::memcmp(p, "TDSh", 4) == 0)
            return 50; // an index file: claimed so that the user hears what it is
        std::string lower(fileName);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return lower.size() > 5 && lower.ends_with(".tdms") ? 20 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        BinFile f(path);
        const Layout L = LayoutParser(f).parse();
        ChannelCatalogue cat;
        cat.reader = name();
        cat.file = path.toStdString();
        cat.warnings = L.warnings;
        for (const Object &o : L.objects) {
            if (o.channel)
                continue;
            for (const SourceProperty &p : o.properties)
                cat.metadata.push_back({o.group ? o.groupName + "/" + p.key : p.key, p.value});
        }
        ValueReader values(f, L);
        for (const Listed &l : listedChannels(L)) {
            const Object &o = L.objects[l.object];
            if (!readable(o)) {
                cat.warnings.push_back("channel '" + o.path + "' holds " +
                                       tdsType(*o.dataType)->name +
                                       " values: not listed (TorsionBench reads numbers only)");
                continue;
            }
            cat.channels.push_back(describe(o, l.id, values, cat.warnings));
        }
        return cat;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        BinFile f(path);
        const Layout L = LayoutParser(f).parse();
        const std::vector<Listed> listed = listedChannels(L);
        std::vector<const Listed *> wanted;
        if (ids.empty()) {
            for (const Listed &l : listed)
                if (readable(L.objects[l.object]))
                    wanted.push_back(&l);
        } else {
            for (const std::string &id : ids)
                wanted.push_back(&resolve(L, listed, id));
        }
        ValueReader values(f, L);
        std::vector<ChannelData> out;
        for (const Listed *l : wanted) {
            const Object &o = L.objects[l->object];
            ChannelData d;
            d.id = l->id;
            d.values = values.values(o, l->id, 0, totalOf(o));
            const auto [dt, start] = waveform(o);
            d.dt_s = dt;
            d.start_s = start;
            out.push_back(std::move(d));
        }
        return out;
    }

    std::vector<ChannelPreview> preview(const QString &path, const ChannelCatalogue &catalogue,
                                        const ReaderOptions &, std::size_t firstCount,
                                        std::int64_t fullReadLimit_bytes) const override
    {
        BinFile f(path);
        const Layout L = LayoutParser(f).parse();
        const std::vector<Listed> listed = listedChannels(L);
        ValueReader values(f, L);
        std::vector<ChannelPreview> out;
        for (const SourceChannel &c : catalogue.channels) {
            const Listed &l = resolve(L, listed, c.id);
            const Object &o = L.objects[l.object];
            ChannelPreview p{c.id, {}, std::nullopt, std::nullopt};
            const std::int64_t total = totalOf(o);
            const auto headCount =
                std::min<std::int64_t>(total, static_cast<std::int64_t>(firstCount));
            p.first = values.values(o, l.id, 0, headCount);
            if (total > 0)
                p.last = values.values(o, l.id, total - 1, 1).front();
            if (total > 0 && bytesOf(o) <= fullReadLimit_bytes) {
                const std::vector<double> all = values.values(o, l.id, 0, total);
                double sum = 0.0;
                for (double x : all)
                    sum += x;
                p.mean = sum / static_cast<double>(all.size());
            }
            out.push_back(std::move(p));
        }
        return out;
    }

private:
    static bool digitalOnly(const Object &o)
    {
        for (const Stream &s : o.streams)
            for (const Run &r : s.runs)
                if (r.bit < 0)
                    return false;
        return true;
    }

    static std::int64_t bytesOf(const Object &o)
    {
        std::int64_t bytes = 0;
        for (const Stream &s : o.streams)
            for (const Run &r : s.runs)
                bytes += r.count * r.chunks * elemSize(r.elem);
        return bytes;
    }

    static const Listed &resolve(const Layout &L, const std::vector<Listed> &listed,
                                 const std::string &id)
    {
        const Listed *hit = nullptr;
        for (const Listed &l : listed)
            if (l.id == id)
                hit = &l;
        if (!hit) {
            int byName = 0;
            for (const Listed &l : listed)
                if (L.objects[l.object].name == id) {
                    hit = &l;
                    ++byName;
                }
            if (byName > 1)
                hit = nullptr;
        }
        if (!hit) {
            std::string known;
            for (const Listed &l : listed)
                if (readable(L.objects[l.object]))
                    known += (known.empty() ? "" : ", ") + l.id;
            throw InputError({L.file, 0, 0, id},
                             "no channel '" + id + "' in the file (channels: " + known + ")");
        }
        const Object &o = L.objects[hit->object];
        if (!readable(o))
            throw InputError({L.file, 0, 0, id},
                             "channel '" + o.path + "' holds " + tdsType(*o.dataType)->name +
                                 " values, not numbers: it cannot be read as samples");
        return *hit;
    }

    /// dt_s and start_s from wf_increment / wf_start_offset (when the x unit is seconds).
    static std::pair<std::optional<double>, double> waveform(const Object &o)
    {
        const std::optional<double> dt = numberProperty(o, "wf_increment");
        const std::string *xunit = o.property("wf_xunit_string");
        if (!dt || !(*dt > 0.0) || !std::isfinite(*dt) ||
            (xunit && !xunit->empty() && *xunit != "s"))
            return {std::nullopt, 0.0};
        const std::optional<double> start = numberProperty(o, "wf_start_offset");
        return {dt, start && std::isfinite(*start) ? *start : 0.0};
    }

    SourceChannel describe(const Object &o, const std::string &id, ValueReader &values,
                           std::vector<std::string> &warnings) const
    {
        SourceChannel c;
        c.id = id;
        c.group = o.groupName;
        c.name = o.name;
        c.samples = totalOf(o);
        c.properties = o.properties;
        const bool timestamp = o.dataType && *o.dataType == 0x44;
        if (const std::string *u = o.property("unit_string"))
            c.unit = *u;
        if (timestamp) {
            c.unit = "s";
            if (c.samples > 0)
                c.properties.push_back({"time_zero", isoText(values.origin(o))});
        }
        const auto [dt, start] = waveform(o);
        c.dt_s = dt;
        c.start_s = start;
        if (const std::optional<double> inc = numberProperty(o, "wf_increment"); inc && !dt)
            warnings.push_back("channel '" + o.path + "': wf_increment " +
                               detail::formatDouble(*inc) +
                               " not used as sample interval (expected > 0 in seconds)");
        c.guess = guessOf(c.unit, timestamp);
        std::string problem;
        const std::vector<Scale> chain = scaleChain(o, problem);
        if (!problem.empty())
            warnings.push_back("channel '" + o.path + "': " + problem + "; reading it will fail");
        else if (o.daqmx && chain.empty() && !digitalOnly(o))
            warnings.push_back("channel '" + o.path +
                               "': DAQmx raw data without NI_Scale properties: values are the "
                               "raw integer codes");
        return c;
    }
};

} // namespace

std::unique_ptr<RunReader> makeTdmsReader()
{
    return std::make_unique<TdmsReader>();
}

} // namespace torsion::core
