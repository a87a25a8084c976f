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

#include "MatListing.h"

#include "../MatSupport.h"
#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>

#include <QFileInfo>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>

namespace torsion::core {

namespace {

using detail::MatPtr;
using detail::VarPtr;
using namespace mat;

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
