#pragma once
// Private to the UFF 58 reader: the file in memory and its lines, the dataset 58 header fields
// (Function), the scan of the whole file (Uff58Records.cpp), the text and number helpers
// (Uff58Text.cpp) and the decoding of record 12 (Uff58Values.cpp). See Uff58Reader.cpp for the
// reader's decisions.

#include <torsion/core/Error.h>
#include <torsion/core/io/SourceChannels.h>

#include <QByteArray>
#include <QFile>
#include <QString>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace torsion::core::uff58 {

// ------------------------------------------------------------------------------------------
// Text fields (Uff58Text.cpp)

[[nodiscard]] std::string_view trim(std::string_view s);
/// A text field of the file as UTF-8: kept when valid UTF-8, else read as Latin-1 (older
/// exports write "°" as the single byte 0xB0).
[[nodiscard]] std::string textField(std::string_view raw);
/// "NONE" (the description's "not used") and blanks give an empty text.
[[nodiscard]] std::string labelField(std::string_view raw);
/// A short printable excerpt of a line for messages.
[[nodiscard]] std::string excerpt(std::string_view line);
/// The blank-delimited field starting at p, for messages.
[[nodiscard]] std::string_view fieldAt(const char *p, const char *end);
[[nodiscard]] std::string numberText(double v);
[[nodiscard]] std::optional<std::int64_t> parseInteger(std::string_view s);
[[nodiscard]] std::vector<std::string_view> splitBlanks(std::string_view s);
/// The end-of-dataset line "    -1" (any line whose trimmed text is "-1").
[[nodiscard]] bool isDelimiter(std::string_view line);

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Scans one number at p (no leading blanks) in the forms Fortran E/D/F/I editing writes
/// (Uff58Values.cpp). Returns the end of the number, nullptr when p does not start a number or
/// the text after it is neither a blank, the end, nor (after an exponent) the sign of a touching
/// next field. `value` is set when a finite double results; `outOfRange` when it would not be
/// finite.
[[nodiscard]] const char *scanNumber(const char *p, const char *end, double &value,
                                     bool &outOfRange);

// ------------------------------------------------------------------------------------------
// The file in memory and its lines

struct Source
{
    std::string path;
    const char *data = nullptr;
    std::size_t size = 0;

    [[noreturn]] void fail(std::int64_t line, const std::string &field,
                           const std::string &message) const
    {
        throw InputError({path, line, 0, field}, message);
    }
};

/// Maps (or, when mapping is impossible, reads) a file for the lifetime of the object.
class FileBytes
{
public:
    explicit FileBytes(const QString &path) : m_file(path)
    {
        if (!m_file.open(QIODevice::ReadOnly))
            throw InputError({path.toStdString(), 0, 0, {}},
                             "cannot open file: " + m_file.errorString().toStdString());
        const qint64 size = m_file.size();
        if (size > 0)
            m_map = m_file.map(0, size);
        if (m_map) {
            m_data = reinterpret_cast<const char *>(m_map);
            m_size = static_cast<std::size_t>(size);
        } else {
            m_copy = m_file.readAll();
            m_data = m_copy.constData();
            m_size = static_cast<std::size_t>(m_copy.size());
        }
    }
    FileBytes(const FileBytes &) = delete;
    FileBytes &operator=(const FileBytes &) = delete;
    ~FileBytes()
    {
        if (m_map)
            m_file.unmap(m_map);
    }
    [[nodiscard]] const char *data() const { return m_data; }
    [[nodiscard]] std::size_t size() const { return m_size; }

private:
    QFile m_file;
    uchar *m_map = nullptr;
    QByteArray m_copy;
    const char *m_data = nullptr;
    std::size_t m_size = 0;
};

struct Line
{
    std::string_view text; ///< without LF and trailing CR
    std::int64_t number = 0;
    std::size_t begin = 0; ///< byte offset of the line
};

class LineReader
{
public:
    explicit LineReader(const Source &src) : m_src(src) {}

    [[nodiscard]] bool atEnd() const { return m_pos >= m_src.size; }
    [[nodiscard]] std::size_t pos() const { return m_pos; }
    [[nodiscard]] std::int64_t lineNumber() const { return m_line; }

    Line next()
    {
        Line l;
        l.number = m_line;
        l.begin = m_pos;
        const char *start = m_src.data + m_pos;
        const std::size_t left = m_src.size - m_pos;
        const void *nl = std::memchr(start, '\n', left);
        std::size_t len =
            nl ? static_cast<std::size_t>(static_cast<const char *>(nl) - start) : left;
        m_pos += nl ? len + 1 : len;
        ++m_line;
        if (len > 0 && start[len - 1] == '\r')
            --len;
        l.text = std::string_view(start, len);
        return l;
    }

    /// Skips `bytes` bytes of binary data (the caller checked they are there).
    void skipBytes(std::size_t bytes)
    {
        const char *b = m_src.data + m_pos;
        m_line += std::count(b, b + bytes, '\n');
        m_pos += bytes;
    }

    /// Skips one LF or CRLF at the current position, if present.
    void skipOneLineEnd()
    {
        if (m_pos < m_src.size && m_src.data[m_pos] == '\n') {
            ++m_pos;
            ++m_line;
        } else if (m_pos + 1 < m_src.size && m_src.data[m_pos] == '\r' &&
                   m_src.data[m_pos + 1] == '\n') {
            m_pos += 2;
            ++m_line;
        }
    }

private:
    const Source &m_src;
    std::size_t m_pos = 0;
    std::int64_t m_line = 1;
};

// ------------------------------------------------------------------------------------------
// Dataset 58 headers

struct Axis
{
    std::int64_t specificType = 0;
    std::int64_t lengthExp = 0, forceExp = 0, temperatureExp = 0;
    std::string label, unit; ///< "NONE" read as empty
};

enum class Ordinate { RealSingle = 2, RealDouble = 4, ComplexSingle = 5, ComplexDouble = 6 };

struct Function
{
    int dataset = 0;             ///< 1-based index among all datasets of the file
    std::int64_t headerLine = 0; ///< line of the "58" / "58b" identifier
    bool binary = false;
    bool bigEndian = false;
    std::int64_t binaryBytes = 0;
    std::array<std::string, 5> idLines;
    std::int64_t functionType = 0, functionId = 0, version = 0, loadCase = 0;
    std::string responseEntity, referenceEntity;
    std::int64_t responseNode = 0, responseDirection = 0, referenceNode = 0, referenceDirection = 0;
    Ordinate ordinate = Ordinate::RealSingle;
    std::int64_t count = 0;
    std::int64_t record7Line = 0; ///< line of record 7 (data characteristics)
    bool even = true;
    double abscissaMin = 0.0, abscissaIncrement = 0.0, zValue = 0.0;
    std::array<Axis, 4> axes; ///< abscissa, ordinate numerator, ordinate denominator, z
    std::size_t dataBegin = 0, dataEnd = 0;
    std::int64_t dataLine = 0; ///< first line of record 12
    std::int64_t endLine = 0;  ///< the closing "    -1" line
    /// 58b double-precision uneven data: the abscissa takes 4 bytes (else 8).
    bool narrowAbscissa = false;

    // Derived in describe():
    bool timeAbscissa = false;
    double abscissaFactor_s = 1.0; ///< abscissa unit -> s when timeAbscissa
    std::string id, name, unit;

    [[nodiscard]] bool complex() const
    {
        return ordinate == Ordinate::ComplexSingle || ordinate == Ordinate::ComplexDouble;
    }
    [[nodiscard]] bool doublePrecision() const
    {
        return ordinate == Ordinate::RealDouble || ordinate == Ordinate::ComplexDouble;
    }
    /// Numbers per sample in record 12: ordinate parts plus the abscissa when uneven.
    [[nodiscard]] int numbersPerSample() const { return (complex() ? 2 : 1) + (even ? 0 : 1); }
    [[nodiscard]] std::string where() const
    {
        return "dataset " + std::to_string(dataset) + (binary ? " (58b)" : " (58)");
    }
};

[[nodiscard]] const char *functionTypeName(std::int64_t t);
[[nodiscard]] const char *ordinateName(Ordinate o);
[[nodiscard]] std::string directionText(std::int64_t d);

// ------------------------------------------------------------------------------------------
// The whole file: datasets, metadata, warnings

struct Scan
{
    std::vector<Function> functions;
    std::vector<SourceProperty> metadata;
    std::vector<std::string> warnings;
    int datasets = 0;
};

/// Reads every dataset of the file: the 58 / 58b headers (record 12 located, not decoded),
/// dataset 151 as metadata, a warning per skipped foreign dataset number (Uff58Records.cpp).
[[nodiscard]] Scan scanFile(const Source &src);

// ------------------------------------------------------------------------------------------
// Record 12 (Uff58Values.cpp)

template <typename U> U byteSwap(U v)
{
    if constexpr (sizeof(U) == 4)
        return __builtin_bswap32(v);
    else
        return __builtin_bswap64(v);
}

template <typename F> double loadValue(const char *p, bool swap)
{
    using U = std::conditional_t<sizeof(F) == 4, std::uint32_t, std::uint64_t>;
    U u;
    std::memcpy(&u, p, sizeof u);
    if (swap)
        u = byteSwap(u);
    return static_cast<double>(std::bit_cast<F>(u));
}

/// Record 12 of `f` into `out` (values, abscissa_s when the channel has its own), at most
/// `maxSamples` samples (all when the count is smaller). Checks the count (when reading all)
/// and that every value is finite.
void decode(const Source &src, const Function &f, ChannelData &out, std::int64_t maxSamples);

} // namespace torsion::core::uff58
