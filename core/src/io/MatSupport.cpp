#include "MatSupport.h"

#include <torsion/core/Error.h>

#include <QByteArray>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <type_traits>

#include <zlib.h>

namespace torsion::core::detail {

namespace {

// matio reports problems through a global log function (stderr by default). Route it into a
// per-thread buffer so that a failed read can say what matio saw, and nothing is printed.
thread_local std::string t_matioMessage;

void matioLog(int /*level*/, char *message)
{
    if (message)
        t_matioMessage = message;
}

void installMatioLogOnce()
{
    static std::once_flag once;
    std::call_once(once, [] { Mat_LogInitFunc("torsionbench", &matioLog); });
}

std::string matioDetailText()
{
    return t_matioMessage.empty() ? std::string() : " (libmatio: " + t_matioMessage + ")";
}

template <typename T> void convertTo(const void *data, std::size_t n, std::vector<double> &out)
{
    const auto *p = static_cast<const T *>(data);
    out.resize(n);
    if constexpr (std::is_same_v<T, double>) {
        std::memcpy(out.data(), data, n * sizeof(double)); // data may be unaligned
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        T x;
        std::memcpy(&x, p + i, sizeof(T)); // data may be unaligned in a corrupt file
        out[i] = static_cast<double>(x);
    }
}

std::uint32_t readU32(const uchar *p, bool swap)
{
    std::uint32_t v = 0;
    std::memcpy(&v, p, 4);
    if (swap)
        v = ((v & 0xFFu) << 24) | ((v & 0xFF00u) << 8) | ((v >> 8) & 0xFF00u) | (v >> 24);
    return v;
}

constexpr std::uint32_t kMiMatrix = 14;
constexpr std::uint32_t kMiCompressed = 15;

std::string checkMat5Elements(const uchar *bytes, qint64 begin, qint64 end, bool swap, int depth,
                              std::int64_t *classId, double *elementCount);

/// Content of one miMATRIX element: its sub-elements must fit, and its dimensions must not claim
/// more elements than the bytes that hold them (every class but sparse stores at least one byte
/// per element).
/// A declared element count for a message: whole digits while it fits, else "2.7e+21" (a
/// product of header dimensions can exceed every integer type).
std::string formatCount(double count)
{
    if (count < 9.0e15)
        return std::to_string(static_cast<long long>(count));
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", count);
    return text;
}

std::string checkMat5Matrix(const uchar *bytes, qint64 begin, qint64 end, bool swap, int depth)
{
    if (begin == end)
        return {}; // an empty placeholder matrix
    std::int64_t cls = -1;
    double count = -1.0;
    std::string problem = checkMat5Elements(bytes, begin, end, swap, depth, &cls, &count);
    constexpr std::int64_t sparse = 5, object = 3, function = 16, opaque = 17;
    if (problem.empty() && cls != sparse && cls != object && cls != function && cls != opaque &&
        count > static_cast<double>(end - begin))
        problem = "an array claims " + formatCount(count) + " elements in " +
                  std::to_string(end - begin) + " bytes";
    return problem;
}

/// Walks the data elements in [begin, end): every declared size must fit in its parent. At the
/// first level of a matrix, `classId` and `elementCount` receive the array flags' class and the
/// product of the dimensions.
std::string checkMat5Elements(const uchar *bytes, qint64 begin, qint64 end, bool swap, int depth,
                              std::int64_t *classId, double *elementCount)
{
    if (depth > 32)
        return "data elements nested too deeply";
    qint64 pos = begin;
    int index = 0;
    while (pos < end) {
        ++index;
        if (end - pos < 8) {
            // Only zero padding may trail the last element.
            for (qint64 k = pos; k < end; ++k)
                if (bytes[k] != 0)
                    return "truncated data element at byte " + std::to_string(pos);
            return {};
        }
        const std::uint32_t tag = readU32(bytes + pos, swap);
        qint64 dataStart = pos + 8;
        qint64 nbytes = 0;
        std::uint32_t type = tag;
        if ((tag >> 16) != 0) { // small data element: type and size in one word, data in 4
            type = tag & 0xFFFFu;
            nbytes = tag >> 16;
            dataStart = pos + 4;
            if (nbytes > 4)
                return "invalid small data element at byte " + std::to_string(pos);
        } else {
            nbytes = readU32(bytes + pos + 4, swap);
        }
        const qint64 dataEnd = dataStart + nbytes;
        if (dataEnd > end)
            return "data element at byte " + std::to_string(pos) + " declares " +
                   std::to_string(nbytes) + " bytes but only " + std::to_string(end - dataStart) +
                   " remain (truncated or corrupt file)";
        if (classId && index == 1 && nbytes >= 4)
            *classId = readU32(bytes + dataStart, swap) & 0xFFu;
        if (elementCount && index == 2) {
            double product = 1.0;
            for (qint64 k = dataStart; k + 4 <= dataEnd; k += 4) {
                const auto d = static_cast<std::int32_t>(readU32(bytes + k, swap));
                if (d < 0)
                    return "negative array dimension at byte " + std::to_string(k);
                product *= d;
            }
            *elementCount = product;
        }
        if (type == kMiMatrix) {
            std::string problem = checkMat5Matrix(bytes, dataStart, dataEnd, swap, depth + 1);
            if (!problem.empty())
                return problem;
        }
        // Elements are padded to 8 bytes, small ones to 4 + 4; compressed ones are not padded.
        if ((tag >> 16) != 0)
            pos += 8;
        else
            pos = type == kMiCompressed ? dataEnd : dataStart + ((nbytes + 7) / 8) * 8;
    }
    return {};
}

/// libmatio reads the data of a truncated uncompressed v5 file without reporting the short
/// read (the missing tail comes back as whatever the buffer held), and a corrupt size field
/// makes it allocate gigabytes. So walk the data elements of a v5 file first (recursively
/// through uncompressed matrices) and refuse one whose declared size runs past its parent.
/// Returns an empty string when the structure is sound, else what is wrong.

} // namespace

void installMatioLog()
{
    installMatioLogOnce();
}

void clearMatioMessage()
{
    t_matioMessage.clear();
}

std::string matioDetail()
{
    return matioDetailText();
}

std::string matClassName(matio_classes c)
{
    switch (c) {
    case MAT_C_EMPTY:
        return "empty";
    case MAT_C_CELL:
        return "cell";
    case MAT_C_STRUCT:
        return "struct";
    case MAT_C_OBJECT:
        return "object";
    case MAT_C_CHAR:
        return "char";
    case MAT_C_SPARSE:
        return "sparse";
    case MAT_C_DOUBLE:
        return "double";
    case MAT_C_SINGLE:
        return "single";
    case MAT_C_INT8:
        return "int8";
    case MAT_C_UINT8:
        return "uint8";
    case MAT_C_INT16:
        return "int16";
    case MAT_C_UINT16:
        return "uint16";
    case MAT_C_INT32:
        return "int32";
    case MAT_C_UINT32:
        return "uint32";
    case MAT_C_INT64:
        return "int64";
    case MAT_C_UINT64:
        return "uint64";
    case MAT_C_FUNCTION:
        return "function handle";
    case MAT_C_OPAQUE:
        return "opaque";
    }
    return "unknown";
}

std::string matSizeText(const matvar_t &v)
{
    if (v.rank <= 0 || !v.dims)
        return "?";
    std::string s;
    for (int i = 0; i < v.rank; ++i) {
        if (i > 0)
            s.push_back('x');
        s.append(std::to_string(v.dims[i]));
    }
    return s;
}

/// Number of elements, or false on overflow / missing dims.
std::optional<QString> matCharData(const matvar_t &v, std::size_t n)
{
    const std::size_t width = v.data_size > 0 ? static_cast<std::size_t>(v.data_size) : 1;
    if (width == 1)
        return QString::fromUtf8(static_cast<const char *>(v.data), static_cast<qsizetype>(n));
    if (width == 2) {
        std::vector<char16_t> u(n);
        std::memcpy(u.data(), v.data, n * 2);
        return QString::fromUtf16(u.data(), static_cast<qsizetype>(n));
    }
    if (width == 4) {
        std::vector<char32_t> u(n);
        std::memcpy(u.data(), v.data, n * 4);
        return QString::fromUcs4(u.data(), static_cast<qsizetype>(n));
    }
    return std::nullopt;
}

bool matElementCount(const matvar_t &v, std::size_t &n)
{
    if (v.rank <= 0 || !v.dims)
        return false;
    n = 1;
    for (int i = 0; i < v.rank; ++i) {
        if (v.dims[i] != 0 && n > SIZE_MAX / v.dims[i])
            return false;
        n *= v.dims[i];
    }
    return true;
}

std::size_t matClassElementSize(matio_classes c)
{
    switch (c) {
    case MAT_C_DOUBLE:
    case MAT_C_INT64:
    case MAT_C_UINT64:
        return 8;
    case MAT_C_SINGLE:
    case MAT_C_INT32:
    case MAT_C_UINT32:
        return 4;
    case MAT_C_INT16:
    case MAT_C_UINT16:
        return 2;
    case MAT_C_INT8:
    case MAT_C_UINT8:
        return 1;
    default:
        return 0;
    }
}

bool matToDoubles(matio_classes c, const void *data, std::size_t n, std::vector<double> &out)
{
    switch (c) {
    case MAT_C_DOUBLE:
        convertTo<double>(data, n, out);
        return true;
    case MAT_C_SINGLE:
        convertTo<float>(data, n, out);
        return true;
    case MAT_C_INT8:
        convertTo<std::int8_t>(data, n, out);
        return true;
    case MAT_C_UINT8:
        convertTo<std::uint8_t>(data, n, out);
        return true;
    case MAT_C_INT16:
        convertTo<std::int16_t>(data, n, out);
        return true;
    case MAT_C_UINT16:
        convertTo<std::uint16_t>(data, n, out);
        return true;
    case MAT_C_INT32:
        convertTo<std::int32_t>(data, n, out);
        return true;
    case MAT_C_UINT32:
        convertTo<std::uint32_t>(data, n, out);
        return true;
    case MAT_C_INT64:
        convertTo<std::int64_t>(data, n, out);
        return true;
    case MAT_C_UINT64:
        convertTo<std::uint64_t>(data, n, out);
        return true;
    default:
        return false;
    }
}

std::string checkMat5Structure(QFile &file)
{
    const qint64 size = file.size();
    if (size < 128)
        return {};
    uchar *map = file.map(0, size);
    QByteArray copy;
    const uchar *bytes = map;
    if (!bytes) {
        copy = file.readAll();
        bytes = reinterpret_cast<const uchar *>(copy.constData());
    }
    std::string problem;
    const bool v5 =
        (bytes[126] == 'I' && bytes[127] == 'M' && bytes[124] == 0x00 && bytes[125] == 0x01) ||
        (bytes[126] == 'M' && bytes[127] == 'I' && bytes[124] == 0x01 && bytes[125] == 0x00);
    if (v5) {
        const bool swap = bytes[126] == 'M'; // written on a big-endian machine
        problem = checkMat5Elements(bytes, 128, size, swap, 0, nullptr, nullptr);
    }
    if (map)
        file.unmap(map);
    return problem;
}

std::string checkMat5CompressedStreams(QFile &file, bool verifyWhole)
{
    // Inflated variables up to this size are also walked like uncompressed ones.
    constexpr std::size_t inflatedWalkLimit = 32u << 20;
    const qint64 size = file.size();
    if (size < 128)
        return {};
    uchar *map = file.map(0, size);
    QByteArray copy;
    const uchar *bytes = map;
    if (!bytes) {
        copy = file.readAll();
        bytes = reinterpret_cast<const uchar *>(copy.constData());
    }
    const bool little = bytes[126] == 'I' && bytes[127] == 'M' && bytes[125] == 0x01;
    const bool big = bytes[126] == 'M' && bytes[127] == 'I' && bytes[124] == 0x01;
    std::string problem;
    std::vector<unsigned char> sink(64 * 1024);
    for (qint64 pos = 128; (little || big) && problem.empty() && size - pos >= 8;) {
        const std::uint32_t tag = readU32(bytes + pos, big);
        if ((tag >> 16) != 0) { // small element at the top level: not a variable, skip it
            pos += 8;
            continue;
        }
        const qint64 n = readU32(bytes + pos + 4, big);
        const qint64 start = pos + 8;
        if (n > size - start)
            break; // checkMat5Structure reports it
        if (tag == kMiCompressed) {
            z_stream z{};
            if (inflateInit(&z) != Z_OK)
                return "cannot initialise zlib";
            z.next_in = const_cast<Bytef *>(bytes + start);
            qint64 left = n;
            int rc = Z_OK;
            std::vector<unsigned char> inflated;
            bool capped = false;
            while (rc == Z_OK) {
                const auto chunk = static_cast<uInt>(std::min<qint64>(left, 1 << 30));
                if (z.avail_in == 0) {
                    z.avail_in = chunk;
                    left -= chunk;
                }
                z.next_out = sink.data();
                z.avail_out = static_cast<uInt>(sink.size());
                rc = inflate(&z, Z_NO_FLUSH);
                if (!capped) {
                    inflated.insert(inflated.end(), sink.begin(),
                                    sink.begin() +
                                        static_cast<std::ptrdiff_t>(sink.size() - z.avail_out));
                    if (inflated.size() > inflatedWalkLimit) {
                        capped = true;
                        std::vector<unsigned char>().swap(inflated);
                    }
                }
                if (capped && !verifyWhole)
                    break; // a large variable: libmatio's own reading and size checks apply
                if (rc == Z_BUF_ERROR && z.avail_in == 0 && left == 0)
                    break;
                if (rc == Z_BUF_ERROR)
                    rc = Z_OK; // output buffer full, go on
            }
            const qint64 unused = static_cast<qint64>(z.avail_in) + left;
            const char *msg = z.msg;
            inflateEnd(&z);
            if (capped && !verifyWhole)
                problem.clear();
            else if (rc != Z_STREAM_END)
                problem = "the compressed variable at byte " + std::to_string(pos) +
                          " fails its zlib check (" +
                          (msg ? std::string(msg) : std::string("stream ends early")) +
                          "): corrupt or truncated data";
            else
                for (qint64 k = start + n - unused; k < start + n && problem.empty(); ++k)
                    if (bytes[k] != 0)
                        problem = "the compressed variable at byte " + std::to_string(pos) +
                                  " has data after its zlib stream";
            if (problem.empty() && !capped) {
                // libmatio allocates nested struct and cell elements from these headers before
                // reading them: walk them as in an uncompressed file.
                const std::string inner =
                    checkMat5Elements(inflated.data(), 0, static_cast<qint64>(inflated.size()), big,
                                      0, nullptr, nullptr);
                if (!inner.empty())
                    problem =
                        "in the compressed variable at byte " + std::to_string(pos) + ": " + inner;
            }
            pos = start + n;
        } else {
            pos = start + ((n + 7) / 8) * 8;
        }
    }
    if (map)
        file.unmap(map);
    return problem;
}

namespace {

[[noreturn]] void failOpen(const std::string &source, const std::string &message)
{
    throw InputError({source, 0, 0, {}}, message);
}

/// A v5 / v7.3 file starts with a 128-byte header ending in the version (0x0100, 0x0200 for
/// v7.3) and the endian indicator "IM"/"MI". Anything else would make libmatio fall back to
/// guessing the headerless v4 format, whose name-length field in arbitrary bytes asks for up
/// to gigabytes of memory: refuse it here, with a message that says what was expected.
void checkHeader(const QString &path, const std::string &source)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        failOpen(source, "cannot open MAT file: " + file.errorString().toStdString());
    const QByteArray h = file.read(128);
    if (h.size() < 128)
        failOpen(source,
                 "not a readable MATLAB v5/v7.3 file: shorter than the 128-byte MAT header (" +
                     std::to_string(h.size()) + " bytes)");
    const auto byte = [&](int i) { return static_cast<unsigned char>(h[i]); };
    const bool little = h[126] == 'I' && h[127] == 'M';
    const bool big = h[126] == 'M' && h[127] == 'I';
    const unsigned version = little ? unsigned(byte(124)) | unsigned(byte(125)) << 8
                                    : unsigned(byte(125)) | unsigned(byte(124)) << 8;
    if (!(little || big) || (version != 0x0100 && version != 0x0200))
        failOpen(source, "not a readable MATLAB v5/v7.3 file: no MAT header (expected the version "
                         "and 'IM'/'MI' endian mark at bytes 125-128; MATLAB v4 files are not "
                         "supported, save with -v7 or -v7.3)");
}

double elementsOf(const matvar_t &v)
{
    if (v.rank <= 0 || !v.dims)
        return 0.0;
    double n = 1.0;
    for (int i = 0; i < v.rank; ++i)
        n *= static_cast<double>(v.dims[i]);
    return n;
}

} // namespace

MatPtr openMatChecked(const QString &path, const std::string &source, bool verifyCompressed)
{
    installMatioLog();
    clearMatioMessage();
    const QFileInfo info(path);
    if (!info.exists())
        failOpen(source, "cannot open MAT file: no such file");
    if (info.size() == 0)
        failOpen(source, "empty file (expected a MATLAB .mat file)");
    {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            failOpen(source, "cannot open MAT file: " + file.errorString().toStdString());
        std::string problem = checkMat5Structure(file);
        if (problem.empty())
            problem = checkMat5CompressedStreams(file, verifyCompressed);
        if (!problem.empty())
            failOpen(source, "corrupt MAT v5 file: " + problem);
    }
    checkHeader(path, source);
    const QByteArray native = QFile::encodeName(path);
    MatPtr mat(Mat_Open(native.constData(), MAT_ACC_RDONLY));
    if (!mat)
        failOpen(source, "not a readable MATLAB v5/v7.3 file (corrupt, truncated or another "
                         "format)" +
                             matioDetail());
    return mat;
}

double matDeclaredBytes(const matvar_t &v)
{
    const double n = elementsOf(v);
    if (v.class_type == MAT_C_STRUCT || v.class_type == MAT_C_CELL) {
        // libmatio keeps the listed fields (struct) or elements (cell) as an array of matvar_t
        // pointers in `data`; count what it holds.
        const double fields =
            v.class_type == MAT_C_STRUCT
                ? std::max(1u, Mat_VarGetNumberOfFields(const_cast<matvar_t *>(&v)))
                : 1.0;
        double total = 8.0 * n * fields;
        const std::size_t held = v.data ? v.nbytes / sizeof(matvar_t *) : 0;
        auto *const *items = static_cast<matvar_t *const *>(v.data);
        for (std::size_t k = 0; items && k < held; ++k)
            if (items[k])
                total += matDeclaredBytes(*items[k]);
        return total;
    }
    std::size_t elem = matClassElementSize(v.class_type);
    if (v.class_type == MAT_C_CHAR)
        elem = 1;
    if (elem == 0)
        return 0.0; // sparse, objects: no dense product to count
    return n * static_cast<double>(elem) * (v.isComplex ? 2.0 : 1.0);
}

/// libmatio allocates a variable's data from its declared dimensions before reading it, so a
/// corrupt header of a few bytes could ask for terabytes. Data cannot be larger than the file
/// times the best zlib ratio (about 1032:1), so refuse anything beyond that up front.
void checkMatDeclaredSize(const matvar_t &v, std::uint64_t fileSize, const std::string &source,
                          const std::string &field)
{
    std::size_t n = 0;
    std::size_t elem = matClassElementSize(v.class_type);
    if (v.class_type == MAT_C_CHAR)
        elem = 1;
    // Each cell / struct field element is a data element of at least an 8-byte tag; matio
    // allocates and visits elements x fields of them before it finds the file too short.
    if (v.class_type == MAT_C_CELL || v.class_type == MAT_C_STRUCT) {
        elem = 8;
        if (v.class_type == MAT_C_STRUCT)
            elem *= std::max(1u, Mat_VarGetNumberOfFields(const_cast<matvar_t *>(&v)));
    }
    if (elem == 0)
        return;
    if (!matElementCount(v, n))
        throw InputError({source, 0, 0, field}, "invalid dimensions (corrupt MAT file)");
    constexpr std::uint64_t maxRatio = 1100;
    const std::uint64_t limit = fileSize * maxRatio + (std::uint64_t{1} << 20);
    if (n > limit / elem || matDeclaredBytes(v) > static_cast<double>(limit))
        throw InputError({source, 0, 0, field},
                         "declares a " + matSizeText(v) + " " + matClassName(v.class_type) +
                             " array, more data than a file of " + std::to_string(fileSize) +
                             " bytes can hold (truncated or corrupt MAT file)");
}

} // namespace torsion::core::detail
