#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>

#include "MatSupport.h"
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

bool endsWith(std::string_view s, std::string_view suffix)
{
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

using detail::matioDetail;
using detail::MatPtr;
using detail::VarPtr;

class RunMatLoader
{
public:
    explicit RunMatLoader(const QString &path) : m_path(path), m_source(path.toStdString()) {}

    Run read()
    {
        const MatPtr mat = detail::openMatChecked(m_path, m_source, true);
        const QFileInfo info(m_path);

        // First the directory (names and classes), then each variable we use in full.
        std::vector<std::string> names;
        while (true) {
            detail::clearMatioMessage();
            VarPtr v(Mat_VarReadNextInfo(mat.get()));
            if (!v)
                break;
            if (v->name) {
                names.emplace_back(v->name);
                detail::checkMatDeclaredSize(*v, static_cast<std::uint64_t>(info.size()), m_source,
                                             v->name);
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
            const bool scalar = detail::matElementCount(*v, n) && n == 1;
            if (RunMetadata::isNumericKey(name) && scalar &&
                detail::matClassElementSize(v->class_type)) {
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

    VarPtr readVariable(mat_t *mat, const std::string &name) const
    {
        detail::clearMatioMessage();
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
            fail(name, "expected a real numeric vector, found a " +
                           detail::matClassName(v.class_type) + " variable");
        if (v.isComplex)
            fail(name, "expected a real numeric vector, found complex data");
        if (v.isLogical)
            fail(name, "expected a real numeric vector, found logical data");
        std::size_t n = 0;
        if (!detail::matElementCount(v, n))
            fail(name, "invalid dimensions (corrupt MAT file)");
        if (n == 0)
            fail(name, "expected a numeric vector, found an empty (" + detail::matSizeText(v) +
                           ") array");
        std::size_t nonSingleton = 0;
        for (int i = 0; i < v.rank; ++i)
            nonSingleton += v.dims[i] > 1 ? 1 : 0;
        if (nonSingleton > 1)
            fail(name,
                 "expected a vector (1xN or Nx1), found a " + detail::matSizeText(v) + " array");
        const std::size_t elem = detail::matClassElementSize(v.class_type);
        if (elem == 0)
            fail(name, "unsupported class " + detail::matClassName(v.class_type));
        if (!v.data || v.nbytes < n * elem)
            fail(name, "data missing or shorter than its " + detail::matSizeText(v) +
                           " size (truncated or corrupt MAT file)" + matioDetail());
        std::vector<double> out;
        if (!detail::matToDoubles(v.class_type, v.data, n, out))
            fail(name, "unsupported class " + detail::matClassName(v.class_type));
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(out[i]))
                fail(name, "element " + std::to_string(i + 1) +
                               " is NaN or Inf: expected finite numbers");
        return out;
    }

    std::string charText(const matvar_t &v, const std::string &name) const
    {
        std::size_t n = 0;
        if (!detail::matElementCount(v, n))
            fail(name, "invalid dimensions (corrupt MAT file)");
        if (n == 0)
            return {};
        if (v.rank != 2 || v.dims[0] != 1)
            fail(name, "expected a 1xN char row, found " + detail::matSizeText(v));
        const std::size_t width = v.data_size > 0 ? static_cast<std::size_t>(v.data_size) : 1;
        if (!v.data || v.nbytes < n * width)
            fail(name, "text data missing (truncated or corrupt MAT file)" + matioDetail());
        const std::optional<QString> text = detail::matCharData(v, n);
        if (!text)
            fail(name, "unsupported character width " + std::to_string(width));
        return text->toStdString();
    }

    void readMeta(mat_t *mat, RunMetadata &meta) const
    {
        VarPtr v = readVariable(mat, "meta");
        if (v->class_type != MAT_C_STRUCT)
            fail("meta", "expected a struct of metadata fields, found a " +
                             detail::matClassName(v->class_type) + " variable");
        std::size_t n = 0;
        if (!detail::matElementCount(*v, n) || n != 1)
            fail("meta", "expected a 1x1 struct, found " + detail::matSizeText(*v));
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
            if (detail::matClassElementSize(f->class_type) == 0 ||
                !detail::matElementCount(*f, m) || m != 1)
                fail(field, "expected a char row or a real numeric scalar, found a " +
                                detail::matSizeText(*f) + " " +
                                detail::matClassName(f->class_type));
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
    return RunMatLoader(path).read();
}

void writeRunMat(const Run &run, const QString &path, MatVersion version)
{
    detail::installMatioLog();
    detail::clearMatioMessage();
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
        detail::installMatioLog();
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
