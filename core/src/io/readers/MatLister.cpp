// The listing of a .mat file: variables, channel structs, groups, struct arrays, time vectors
// and metadata, with the recipe read() follows to each channel (MatListing.h; rules in
// MatReader.cpp).

#include "MatListing.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFileInfo>

#include <cmath>
#include <cstring>
#include <set>

namespace torsion::core::mat {

namespace {

using detail::MatPtr;
using detail::VarPtr;

/// Structs declaring at most this many bytes are read whole while listing (for their text).
constexpr double kFullReadLimit = 32.0 * 1024 * 1024;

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

    /// Sampling stated by the fields of struct element `e` (at `where`, for the warning about a
    /// field that states no usable interval): nullopt dt when none.
    void samplingOf(matvar_t *s, std::size_t e, const std::string &where, Context &ctx)
    {
        const auto dt = firstScalar(s, e, kDtFields);
        const auto fs = firstScalar(s, e, kRateFields);
        if (dt)
            ctx.dt_s = sampleIntervalFrom(*dt, false);
        if (!ctx.dt_s && fs)
            ctx.dt_s = sampleIntervalFrom(*fs, true);
        if (!ctx.dt_s && (dt || fs))
            warnNoInterval(where, dt ? *dt : *fs, dt.has_value());
        if (const auto t0 = firstScalar(s, e, kStartFields))
            ctx.start_s = *t0;
    }

    void warnNoInterval(const std::string &where, double value, bool interval)
    {
        const std::string v = detail::formatDouble(value);
        m_listing.catalogue.warnings.push_back(
            "'" + where + "': " +
            (interval ? "sample interval " + v + " s is not positive and finite"
                      : "sample rate " + v + " Hz gives no positive, finite sample interval") +
            "; no time base taken from it");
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
            const bool interval = isOneOf(kDtFields, m.name);
            const bool rate = isOneOf(kRateFields, m.name);
            if (interval || rate || isOneOf(kStartFields, m.name)) {
                if (const auto x = scalarValue(m.var)) {
                    if (interval || rate) {
                        const auto dt = sampleIntervalFrom(*x, rate);
                        if (!dt)
                            warnNoInterval(m.id, *x, interval);
                        else if (interval || !own.dt_s)
                            own.dt_s = dt;
                    } else {
                        own.start_s = *x;
                    }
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
        samplingOf(s.var, e, path, ctx);
        matvar_t *xValues = field(s.var, e, "x_values");
        if (xValues && (xValues->class_type != MAT_C_STRUCT || countOf(*xValues) != 1))
            xValues = nullptr;
        bool xIsTime = false;
        if (!ctx.dt_s && xValues) {
            const auto xLabel = firstText(field(xValues, 0, "quantity"), 0, kLabelOnly);
            if (!xLabel || xLabel->empty() || *xLabel == "s") {
                xIsTime = true;
                samplingOf(xValues, 0, path + ".x_values", ctx);
            } else {
                c.properties.push_back({"x_unit", *xLabel});
                m_listing.catalogue.warnings.push_back(
                    "'" + path + "' has a '" + *xLabel +
                    "' abscissa (x_values), not a time base: no sample interval");
            }
        }
        if (!ctx.dt_s)
            ownTimeVector(s, e, path, group, xIsTime ? xValues : nullptr, samples, ctx);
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

    /// An own time vector of channel struct element `s(e)` of `samples` values: a time-named
    /// field, or a Testlab abscissa given as values (`xValues`, when it is a time). Listed as a
    /// Time channel and set as `ctx`'s time base.
    void ownTimeVector(const Item &s, std::size_t e, const std::string &path,
                       const std::string &group, matvar_t *xValues, std::size_t samples,
                       Context &ctx)
    {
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
        if (xValues) {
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

} // namespace

Listing listFile(mat_t *mat, const QString &path)
{
    const std::string source = path.toStdString();
    Listing l = Lister(mat, source, static_cast<std::uint64_t>(QFileInfo(path).size())).run();
    l.catalogue.reader = "mat";
    l.catalogue.file = source;
    return l;
}

} // namespace torsion::core::mat
