// Universal File Format dataset 58 ("function at nodal DOF"), ASCII and the 58b binary variant,
// behind the registry. Written from the public description of dataset 58 (records 1-12) and of
// the 58b identifier line (I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12: byte ordering, floating-point
// format, number of ASCII lines following, number of bytes following).
//
// Decisions where the description leaves room (also in the reader's report):
//  - A file is a sequence of datasets, each "    -1" / number / records / "    -1". Blank lines
//    between datasets are tolerated; anything else outside a dataset is an error. The delimiter
//    is any line whose trimmed text is "-1".
//  - Dataset 151 (header) becomes file metadata; every other dataset that is not 58 / 58b is
//    skipped with one catalogue warning per dataset number. Foreign binary datasets ("2414b")
//    are skipped by the byte count of their identifier line, which the 58b description says
//    stays the same for every binary dataset.
//  - Channel id: the name when unique in the file, else "record N/name" with N the 1-based index
//    of the dataset among all datasets of the file (the same N as in error messages). The name
//    is ID line 1 (record 1), or "<response entity or 'node'> <node> <direction>" when ID line
//    1 is empty or "NONE". Names and labels that are not valid UTF-8 are read as Latin-1.
//  - Unit: the ordinate numerator units label (record 9), "num/den" when the ordinate
//    denominator label (record 10) is set; "NONE" counts as empty.
//  - Abscissa: a time when its units label (record 8) is a time unit of the unit table ("s",
//    "ms", "us", ...; converted to s), or when it is empty / "NONE" and the function is a time
//    response (type 1) or the abscissa's specific data type is 17 (time): then seconds are
//    assumed. Even spacing with a time abscissa gives dt_s / start_s; uneven spacing gives
//    ChannelData::abscissa_s (converted to s). Any other abscissa (Hz, deg, an unknown label)
//    is not converted: the channel has its own abscissa (even spacing expanded to
//    min + i * increment) in the file's abscissa unit, and the catalogue warns.
//  - Complex ordinates (data types 5, 6: spectra, FRFs) are listed with their properties and a
//    warning; reading one is an InputError (TorsionBench analyses real time histories).
//  - 58b: byte ordering 1 = little endian, 2 = big endian, anything else is an error;
//    floating-point format 2 = IEEE 754 only (1 = DEC VMS and 3 = IBM 370 are refused); exactly
//    11 ASCII lines (records 1-11). The declared byte count must equal what record 7 implies.
//    For double-precision uneven data the abscissa may be 4 bytes (like the ASCII E13.5 field)
//    or 8 bytes (as several writers do): the byte count decides, 12 or 16 bytes per pair (20 or
//    24 per complex triple). The "    -1" line follows the binary data, optionally after one
//    LF or CRLF.
//  - ASCII record 12 is read as a sequence of numbers, not by columns: blanks separate fields,
//    a sign right after an exponent starts the next field (touching fixed-width fields), the
//    Fortran forms "1.5D+03" and "1.50000-100" (exponent without the letter) are accepted. The
//    count must equal what record 7 declares.
//  - Line numbers in messages count every LF of the file, also those inside binary data.

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFile>
#include <QString>
#include <QStringDecoder>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace torsion::core {

namespace {

constexpr std::string_view kBlanks = " \t\r\v\f";

std::string_view trim(std::string_view s)
{
    const std::size_t b = s.find_first_not_of(kBlanks);
    if (b == std::string_view::npos)
        return {};
    const std::size_t e = s.find_last_not_of(kBlanks);
    return s.substr(b, e - b + 1);
}

/// A text field of the file as UTF-8: kept when valid UTF-8, else read as Latin-1 (older
/// exports write "°" as the single byte 0xB0).
std::string textField(std::string_view raw)
{
    const std::string_view t = trim(raw);
    QStringDecoder utf8(QStringDecoder::Utf8);
    const QString s = utf8(QByteArrayView(t.data(), static_cast<qsizetype>(t.size())));
    if (!utf8.hasError())
        return std::string(t);
    return QString::fromLatin1(t.data(), static_cast<qsizetype>(t.size())).toStdString();
}

/// "NONE" (the description's "not used") and blanks give an empty text.
std::string labelField(std::string_view raw)
{
    std::string s = textField(raw);
    return s == "NONE" || s == "none" ? std::string() : s;
}

/// A short printable excerpt of a line for messages.
std::string excerpt(std::string_view line)
{
    std::string out;
    for (const char c : trim(line).substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7F) {
            out += c;
        } else {
            static const char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        }
    }
    if (trim(line).size() > 40)
        out += "...";
    return out;
}

/// The blank-delimited field starting at p, for messages.
std::string_view fieldAt(const char *p, const char *end)
{
    const char *q = p;
    while (q < end && *q != ' ' && *q != '\t' && *q != '\r' && *q != '\n')
        ++q;
    return std::string_view(p, static_cast<std::size_t>(q - p));
}

std::string numberText(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

/// Scans one number at p (no leading blanks) in the forms Fortran E/D/F/I editing writes.
/// Returns the end of the number, nullptr when p does not start a number or the text after it
/// is neither a blank, the end, nor (after an exponent) the sign of a touching next field.
/// `value` is set when a finite double results; `outOfRange` when it would not be finite.
const char *scanNumber(const char *p, const char *end, double &value, bool &outOfRange)
{
    outOfRange = false;
    const char *q = p;
    if (q < end && (*q == '+' || *q == '-'))
        ++q;
    const char *mant = q;
    int digits = 0;
    while (q < end && isDigit(*q)) {
        ++q;
        ++digits;
    }
    if (q < end && *q == '.') {
        ++q;
        while (q < end && isDigit(*q)) {
            ++q;
            ++digits;
        }
    }
    if (digits == 0)
        return nullptr;
    const char *mantEnd = q;
    const char *expSign = nullptr; // sign or first digit of the exponent
    const char *expEnd = nullptr;
    if (q < end && (*q == 'e' || *q == 'E' || *q == 'd' || *q == 'D')) {
        ++q;
        expSign = q;
        if (q < end && (*q == '+' || *q == '-'))
            ++q;
        const char *d = q;
        while (q < end && isDigit(*q))
            ++q;
        if (q == d)
            return nullptr;
        expEnd = q;
    } else if (q + 1 < end && (*q == '+' || *q == '-') && isDigit(q[1])) {
        // Fortran drops the letter when the exponent needs three digits: 1.23450-100.
        expSign = q;
        ++q;
        while (q < end && isDigit(*q))
            ++q;
        expEnd = q;
    }
    if (q < end && !isBlank(*q) && *q != '\n' && !(expEnd && (*q == '+' || *q == '-')))
        return nullptr;
    // Normalised copy for from_chars: no leading '+', exponent letter 'e'.
    char buf[96];
    std::size_t n = 0;
    const auto put = [&](const char *a, const char *b) {
        const auto len = static_cast<std::size_t>(b - a);
        if (n + len >= sizeof buf)
            return false;
        std::memcpy(buf + n, a, len);
        n += len;
        return true;
    };
    if (*p == '-')
        buf[n++] = '-';
    if (!put(mant, mantEnd))
        return nullptr;
    if (expEnd) {
        buf[n++] = 'e';
        if (!put(expSign, expEnd))
            return nullptr;
    }
    double v = 0.0;
    const auto r = std::from_chars(buf, buf + n, v);
    if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && !std::isfinite(v))) {
        outOfRange = true;
        return q;
    }
    if (r.ec != std::errc() || r.ptr != buf + n)
        return nullptr;
    value = v;
    return q;
}

std::optional<std::int64_t> parseInteger(std::string_view s)
{
    s = trim(s);
    if (s.empty())
        return std::nullopt;
    if (s.front() == '+')
        s.remove_prefix(1);
    std::int64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return std::nullopt;
    return v;
}

std::vector<std::string_view> splitBlanks(std::string_view s)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isBlank(s[i]))
            ++i;
        const std::size_t b = i;
        while (i < s.size() && !isBlank(s[i]))
            ++i;
        if (i > b)
            out.push_back(s.substr(b, i - b));
    }
    return out;
}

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

bool isDelimiter(std::string_view line)
{
    return trim(line) == "-1";
}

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

const char *functionTypeName(std::int64_t t)
{
    static const char *names[] = {"general or unknown",
                                  "time response",
                                  "auto spectrum",
                                  "cross spectrum",
                                  "frequency response function",
                                  "transmissibility",
                                  "coherence",
                                  "auto correlation",
                                  "cross correlation",
                                  "power spectral density",
                                  "energy spectral density",
                                  "probability density function",
                                  "spectrum",
                                  "cumulative frequency distribution",
                                  "peaks valley",
                                  "stress/cycles",
                                  "strain/cycles",
                                  "orbit",
                                  "mode indicator function",
                                  "force pattern",
                                  "partial power",
                                  "partial coherence",
                                  "eigenvalue",
                                  "eigenvector",
                                  "shock response spectrum",
                                  "finite impulse response filter",
                                  "multiple coherence",
                                  "order function",
                                  "phase compensation"};
    if (t >= 0 && t < static_cast<std::int64_t>(std::size(names)))
        return names[t];
    return "unknown function type";
}

const char *ordinateName(Ordinate o)
{
    switch (o) {
    case Ordinate::RealSingle:
        return "real single precision";
    case Ordinate::RealDouble:
        return "real double precision";
    case Ordinate::ComplexSingle:
        return "complex single precision";
    case Ordinate::ComplexDouble:
        return "complex double precision";
    }
    return "?";
}

std::string directionText(std::int64_t d)
{
    static const char *axes[] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    if (d == 0)
        return "scalar";
    const std::int64_t a = d < 0 ? -d : d;
    if (a > 6)
        return "dir " + std::to_string(d);
    return std::string(d < 0 ? "-" : "+") + axes[a - 1];
}

/// Record 6: Format(2(I5,I10),2(1X,10A1,I10,I4)). Read by blanks first (entity names without
/// blanks, any alignment), then by the fixed columns (entity names with blanks).
void parseRecord6(const Source &src, const Line &l, Function &f)
{
    const std::string field = f.where() + " record 6";
    const std::vector<std::string_view> tok = splitBlanks(l.text);
    if (tok.size() == 10) {
        const std::array<int, 8> intAt{0, 1, 2, 3, 5, 6, 8, 9};
        std::array<std::int64_t, 8> v{};
        bool ok = true;
        for (std::size_t i = 0; i < intAt.size() && ok; ++i) {
            const auto x = parseInteger(tok[static_cast<std::size_t>(intAt[i])]);
            ok = x.has_value();
            if (ok)
                v[i] = *x;
        }
        if (ok) {
            f.functionType = v[0];
            f.functionId = v[1];
            f.version = v[2];
            f.loadCase = v[3];
            f.responseEntity = labelField(tok[4]);
            f.responseNode = v[4];
            f.responseDirection = v[5];
            f.referenceEntity = labelField(tok[7]);
            f.referenceNode = v[6];
            f.referenceDirection = v[7];
            return;
        }
    }
    const std::string_view t = l.text;
    const auto col = [&](std::size_t from, std::size_t width) {
        return from < t.size() ? t.substr(from, width) : std::string_view();
    };
    const std::array<std::pair<std::size_t, std::size_t>, 8> ints{
        {{0, 5}, {5, 10}, {15, 5}, {20, 10}, {41, 10}, {51, 4}, {66, 10}, {76, 4}}};
    std::array<std::int64_t, 8> v{};
    bool ok = t.size() >= 55;
    for (std::size_t i = 0; i < ints.size() && ok; ++i) {
        const std::string_view c = col(ints[i].first, ints[i].second);
        if (trim(c).empty() && i >= 6) { // reference node / direction may be left blank
            v[i] = 0;
            continue;
        }
        const auto x = parseInteger(c);
        ok = x.has_value();
        if (ok)
            v[i] = *x;
    }
    if (!ok)
        src.fail(l.number, field,
                 field +
                     ": expected function type, function id, version, load case, response "
                     "entity, node, direction, reference entity, node, direction "
                     "(Format(2(I5,I10),2(1X,10A1,I10,I4))), found '" +
                     excerpt(t) + "'");
    f.functionType = v[0];
    f.functionId = v[1];
    f.version = v[2];
    f.loadCase = v[3];
    f.responseEntity = labelField(col(31, 10));
    f.responseNode = v[4];
    f.responseDirection = v[5];
    f.referenceEntity = labelField(col(56, 10));
    f.referenceNode = v[6];
    f.referenceDirection = v[7];
}

/// The numbers of a record read by scanNumber (blank-separated or touching fields).
std::vector<double> numbersOf(const Source &src, const Line &l, const std::string &field,
                              const std::string &expected)
{
    std::vector<double> out;
    const char *p = l.text.data();
    const char *end = p + l.text.size();
    while (p < end) {
        if (isBlank(*p)) {
            ++p;
            continue;
        }
        double v = 0.0;
        bool range = false;
        const char *q = scanNumber(p, end, v, range);
        if (!q || range)
            src.fail(l.number, field,
                     field + ": expected " + expected + ", found '" + excerpt(fieldAt(p, end)) +
                         "'" + (range ? " (out of the double range)" : ""));
        out.push_back(v);
        p = q;
    }
    return out;
}

/// Record 7: Format(3I10,3E13.5).
void parseRecord7(const Source &src, const Line &l, Function &f)
{
    const std::string field = f.where() + " record 7";
    const std::string expected =
        "ordinate data type, number of values, abscissa spacing, abscissa minimum, abscissa "
        "increment, z-axis value (Format(3I10,3E13.5))";
    const std::vector<double> v = numbersOf(src, l, field, expected);
    if (v.size() != 6)
        src.fail(l.number, field,
                 field + ": expected 6 fields: " + expected + ", found " +
                     std::to_string(v.size()));
    for (int i = 0; i < 3; ++i)
        if (v[static_cast<std::size_t>(i)] != std::floor(v[static_cast<std::size_t>(i)]) ||
            std::abs(v[static_cast<std::size_t>(i)]) > 9.0e15)
            src.fail(l.number, field,
                     field + ": field " + std::to_string(i + 1) + " must be an integer, found " +
                         numberText(v[static_cast<std::size_t>(i)]));
    const auto type = static_cast<std::int64_t>(v[0]);
    if (type != 2 && type != 4 && type != 5 && type != 6)
        src.fail(l.number, field,
                 field + ": ordinate data type " + std::to_string(type) +
                     " is not one of 2 (real single), 4 (real double), 5 (complex single), 6 "
                     "(complex double)");
    f.ordinate = static_cast<Ordinate>(type);
    f.count = static_cast<std::int64_t>(v[1]);
    if (f.count < 0)
        src.fail(l.number, field, field + ": negative number of values " + std::to_string(f.count));
    const auto spacing = static_cast<std::int64_t>(v[2]);
    if (spacing != 0 && spacing != 1)
        src.fail(l.number, field,
                 field + ": abscissa spacing " + std::to_string(spacing) +
                     " is not 0 (uneven) or 1 (even)");
    f.even = spacing == 1;
    f.abscissaMin = v[3];
    f.abscissaIncrement = v[4];
    f.zValue = v[5];
    if (f.even && f.count > 1 && !(f.abscissaIncrement > 0.0))
        src.fail(l.number, field,
                 field + ": even abscissa spacing needs an abscissa increment > 0, found " +
                     numberText(f.abscissaIncrement));
}

/// Records 8-11: Format(I10,3I5,2(1X,20A1)). Fixed columns first (labels may hold blanks),
/// else blank-separated with one-word labels.
Axis parseAxisRecord(const Source &src, const Line &l, const std::string &field)
{
    Axis a;
    const std::string_view t = l.text;
    const auto col = [&](std::size_t from, std::size_t width) {
        return from < t.size() ? t.substr(from, width) : std::string_view();
    };
    const std::array<std::pair<std::size_t, std::size_t>, 4> ints{
        {{0, 10}, {10, 5}, {15, 5}, {20, 5}}};
    std::array<std::int64_t, 4> v{};
    bool fixed = t.size() >= 25 && (t.size() == 25 || isBlank(t[25]));
    for (std::size_t i = 0; i < ints.size() && fixed; ++i) {
        const auto x = parseInteger(col(ints[i].first, ints[i].second));
        fixed = x.has_value();
        if (fixed)
            v[i] = *x;
    }
    if (fixed) {
        a.specificType = v[0];
        a.lengthExp = v[1];
        a.forceExp = v[2];
        a.temperatureExp = v[3];
        a.label = labelField(col(26, 20));
        a.unit = labelField(col(47, 20));
        return a;
    }
    const std::vector<std::string_view> tok = splitBlanks(t);
    bool ok = tok.size() >= 4 && tok.size() <= 6;
    for (std::size_t i = 0; i < 4 && ok; ++i) {
        const auto x = parseInteger(tok[i]);
        ok = x.has_value();
        if (ok)
            v[i] = *x;
    }
    if (!ok)
        src.fail(l.number, field,
                 field +
                     ": expected specific data type, length, force and temperature unit "
                     "exponents, axis label, axis units label (Format(I10,3I5,2(1X,20A1))), "
                     "found '" +
                     excerpt(t) + "'");
    a.specificType = v[0];
    a.lengthExp = v[1];
    a.forceExp = v[2];
    a.temperatureExp = v[3];
    if (tok.size() > 4)
        a.label = labelField(tok[4]);
    if (tok.size() > 5)
        a.unit = labelField(tok[5]);
    return a;
}

// ------------------------------------------------------------------------------------------
// The whole file: datasets, metadata, warnings

struct Scan
{
    std::vector<Function> functions;
    std::vector<SourceProperty> metadata;
    std::vector<std::string> warnings;
    int datasets = 0;
};

/// Reads up to the closing "    -1" of a dataset whose content is lines; returns them.
std::vector<Line> linesToDelimiter(const Source &src, LineReader &r, int dataset,
                                   const std::string &what, std::int64_t headerLine)
{
    std::vector<Line> lines;
    while (!r.atEnd()) {
        const Line l = r.next();
        if (isDelimiter(l.text))
            return lines;
        if (lines.size() < 16)
            lines.push_back(l);
    }
    src.fail(r.lineNumber() - 1, "dataset " + std::to_string(dataset),
             "dataset " + std::to_string(dataset) + " (" + what + ", line " +
                 std::to_string(headerLine) +
                 "): missing end-of-dataset line '    -1' (end of file reached)");
}

std::size_t binaryBytesPerSample(const Function &f, bool narrowAbscissa)
{
    const std::size_t value = f.doublePrecision() ? 8 : 4;
    const std::size_t parts = f.complex() ? 2 : 1;
    std::size_t perSample = value * parts;
    if (!f.even)
        perSample += narrowAbscissa ? 4 : value;
    return perSample;
}

void readFunction(const Source &src, LineReader &r, const Line &header, bool binary,
                  std::span<const std::string_view> headerTokens, Function &f)
{
    f.headerLine = header.number;
    f.binary = binary;
    if (binary) {
        const std::string field = f.where() + " identifier";
        const char *expected = "byte ordering, floating-point format, number of ASCII lines, "
                               "number of bytes (Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12))";
        std::array<std::int64_t, 4> v{};
        for (std::size_t i = 0; i < 4; ++i) {
            const auto x =
                i + 1 < headerTokens.size() ? parseInteger(headerTokens[i + 1]) : std::nullopt;
            if (!x)
                src.fail(header.number, field,
                         field + ": expected " + expected + " after '58b', found '" +
                             excerpt(header.text) + "'");
            v[i] = *x;
        }
        if (v[0] != 1 && v[0] != 2)
            src.fail(header.number, field,
                     field + ": bad byte-order code " + std::to_string(v[0]) +
                         " (expected 1 = little endian or 2 = big endian)");
        f.bigEndian = v[0] == 2;
        if (v[1] != 2)
            src.fail(header.number, field,
                     field + ": floating-point format " + std::to_string(v[1]) +
                         " is not read (expected 2 = IEEE 754; 1 = DEC VMS and 3 = IBM 370 are "
                         "not supported)");
        if (v[2] != 11)
            src.fail(header.number, field,
                     field +
                         ": expected 11 ASCII lines (records 1-11) before the binary data, "
                         "the identifier declares " +
                         std::to_string(v[2]));
        if (v[3] < 0)
            src.fail(header.number, field,
                     field + ": negative number of bytes " + std::to_string(v[3]));
        f.binaryBytes = v[3];
    }
    static const char *recordNames[] = {"ID line 1",
                                        "ID line 2",
                                        "ID line 3",
                                        "ID line 4",
                                        "ID line 5",
                                        "DOF identification",
                                        "data form",
                                        "abscissa data characteristics",
                                        "ordinate (numerator) data characteristics",
                                        "ordinate denominator data characteristics",
                                        "z-axis data characteristics"};
    for (int k = 1; k <= 11; ++k) {
        const std::string field = f.where() + " record " + std::to_string(k);
        if (r.atEnd())
            src.fail(r.lineNumber() - 1, field,
                     field + ": file ends, expected record " + std::to_string(k) + " (" +
                         recordNames[k - 1] + ")");
        const Line l = r.next();
        if (isDelimiter(l.text))
            src.fail(l.number, field,
                     field + ": the dataset ends ('    -1') where record " + std::to_string(k) +
                         " (" + recordNames[k - 1] + ") was expected");
        if (k <= 5)
            f.idLines[static_cast<std::size_t>(k - 1)] = textField(l.text);
        else if (k == 6)
            parseRecord6(src, l, f);
        else if (k == 7)
            parseRecord7(src, l, f);
        else
            f.axes[static_cast<std::size_t>(k - 8)] = parseAxisRecord(src, l, field);
    }
    f.dataBegin = r.pos();
    f.dataLine = r.lineNumber();
    const std::string field12 = f.where() + " record 12";
    if (!binary) {
        // Headers only: record 12 is skipped line by line up to the delimiter; read() parses.
        while (!r.atEnd()) {
            const Line l = r.next();
            if (isDelimiter(l.text)) {
                f.dataEnd = l.begin;
                f.endLine = l.number;
                return;
            }
        }
        src.fail(r.lineNumber() - 1, field12,
                 f.where() + " (line " + std::to_string(f.headerLine) +
                     "): missing end-of-dataset line '    -1' after the data values (end of "
                     "file reached)");
    }
    const auto declared = static_cast<std::uint64_t>(f.binaryBytes);
    const std::size_t left = src.size - r.pos();
    if (declared > left)
        src.fail(f.dataLine, field12,
                 field12 + ": truncated binary data: the identifier declares " +
                     std::to_string(declared) + " bytes, the file holds " + std::to_string(left) +
                     " after line " + std::to_string(f.dataLine - 1));
    // What record 7 implies; for double uneven data both abscissa widths are accepted.
    const auto count = static_cast<std::uint64_t>(f.count);
    const std::size_t wide = binaryBytesPerSample(f, false);
    const std::size_t narrow = binaryBytesPerSample(f, true);
    const bool fitsWide = count <= declared / wide && count * wide == declared;
    const bool fitsNarrow =
        !f.even && f.doublePrecision() && count <= declared / narrow && count * narrow == declared;
    if (!fitsWide && !fitsNarrow)
        src.fail(f.dataLine, field12,
                 field12 + ": record 7 declares " + std::to_string(f.count) + " " +
                     ordinateName(f.ordinate) + (f.even ? "" : " uneven") + " values (" +
                     std::to_string(wide) + " bytes each" +
                     (!f.even && f.doublePrecision()
                          ? " or " + std::to_string(narrow) + " with a 4-byte abscissa"
                          : std::string()) +
                     "), the identifier declares " + std::to_string(declared) + " bytes");
    f.narrowAbscissa = !fitsWide && fitsNarrow;
    r.skipBytes(static_cast<std::size_t>(declared));
    f.dataEnd = r.pos();
    r.skipOneLineEnd();
    if (r.atEnd())
        src.fail(r.lineNumber(), field12,
                 f.where() + ": missing end-of-dataset line '    -1' after the " +
                     std::to_string(declared) + " bytes of binary data (end of file reached)");
    const Line l = r.next();
    if (!isDelimiter(l.text))
        src.fail(l.number, field12,
                 f.where() + ": expected the end-of-dataset line '    -1' right after the " +
                     std::to_string(declared) + " bytes of binary data, found '" + excerpt(l.text) +
                     "'");
    f.endLine = l.number;
}

/// Dataset 151 (header): model file name, description, programs, dates.
void readHeader151(const std::vector<Line> &lines, std::vector<SourceProperty> &metadata)
{
    const auto at = [&](std::size_t i) {
        return i < lines.size() ? lines[i].text : std::string_view();
    };
    const auto add = [&](const char *key, std::string value) {
        if (!value.empty())
            metadata.push_back({key, std::move(value)});
    };
    const auto dateTime = [&](std::string_view l) {
        const std::string d = textField(l.substr(0, std::min<std::size_t>(10, l.size())));
        const std::string t = textField(l.size() > 10 ? l.substr(10, 10) : std::string_view());
        return t.empty() ? d : d + " " + t;
    };
    add("model_file_name", labelField(at(0)));
    add("model_file_description", labelField(at(1)));
    add("database_program", labelField(at(2)));
    add("database_created", dateTime(at(3)));
    add("database_saved", dateTime(at(4)));
    add("universal_file_program", labelField(at(5)));
    add("universal_file_written", dateTime(at(6)));
}

Scan scanFile(const Source &src)
{
    if (src.size == 0)
        src.fail(0, {}, "empty file: expected a universal file ('    -1' line, then a dataset)");
    Scan scan;
    LineReader r(src);
    std::map<std::int64_t, std::vector<int>> skipped; // dataset number -> indices
    while (true) {
        Line l;
        bool found = false;
        while (!r.atEnd()) {
            l = r.next();
            if (!trim(l.text).empty()) {
                found = true;
                break;
            }
        }
        if (!found)
            break;
        if (!isDelimiter(l.text)) {
            std::string hint;
            const std::vector<std::string_view> tok = splitBlanks(l.text);
            if (scan.datasets > 0 && tok.size() == 1 && parseInteger(tok[0]))
                hint = " (is the end-of-dataset line of dataset " + std::to_string(scan.datasets) +
                       " missing?)";
            src.fail(l.number, "dataset " + std::to_string(scan.datasets + 1),
                     "expected '    -1' starting dataset " + std::to_string(scan.datasets + 1) +
                         ", found '" + excerpt(l.text) + "'" + hint);
        }
        const int index = ++scan.datasets;
        const std::string field = "dataset " + std::to_string(index);
        if (r.atEnd())
            src.fail(l.number, field,
                     field + ": file ends after '    -1', expected the dataset number");
        const Line header = r.next();
        const std::vector<std::string_view> tok = splitBlanks(header.text);
        std::string_view number = tok.empty() ? std::string_view() : tok[0];
        bool binary = false;
        if (!number.empty() && (number.back() == 'b' || number.back() == 'B')) {
            binary = true;
            number.remove_suffix(1);
        }
        const auto type = parseInteger(number);
        if (!type || *type < 0)
            src.fail(header.number, field,
                     field + ": expected the dataset number (I6) after '    -1', found '" +
                         excerpt(header.text) + "'");
        if (*type == 58) {
            Function f;
            f.dataset = index;
            readFunction(src, r, header, binary, tok, f);
            scan.functions.push_back(std::move(f));
            continue;
        }
        const std::string what = std::to_string(*type) + (binary ? "b" : "");
        if (binary) {
            // A foreign binary dataset: the identifier line has the 58b layout.
            std::array<std::int64_t, 4> v{};
            for (std::size_t i = 0; i < 4; ++i) {
                const auto x = i + 1 < tok.size() ? parseInteger(tok[i + 1]) : std::nullopt;
                if (!x || *x < 0)
                    src.fail(header.number, field,
                             field + " (" + what +
                                 "): expected byte ordering, floating-point format, number of "
                                 "ASCII lines and number of bytes after '" +
                                 what + "', found '" + excerpt(header.text) + "'");
                v[i] = *x;
            }
            for (std::int64_t k = 0; k < v[2]; ++k) {
                if (r.atEnd())
                    src.fail(r.lineNumber() - 1, field,
                             field + " (" + what + "): file ends in its " + std::to_string(v[2]) +
                                 " ASCII lines");
                r.next();
            }
            const auto bytes = static_cast<std::uint64_t>(v[3]);
            if (bytes > src.size - r.pos())
                src.fail(
                    r.lineNumber(), field,
                    field + " (" + what + "): truncated binary data: " + std::to_string(bytes) +
                        " bytes declared, " + std::to_string(src.size - r.pos()) + " in the file");
            r.skipBytes(static_cast<std::size_t>(bytes));
            r.skipOneLineEnd();
            const Line end = r.atEnd() ? Line{} : r.next();
            if (!isDelimiter(end.text))
                src.fail(end.number > 0 ? end.number : r.lineNumber(), field,
                         field + " (" + what +
                             "): expected the end-of-dataset line '    -1' after its binary "
                             "data");
            skipped[*type].push_back(index);
            continue;
        }
        const std::vector<Line> lines = linesToDelimiter(src, r, index, what, header.number);
        if (*type == 151)
            readHeader151(lines, scan.metadata);
        else
            skipped[*type].push_back(index);
    }
    if (scan.datasets == 0)
        src.fail(0, {}, "no dataset found: expected '    -1' lines delimiting datasets");
    for (const auto &[type, indices] : skipped) {
        std::string list;
        for (std::size_t i = 0; i < indices.size() && i < 10; ++i)
            list += (i ? ", " : "") + std::to_string(indices[i]);
        if (indices.size() > 10)
            list += ", ...";
        scan.warnings.push_back("skipped " + std::to_string(indices.size()) + " dataset" +
                                (indices.size() > 1 ? "s" : "") + " " + std::to_string(type) +
                                " (dataset " + list +
                                "): only dataset 58 / 58b (function at nodal DOF) holds channels");
    }
    return scan;
}

// ------------------------------------------------------------------------------------------
// Catalogue

void describe(Function &f)
{
    const Axis &x = f.axes[0];
    if (const auto u = findUnit(x.unit, Dimension::Time)) {
        f.timeAbscissa = true;
        f.abscissaFactor_s = u->factor;
    } else if (x.unit.empty() && (f.functionType == 1 || x.specificType == 17)) {
        f.timeAbscissa = true;
        f.abscissaFactor_s = 1.0;
    }
    f.name = labelField(f.idLines[0]);
    if (f.name.empty())
        f.name = (f.responseEntity.empty() ? std::string("node") : f.responseEntity) + " " +
                 std::to_string(f.responseNode) + " " + directionText(f.responseDirection);
    f.unit = f.axes[1].unit;
    if (!f.axes[2].unit.empty())
        f.unit += "/" + f.axes[2].unit;
}

QuantityGuess guessOf(const std::string &unit)
{
    const auto u = findUnit(unit);
    if (u && u->dimension == Dimension::Time)
        return QuantityGuess::Time;
    return guessFromUnit(unit);
}

void addAxisProperties(std::vector<SourceProperty> &p, const char *prefix, const Axis &a)
{
    const std::string s(prefix);
    p.push_back({s + "_specific_data_type", std::to_string(a.specificType)});
    p.push_back({s + "_length_exponent", std::to_string(a.lengthExp)});
    p.push_back({s + "_force_exponent", std::to_string(a.forceExp)});
    p.push_back({s + "_temperature_exponent", std::to_string(a.temperatureExp)});
    p.push_back({s + "_label", a.label});
    p.push_back({s + "_unit", a.unit});
}

SourceChannel channelOf(const Function &f)
{
    SourceChannel c;
    c.id = f.id;
    c.group = "record " + std::to_string(f.dataset);
    c.name = f.name;
    c.unit = f.unit;
    c.samples = f.count;
    if (f.timeAbscissa && f.even) {
        c.dt_s = f.abscissaIncrement * f.abscissaFactor_s;
        c.start_s = f.abscissaMin * f.abscissaFactor_s;
    } else {
        c.hasOwnAbscissa = true;
    }
    c.guess = guessOf(f.unit);
    auto &p = c.properties;
    p.push_back({"format", f.binary ? "58b" : "58"});
    p.push_back({"dataset", std::to_string(f.dataset)});
    for (std::size_t i = 0; i < 5; ++i)
        p.push_back({"id_line_" + std::to_string(i + 1), f.idLines[i]});
    p.push_back({"function_type",
                 std::to_string(f.functionType) + " (" + functionTypeName(f.functionType) + ")"});
    p.push_back({"function_id", std::to_string(f.functionId)});
    p.push_back({"version", std::to_string(f.version)});
    p.push_back({"load_case", std::to_string(f.loadCase)});
    p.push_back({"response_entity", f.responseEntity});
    p.push_back({"response_node", std::to_string(f.responseNode)});
    p.push_back({"response_direction", std::to_string(f.responseDirection) + " (" +
                                           directionText(f.responseDirection) + ")"});
    p.push_back({"reference_entity", f.referenceEntity});
    p.push_back({"reference_node", std::to_string(f.referenceNode)});
    p.push_back({"reference_direction", std::to_string(f.referenceDirection) + " (" +
                                            directionText(f.referenceDirection) + ")"});
    p.push_back({"ordinate_data_type", std::to_string(static_cast<int>(f.ordinate)) + " (" +
                                           ordinateName(f.ordinate) + ")"});
    p.push_back({"abscissa_spacing", f.even ? "1 (even)" : "0 (uneven)"});
    p.push_back({"abscissa_minimum", numberText(f.abscissaMin)});
    p.push_back({"abscissa_increment", numberText(f.abscissaIncrement)});
    p.push_back({"z_axis_value", numberText(f.zValue)});
    addAxisProperties(p, "abscissa", f.axes[0]);
    addAxisProperties(p, "ordinate", f.axes[1]);
    addAxisProperties(p, "ordinate_denominator", f.axes[2]);
    addAxisProperties(p, "z_axis", f.axes[3]);
    if (f.binary) {
        p.push_back({"byte_order", f.bigEndian ? "2 (big endian)" : "1 (little endian)"});
        p.push_back({"binary_bytes", std::to_string(f.binaryBytes)});
    }
    if (c.hasOwnAbscissa)
        p.push_back({"abscissa_values_unit", f.timeAbscissa ? "s" : f.axes[0].unit});
    return c;
}

struct Parsed
{
    Scan scan;
    ChannelCatalogue catalogue;
};

Parsed parse(const Source &src, const std::string &readerName)
{
    Parsed out;
    out.scan = scanFile(src);
    std::map<std::string, int> names;
    for (Function &f : out.scan.functions) {
        describe(f);
        ++names[f.name];
    }
    ChannelCatalogue &cat = out.catalogue;
    cat.reader = readerName;
    cat.file = src.path;
    cat.metadata = out.scan.metadata;
    cat.metadata.push_back({"datasets", std::to_string(out.scan.datasets)});
    for (Function &f : out.scan.functions) {
        f.id = names[f.name] == 1 ? f.name : "record " + std::to_string(f.dataset) + "/" + f.name;
        cat.channels.push_back(channelOf(f));
        if (f.complex())
            cat.warnings.push_back(f.where() + " ('" + f.id + "'): " + ordinateName(f.ordinate) +
                                   " ordinate (" + functionTypeName(f.functionType) +
                                   ") is listed but cannot be read: only real functions are");
        else if (!f.timeAbscissa)
            cat.warnings.push_back(
                f.where() + " ('" + f.id + "'): the abscissa is not a time (units label '" +
                f.axes[0].unit + "', function type " + std::to_string(f.functionType) + " " +
                functionTypeName(f.functionType) +
                "): its values are given as the channel's own abscissa, not converted");
    }
    for (const std::string &w : out.scan.warnings)
        cat.warnings.push_back(w);
    return out;
}

// ------------------------------------------------------------------------------------------
// Record 12

/// Reserves `n` values in `v` and, on Linux, asks for transparent huge pages for the block
/// before it is first touched: filling hundreds of MB of fresh 4 KiB pages costs more than
/// decoding them (one page fault per 512 values; measured 3-4x on a virtual machine).
void reserveLarge(std::vector<double> &v, std::size_t n)
{
    v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t huge = 2u << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + n * sizeof(double);
    const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
    if (n * sizeof(double) >= 4 * huge && first < end)
        (void)madvise(reinterpret_cast<void *>(first), (end - first) & ~(huge - 1), MADV_HUGEPAGE);
#endif
}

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
void decode(const Source &src, const Function &f, ChannelData &out, std::int64_t maxSamples)
{
    const std::string field = f.where() + " record 12";
    if (f.complex())
        src.fail(f.dataLine, field,
                 f.where() + " ('" + f.id + "'): " + ordinateName(f.ordinate) + " ordinate (" +
                     functionTypeName(f.functionType) +
                     ") cannot be read: TorsionBench reads real functions (ordinate data type "
                     "2 or 4) only");
    const std::int64_t samples = std::min(f.count, maxSamples);
    const bool all = samples == f.count;
    const bool ownAbscissa = !(f.timeAbscissa && f.even);
    const double xFactor = f.timeAbscissa ? f.abscissaFactor_s : 1.0;
    out.values.clear();
    out.abscissa_s.clear();
    const int per = f.numbersPerSample();
    const std::size_t regionBytes = f.dataEnd - f.dataBegin;
    if (f.binary) {
        // The byte count was checked against record 7 when the file was scanned.
        const bool swap = f.bigEndian != (std::endian::native == std::endian::big);
        const std::size_t yBytes = f.doublePrecision() ? 8 : 4;
        const std::size_t xBytes = f.even ? 0 : (f.narrowAbscissa ? 4 : yBytes);
        const std::size_t stride = xBytes + yBytes;
        const auto n = static_cast<std::size_t>(samples);
        reserveLarge(out.values, n);
        out.values.resize(n);
        if (!f.even) {
            reserveLarge(out.abscissa_s, n);
            out.abscissa_s.resize(n);
        }
        const char *p = src.data + f.dataBegin;
        for (std::size_t i = 0; i < n; ++i, p += stride) {
            if (xBytes == 4)
                out.abscissa_s[i] = loadValue<float>(p, swap) * xFactor;
            else if (xBytes == 8)
                out.abscissa_s[i] = loadValue<double>(p, swap) * xFactor;
            out.values[i] = yBytes == 4 ? loadValue<float>(p + xBytes, swap)
                                        : loadValue<double>(p + xBytes, swap);
        }
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(out.values[i]) || (!f.even && !std::isfinite(out.abscissa_s[i])))
                src.fail(f.dataLine, field,
                         field + ": value " + std::to_string(i + 1) + " of " +
                             std::to_string(f.count) + " is not a finite number");
    } else {
        const auto wanted = static_cast<std::uint64_t>(samples) * static_cast<std::uint64_t>(per);
        const std::uint64_t declared =
            static_cast<std::uint64_t>(f.count) * static_cast<std::uint64_t>(per);
        // Each number takes at least two bytes with its separator: no allocation beyond that.
        const std::size_t room = regionBytes / 2 + 1;
        reserveLarge(out.values, static_cast<std::size_t>(std::min<std::uint64_t>(
                                     static_cast<std::uint64_t>(samples), room)));
        if (!f.even)
            reserveLarge(out.abscissa_s, out.values.capacity());
        const char *p = src.data + f.dataBegin;
        const char *end = src.data + f.dataEnd;
        const char *lineStart = p;
        std::int64_t line = f.dataLine;
        std::uint64_t found = 0;
        std::int64_t excessLine = 0;
        while (p < end) {
            const char c = *p;
            if (c == '\n') {
                ++line;
                lineStart = ++p;
                continue;
            }
            if (isBlank(c)) {
                ++p;
                continue;
            }
            double v = 0.0;
            bool range = false;
            const char *q = scanNumber(p, end, v, range);
            if (!q || range) {
                throw InputError(
                    {src.path, line, static_cast<std::int64_t>(p - lineStart) + 1, field},
                    field + " (data values): expected a number, found '" +
                        excerpt(fieldAt(p, end)) + "'" +
                        (range ? " (out of the double range)" : ""));
            }
            if (found < wanted) {
                const auto k = static_cast<int>(found % static_cast<std::uint64_t>(per));
                if (!f.even && k == 0)
                    out.abscissa_s.push_back(v * xFactor);
                else
                    out.values.push_back(v);
            } else if (found == declared) {
                excessLine = line;
            }
            ++found;
            p = q;
            if (!all && found >= wanted)
                break;
        }
        if (all && found != declared) {
            const std::string pairs =
                f.even ? std::string()
                       : " (abscissa, ordinate pairs: " + std::to_string(declared) + " numbers)";
            src.fail(found < declared ? f.endLine : excessLine, field,
                     field + " (lines " + std::to_string(f.dataLine) + "-" +
                         std::to_string(f.endLine - 1) + "): record 7 declares " +
                         std::to_string(f.count) + " values" + pairs + ", found " +
                         std::to_string(found) + " numbers");
        }
        if (!all && found < wanted)
            src.fail(f.endLine, field,
                     field + ": record 7 declares " + std::to_string(f.count) +
                         " values, the data end after " + std::to_string(found) + " numbers");
    }
    if (ownAbscissa && f.even) {
        out.abscissa_s.resize(out.values.size());
        for (std::size_t i = 0; i < out.abscissa_s.size(); ++i)
            out.abscissa_s[i] =
                (f.abscissaMin + static_cast<double>(i) * f.abscissaIncrement) * xFactor;
    }
    out.id = f.id;
    if (!ownAbscissa) {
        out.dt_s = f.abscissaIncrement * f.abscissaFactor_s;
        out.start_s = f.abscissaMin * f.abscissaFactor_s;
    }
}

const Function &functionFor(const Source &src, const Parsed &parsed, const std::string &id)
{
    const SourceChannel *c = parsed.catalogue.find(id);
    if (!c) {
        std::string known;
        for (const SourceChannel &k : parsed.catalogue.channels)
            known += (known.empty() ? "'" : ", '") + k.id + "'";
        src.fail(0, id,
                 "no channel '" + id + "' in the file (channels: " +
                     (known.empty() ? std::string("none") : known) + ")");
    }
    for (const Function &f : parsed.scan.functions)
        if (f.id == c->id)
            return f;
    src.fail(0, id, "no channel '" + id + "' in the file");
}

class Uff58Reader final : public RunReader
{
public:
    std::string name() const override { return "uff58"; }
    std::string displayName() const override { return "UFF 58 / 58b (universal file)"; }
    std::vector<std::string> extensions() const override { return {"uff", "unv", "uf", "58"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const std::string_view text(reinterpret_cast<const char *>(head.data()), head.size());
        std::size_t pos = 0;
        std::vector<std::string_view> lines;
        while (pos < text.size() && lines.size() < 2) {
            const std::size_t nl = text.find('\n', pos);
            const std::string_view l =
                text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
            pos = nl == std::string_view::npos ? text.size() : nl + 1;
            if (!trim(l).empty() || !lines.empty())
                lines.push_back(l);
        }
        int score = 0;
        if (lines.size() == 2 && isDelimiter(lines[0])) {
            const std::vector<std::string_view> tok = splitBlanks(lines[1]);
            std::string_view number = tok.empty() ? std::string_view() : tok[0];
            if (!number.empty() && (number.back() == 'b' || number.back() == 'B'))
                number.remove_suffix(1);
            if (const auto n = parseInteger(number); n && *n > 0)
                score = (*n == 58 || *n == 151 || *n == 164) ? 95 : 80;
        }
        if (score == 0) {
            std::string ext;
            const std::size_t dot = fileName.rfind('.');
            if (dot != std::string_view::npos)
                for (const char c : fileName.substr(dot + 1))
                    ext += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            const std::vector<std::string> exts = extensions();
            if (std::find(exts.begin(), exts.end(), ext) != exts.end())
                score = 20;
        }
        return score;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        return parse(src, name()).catalogue;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        const Parsed parsed = parse(src, name());
        std::vector<const Function *> wanted;
        if (ids.empty())
            for (const Function &f : parsed.scan.functions)
                wanted.push_back(&f);
        else
            for (const std::string &id : ids)
                wanted.push_back(&functionFor(src, parsed, id));
        std::vector<ChannelData> out(wanted.size());
        for (std::size_t i = 0; i < wanted.size(); ++i)
            decode(src, *wanted[i], out[i], wanted[i]->count);
        return out;
    }

    std::vector<ChannelPreview> preview(const QString &path, const ChannelCatalogue &catalogue,
                                        const ReaderOptions &, std::size_t firstCount,
                                        std::int64_t fullReadLimit_bytes) const override
    {
        const FileBytes bytes(path);
        const Source src{path.toStdString(), bytes.data(), bytes.size()};
        const Parsed parsed = parse(src, name());
        std::vector<ChannelPreview> out;
        for (const SourceChannel &c : catalogue.channels) {
            ChannelPreview pv{c.id, {}, std::nullopt, std::nullopt};
            const Function &f = functionFor(src, parsed, c.id);
            if (!f.complex()) {
                const bool whole =
                    static_cast<std::int64_t>(f.dataEnd - f.dataBegin) <= fullReadLimit_bytes;
                ChannelData d;
                decode(
                    src, f, d,
                    whole ? f.count
                          : std::min<std::int64_t>(f.count, static_cast<std::int64_t>(firstCount)));
                pv.first.assign(d.values.begin(),
                                d.values.begin() + static_cast<std::ptrdiff_t>(
                                                       std::min(firstCount, d.values.size())));
                if (whole && !d.values.empty()) {
                    pv.last = d.values.back();
                    double sum = 0.0;
                    for (const double v : d.values)
                        sum += v;
                    pv.mean = sum / static_cast<double>(d.values.size());
                } else if (f.binary && f.count > 0) {
                    // Binary data seek: the last value directly.
                    const std::size_t yBytes = f.doublePrecision() ? 8 : 4;
                    const bool swap = f.bigEndian != (std::endian::native == std::endian::big);
                    const char *p = src.data + f.dataEnd - yBytes;
                    const double last =
                        yBytes == 4 ? loadValue<float>(p, swap) : loadValue<double>(p, swap);
                    if (std::isfinite(last))
                        pv.last = last;
                }
            }
            out.push_back(std::move(pv));
        }
        return out;
    }
};

} // namespace

std::unique_ptr<RunReader> makeUff58Reader()
{
    return std::make_unique<Uff58Reader>();
}

} // namespace torsion::core
