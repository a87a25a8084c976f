#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>

#include "NumberText.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QTemporaryDir>

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace torsion::core {

namespace {

// matio reports problems through a global log function (stderr by default). Route it into a
// per-thread buffer so that a failed read can say what matio saw, and nothing is printed.
thread_local std::string t_matioMessage;

void matioLog(int /*level*/, char *message)
{
    if (message)
        t_matioMessage = message;
}

void installMatioLog()
{
    static std::once_flag once;
    std::call_once(once, [] { Mat_LogInitFunc("torsionbench", &matioLog); });
}

std::string matioDetail()
{
    return t_matioMessage.empty() ? std::string() : " (libmatio: " + t_matioMessage + ")";
}

struct MatCloser
{
    void operator()(mat_t *m) const { Mat_Close(m); }
};
struct VarFreer
{
    void operator()(matvar_t *v) const { Mat_VarFree(v); }
};
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

bool endsWith(std::string_view s, std::string_view suffix)
{
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string className(matio_classes c)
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

std::string sizeText(const matvar_t &v)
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
bool elementCount(const matvar_t &v, std::size_t &n)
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

std::size_t classElementSize(matio_classes c)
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

template <typename T> void convertTo(const void *data, std::size_t n, std::vector<double> &out)
{
    const auto *p = static_cast<const T *>(data);
    out.resize(n);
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

class MatReader
{
public:
    explicit MatReader(const QString &path) : m_path(path), m_source(path.toStdString()) {}

    Run read()
    {
        installMatioLog();
        t_matioMessage.clear();
        const QFileInfo info(m_path);
        if (!info.exists())
            fail({}, "cannot open MAT file: no such file");
        if (info.size() == 0)
            fail({}, "empty file (expected a MATLAB .mat file)");
        {
            QFile file(m_path);
            if (!file.open(QIODevice::ReadOnly))
                fail({}, "cannot open MAT file: " + file.errorString().toStdString());
            const std::string problem = checkMat5Structure(file);
            if (!problem.empty())
                fail({}, "corrupt MAT v5 file: " + problem);
        }
        checkHeader();
        const QByteArray native = QFile::encodeName(m_path);
        MatPtr mat(Mat_Open(native.constData(), MAT_ACC_RDONLY));
        if (!mat)
            fail({}, "not a readable MATLAB v5/v7.3 file (corrupt, truncated or another "
                     "format)" +
                         matioDetail());

        // First the directory (names and classes), then each variable we use in full.
        std::vector<std::string> names;
        while (true) {
            t_matioMessage.clear();
            VarPtr v(Mat_VarReadNextInfo(mat.get()));
            if (!v)
                break;
            if (v->name) {
                names.emplace_back(v->name);
                checkDeclaredSize(*v, static_cast<std::uint64_t>(info.size()));
            }
        }
        if (names.empty())
            fail({}, "no variables could be read (empty, truncated or corrupt MAT file)" +
                         matioDetail());

        Run run;
        run.metadata.setSourceFile(m_source);
        bool haveTime = false;
        std::string metaName;
        for (const std::string &name : names) {
            if (name == "meta") {
                metaName = name;
                continue;
            }
            if (name == "time_s") {
                run.time_s = readVector(mat.get(), name);
                haveTime = true;
                continue;
            }
            VarPtr v = readVariable(mat.get(), name);
            if (v->class_type == MAT_C_CHAR) {
                run.metadata.set(name, charText(*v, name));
                continue;
            }
            std::size_t n = 0;
            const bool scalar = elementCount(*v, n) && n == 1;
            if (RunMetadata::isNumericKey(name) && scalar && classElementSize(v->class_type)) {
                run.metadata.set(name, detail::formatDouble(numeric(*v, name).front()));
                continue;
            }
            if (endsWith(name, "_edge_s")) {
                run.pulses.push_back({name.substr(0, name.size() - 7), numeric(*v, name)});
                continue;
            }
            static constexpr std::pair<std::string_view, SampledQuantity> units[] = {
                {"_rad_s", SampledQuantity::Speed_rad_s},
                {"_rpm", SampledQuantity::Speed_rpm},
                {"_rad", SampledQuantity::Displacement_rad},
            };
            for (const auto &[suffix, quantity] : units) {
                if (endsWith(name, suffix)) {
                    run.sampled.push_back(
                        {name.substr(0, name.size() - suffix.size()), quantity, numeric(*v, name)});
                    break;
                }
            }
            // Anything else (other variables a lab keeps in its files) is not part of the run.
        }
        if (!metaName.empty())
            readMeta(mat.get(), run.metadata);
        if (!run.sampled.empty() && !haveTime)
            fail("time_s", "missing variable time_s (needed by the sampled channels)");
        if (run.sampled.empty() && run.pulses.empty())
            fail({}, "no channel variables found: expected time_s with <channel>_rad, "
                     "<channel>_rad_s or <channel>_rpm, or <channel>_edge_s vectors");
        run.validate();
        return run;
    }

private:
    [[noreturn]] void fail(const std::string &field, const std::string &message) const
    {
        throw InputError({m_source, 0, 0, field}, message);
    }

    /// A v5 / v7.3 file starts with a 128-byte header ending in the version (0x0100, 0x0200 for
    /// v7.3) and the endian indicator "IM"/"MI". Anything else would make libmatio fall back to
    /// guessing the headerless v4 format, whose name-length field in arbitrary bytes asks for up
    /// to gigabytes of memory: refuse it here, with a message that says what was expected.
    void checkHeader() const
    {
        QFile file(m_path);
        if (!file.open(QIODevice::ReadOnly))
            fail({}, "cannot open MAT file: " + file.errorString().toStdString());
        const QByteArray h = file.read(128);
        if (h.size() < 128)
            fail({}, "not a readable MATLAB v5/v7.3 file: shorter than the 128-byte MAT header (" +
                         std::to_string(h.size()) + " bytes)");
        const auto byte = [&](int i) { return static_cast<unsigned char>(h[i]); };
        const bool little = h[126] == 'I' && h[127] == 'M';
        const bool big = h[126] == 'M' && h[127] == 'I';
        const unsigned version = little ? unsigned(byte(124)) | unsigned(byte(125)) << 8
                                        : unsigned(byte(125)) | unsigned(byte(124)) << 8;
        if (!(little || big) || (version != 0x0100 && version != 0x0200))
            fail({}, "not a readable MATLAB v5/v7.3 file: no MAT header (expected the version and "
                     "'IM'/'MI' endian mark at bytes 125-128; MATLAB v4 files are not supported, "
                     "save with -v7 or -v7.3)");
    }

    /// libmatio allocates a variable's data from its declared dimensions before reading it, so
    /// a corrupt header of a few bytes could ask for terabytes. Data cannot be larger than the
    /// file times the best zlib ratio (about 1032:1), so refuse anything beyond that up front.
    void checkDeclaredSize(const matvar_t &v, std::uint64_t fileSize) const
    {
        std::size_t n = 0;
        std::size_t elem = classElementSize(v.class_type);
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
        const std::string name = v.name;
        if (!elementCount(v, n))
            fail(name, "invalid dimensions (corrupt MAT file)");
        constexpr std::uint64_t maxRatio = 1100;
        const std::uint64_t limit = fileSize * maxRatio + (std::uint64_t{1} << 20);
        if (n > limit / elem)
            fail(name, "declares a " + sizeText(v) + " " + className(v.class_type) +
                           " array, more data than a file of " + std::to_string(fileSize) +
                           " bytes can hold (truncated or corrupt MAT file)");
    }

    VarPtr readVariable(mat_t *mat, const std::string &name) const
    {
        t_matioMessage.clear();
        VarPtr v(Mat_VarRead(mat, name.c_str()));
        if (!v)
            fail(name, "cannot read variable (truncated or corrupt MAT file)" + matioDetail());
        return v;
    }

    std::vector<double> readVector(mat_t *mat, const std::string &name) const
    {
        VarPtr v = readVariable(mat, name);
        return numeric(*v, name);
    }

    /// Checks class, complexity, rank and size of a numeric vector and converts it to double.
    std::vector<double> numeric(const matvar_t &v, const std::string &name) const
    {
        if (v.class_type == MAT_C_SPARSE || v.class_type == MAT_C_CELL ||
            v.class_type == MAT_C_STRUCT || v.class_type == MAT_C_CHAR ||
            v.class_type == MAT_C_OBJECT || v.class_type == MAT_C_FUNCTION ||
            v.class_type == MAT_C_OPAQUE || v.class_type == MAT_C_EMPTY)
            fail(name, "expected a real numeric vector, found a " + className(v.class_type) +
                           " variable");
        if (v.isComplex)
            fail(name, "expected a real numeric vector, found complex data");
        if (v.isLogical)
            fail(name, "expected a real numeric vector, found logical data");
        std::size_t n = 0;
        if (!elementCount(v, n))
            fail(name, "invalid dimensions (corrupt MAT file)");
        if (n == 0)
            fail(name, "expected a numeric vector, found an empty (" + sizeText(v) + ") array");
        std::size_t nonSingleton = 0;
        for (int i = 0; i < v.rank; ++i)
            nonSingleton += v.dims[i] > 1 ? 1 : 0;
        if (nonSingleton > 1)
            fail(name, "expected a vector (1xN or Nx1), found a " + sizeText(v) + " array");
        const std::size_t elem = classElementSize(v.class_type);
        if (elem == 0)
            fail(name, "unsupported class " + className(v.class_type));
        if (!v.data || v.nbytes < n * elem)
            fail(name, "data missing or shorter than its " + sizeText(v) +
                           " size (truncated or corrupt MAT file)" + matioDetail());
        std::vector<double> out;
        switch (v.class_type) {
        case MAT_C_DOUBLE:
            convertTo<double>(v.data, n, out);
            break;
        case MAT_C_SINGLE:
            convertTo<float>(v.data, n, out);
            break;
        case MAT_C_INT8:
            convertTo<std::int8_t>(v.data, n, out);
            break;
        case MAT_C_UINT8:
            convertTo<std::uint8_t>(v.data, n, out);
            break;
        case MAT_C_INT16:
            convertTo<std::int16_t>(v.data, n, out);
            break;
        case MAT_C_UINT16:
            convertTo<std::uint16_t>(v.data, n, out);
            break;
        case MAT_C_INT32:
            convertTo<std::int32_t>(v.data, n, out);
            break;
        case MAT_C_UINT32:
            convertTo<std::uint32_t>(v.data, n, out);
            break;
        case MAT_C_INT64:
            convertTo<std::int64_t>(v.data, n, out);
            break;
        case MAT_C_UINT64:
            convertTo<std::uint64_t>(v.data, n, out);
            break;
        default:
            fail(name, "unsupported class " + className(v.class_type));
        }
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(out[i]))
                fail(name, "element " + std::to_string(i + 1) +
                               " is NaN or Inf: expected finite numbers");
        return out;
    }

    std::string charText(const matvar_t &v, const std::string &name) const
    {
        std::size_t n = 0;
        if (!elementCount(v, n))
            fail(name, "invalid dimensions (corrupt MAT file)");
        if (n == 0)
            return {};
        if (v.rank != 2 || v.dims[0] != 1)
            fail(name, "expected a 1xN char row, found " + sizeText(v));
        const std::size_t width = v.data_size > 0 ? static_cast<std::size_t>(v.data_size) : 1;
        if (!v.data || v.nbytes < n * width)
            fail(name, "text data missing (truncated or corrupt MAT file)" + matioDetail());
        QString text;
        if (width == 1) {
            text = QString::fromUtf8(static_cast<const char *>(v.data), static_cast<qsizetype>(n));
        } else if (width == 2) {
            std::vector<char16_t> u(n);
            std::memcpy(u.data(), v.data, n * 2);
            text = QString::fromUtf16(u.data(), static_cast<qsizetype>(n));
        } else if (width == 4) {
            std::vector<char32_t> u(n);
            std::memcpy(u.data(), v.data, n * 4);
            text = QString::fromUcs4(u.data(), static_cast<qsizetype>(n));
        } else {
            fail(name, "unsupported character width " + std::to_string(width));
        }
        return text.toStdString();
    }

    void readMeta(mat_t *mat, RunMetadata &meta) const
    {
        VarPtr v = readVariable(mat, "meta");
        if (v->class_type != MAT_C_STRUCT)
            fail("meta", "expected a struct of metadata fields, found a " +
                             className(v->class_type) + " variable");
        std::size_t n = 0;
        if (!elementCount(*v, n) || n != 1)
            fail("meta", "expected a 1x1 struct, found " + sizeText(*v));
        const unsigned fields = Mat_VarGetNumberOfFields(v.get());
        char *const *fieldNames = Mat_VarGetStructFieldnames(v.get());
        if (fields > 0 && !fieldNames)
            fail("meta", "cannot read the struct's field names (corrupt MAT file)");
        for (unsigned i = 0; i < fields; ++i) {
            const std::string key = fieldNames[i] ? fieldNames[i] : "";
            const std::string field = "meta." + key;
            if (key.empty())
                fail("meta", "a field without a name (corrupt MAT file)");
            matvar_t *f = Mat_VarGetStructFieldByIndex(v.get(), i, 0);
            if (!f)
                fail(field, "cannot read the field (corrupt MAT file)");
            if (f->class_type == MAT_C_CHAR) {
                meta.set(key, charText(*f, field));
                continue;
            }
            std::size_t m = 0;
            if (classElementSize(f->class_type) == 0 || !elementCount(*f, m) || m != 1)
                fail(field, "expected a char row or a real numeric scalar, found a " +
                                sizeText(*f) + " " + className(f->class_type));
            meta.set(key, detail::formatDouble(numeric(*f, field).front()));
        }
    }

    QString m_path;
    std::string m_source;
};

bool validMatName(const std::string &s)
{
    if (s.empty() || s.size() > 63 || !std::isalpha(static_cast<unsigned char>(s[0])))
        return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
            return false;
    return true;
}

class MatWriter
{
public:
    MatWriter(mat_t *mat, std::string source) : m_mat(mat), m_source(std::move(source)) {}

    void vector(const std::string &name, const std::vector<double> &values)
    {
        std::size_t dims[2] = {values.size(), 1};
        VarPtr v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                               const_cast<double *>(values.data()), MAT_F_DONT_COPY_DATA));
        write(name, std::move(v));
    }

    void meta(const RunMetadata &meta)
    {
        std::vector<const char *> names;
        for (const auto &e : meta.entries()) {
            if (!validMatName(e.key))
                throw InputError({m_source, 0, 0, e.key},
                                 "metadata key is not a valid MATLAB field name");
            names.push_back(e.key.c_str());
        }
        if (names.empty())
            return;
        std::size_t dims[2] = {1, 1};
        VarPtr s(Mat_VarCreateStruct("meta", 2, dims, names.data(),
                                     static_cast<unsigned>(names.size())));
        if (!s)
            failWrite("meta");
        for (const auto &e : meta.entries()) {
            std::size_t cdims[2] = {1, e.value.size()};
            matvar_t *f = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, cdims,
                                        const_cast<char *>(e.value.data()), MAT_F_DONT_COPY_DATA);
            if (!f)
                failWrite("meta." + e.key);
            // The struct owns the field from here on (freed with it).
            Mat_VarSetStructFieldByName(s.get(), e.key.c_str(), 0, f);
        }
        write("meta", std::move(s));
    }

private:
    void write(const std::string &name, VarPtr v)
    {
        if (!v)
            failWrite(name);
        if (Mat_VarWrite(m_mat, v.get(), MAT_COMPRESSION_NONE) != 0)
            failWrite(name);
    }

    [[noreturn]] void failWrite(const std::string &name) const
    {
        throw InputError({m_source, 0, 0, name}, "cannot write variable" + matioDetail());
    }

    mat_t *m_mat;
    std::string m_source;
};

} // namespace

Run readRunMat(const QString &path)
{
    return MatReader(path).read();
}

void writeRunMat(const Run &run, const QString &path, MatVersion version)
{
    installMatioLog();
    t_matioMessage.clear();
    run.validate();
    const std::string source = path.toStdString();
    // matio writes in place: write a sibling temporary and rename it over the target, so that a
    // failed write never leaves a half-written run behind.
    const QString temp = path + QStringLiteral(".part");
    QFile::remove(temp);
    const QByteArray native = QFile::encodeName(temp);
    const mat_ft ft = version == MatVersion::V73 ? MAT_FT_MAT73 : MAT_FT_MAT5;
    {
        MatPtr mat(Mat_CreateVer(native.constData(), nullptr, ft));
        if (!mat)
            throw InputError({source, 0, 0, {}},
                             std::string("cannot create MAT file") +
                                 (version == MatVersion::V73 && !matV73Supported()
                                      ? " (this libmatio has no v7.3/HDF5 support)"
                                      : "") +
                                 matioDetail());
        try {
            MatWriter w(mat.get(), source);
            if (!run.time_s.empty())
                w.vector("time_s", run.time_s);
            for (const SampledChannel &c : run.sampled)
                w.vector(c.name + "_" + std::string(unitSuffix(c.quantity)), c.values);
            for (const PulseChannel &c : run.pulses)
                w.vector(c.name + "_edge_s", c.edges_s);
            w.meta(run.metadata);
        } catch (...) {
            mat.reset();
            QFile::remove(temp);
            throw;
        }
    }
    QFile::remove(path);
    if (!QFile::rename(temp, path)) {
        QFile::remove(temp);
        throw InputError({source, 0, 0, {}}, "cannot move the written MAT file into place");
    }
}

bool matV73Supported()
{
    static const bool supported = [] {
        installMatioLog();
        QTemporaryDir dir;
        if (!dir.isValid())
            return false;
        const QByteArray native = QFile::encodeName(dir.filePath(QStringLiteral("probe.mat")));
        MatPtr mat(Mat_CreateVer(native.constData(), nullptr, MAT_FT_MAT73));
        return mat != nullptr;
    }();
    return supported;
}

} // namespace torsion::core
