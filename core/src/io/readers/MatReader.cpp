// MATLAB .mat (v5 and v7.3, through libmatio) behind the registry: TorsionBench's own MAT runs
// load natively (readRunMat), and any other .mat lists its numeric arrays as channels.
//
// What is a channel (ids are the MATLAB expression of the array):
// - A real numeric vector (any numeric class, logical as 0/1; 1xN or Nx1) of any name: one
//   channel, id = its path ("casing", "sig.ring"). A 2-D numeric matrix (both dimensions > 1):
//   one channel per column, id "M(:,2)" (1-based, MATLAB's notation). N-D, complex, sparse, cell,
//   object and function-handle variables are not channels: the catalogue says so in a warning,
//   and read() of such an id throws an InputError naming it and what was expected.
// - A channel struct: a 1x1 struct (or one element of a struct array) with a data field, the
//   first of data, Data, values, Values, value, Value, y, Y, signal, Signal, samples that is a
//   real numeric vector or matrix, or a Simcenter Testlab / LMS `y_values` struct holding
//   `values`. Id = the struct's path ("tacho", "rig.front", "data(2)"; "Signal_0(:,1)" for a
//   matrix). Its fields give, by name:
//     sample interval  dt, Dt, DT, delta_t, deltaT, increment, Increment, x_delta,
//                      sample_interval, sampling_interval, SampleInterval, wf_increment [s]
//     sample rate      fs, Fs, FS, sample_rate, sampleRate, SampleRate, samplerate,
//                      samplingRate, SamplingRate, sampling_rate, srate, rate [Hz] -> dt = 1/x
//     start time       t0, T0, start, Start, start_time, startTime, StartTime, x_start,
//                      start_value, x0, wf_start_offset [s]
//     unit             unit, units, Unit, Units, y_unit, yunit, unit_label (char)
//     name             name, Name, label, Label, channel_name, ChannelName, title, Title (char)
//     scaling          scale, Scale, factor, Factor, scale_factor, ScaleFactor, and offset,
//                      Offset: value = raw * scale + offset (integer counts become file units)
//     own time vector  t, time, Time, time_s, x, X: a Time channel "<path>.<field>" that the
//                      channel references when no sample interval is given
//   Testlab / LMS exports (`x_values` {start_value, increment, number_of_values, quantity.label},
//   `y_values` {values, quantity.label}, `function_record` {name, ...}) read as: dt = increment,
//   start = start_value, or an x_values.values vector as its Time channel
//   "<path>.x_values.values" (only when the abscissa label is empty or "s"; otherwise, e.g. a
//   spectrum over Hz, the channel has no time base and a warning says which abscissa it has),
//   unit = y_values.quantity.label (or
//   y_values.unit/units), name = function_record.name. MATLAB timeseries-like structs (Time,
//   Data, Name, Units) and Simulink "structure with time" (time + signals(k).values/label) are
//   covered by the same rules. Every other char or real scalar field of a channel struct, and of
//   its 1x1 sub-structs ("function_record.type"), is a channel property.
// - A struct of channels (a 1x1 struct that is not a channel struct): each field is listed with
//   group = the struct's path, recursively; its own sampling, unit and time-vector fields (same
//   names) apply to its member vectors and member channel structs that have none of their own.
//   The top level of the file is such a group (a top-level `fs` scalar samples top-level
//   vectors). A struct array (1xN or Nx1): element k is "<path>(k)", a channel struct or a
//   group, with group = the array's path.
// - Time vectors (a real vector named t, time, Time, time_s, x or X in a group, or a channel
//   struct's own) are Time channels. A channel references the nearest enclosing time vector of
//   its own length through timeChannel when it has no sample interval; a sample interval wins
//   over a time vector.
// - Metadata: top-level char variables and real numeric scalars (key = name), the fields of a
//   top-level struct named meta, Meta, META, info, Info, header or Header when all of them are
//   char rows or real scalars (key = field), and the other char / scalar fields of groups (key =
//   path, "sig.comment").
// - Units: as written in a unit field; otherwise TorsionBench's name suffixes (_rad, _rad_s,
//   _rpm, _edge_s, time_s) say it. Values are in the file's units after the file's own scaling.
//
// listChannels reads no bulk data: libmatio lists dimensions and classes (v5: element headers;
// v7.3: HDF5 dataspaces); small scalars of structs are read one by one. Char fields of a struct
// need the struct read whole, which is done for structs declaring up to kFullReadLimit bytes;
// larger structs are listed without their text fields (a warning says so). v7.3 variables come
// in HDF5 name order; v7.3 struct arrays (fields of object references into "#refs#", as MATLAB
// writes them) are listed like v5 ones.

#include "../MatSupport.h"
#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFileInfo>
#include <QString>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>

namespace torsion::core {

namespace {

using detail::MatPtr;
using detail::VarPtr;

/// Structs declaring at most this many bytes are read whole while listing (for their text).
constexpr double kFullReadLimit = 32.0 * 1024 * 1024;
/// Char variables longer than this are not read as metadata.
constexpr std::size_t kMaxTextChars = 64 * 1024;

constexpr std::array kDataFields{"data", "Data", "values", "Values", "value",  "Value",
                                 "y",    "Y",    "signal", "Signal", "samples"};
constexpr std::array kTimeFields{"t", "time", "Time", "time_s", "x", "X"};
constexpr std::array kDtFields{"dt",
                               "Dt",
                               "DT",
                               "delta_t",
                               "deltaT",
                               "increment",
                               "Increment",
                               "x_delta",
                               "sample_interval",
                               "sampling_interval",
                               "SampleInterval",
                               "wf_increment"};
constexpr std::array kRateFields{
    "fs",         "Fs",           "FS",           "sample_rate",   "sampleRate", "SampleRate",
    "samplerate", "samplingRate", "SamplingRate", "sampling_rate", "srate",      "rate"};
constexpr std::array kStartFields{"t0",          "T0",        "start",          "Start",
                                  "start_time",  "startTime", "StartTime",      "x_start",
                                  "start_value", "x0",        "wf_start_offset"};
constexpr std::array kUnitFields{"unit", "units", "Unit", "Units", "y_unit", "yunit", "unit_label"};
constexpr std::array kNameFields{"name",         "Name",        "label", "Label",
                                 "channel_name", "ChannelName", "title", "Title"};
constexpr std::array kScaleFields{"scale",  "Scale",        "factor",
                                  "Factor", "scale_factor", "ScaleFactor"};
constexpr std::array kOffsetFields{"offset", "Offset"};
constexpr std::array kMetaStructs{"meta", "Meta", "META", "info", "Info", "header", "Header"};

template <std::size_t N> bool isOneOf(const std::array<const char *, N> &names, std::string_view s)
{
    return std::any_of(names.begin(), names.end(), [&](const char *n) { return s == n; });
}

bool endsWith(std::string_view s, std::string_view suffix)
{
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::size_t countOf(const matvar_t &v)
{
    std::size_t n = 0;
    return detail::matElementCount(v, n) ? n : 0;
}

bool isNumeric(const matvar_t &v)
{
    return detail::matClassElementSize(v.class_type) > 0;
}

bool isRealNumeric(const matvar_t &v)
{
    return isNumeric(v) && !v.isComplex;
}

/// Rows and columns of a 2-D array (false for N-D or missing dimensions).
bool shape2(const matvar_t &v, std::size_t &rows, std::size_t &cols)
{
    if (v.rank != 2 || !v.dims)
        return false;
    rows = v.dims[0];
    cols = v.dims[1];
    return true;
}

bool isVector(const matvar_t &v)
{
    std::size_t r = 0, c = 0;
    return shape2(v, r, c) && (r == 1 || c == 1) && r * c > 1;
}

bool isScalar(const matvar_t &v)
{
    return countOf(v) == 1 && v.rank >= 1 && v.dims;
}

/// What a non-channel array is, for messages: "complex double 50x1", "cell 1x2".
std::string describe(const matvar_t &v)
{
    std::string kind = detail::matClassName(v.class_type);
    if (v.isComplex)
        kind = "complex " + kind;
    if (v.isLogical)
        kind = "logical";
    return kind + " " + detail::matSizeText(v);
}

std::optional<std::string> charValue(const matvar_t &v)
{
    if (v.class_type != MAT_C_CHAR)
        return std::nullopt;
    const std::size_t n = countOf(v);
    if (n == 0)
        return std::string();
    if (n > kMaxTextChars || v.rank != 2 || (v.dims[0] != 1 && v.dims[1] != 1))
        return std::nullopt;
    const std::size_t width = v.data_size > 0 ? static_cast<std::size_t>(v.data_size) : 1;
    if (!v.data || v.nbytes < n * width)
        return std::nullopt;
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
        return std::nullopt;
    }
    return text.trimmed().toStdString();
}

/// Field `name` of element `element` (0-based) of struct `s`; nullptr when there is none. Looks
/// the name up itself: in a corrupt file libmatio can hold a struct with missing field names,
/// which its own Mat_VarGetStructFieldByName dereferences.
matvar_t *structField(matvar_t *s, std::size_t element, const char *name)
{
    if (!s || s->class_type != MAT_C_STRUCT || !s->data)
        return nullptr;
    const unsigned fields = Mat_VarGetNumberOfFields(s);
    char *const *names = Mat_VarGetStructFieldnames(s);
    const std::size_t elements = countOf(*s);
    if (!names || fields == 0 || element >= elements ||
        s->nbytes / sizeof(matvar_t *) < elements * fields)
        return nullptr;
    for (unsigned i = 0; i < fields; ++i)
        if (names[i] && std::strcmp(names[i], name) == 0)
            return static_cast<matvar_t *const *>(s->data)[element * fields + i];
    return nullptr;
}

/// One step from a struct to one of its fields: struct element (0-based) and field name.
struct Step
{
    std::size_t element = 0;
    std::string field;
};

/// How read() finds a listed channel's numbers.
struct Recipe
{
    std::string id;
    std::string top;                   ///< top-level variable
    std::vector<Step> steps;           ///< from the top-level variable to the numeric array
    std::optional<std::size_t> column; ///< 0-based column of a 2-D matrix
    std::size_t rows = 0, cols = 0;    ///< the array's dimensions as listed
    double scale = 1.0;
    double offset = 0.0;
    std::optional<double> dt_s;
    double start_s = 0.0;
};

/// Sampling a group hands down to its members.
struct Context
{
    std::string timeId;
    std::size_t timeLength = 0;
    std::optional<double> dt_s;
    double start_s = 0.0;
    std::string unit;
};

/// A variable or field being classified.
struct Item
{
    matvar_t *var = nullptr;
    std::string id;   ///< MATLAB path
    std::string name; ///< last component
    std::string top;
    std::vector<Step> steps;
};

struct Listing
{
    ChannelCatalogue catalogue;
    std::vector<Recipe> recipes;
    std::map<std::string, std::string> refused; ///< id -> what it is instead of a channel
};

/// TorsionBench's own suffixes when the file states no unit.
void unitFromSuffix(const std::string &name, SourceChannel &c)
{
    if (name == "time_s") {
        c.unit = "s";
        c.guess = QuantityGuess::Time;
    } else if (endsWith(name, "_edge_s")) {
        c.unit = "s";
        c.guess = QuantityGuess::PulseEdgeTimes;
    } else if (endsWith(name, "_rad_s")) {
        c.unit = "rad/s";
    } else if (endsWith(name, "_rpm")) {
        c.unit = "rpm";
    } else if (endsWith(name, "_rad")) {
        c.unit = "rad";
    }
}

class Lister
{
public:
    Lister(mat_t *mat, std::string source, std::uint64_t fileSize)
        : m_mat(mat), m_source(std::move(source)), m_fileSize(fileSize)
    {}

    Listing run()
    {
        std::vector<VarPtr> infos;
        while (true) {
            detail::clearMatioMessage();
            VarPtr v(Mat_VarReadNextInfo(m_mat));
            if (!v)
                break;
            if (!v->name)
                continue;
            detail::checkMatDeclaredSize(*v, m_fileSize, m_source, v->name);
            // MATLAB cannot write two variables of one name, and libmatio reads only the first
            // by name: a later one is not listed.
            const bool duplicate = std::any_of(infos.begin(), infos.end(), [&](const VarPtr &x) {
                return std::strcmp(x->name, v->name) == 0;
            });
            if (duplicate) {
                m_listing.catalogue.warnings.push_back("variable '" + std::string(v->name) +
                                                       "' appears twice: only the first is read");
                continue;
            }
            infos.push_back(std::move(v));
        }
        if (infos.empty())
            throw InputError({m_source, 0, 0, {}},
                             "no variables could be read (empty, truncated or corrupt MAT file)" +
                                 detail::matioDetail());
        // Text lives in char arrays whose data libmatio only reads with the variable: read small
        // structs and char variables whole (after the directory pass: reading moves matio's file
        // position, which Mat_VarReadNextInfo continues from).
        for (VarPtr &v : infos) {
            const bool text = v->class_type == MAT_C_CHAR && countOf(*v) <= kMaxTextChars;
            const bool smallStruct =
                v->class_type == MAT_C_STRUCT && detail::matDeclaredBytes(*v) <= kFullReadLimit;
            if (!text && !smallStruct) {
                if (v->class_type == MAT_C_STRUCT)
                    m_listing.catalogue.warnings.push_back(
                        "struct '" + std::string(v->name) +
                        "' is large: its text fields (names, units) were not read for the "
                        "listing");
                continue;
            }
            const std::string name = v->name;
            detail::clearMatioMessage();
            VarPtr full(Mat_VarRead(m_mat, name.c_str()));
            if (!full)
                throw InputError({m_source, 0, 0, name},
                                 "cannot read variable (truncated or corrupt MAT file)" +
                                     detail::matioDetail());
            v = std::move(full);
        }
        std::vector<Item> items;
        for (const VarPtr &v : infos)
            items.push_back({v.get(), v->name, v->name, v->name, {}});
        listGroup(items, {}, Context{}, true);
        m_infos = std::move(infos);
        return std::move(m_listing);
    }

private:
    // --- small values -----------------------------------------------------------------------

    std::optional<double> scalarValue(matvar_t *v)
    {
        if (!v || !isRealNumeric(*v) || !isScalar(*v))
            return std::nullopt;
        std::vector<double> out;
        const std::size_t elem = detail::matClassElementSize(v->class_type);
        if (v->data) {
            if (v->nbytes < elem || !detail::matToDoubles(v->class_type, v->data, 1, out))
                return std::nullopt;
        } else {
            alignas(8) unsigned char buffer[8] = {};
            detail::clearMatioMessage();
            if (Mat_VarReadDataLinear(m_mat, v, buffer, 0, 1, 1) != 0 ||
                !detail::matToDoubles(v->class_type, buffer, 1, out))
                return std::nullopt;
        }
        if (out.empty() || !std::isfinite(out.front()))
            return std::nullopt;
        return out.front();
    }

    static matvar_t *field(matvar_t *s, std::size_t element, const char *name)
    {
        return structField(s, element, name);
    }

    template <std::size_t N>
    std::optional<double> firstScalar(matvar_t *s, std::size_t e,
                                      const std::array<const char *, N> &names)
    {
        for (const char *n : names)
            if (const auto x = scalarValue(field(s, e, n)))
                return x;
        return std::nullopt;
    }

    template <std::size_t N>
    std::optional<std::string> firstText(matvar_t *s, std::size_t e,
                                         const std::array<const char *, N> &names)
    {
        for (const char *n : names)
            if (matvar_t *f = field(s, e, n))
                if (const auto t = charValue(*f))
                    return t;
        return std::nullopt;
    }

    static std::vector<std::string> fieldNames(matvar_t *s)
    {
        std::vector<std::string> out;
        const unsigned n = Mat_VarGetNumberOfFields(s);
        char *const *names = Mat_VarGetStructFieldnames(s);
        for (unsigned i = 0; names && i < n; ++i)
            out.emplace_back(names[i] ? names[i] : "");
        return out;
    }

    /// Sampling stated by the fields of struct element `e`: nullopt dt when none.
    void samplingOf(matvar_t *s, std::size_t e, Context &ctx)
    {
        if (const auto dt = firstScalar(s, e, kDtFields); dt && *dt > 0.0) {
            ctx.dt_s = *dt;
        } else if (const auto fs = firstScalar(s, e, kRateFields); fs && *fs > 0.0) {
            ctx.dt_s = 1.0 / *fs;
        }
        if (const auto t0 = firstScalar(s, e, kStartFields))
            ctx.start_s = *t0;
    }

    // --- classification ---------------------------------------------------------------------

    void refuse(const Item &item, const std::string &what)
    {
        m_listing.refused[item.id] = what;
        m_listing.catalogue.warnings.push_back("'" + item.id + "' is not a channel: " + what);
    }

    Item child(const Item &parent, std::size_t element, const std::string &fieldName,
               const std::string &id)
    {
        Item c;
        c.var = field(parent.var, element, fieldName.c_str());
        c.id = id;
        c.name = fieldName;
        c.top = parent.top;
        c.steps = parent.steps;
        c.steps.push_back({element, fieldName});
        return c;
    }

    /// The data array of a channel struct element: the item to read, or nullopt when `s(e)` is
    /// not a channel struct. `testlab` is set for a y_values struct.
    std::optional<Item> dataOf(const Item &s, std::size_t e, const std::string &path, bool &testlab)
    {
        testlab = false;
        for (const char *n : kDataFields) {
            matvar_t *f = field(s.var, e, n);
            if (f && isNumeric(*f) && countOf(*f) > 1)
                return child(s, e, n, path);
        }
        matvar_t *y = field(s.var, 0 + e, "y_values");
        if (y && y->class_type == MAT_C_STRUCT && countOf(*y) == 1) {
            matvar_t *values = field(y, 0, "values");
            if (values && isNumeric(*values) && countOf(*values) > 1) {
                testlab = true;
                Item yi = child(s, e, "y_values", path);
                return child(yi, 0, "values", path);
            }
        }
        return std::nullopt;
    }

    void listGroup(const std::vector<Item> &members, const std::string &group, Context ctx,
                   bool topLevel)
    {
        // Scalars that sample the group's vectors, the group's unit, and its time vector.
        Context own = ctx;
        for (const Item &m : members) {
            if (!m.var)
                continue;
            if (isOneOf(kDtFields, m.name) || isOneOf(kRateFields, m.name) ||
                isOneOf(kStartFields, m.name)) {
                if (const auto x = scalarValue(m.var)) {
                    if (isOneOf(kDtFields, m.name) && *x > 0.0)
                        own.dt_s = *x;
                    else if (isOneOf(kRateFields, m.name) && *x > 0.0 && !own.dt_s)
                        own.dt_s = 1.0 / *x;
                    else if (isOneOf(kStartFields, m.name))
                        own.start_s = *x;
                }
            }
            if (isOneOf(kUnitFields, m.name))
                if (const auto u = charValue(*m.var))
                    own.unit = *u;
        }
        bool haveTime = false;
        for (const Item &m : members) {
            if (!haveTime && m.var && isOneOf(kTimeFields, m.name) && isRealNumeric(*m.var) &&
                isVector(*m.var)) {
                own.timeId = m.id;
                own.timeLength = countOf(*m.var);
                haveTime = true;
            }
        }
        for (const Item &m : members)
            listItem(m, group, own, topLevel);
    }

    void listItem(const Item &m, const std::string &group, const Context &ctx, bool topLevel)
    {
        matvar_t *v = m.var;
        if (!v)
            return;
        if (v->class_type == MAT_C_STRUCT) {
            listStruct(m, group, ctx, topLevel);
            return;
        }
        if (v->class_type == MAT_C_CHAR) {
            if (const auto t = charValue(*v))
                m_listing.catalogue.metadata.push_back({m.id, *t});
            m_listing.refused[m.id] = "expected a real numeric vector or matrix, found a " +
                                      describe(*v) + " (text: listed as metadata)";
            return;
        }
        if (v->class_type == MAT_C_SPARSE) {
            refuse(m, "expected a real numeric vector or matrix, found a sparse " +
                          detail::matSizeText(*v) + " matrix");
            return;
        }
        if (!isNumeric(*v)) {
            refuse(m, "expected a real numeric vector or matrix, found a " + describe(*v));
            return;
        }
        if (v->isComplex) {
            refuse(m, "expected a real numeric vector or matrix, found " + describe(*v) +
                          " (complex data)");
            return;
        }
        const std::size_t n = countOf(*v);
        if (n == 0) {
            refuse(m, "empty " + describe(*v));
            return;
        }
        if (n == 1) {
            if (const auto x = scalarValue(v))
                m_listing.catalogue.metadata.push_back({m.id, detail::formatDouble(*x)});
            return;
        }
        std::size_t rows = 0, cols = 0;
        if (!shape2(*v, rows, cols)) {
            refuse(m, "expected a vector or 2-D matrix, found a " + describe(*v) + " array");
            return;
        }
        const bool time = m.id == ctx.timeId;
        SourceChannel c;
        c.group = group;
        c.name = m.name;
        c.unit = ctx.unit;
        if (time) {
            c.unit.clear();
            c.guess = QuantityGuess::Time;
        }
        if (c.unit.empty())
            unitFromSuffix(m.name, c);
        if (!time && c.guess == QuantityGuess::Unknown)
            c.guess = guessFromUnit(c.unit);
        Recipe r;
        r.top = m.top;
        r.steps = m.steps;
        addArray(m.id, rows, cols, c, r, time ? Context{} : ctx);
    }

    /// Adds one channel for a vector, one per column for a matrix.
    void addArray(const std::string &id, std::size_t rows, std::size_t cols,
                  const SourceChannel &proto, const Recipe &recipe, const Context &ctx)
    {
        const bool vector = rows == 1 || cols == 1;
        const std::size_t samples = vector ? rows * cols : rows;
        const std::size_t columns = vector ? 1 : cols;
        for (std::size_t j = 0; j < columns; ++j) {
            SourceChannel c = proto;
            Recipe r = recipe;
            c.id = vector ? id : id + "(:," + std::to_string(j + 1) + ")";
            if (!vector) {
                c.name = proto.name + "(:," + std::to_string(j + 1) + ")";
                r.column = j;
            }
            r.id = c.id;
            r.rows = rows;
            r.cols = cols;
            c.samples = static_cast<std::int64_t>(samples);
            if (ctx.dt_s) {
                c.dt_s = ctx.dt_s;
                c.start_s = ctx.start_s;
            } else if (!ctx.timeId.empty() && ctx.timeLength == samples && ctx.timeId != c.id) {
                c.timeChannel = ctx.timeId;
            }
            r.dt_s = c.dt_s;
            r.start_s = c.start_s;
            m_listing.catalogue.channels.push_back(std::move(c));
            m_listing.recipes.push_back(std::move(r));
        }
    }

    void listStruct(const Item &m, const std::string &group, const Context &ctx, bool topLevel)
    {
        matvar_t *s = m.var;
        const std::size_t n = countOf(*s);
        if (n == 0)
            return;
        if (topLevel && n == 1 && isOneOf(kMetaStructs, m.name) && metadataStruct(s))
            return;
        if (!s->data) {
            m_listing.refused[m.id] = "a struct whose fields could not be listed";
            return;
        }
        for (std::size_t e = 0; e < n; ++e) {
            const std::string path = n == 1 ? m.id : m.id + "(" + std::to_string(e + 1) + ")";
            const std::string memberGroup = n == 1 ? group : m.id;
            bool testlab = false;
            if (const auto data = dataOf(m, e, path, testlab)) {
                channelStruct(m, e, path, *data, testlab, memberGroup, ctx);
                continue;
            }
            std::vector<Item> members;
            for (const std::string &f : fieldNames(s))
                if (!f.empty())
                    members.push_back(child(m, e, f, path + "." + f));
            listGroup(members, path, ctx, false);
        }
    }

    /// A meta/info/header struct of char rows and real scalars: file metadata. False (nothing
    /// added) when some field is anything else.
    bool metadataStruct(matvar_t *s)
    {
        if (!s->data)
            return false;
        std::vector<SourceProperty> entries;
        for (const std::string &f : fieldNames(s)) {
            matvar_t *v = field(s, 0, f.c_str());
            if (!v || f.empty())
                return false;
            if (const auto t = charValue(*v))
                entries.push_back({f, *t});
            else if (const auto x = scalarValue(v))
                entries.push_back({f, detail::formatDouble(*x)});
            else
                return false;
        }
        for (SourceProperty &p : entries)
            m_listing.catalogue.metadata.push_back(std::move(p));
        return true;
    }

    void channelStruct(const Item &s, std::size_t e, const std::string &path, const Item &data,
                       bool testlab, const std::string &group, const Context &outer)
    {
        matvar_t *d = data.var;
        if (d->isComplex || d->class_type == MAT_C_SPARSE) {
            refuse({d, path, path, s.top, data.steps},
                   "expected real numeric data, found " + describe(*d));
            return;
        }
        std::size_t rows = 0, cols = 0;
        if (!shape2(*d, rows, cols)) {
            refuse({d, path, path, s.top, data.steps},
                   "expected a vector or 2-D matrix of data, found a " + describe(*d) + " array");
            return;
        }
        const std::size_t samples = rows == 1 || cols == 1 ? rows * cols : rows;

        SourceChannel c;
        c.group = group;
        const std::size_t dot = path.find_last_of('.');
        c.name = dot == std::string::npos ? path : path.substr(dot + 1);
        Recipe r;
        r.top = s.top;
        r.steps = data.steps;
        r.scale = firstScalar(s.var, e, kScaleFields).value_or(1.0);
        r.offset = firstScalar(s.var, e, kOffsetFields).value_or(0.0);

        // Sampling: own fields, then a Testlab abscissa, then an own time vector, then the
        // enclosing group's.
        Context ctx;
        samplingOf(s.var, e, ctx);
        matvar_t *xValues = field(s.var, e, "x_values");
        if (xValues && (xValues->class_type != MAT_C_STRUCT || countOf(*xValues) != 1))
            xValues = nullptr;
        bool xIsTime = false;
        if (!ctx.dt_s && xValues) {
            const auto xLabel = firstText(field(xValues, 0, "quantity"), 0, kLabelOnly);
            if (!xLabel || xLabel->empty() || *xLabel == "s") {
                xIsTime = true;
                samplingOf(xValues, 0, ctx);
            } else {
                c.properties.push_back({"x_unit", *xLabel});
                m_listing.catalogue.warnings.push_back(
                    "'" + path + "' has a '" + *xLabel +
                    "' abscissa (x_values), not a time base: no sample interval");
            }
        }
        if (!ctx.dt_s) {
            // An own time vector: a time-named field, or a Testlab abscissa given as values.
            struct Candidate
            {
                matvar_t *var;
                std::vector<Step> steps;
                std::string id;
                std::string name;
            };
            std::vector<Candidate> candidates;
            for (const char *t : kTimeFields) {
                std::vector<Step> st = s.steps;
                st.push_back({e, t});
                candidates.push_back({field(s.var, e, t), std::move(st), path + "." + t, t});
            }
            if (xIsTime && xValues) {
                std::vector<Step> st = s.steps;
                st.push_back({e, "x_values"});
                st.push_back({0, "values"});
                candidates.push_back({field(xValues, 0, "values"), std::move(st),
                                      path + ".x_values.values", "x_values"});
            }
            for (Candidate &cand : candidates) {
                matvar_t *tv = cand.var;
                if (!tv || !isRealNumeric(*tv) || !isVector(*tv) || countOf(*tv) != samples)
                    continue;
                SourceChannel tc;
                tc.id = cand.id;
                tc.group = group;
                tc.name = cand.name;
                tc.samples = static_cast<std::int64_t>(samples);
                tc.guess = QuantityGuess::Time;
                Recipe tr;
                tr.id = cand.id;
                tr.top = s.top;
                tr.steps = std::move(cand.steps);
                tr.rows = tv->dims[0];
                tr.cols = tv->dims[1];
                m_listing.catalogue.channels.push_back(std::move(tc));
                m_listing.recipes.push_back(std::move(tr));
                ctx.timeId = cand.id;
                ctx.timeLength = samples;
                break;
            }
        }
        if (!ctx.dt_s && ctx.timeId.empty()) {
            ctx.dt_s = outer.dt_s;
            ctx.start_s = outer.start_s;
            ctx.timeId = outer.timeId;
            ctx.timeLength = outer.timeLength;
        }

        // Unit and name.
        if (const auto u = firstText(s.var, e, kUnitFields))
            c.unit = *u;
        if (c.unit.empty() && testlab) {
            matvar_t *y = field(s.var, e, "y_values");
            if (const auto l = firstText(field(y, 0, "quantity"), 0, kLabelOnly))
                c.unit = *l;
            else if (const auto u = firstText(y, 0, kUnitFields))
                c.unit = *u;
        }
        if (c.unit.empty())
            c.unit = outer.unit;
        if (c.unit.empty())
            unitFromSuffix(c.name, c);
        if (c.guess == QuantityGuess::Unknown)
            c.guess = guessFromUnit(c.unit);
        if (const auto nm = firstText(s.var, e, kNameFields); nm && !nm->empty())
            c.name = *nm;
        else if (const auto fr = firstText(field(s.var, e, "function_record"), 0, kNameOnly);
                 fr && !fr->empty())
            c.name = *fr;

        // Every other char / real scalar field (and those of 1x1 sub-structs) is a property.
        for (const std::string &f : fieldNames(s.var)) {
            matvar_t *v = field(s.var, e, f.c_str());
            if (!v || f == data.steps.back().field || f == "y_values" || f == "x_values")
                continue;
            addProperty(c.properties, f, v);
            if (v->class_type == MAT_C_STRUCT && countOf(*v) == 1 && v->data)
                for (const std::string &g : fieldNames(v))
                    if (matvar_t *w = field(v, 0, g.c_str()))
                        addProperty(c.properties, f + "." + g, w);
        }
        addArray(path, rows, cols, c, r, ctx);
    }

    void addProperty(std::vector<SourceProperty> &props, const std::string &key, matvar_t *v)
    {
        if (const auto t = charValue(*v))
            props.push_back({key, *t});
        else if (const auto x = scalarValue(v))
            props.push_back({key, detail::formatDouble(*x)});
    }

    static constexpr std::array kLabelOnly{"label"};
    static constexpr std::array kNameOnly{"name"};

    mat_t *m_mat;
    std::string m_source;
    std::uint64_t m_fileSize;
    Listing m_listing;
    std::vector<VarPtr> m_infos;
};

Listing listFile(mat_t *mat, const QString &path)
{
    const std::string source = path.toStdString();
    Listing l = Lister(mat, source, static_cast<std::uint64_t>(QFileInfo(path).size())).run();
    l.catalogue.reader = "mat";
    l.catalogue.file = source;
    return l;
}

class MatRegistryReader final : public RunReader
{
public:
    std::string name() const override { return "mat"; }
    std::string displayName() const override { return "MATLAB .mat (v5, v7.3)"; }
    std::vector<std::string> extensions() const override { return {"mat"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        const auto *b = reinterpret_cast<const unsigned char *>(head.data());
        const std::string_view text(reinterpret_cast<const char *>(head.data()), head.size());
        const bool matlabText = text.substr(0, 10) == "MATLAB 5.0" ||
                                text.substr(0, 10) == "MATLAB 7.3" ||
                                text.substr(0, 7) == "MATLAB ";
        if (head.size() >= 128) {
            const bool little = b[126] == 'I' && b[127] == 'M';
            const bool big = b[126] == 'M' && b[127] == 'I';
            const unsigned version = little ? unsigned(b[124]) | unsigned(b[125]) << 8
                                            : unsigned(b[125]) | unsigned(b[124]) << 8;
            if ((little || big) && (version == 0x0100 || version == 0x0200))
                return matlabText ? 100 : 80;
        }
        if (matlabText && text.find("MAT-file") != std::string_view::npos)
            return 60; // a MAT header cut short: listChannels says what is wrong
        const bool matExt =
            fileName.size() > 4 && (fileName.substr(fileName.size() - 4) == ".mat" ||
                                    fileName.substr(fileName.size() - 4) == ".MAT");
        return matExt ? 20 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &) const override
    {
        const MatPtr mat = detail::openMatChecked(path, path.toStdString(), false);
        return listFile(mat.get(), path).catalogue;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &) const override
    {
        const std::string source = path.toStdString();
        const MatPtr mat = detail::openMatChecked(path, source, true);
        const Listing listing = listFile(mat.get(), path);
        std::vector<const Recipe *> wanted;
        if (ids.empty()) {
            for (const Recipe &r : listing.recipes)
                wanted.push_back(&r);
        }
        for (const std::string &id : ids) {
            const auto it = std::find_if(listing.recipes.begin(), listing.recipes.end(),
                                         [&](const Recipe &r) { return r.id == id; });
            if (it != listing.recipes.end()) {
                wanted.push_back(&*it);
                continue;
            }
            if (const auto bad = listing.refused.find(id); bad != listing.refused.end())
                throw InputError({source, 0, 0, id},
                                 "variable '" + id +
                                     "' cannot be read as a channel: " + bad->second);
            std::string known;
            for (std::size_t k = 0; k < listing.recipes.size() && k < 12; ++k)
                known += (k ? ", " : "") + listing.recipes[k].id;
            throw InputError({source, 0, 0, id},
                             "no channel '" + id + "' in this file (" +
                                 (known.empty() ? "it has none" : "channels: " + known) + ")");
        }
        // Each top-level variable is read once, whole (libmatio checks its sizes as it reads).
        std::map<std::string, VarPtr> vars;
        std::vector<ChannelData> out;
        out.reserve(wanted.size());
        for (const Recipe *r : wanted) {
            auto it = vars.find(r->top);
            if (it == vars.end()) {
                detail::clearMatioMessage();
                VarPtr v(Mat_VarRead(mat.get(), r->top.c_str()));
                if (!v)
                    throw InputError({source, 0, 0, r->top},
                                     "cannot read variable (truncated or corrupt MAT file)" +
                                         detail::matioDetail());
                it = vars.emplace(r->top, std::move(v)).first;
            }
            out.push_back(extract(source, *r, it->second.get()));
        }
        return out;
    }

    bool isNative() const override { return true; }
    Run readNative(const QString &path) const override { return readRunMat(path); }

    bool nativeApplies(const QString &path) const override
    {
        try {
            const MatPtr mat = detail::openMatChecked(path, path.toStdString(), false);
            bool time = false, sampled = false, edges = false;
            while (true) {
                VarPtr v(Mat_VarReadNextInfo(mat.get()));
                if (!v)
                    break;
                if (!v->name || !isNumeric(*v))
                    continue;
                const std::string n = v->name;
                time = time || n == "time_s";
                edges = edges || endsWith(n, "_edge_s");
                sampled =
                    sampled || endsWith(n, "_rad") || endsWith(n, "_rad_s") || endsWith(n, "_rpm");
            }
            return (time && sampled) || edges;
        } catch (const InputError &) {
            return false;
        }
    }

private:
    static ChannelData extract(const std::string &source, const Recipe &r, matvar_t *top)
    {
        matvar_t *v = top;
        for (const Step &s : r.steps)
            v = structField(v, s.element, s.field.c_str());
        const auto fail = [&](const std::string &what) {
            throw InputError({source, 0, 0, r.id}, "variable '" + r.id + "': " + what);
        };
        if (!v)
            fail("not found when read (the file changed, or it is corrupt)");
        if (!isRealNumeric(*v) || v->class_type == MAT_C_SPARSE)
            fail("expected a real numeric vector or matrix, found a " + describe(*v));
        std::size_t rows = 0, cols = 0;
        if (!shape2(*v, rows, cols))
            fail("expected a vector or 2-D matrix, found a " + describe(*v) + " array");
        if (rows != r.rows || cols != r.cols)
            fail("read as " + detail::matSizeText(*v) + " but listed as " + std::to_string(r.rows) +
                 "x" + std::to_string(r.cols) + " (corrupt MAT file)");
        const std::size_t n = countOf(*v);
        const std::size_t elem = detail::matClassElementSize(v->class_type);
        if (!v->data || v->nbytes < n * elem)
            fail("data missing or shorter than its " + detail::matSizeText(*v) +
                 " size (truncated or corrupt MAT file)" + detail::matioDetail());
        ChannelData d;
        d.id = r.id;
        d.dt_s = r.dt_s;
        d.start_s = r.start_s;
        const auto *bytes = static_cast<const unsigned char *>(v->data);
        bool ok = false;
        if (r.column) {
            if (*r.column >= cols)
                fail("column " + std::to_string(*r.column + 1) + " of a " +
                     detail::matSizeText(*v) + " matrix does not exist");
            ok = detail::matToDoubles(v->class_type, bytes + *r.column * rows * elem, rows,
                                      d.values);
        } else {
            ok = detail::matToDoubles(v->class_type, bytes, n, d.values);
        }
        if (!ok)
            fail("unsupported class " + detail::matClassName(v->class_type));
        for (std::size_t i = 0; i < d.values.size(); ++i) {
            double &x = d.values[i];
            if (r.scale != 1.0 || r.offset != 0.0)
                x = x * r.scale + r.offset;
            if (!std::isfinite(x))
                fail("element " + std::to_string(i + 1) +
                     " is NaN or Inf: expected finite numbers");
        }
        return d;
    }
};

} // namespace

std::unique_ptr<RunReader> makeMatReader()
{
    return std::make_unique<MatRegistryReader>();
}

} // namespace torsion::core
