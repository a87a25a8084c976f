#pragma once
// A small NI TDMS writer for tests, written from NI's published description of the TDMS internal
// structure, independently of the reader (core/src/io/readers/TdmsReader.cpp). It writes what the
// test tells it, byte by byte, including what a correct writer would not (wrong offsets, reused
// indexes without a predecessor, unknown type codes): hostile files are built with it too.
//
// Layout written: per segment a 28-byte lead-in ("TDSm", ToC mask little endian, then version,
// next-segment offset and raw-data offset in the segment's byte order), the metadata (when the
// ToC says so) and the raw bytes given by the test. Raw data are composed with RawBytes.

#include <QFile>
#include <QString>

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace torsion::test::tdms {

enum Toc : std::uint32_t {
    MetaData = 1u << 1,
    NewObjList = 1u << 2,
    RawData = 1u << 3,
    Interleaved = 1u << 5,
    BigEndian = 1u << 6,
    DaqmxRawData = 1u << 7,
};

/// tdsDataType codes.
enum Type : std::uint32_t {
    I8 = 0x01,
    I16 = 0x02,
    I32 = 0x03,
    I64 = 0x04,
    U8 = 0x05,
    U16 = 0x06,
    U32 = 0x07,
    U64 = 0x08,
    F32 = 0x09,
    F64 = 0x0A,
    String = 0x20,
    Bool = 0x21,
    Time = 0x44,
    DaqmxRaw = 0xFFFFFFFF,
};

/// DAQmx scaler data type codes (their own enumeration).
enum DaqmxType : std::uint32_t { DU8 = 0, DI8 = 1, DU16 = 2, DI16 = 3, DU32 = 4, DI32 = 5 };

/// Seconds since 1904-01-01 00:00 UTC plus 2^-64 fractions.
struct Timestamp
{
    std::int64_t seconds = 0;
    std::uint64_t fraction = 0;
};

/// Unix seconds -> TDMS seconds.
inline constexpr std::int64_t kSeconds1904To1970 = 2082844800;

struct Property
{
    std::string name;
    std::uint32_t type = F64;
    std::variant<std::int64_t, std::uint64_t, double, std::string, Timestamp> value;

    static Property i32(std::string n, std::int32_t v)
    {
        return {std::move(n), I32, std::int64_t{v}};
    }
    static Property u32(std::string n, std::uint32_t v)
    {
        return {std::move(n), U32, std::uint64_t{v}};
    }
    static Property f64(std::string n, double v) { return {std::move(n), F64, v}; }
    static Property str(std::string n, std::string v)
    {
        return {std::move(n), String, std::move(v)};
    }
    static Property time(std::string n, Timestamp t) { return {std::move(n), Time, t}; }
    static Property of(std::string n, std::uint32_t type, std::int64_t v)
    {
        return {std::move(n), type, v};
    }
};

struct DaqmxScaler
{
    std::uint32_t type = DI16;
    std::uint32_t buffer = 0;
    std::uint32_t offset = 0; ///< byte offset (format changing) or bit offset (digital line)
    std::uint32_t bitmap = 0;
    std::uint32_t scaleId = 0;
};

struct Object
{
    enum class Index { None, Reuse, Plain, Daqmx, DaqmxDigital, RawHeader };
    std::string path;
    Index index = Index::None;
    std::uint32_t type = F64;
    std::uint64_t count = 0;
    std::uint64_t stringBytes = 0; ///< strings: total bytes of the chunk's string data
    std::uint32_t indexLength = 0; ///< 0: the correct one (20, 28 for strings)
    std::uint32_t rawHeader = 0;   ///< Index::RawHeader: this u32 is written, nothing else
    std::uint32_t dimension = 1;
    std::vector<DaqmxScaler> scalers;
    std::vector<std::uint32_t> widths;
    std::vector<Property> properties;
};

/// An object path: "/" (no names), "/'group'", "/'group'/'channel'"; quotes doubled.
inline std::string path(std::initializer_list<std::string> names)
{
    if (names.size() == 0)
        return "/";
    std::string p;
    for (const std::string &n : names) {
        p += "/'";
        for (char c : n) {
            p += c;
            if (c == '\'')
                p += '\'';
        }
        p += "'";
    }
    return p;
}

inline Object plain(std::string objectPath, std::uint32_t type, std::uint64_t count,
                    std::vector<Property> props = {})
{
    Object o;
    o.path = std::move(objectPath);
    o.index = Object::Index::Plain;
    o.type = type;
    o.count = count;
    o.properties = std::move(props);
    return o;
}

inline Object noData(std::string objectPath, std::vector<Property> props = {})
{
    Object o;
    o.path = std::move(objectPath);
    o.properties = std::move(props);
    return o;
}

inline Object reuse(std::string objectPath, std::vector<Property> props = {})
{
    Object o;
    o.path = std::move(objectPath);
    o.index = Object::Index::Reuse;
    o.properties = std::move(props);
    return o;
}

/// Bytes in a chosen byte order.
class Bytes
{
public:
    explicit Bytes(bool bigEndian = false) : m_be(bigEndian) {}

    template <typename T> Bytes &put(T v)
    {
        static_assert(std::is_arithmetic_v<T>);
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if (m_be != (std::endian::native == std::endian::big))
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
                std::swap(b[i], b[sizeof(T) - 1 - i]);
        m_data.insert(m_data.end(), b, b + sizeof(T));
        return *this;
    }
    Bytes &time(Timestamp t)
    {
        // Little endian: fractions first; big endian: the whole 128-bit number, seconds first.
        if (m_be)
            return put(t.seconds).put(t.fraction);
        return put(t.fraction).put(t.seconds);
    }
    Bytes &text(const std::string &s)
    {
        put(static_cast<std::uint32_t>(s.size()));
        m_data.insert(m_data.end(), s.begin(), s.end());
        return *this;
    }
    Bytes &raw(const std::vector<std::uint8_t> &b)
    {
        m_data.insert(m_data.end(), b.begin(), b.end());
        return *this;
    }
    [[nodiscard]] const std::vector<std::uint8_t> &data() const { return m_data; }
    [[nodiscard]] bool bigEndian() const { return m_be; }

private:
    bool m_be;
    std::vector<std::uint8_t> m_data;
};

struct Segment
{
    std::uint32_t toc = MetaData | NewObjList | RawData;
    std::uint32_t version = 4713;
    std::vector<Object> objects;
    std::vector<std::uint8_t> raw;           ///< raw data bytes as written
    std::optional<std::uint64_t> nextOffset; ///< override (default: metadata + raw size)
    std::optional<std::uint64_t> rawOffset;  ///< override (default: metadata size)
    const char *tag = "TDSm";
};

inline void writeProperty(Bytes &b, const Property &p)
{
    b.text(p.name).put(p.type);
    switch (p.type) {
    case I8:
        b.put(static_cast<std::int8_t>(std::get<std::int64_t>(p.value)));
        break;
    case I16:
        b.put(static_cast<std::int16_t>(std::get<std::int64_t>(p.value)));
        break;
    case I32:
        b.put(static_cast<std::int32_t>(std::get<std::int64_t>(p.value)));
        break;
    case I64:
        b.put(std::get<std::int64_t>(p.value));
        break;
    case U8:
        b.put(static_cast<std::uint8_t>(std::get<std::uint64_t>(p.value)));
        break;
    case U16:
        b.put(static_cast<std::uint16_t>(std::get<std::uint64_t>(p.value)));
        break;
    case U32:
        b.put(static_cast<std::uint32_t>(std::get<std::uint64_t>(p.value)));
        break;
    case U64:
        b.put(std::get<std::uint64_t>(p.value));
        break;
    case F32:
        b.put(static_cast<float>(std::get<double>(p.value)));
        break;
    case F64:
        b.put(std::get<double>(p.value));
        break;
    case String:
        b.text(std::get<std::string>(p.value));
        break;
    case Bool:
        b.put(static_cast<std::uint8_t>(std::get<std::int64_t>(p.value) != 0));
        break;
    case Time:
        b.time(std::get<Timestamp>(p.value));
        break;
    default: // an unknown type code: the test wants it written as is, with 4 value bytes
        b.put(static_cast<std::uint32_t>(std::get<std::int64_t>(p.value)));
        break;
    }
}

inline std::vector<std::uint8_t> metadata(const Segment &s)
{
    Bytes b(s.toc & BigEndian);
    b.put(static_cast<std::uint32_t>(s.objects.size()));
    for (const Object &o : s.objects) {
        b.text(o.path);
        switch (o.index) {
        case Object::Index::None:
            b.put(std::uint32_t{0xFFFFFFFF});
            break;
        case Object::Index::Reuse:
            b.put(std::uint32_t{0});
            break;
        case Object::Index::RawHeader:
            b.put(o.rawHeader);
            break;
        case Object::Index::Plain:
            b.put(o.indexLength ? o.indexLength : (o.type == String ? 28u : 20u));
            b.put(o.type).put(o.dimension).put(o.count);
            if (o.type == String)
                b.put(o.stringBytes);
            break;
        case Object::Index::Daqmx:
        case Object::Index::DaqmxDigital: {
            const bool digital = o.index == Object::Index::DaqmxDigital;
            // NI's "0x69120000" / "0x69130000": the bytes 69 12 00 00 / 69 13 00 00.
            b.put(std::uint32_t{digital ? 0x00001369u : 0x00001269u});
            b.put(std::uint32_t{0xFFFFFFFF}).put(o.dimension).put(o.count);
            b.put(static_cast<std::uint32_t>(o.scalers.size()));
            for (const DaqmxScaler &sc : o.scalers) {
                b.put(sc.type).put(sc.buffer).put(sc.offset);
                if (digital)
                    b.put(static_cast<std::uint8_t>(sc.bitmap));
                else
                    b.put(sc.bitmap);
                b.put(sc.scaleId);
            }
            b.put(static_cast<std::uint32_t>(o.widths.size()));
            for (std::uint32_t w : o.widths)
                b.put(w);
            break;
        }
        }
        b.put(static_cast<std::uint32_t>(o.properties.size()));
        for (const Property &p : o.properties)
            writeProperty(b, p);
    }
    return b.data();
}

inline std::vector<std::uint8_t> segmentBytes(const Segment &s)
{
    const bool be = s.toc & BigEndian;
    const std::vector<std::uint8_t> meta =
        (s.toc & MetaData) ? metadata(s) : std::vector<std::uint8_t>{};
    Bytes lead(false);
    for (int i = 0; i < 4; ++i)
        lead.put(static_cast<std::uint8_t>(s.tag[i]));
    lead.put(s.toc); // the ToC mask: always little endian
    Bytes rest(be);
    rest.put(s.version);
    rest.put(s.nextOffset.value_or(meta.size() + s.raw.size()));
    rest.put(s.rawOffset.value_or(meta.size()));
    std::vector<std::uint8_t> out = lead.data();
    out.insert(out.end(), rest.data().begin(), rest.data().end());
    out.insert(out.end(), meta.begin(), meta.end());
    out.insert(out.end(), s.raw.begin(), s.raw.end());
    return out;
}

inline std::vector<std::uint8_t> fileBytes(const std::vector<Segment> &segments)
{
    std::vector<std::uint8_t> out;
    for (const Segment &s : segments) {
        const std::vector<std::uint8_t> b = segmentBytes(s);
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

inline bool writeFile(const QString &fileName, const std::vector<std::uint8_t> &bytes)
{
    QFile f(fileName);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return f.write(reinterpret_cast<const char *>(bytes.data()),
                   static_cast<qint64>(bytes.size())) == static_cast<qint64>(bytes.size());
}

} // namespace torsion::test::tdms
