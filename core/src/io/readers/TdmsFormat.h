#pragma once
// Private to the TDMS reader: the TDMS binary vocabulary (ToC flags, tdsDataType and DAQmx type
// codes, timestamps) and the file layout the metadata parser builds (TdmsLayout.cpp) and the
// value reader uses (TdmsReader.cpp). See TdmsReader.cpp for the reader's decisions.

#include <torsion/core/Error.h>
#include <torsion/core/io/SourceChannels.h>

#include <QFile>
#include <QString>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace torsion::core::tdms {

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

inline int elemSize(Elem e)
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

inline std::optional<TdsType> tdsType(std::uint32_t code)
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
inline std::optional<Elem> daqmxElem(std::uint32_t code)
{
    static constexpr Elem table[] = {Elem::U8,  Elem::I8,  Elem::U16, Elem::I16, Elem::U32,
                                     Elem::I32, Elem::U64, Elem::I64, Elem::F32, Elem::F64};
    if (code < std::size(table))
        return table[code];
    return std::nullopt;
}

inline std::string hex(std::uint64_t v)
{
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(v));
    return buf;
}

template <typename T> inline T loadAs(const std::uint8_t *p, bool bigEndian)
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

inline Stamp loadStamp(const std::uint8_t *p, bool bigEndian)
{
    // Little endian: fractions then seconds; big endian: the 128-bit value, seconds first.
    if (bigEndian)
        return {loadAs<std::int64_t>(p, true), loadAs<std::uint64_t>(p + 8, true)};
    return {loadAs<std::int64_t>(p + 8, false), loadAs<std::uint64_t>(p, false)};
}

inline double secondsBetween(const Stamp &t, const Stamp &origin)
{
    // Whole seconds as integers first: no loss at 1904-epoch magnitudes (~4e9 s).
    const double whole = static_cast<double>(static_cast<std::int64_t>(
        static_cast<std::uint64_t>(t.seconds) - static_cast<std::uint64_t>(origin.seconds)));
    const double frac =
        (static_cast<double>(t.fraction) - static_cast<double>(origin.fraction)) * 0x1p-64;
    return whole + frac;
}

/// ISO 8601 UTC text of a timestamp, nanosecond resolution, trailing zeros trimmed.
[[nodiscard]] std::string isoText(const Stamp &t);

// --- file layout ------------------------------------------------------------------------------

/// Values of one channel (or one DAQmx scaler of it) in one segment: `chunks` chunks of `count`
/// values; value i of chunk c starts at offset + c * chunkStride + i * stride.
struct ValueRun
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
    std::vector<ValueRun> runs;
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

/// Reads every segment's lead-in and metadata (never the raw data) and returns the channels'
/// runs. InputError naming the file, segment and byte offset on a malformed file.
[[nodiscard]] Layout parseLayout(BinFile &file);

} // namespace torsion::core::tdms
