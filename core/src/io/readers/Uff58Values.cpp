// Numbers of a universal file and the decoding of record 12, ASCII and binary (Uff58Format.h).
// The number scanner lives here, next to its hot loop.

#include "Uff58Format.h"

#include <charconv>
#include <cmath>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace torsion::core::uff58 {

namespace {

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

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

} // namespace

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

namespace {

/// Record 12 of a 58b dataset: `samples` values (and the abscissa when uneven), checked finite.
void decodeBinary(const Source &src, const Function &f, std::int64_t samples, double xFactor,
                  const std::string &field, ChannelData &out)
{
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
        out.values[i] =
            yBytes == 4 ? loadValue<float>(p + xBytes, swap) : loadValue<double>(p + xBytes, swap);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(out.values[i]) || (!f.even && !std::isfinite(out.abscissa_s[i])))
            src.fail(f.dataLine, field,
                     field + ": value " + std::to_string(i + 1) + " of " + std::to_string(f.count) +
                         " is not a finite number");
}

/// Record 12 of an ASCII dataset: `samples` values (and the abscissa when uneven); when `all`,
/// the count of numbers must be exactly what record 7 declares.
void decodeAscii(const Source &src, const Function &f, std::int64_t samples, bool all,
                 double xFactor, const std::string &field, ChannelData &out)
{
    const int per = f.numbersPerSample();
    const std::size_t regionBytes = f.dataEnd - f.dataBegin;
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
            throw InputError({src.path, line, static_cast<std::int64_t>(p - lineStart) + 1, field},
                             field + " (data values): expected a number, found '" +
                                 excerpt(fieldAt(p, end)) + "'" +
                                 (range ? " (out of the double range)" : ""));
        }
        if (found < wanted) {
            const auto k = static_cast<int>(found % static_cast<std::uint64_t>(per));
            if (!f.even && k == 0) {
                if (!std::isfinite(v * xFactor))
                    throw InputError(
                        {src.path, line, static_cast<std::int64_t>(p - lineStart) + 1, field},
                        field + ": abscissa value " +
                            std::to_string(found / static_cast<std::uint64_t>(per) + 1) + " (" +
                            numberText(v) + " " + f.axes[0].unit +
                            ") is out of the double range in seconds");
                out.abscissa_s.push_back(v * xFactor);
            } else {
                out.values.push_back(v);
            }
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

} // namespace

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
    if (f.binary)
        decodeBinary(src, f, samples, xFactor, field, out);
    else
        decodeAscii(src, f, samples, all, xFactor, field, out);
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

} // namespace torsion::core::uff58
