#pragma once
// A small writer of universal files (dataset 58 "function at nodal DOF", ASCII and 58b binary;
// dataset 151 header; any foreign dataset as given lines), built byte by byte from the public
// description of the records, independently of the reader under test. Tests use it to make
// files whose every value is known; hostile variants come from the override fields.
//
// ASCII records follow the description's Fortran formats:
//   record 6   Format(2(I5,I10),2(1X,10A1,I10,I4))
//   record 7   Format(3I10,3E13.5)
//   8-11       Format(I10,3I5,2(1X,20A1))
//   record 12  real single even 6E13.5; real single uneven 6E13.5 (x, y pairs);
//              complex single 6E13.5; real double even 4E20.12;
//              real double uneven 2(E13.5,E20.12); complex double even 4E20.12;
//              complex double uneven E13.5,2E20.12
// 58b: identifier Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12) with byte ordering (1 little,
// 2 big endian), floating-point format (2 = IEEE 754), 11 ASCII lines, the byte count; the
// binary values follow record 11 in the ASCII field order, then "    -1".

#include <array>
#include <bit>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace torsion::test::uff {

enum class Encoding { Ascii, Binary };
enum class Precision { Single, Double };
enum class ByteOrder { Little, Big };

/// Records 8-11: data characteristics of one axis.
struct Axis
{
    int specificType = 0;
    int lengthExp = 0, forceExp = 0, temperatureExp = 0;
    std::string label = "NONE";
    std::string unit = "NONE";
};

/// One dataset 58 / 58b.
struct Function58
{
    Encoding encoding = Encoding::Ascii;
    Precision precision = Precision::Double;
    ByteOrder byteOrder = ByteOrder::Little;
    bool complex = false;
    std::array<std::string, 5> idLines{"NONE", "NONE", "NONE", "NONE", "NONE"};
    int functionType = 1; ///< 1 = time response
    int functionId = 1, version = 0, loadCase = 0;
    std::string responseEntity = "NONE";
    int responseNode = 1, responseDirection = 0;
    std::string referenceEntity = "NONE";
    int referenceNode = 0, referenceDirection = 0;
    bool even = true;
    double abscissaMin = 0.0, abscissaIncrement = 1e-3, zValue = 0.0;
    std::vector<double> abscissa; ///< uneven spacing: one x per sample
    std::vector<double> values;   ///< real: one per sample; complex: re, im per sample
    Axis abscissaAxis{17, 0, 0, 0, "Time", "s"};
    Axis ordinateAxis{8, 0, 0, 0, "Angle", "deg"};
    Axis denominatorAxis{};
    Axis zAxis{};
    /// 58b double precision uneven: write the abscissa in 4 bytes (else 8).
    bool narrowBinaryAbscissa = false;
    /// 58b: an LF between the binary data and the closing "    -1".
    bool newlineAfterBinary = false;

    // Overrides for hostile files (nullopt / true = what the description asks).
    std::optional<long long> declaredCount;    ///< record 7 field 2
    std::optional<long long> declaredBytes;    ///< 58b byte count
    std::optional<int> byteOrderCode;          ///< 58b field 3
    std::optional<int> floatFormatCode;        ///< 58b field 4
    std::optional<std::size_t> truncateDataTo; ///< keep only this many bytes of record 12
    bool terminator = true;                    ///< the closing "    -1"
    std::string lineEnd = "\n";
};

inline std::string formatted(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
inline std::string formatted(const char *fmt, ...)
{
    char buf[256];
    va_list args;
    va_start(args, fmt);
    const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return std::string(buf, static_cast<std::size_t>(n > 0 ? n : 0));
}

inline std::string e13(double v)
{
    return formatted("%13.5E", v);
}

inline std::string e20(double v)
{
    return formatted("%20.12E", v);
}

inline std::string axisRecord(const Axis &a)
{
    return formatted("%10d%5d%5d%5d %-20.20s %-20.20s", a.specificType, a.lengthExp, a.forceExp,
                     a.temperatureExp, a.label.c_str(), a.unit.c_str());
}

template <typename U> void appendBytes(std::string &out, U u, ByteOrder order)
{
    unsigned char b[sizeof(U)];
    for (std::size_t i = 0; i < sizeof(U); ++i) {
        const std::size_t shift = 8 * (order == ByteOrder::Little ? i : sizeof(U) - 1 - i);
        b[i] = static_cast<unsigned char>((u >> shift) & 0xFFu);
    }
    out.append(reinterpret_cast<const char *>(b), sizeof(U));
}

inline void appendFloat(std::string &out, double v, bool eightBytes, ByteOrder order)
{
    if (eightBytes)
        appendBytes(out, std::bit_cast<std::uint64_t>(v), order);
    else
        appendBytes(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)), order);
}

/// Number of samples of a function (values per sample: 1 real, 2 complex).
inline std::size_t sampleCount(const Function58 &f)
{
    return f.complex ? f.values.size() / 2 : f.values.size();
}

/// Record 12 in ASCII: fields in file order, lines of the description's widths.
inline std::string asciiData(const Function58 &f)
{
    const std::size_t n = sampleCount(f);
    const bool dbl = f.precision == Precision::Double;
    // The fields, each with its formatter, in file order.
    std::vector<std::string> fields;
    for (std::size_t i = 0; i < n; ++i) {
        if (!f.even)
            fields.push_back(e13(f.abscissa.at(i)));
        const int parts = f.complex ? 2 : 1;
        for (int k = 0; k < parts; ++k) {
            const double v =
                f.values.at(i * static_cast<std::size_t>(parts) + static_cast<std::size_t>(k));
            fields.push_back(dbl ? e20(v) : e13(v));
        }
    }
    // Fields per line from the formats: 6E13.5, 4E20.12, 2(E13.5,E20.12), E13.5,2E20.12.
    std::size_t perLine = 6;
    if (dbl)
        perLine = f.even ? 4 : (f.complex ? 3 : 4);
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        out += fields[i];
        if ((i + 1) % perLine == 0 || i + 1 == fields.size())
            out += f.lineEnd;
    }
    return out;
}

/// Record 12 in binary, in file field order.
inline std::string binaryData(const Function58 &f)
{
    const std::size_t n = sampleCount(f);
    const bool dbl = f.precision == Precision::Double;
    std::string out;
    for (std::size_t i = 0; i < n; ++i) {
        if (!f.even)
            appendFloat(out, f.abscissa.at(i), dbl && !f.narrowBinaryAbscissa, f.byteOrder);
        const int parts = f.complex ? 2 : 1;
        for (int k = 0; k < parts; ++k)
            appendFloat(
                out, f.values.at(i * static_cast<std::size_t>(parts) + static_cast<std::size_t>(k)),
                dbl, f.byteOrder);
    }
    return out;
}

/// One complete dataset 58 / 58b, from its "    -1" to its "    -1".
inline std::string dataset58(const Function58 &f)
{
    const std::string &nl = f.lineEnd;
    const bool binary = f.encoding == Encoding::Binary;
    std::string data = binary ? binaryData(f) : asciiData(f);
    if (f.truncateDataTo && *f.truncateDataTo < data.size())
        data.resize(*f.truncateDataTo);
    std::string out = "    -1" + nl;
    if (binary) {
        const long long bytes =
            f.declaredBytes.value_or(static_cast<long long>(binaryData(f).size()));
        out += formatted("%6d%c%6d%6d%12d%12lld%6d%6d%12d%12d", 58, 'b',
                         f.byteOrderCode.value_or(f.byteOrder == ByteOrder::Little ? 1 : 2),
                         f.floatFormatCode.value_or(2), 11, bytes, 0, 0, 0, 0) +
               nl;
    } else {
        out += "    58" + nl;
    }
    for (const std::string &id : f.idLines)
        out += id + nl;
    out += formatted("%5d%10d%5d%10d %-10.10s%10d%4d %-10.10s%10d%4d", f.functionType, f.functionId,
                     f.version, f.loadCase, f.responseEntity.c_str(), f.responseNode,
                     f.responseDirection, f.referenceEntity.c_str(), f.referenceNode,
                     f.referenceDirection) +
           nl;
    const int type = f.precision == Precision::Single ? (f.complex ? 5 : 2) : (f.complex ? 6 : 4);
    const long long count = f.declaredCount.value_or(static_cast<long long>(sampleCount(f)));
    out += formatted("%10d%10lld%10d", type, count, f.even ? 1 : 0) +
           e13(f.even ? f.abscissaMin : 0.0) + e13(f.even ? f.abscissaIncrement : 0.0) +
           e13(f.zValue) + nl;
    out += axisRecord(f.abscissaAxis) + nl;
    out += axisRecord(f.ordinateAxis) + nl;
    out += axisRecord(f.denominatorAxis) + nl;
    out += axisRecord(f.zAxis) + nl;
    out += data;
    if (binary && f.newlineAfterBinary)
        out += nl;
    if (f.terminator)
        out += "    -1" + nl;
    return out;
}

/// Dataset 151 (header): records 1-7.
inline std::string dataset151(const std::string &modelName, const std::string &description,
                              const std::string &program)
{
    std::string out = "    -1\n   151\n";
    out += modelName + "\n" + description + "\n" + program + "\n";
    out += formatted("%-10s%-10s%10d%10d%10d", "17-DEC-26", "02:30:00", 1, 0, 0) + "\n";
    out += formatted("%-10s%-10s", "17-DEC-26", "02:31:00") + "\n";
    out += program + "\n";
    out += formatted("%-10s%-10s", "17-DEC-26", "02:32:00") + "\n";
    out += "    -1\n";
    return out;
}

/// Any other ASCII dataset: "    -1", its number (I6), the given lines, "    -1".
inline std::string foreignDataset(int number, const std::vector<std::string> &lines)
{
    std::string out = "    -1\n" + formatted("%6d", number) + "\n";
    for (const std::string &l : lines)
        out += l + "\n";
    out += "    -1\n";
    return out;
}

} // namespace torsion::test::uff
