// HDF5 files behind the registry, read through the libhdf5 C API.
//
// Listing: every object reachable by hard links from the root is visited once (H5Ovisit, which
// also stops at cycles; soft and external links are not followed, so no other file is opened).
//  - a 1-D integer or floating-point dataset is one channel, id = its full path ("/run/casing");
//  - a 2-D numeric dataset of shape [rows, cols] gives one channel per column when rows >= cols
//    (id "/path[:,j]", j from 0: the usual C-order "samples x channels" layout of h5py and
//    pandas), else one channel per row (id "/path[i,:]": MATLAB/Fortran column-major writers
//    store samples x channels transposed). Reader option "matrix_channels" = "columns" | "rows"
//    overrides the guess ("auto", the default);
//  - a scalar numeric or string dataset is file metadata (key = its path);
//  - anything else (strings, compound, enum - h5py booleans -, references, rank > 2, virtual or
//    external storage, a filter this libhdf5 lacks) is skipped with a catalogue warning and
//    refused with a clear InputError when requested.
// Attributes: of the root -> file metadata; of a dataset -> channel properties by name; of the
// groups above a dataset (root excluded) -> channel properties "<group path>@<name>". Numbers in
// shortest round-trip form, strings as written; arrays of up to 16 values in full ("[1, 2.5]"),
// longer ones as "[first, second, third, ..., last] (N values)".
// unit: the dataset attribute unit / units / unit_string (any case); a string array with one
// entry per channel of a 2-D dataset gives each column (row) its own unit.
// dt_s: the first of dt, dt_s, wf_increment, sample_interval, sampling_interval [s], or 1 / the
// first of sampling_rate, sample_rate, fs, sampling_frequency [Hz], looked up on the dataset,
// then on each group above it up to the root. start_s: t0 / t0_s / wf_start_offset [s], same
// lookup. Values are taken to be in seconds / hertz (the attributes carry no unit of their own).
// Time: a 1-D numeric dataset named time_s, time, Time or t is a Time channel; its siblings in
// the same group with the same number of samples and no dt_s get timeChannel = its id.
// Reading: H5Dread with conversion to native double (any integer or float type, either byte
// order): 1-D whole, table rows by one hyperslab each, table columns in one pass over blocks of
// rows aligned to the chunk rows; the declared size is checked against the file first (a deflate
// stream cannot expand more than ~1032:1). Non-finite values are an InputError naming the dataset
// and the index. libhdf5's own error printing is switched off around every call; its error stack
// becomes the InputError message. Thread-safe: libhdf5 is called under its own lock (thread-safe
// build) or under this reader's mutex.

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/Units.h>

#include <QFile>
#include <QFileInfo>

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace torsion::core {

namespace {

using detail::formatDouble;

/// Owns one libhdf5 identifier.
class Hid
{
public:
    using Closer = herr_t (*)(hid_t);
    Hid() = default;
    Hid(hid_t id, Closer closer) : m_id(id), m_close(closer) {}
    Hid(const Hid &) = delete;
    Hid &operator=(const Hid &) = delete;
    Hid(Hid &&o) noexcept : m_id(std::exchange(o.m_id, H5I_INVALID_HID)), m_close(o.m_close) {}
    Hid &operator=(Hid &&o) noexcept
    {
        if (this != &o) {
            reset();
            m_id = std::exchange(o.m_id, H5I_INVALID_HID);
            m_close = o.m_close;
        }
        return *this;
    }
    ~Hid() { reset(); }
    [[nodiscard]] hid_t get() const noexcept { return m_id; }
    [[nodiscard]] bool valid() const noexcept { return m_id >= 0; }

private:
    void reset() noexcept
    {
        if (m_id >= 0 && m_close)
            m_close(m_id);
        m_id = H5I_INVALID_HID;
    }
    hid_t m_id = H5I_INVALID_HID;
    Closer m_close = nullptr;
};

/// Held around every use of libhdf5 by this reader: serialises the calls when the library was
/// built without its own thread-safety (Debian's is thread-safe: H5_HAVE_THREADSAFE), and
/// switches libhdf5's automatic error printing off for this thread, restoring it at the end.
class LibraryCall
{
public:
    LibraryCall()
    {
        H5Eget_auto2(H5E_DEFAULT, &m_func, &m_data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    LibraryCall(const LibraryCall &) = delete;
    LibraryCall &operator=(const LibraryCall &) = delete;
    ~LibraryCall() { H5Eset_auto2(H5E_DEFAULT, m_func, m_data); }

private:
#ifndef H5_HAVE_THREADSAFE
    static std::mutex &mutex()
    {
        static std::mutex m;
        return m;
    }
    std::lock_guard<std::mutex> m_lock{mutex()};
#endif
    H5E_auto2_t m_func = nullptr;
    void *m_data = nullptr;
};

herr_t collectError(unsigned, const H5E_error2_t *e, void *data)
{
    auto *parts = static_cast<std::vector<std::string> *>(data);
    std::string text = e->desc ? e->desc : "";
    if (text.empty()) {
        char minor[128] = {};
        if (H5Eget_msg(e->min_num, nullptr, minor, sizeof minor) > 0)
            text = minor;
    }
    if (!text.empty() && std::find(parts->begin(), parts->end(), text) == parts->end())
        parts->push_back(std::move(text));
    return 0;
}

/// The current libhdf5 error stack as one line (outermost call first), and clears it.
std::string errorStackText()
{
    std::vector<std::string> parts;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collectError, &parts);
    H5Eclear2(H5E_DEFAULT);
    if (parts.empty())
        return "libhdf5 reported no details";
    std::string text;
    for (std::size_t i = 0; i < parts.size() && i < 6; ++i)
        text += (i ? "; " : "") + parts[i];
    return text;
}

[[noreturn]] void fail(const std::string &file, const std::string &field,
                       const std::string &message)
{
    throw InputError({file, 0, 0, field}, message);
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// --- values of attributes and scalar datasets -------------------------------------------------

/// One attribute (or scalar dataset) value, as text and, when it is one number, as a number.
struct Value
{
    std::string text;
    std::optional<double> number;     ///< set for a single finite number
    std::vector<std::string> strings; ///< the elements of a string value
};

constexpr hssize_t kMaxValueElements = 1 << 16;
constexpr std::size_t kShownElements = 16;

std::string classText(H5T_class_t cls)
{
    switch (cls) {
    case H5T_INTEGER:
        return "integer";
    case H5T_FLOAT:
        return "floating-point";
    case H5T_STRING:
        return "string";
    case H5T_COMPOUND:
        return "compound";
    case H5T_ENUM:
        return "enum";
    case H5T_REFERENCE:
        return "reference";
    case H5T_OPAQUE:
        return "opaque";
    case H5T_VLEN:
        return "variable-length";
    case H5T_ARRAY:
        return "array";
    case H5T_BITFIELD:
        return "bitfield";
    case H5T_TIME:
        return "time";
    default:
        return "unknown-class";
    }
}

std::string joined(const std::vector<std::string> &items, hssize_t total)
{
    if (items.size() == 1 && total == 1)
        return items.front();
    std::string s = "[";
    if (items.size() <= kShownElements) {
        for (std::size_t i = 0; i < items.size(); ++i)
            s += (i ? ", " : "") + items[i];
        return s + "]";
    }
    for (std::size_t i = 0; i < 3; ++i)
        s += items[i] + ", ";
    return s + "..., " + items.back() + "] (" + std::to_string(total) + " values)";
}

/// Reads a value of `type` and `space` through `read(memType, buffer)` (H5Aread or H5Dread).
template <class ReadFn> Value readValue(hid_t type, hid_t space, ReadFn read)
{
    Value v;
    const H5T_class_t cls = H5Tget_class(type);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n < 0)
        return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
    if (n == 0)
        return {"[]", std::nullopt, {}};
    if (cls == H5T_INTEGER || cls == H5T_FLOAT) {
        if (n > kMaxValueElements)
            return {"(" + std::to_string(n) + " values, not shown)", std::nullopt, {}};
        std::vector<std::string> items;
        std::vector<double> d(static_cast<std::size_t>(n));
        if (read(H5T_NATIVE_DOUBLE, d.data()) < 0)
            return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
        if (cls == H5T_INTEGER) {
            // Integers as integers: a 64-bit id must not come out rounded through a double.
            const bool isSigned = H5Tget_sign(type) != H5T_SGN_NONE;
            if (isSigned) {
                std::vector<long long> i(static_cast<std::size_t>(n));
                if (read(H5T_NATIVE_LLONG, i.data()) < 0)
                    return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
                for (long long x : i)
                    items.push_back(std::to_string(x));
            } else {
                std::vector<unsigned long long> u(static_cast<std::size_t>(n));
                if (read(H5T_NATIVE_ULLONG, u.data()) < 0)
                    return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
                for (unsigned long long x : u)
                    items.push_back(std::to_string(x));
            }
        } else {
            for (double x : d)
                items.push_back(std::isfinite(x)
                                    ? formatDouble(x)
                                    : (std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf")));
        }
        if (n == 1 && std::isfinite(d[0]))
            v.number = d[0];
        v.text = joined(items, n);
        return v;
    }
    if (cls == H5T_STRING) {
        const htri_t variable = H5Tis_variable_str(type);
        Hid memType(H5Tcopy(H5T_C_S1), H5Tclose);
        if (variable < 0 || !memType.valid())
            return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
        H5Tset_cset(memType.get(), H5Tget_cset(type));
        if (variable > 0) {
            if (n > kMaxValueElements)
                return {"(" + std::to_string(n) + " strings, not shown)", std::nullopt, {}};
            H5Tset_size(memType.get(), H5T_VARIABLE);
            std::vector<char *> ptrs(static_cast<std::size_t>(n), nullptr);
            if (read(memType.get(), ptrs.data()) < 0)
                return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
            for (char *p : ptrs)
                v.strings.emplace_back(p ? p : "");
#if H5_VERSION_GE(1, 12, 0)
            H5Treclaim(memType.get(), space, H5P_DEFAULT, ptrs.data());
#else
            H5Dvlen_reclaim(memType.get(), space, H5P_DEFAULT, ptrs.data());
#endif
        } else {
            const std::size_t size = H5Tget_size(type);
            if (size == 0 || static_cast<double>(size) * static_cast<double>(n) > 1 << 20)
                return {"(" + std::to_string(n) + " strings, not shown)", std::nullopt, {}};
            H5Tset_size(memType.get(), size);
            H5Tset_strpad(memType.get(), H5T_STR_NULLPAD);
            std::vector<char> buffer(size * static_cast<std::size_t>(n), '\0');
            if (read(memType.get(), buffer.data()) < 0)
                return {"(unreadable: " + errorStackText() + ")", std::nullopt, {}};
            const bool spacePad = H5Tget_strpad(type) == H5T_STR_SPACEPAD;
            for (hssize_t k = 0; k < n; ++k) {
                const char *p = buffer.data() + static_cast<std::size_t>(k) * size;
                std::string s(p, strnlen(p, size));
                if (spacePad)
                    while (!s.empty() && s.back() == ' ')
                        s.pop_back();
                v.strings.push_back(std::move(s));
            }
        }
        v.text = joined(v.strings, n);
        return v;
    }
    return {"(" + classText(cls) + " value, not shown)", std::nullopt, {}};
}

struct Attribute
{
    std::string name;
    Value value;
};

struct AttributeWalk
{
    std::vector<Attribute> attributes;
    std::vector<std::string> problems;
};

herr_t collectAttribute(hid_t loc, const char *name, const H5A_info_t *, void *data)
{
    auto *walk = static_cast<AttributeWalk *>(data);
    try {
        Hid attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
        if (!attr.valid()) {
            walk->problems.push_back(std::string("attribute '") + name +
                                     "' cannot be opened: " + errorStackText());
            return 0;
        }
        Hid type(H5Aget_type(attr.get()), H5Tclose);
        Hid space(H5Aget_space(attr.get()), H5Sclose);
        if (!type.valid() || !space.valid()) {
            walk->problems.push_back(std::string("attribute '") + name +
                                     "' cannot be read: " + errorStackText());
            return 0;
        }
        const hid_t a = attr.get();
        walk->attributes.push_back(
            {name, readValue(type.get(), space.get(),
                             [a](hid_t memType, void *buf) { return H5Aread(a, memType, buf); })});
    } catch (const std::bad_alloc &) {
        walk->problems.push_back(std::string("attribute '") + name + "' too large to read");
    }
    return 0;
}

/// The attributes of an object, in name order. Unreadable ones become `problems`.
AttributeWalk attributesOf(hid_t obj)
{
    AttributeWalk walk;
    hsize_t index = 0;
    if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &index, collectAttribute, &walk) < 0)
        walk.problems.push_back("attributes cannot be listed: " + errorStackText());
    return walk;
}

const Attribute *findAttribute(const std::vector<Attribute> &attrs,
                               std::initializer_list<const char *> names)
{
    for (const char *wanted : names)
        for (const Attribute &a : attrs)
            if (lower(a.name) == wanted)
                return &a;
    return nullptr;
}

// --- the walk ---------------------------------------------------------------------------------

/// How a channel maps onto its dataset.
struct Slot
{
    std::string dataset; ///< full path
    int rank = 1;
    bool rowsAreChannels = false;
    hsize_t index = 0; ///< column (or row) of a 2-D dataset
    hsize_t rows = 0;
    hsize_t cols = 0;
};

struct Listing
{
    ChannelCatalogue catalogue;
    std::vector<Slot> channelSlots;             ///< parallel to catalogue.channels
    std::map<std::string, std::string> skipped; ///< dataset path -> why it is not a channel
};

#if H5_VERSION_GE(1, 12, 0)
using ObjectInfo = H5O_info2_t;
#else
using ObjectInfo = H5O_info_t;
#endif

struct Visit
{
    std::vector<std::string> datasets;
    std::size_t objects = 0;
};

constexpr std::size_t kMaxObjects = 1'000'000;

herr_t visitObject(hid_t, const char *name, const ObjectInfo *info, void *data)
{
    auto *visit = static_cast<Visit *>(data);
    if (++visit->objects > kMaxObjects)
        return 1;
    if (info->type == H5O_TYPE_DATASET && std::strcmp(name, ".") != 0) {
        try {
            visit->datasets.push_back(std::string("/") + name);
        } catch (...) {
            return -1;
        }
    }
    return 0;
}

std::string parentOf(const std::string &path)
{
    const std::size_t slash = path.rfind('/');
    return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

std::string baseName(const std::string &path)
{
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string datatypeText(hid_t type)
{
    const H5T_class_t cls = H5Tget_class(type);
    const std::size_t bits = H5Tget_size(type) * 8;
    std::string s;
    if (cls == H5T_INTEGER)
        s = (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(bits);
    else if (cls == H5T_FLOAT)
        s = "float" + std::to_string(bits);
    else
        return classText(cls);
    if (bits > 8 && H5Tget_order(type) == H5T_ORDER_BE)
        s += " big-endian";
    return s;
}

/// Why a dataset's storage cannot be read here, empty when it can; layout/filter text for
/// the properties.
std::string storageProblem(hid_t dataset, std::string &layoutText, std::string &filterText)
{
    Hid dcpl(H5Dget_create_plist(dataset), H5Pclose);
    if (!dcpl.valid())
        return "its creation properties cannot be read: " + errorStackText();
    const H5D_layout_t layout = H5Pget_layout(dcpl.get());
    switch (layout) {
    case H5D_COMPACT:
        layoutText = "compact";
        break;
    case H5D_CONTIGUOUS:
        layoutText = "contiguous";
        break;
    case H5D_CHUNKED:
        layoutText = "chunked";
        break;
    case H5D_VIRTUAL:
        return "it is a virtual dataset (its data live in other files)";
    default:
        return "its storage layout cannot be read: " + errorStackText();
    }
    if (H5Pget_external_count(dcpl.get()) > 0)
        return "its data are stored in external raw files";
    const int filters = H5Pget_nfilters(dcpl.get());
    for (int k = 0; k < filters; ++k) {
        unsigned flags = 0;
        std::size_t nValues = 0;
        char name[64] = {};
        unsigned config = 0;
        const H5Z_filter_t id = H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags,
                                               &nValues, nullptr, sizeof name, name, &config);
        if (id < 0)
            return "its filter pipeline cannot be read: " + errorStackText();
        const std::string filterName = name[0] ? std::string(name) : "filter " + std::to_string(id);
        filterText += (filterText.empty() ? "" : ", ") + filterName;
        if (H5Zfilter_avail(id) <= 0)
            return "it is compressed with " + filterName + " (filter id " + std::to_string(id) +
                   "), which this libhdf5 cannot decode";
    }
    return {};
}

/// A warning when part or all of a dataset's storage was never written (a writer that stopped
/// early): those elements read as the fill value. Empty when all is written.
std::string unwrittenData(hid_t dataset, int rank, const hsize_t *dims)
{
    if (dims[0] == 0 || (rank == 2 && dims[1] == 0))
        return {};
    Hid dcpl(H5Dget_create_plist(dataset), H5Pclose);
    if (!dcpl.valid())
        return {};
    H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
    if (H5Dget_space_status(dataset, &status) >= 0 && status == H5D_SPACE_STATUS_NOT_ALLOCATED)
        return "no data were ever written; it reads as its fill value";
    if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED)
        return {};
#if H5_VERSION_GE(1, 10, 5)
    // H5Dget_space_status() calls compressed chunks "partly allocated": count chunks instead.
    hsize_t chunk[2] = {0, 0};
    if (H5Pget_chunk(dcpl.get(), rank, chunk) != rank || chunk[0] == 0 ||
        (rank == 2 && chunk[1] == 0))
        return {};
    double expected = 1.0;
    for (int k = 0; k < rank; ++k)
        expected *= std::ceil(static_cast<double>(dims[k]) / static_cast<double>(chunk[k]));
    hsize_t written = 0;
    Hid space(H5Dget_space(dataset), H5Sclose);
    if (!space.valid() || H5Dget_num_chunks(dataset, space.get(), &written) < 0) {
        H5Eclear2(H5E_DEFAULT);
        return {};
    }
    if (written == 0)
        return "no data were ever written; it reads as its fill value";
    if (static_cast<double>(written) < expected)
        return "only " + std::to_string(written) + " of its " + formatDouble(expected) +
               " chunks were written; the rest reads as its fill value";
#endif
    return {};
}

class Hdf5File
{
public:
    explicit Hdf5File(const QString &path) : m_path(path.toStdString())
    {
        QFileInfo fi(path);
        if (!fi.exists())
            fail(m_path, {}, "cannot open file: it does not exist");
        {
            QFile probe(path);
            if (!probe.open(QIODevice::ReadOnly))
                fail(m_path, {}, "cannot open file: " + probe.errorString().toStdString());
        }
        m_size_bytes = fi.size();
        Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
#if H5_VERSION_GE(1, 10, 7)
        // Keep the lock (a writer still at work is refused) but accept file systems without
        // locks (network shares), as h5py does.
        H5Pset_file_locking(fapl.get(), true, true);
#endif
        // Close every object with the file, even one a failed call left open.
        H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
        m_file =
            Hid(H5Fopen(QFile::encodeName(path).constData(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
        if (!m_file.valid())
            fail(m_path, {}, "not a readable HDF5 file: libhdf5 says \"" + errorStackText() + "\"");
    }

    [[nodiscard]] hid_t id() const
    {
        return m_file.get();
    }
    [[nodiscard]] const std::string &path() const
    {
        return m_path;
    }
    [[nodiscard]] std::int64_t size_bytes() const
    {
        return m_size_bytes;
    }

    /// Attributes of a group, cached (several datasets share their groups).
    const AttributeWalk &groupAttributes(const std::string &group)
    {
        auto it = m_groups.find(group);
        if (it != m_groups.end())
            return it->second;
        AttributeWalk walk;
        Hid g(H5Gopen2(m_file.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
        if (g.valid())
            walk = attributesOf(g.get());
        else
            walk.problems.push_back("group cannot be opened: " + errorStackText());
        return m_groups.emplace(group, std::move(walk)).first->second;
    }

private:
    std::string m_path;
    std::int64_t m_size_bytes = 0;
    Hid m_file;
    std::map<std::string, AttributeWalk> m_groups;
};

/// Groups above a dataset, root first ("/", "/run", "/run/a").
std::vector<std::string> ancestors(const std::string &dataset)
{
    std::vector<std::string> groups{"/"};
    for (std::size_t pos = dataset.find('/', 1); pos != std::string::npos;
         pos = dataset.find('/', pos + 1))
        groups.push_back(dataset.substr(0, pos));
    return groups;
}

/// A sampling attribute (dt or rate) found on the dataset or a group above it.
struct Timing
{
    std::optional<double> dt_s;
    double start_s = 0.0;
};

Timing timingOf(Hdf5File &file, const std::vector<Attribute> &own, const std::string &dataset,
                std::vector<std::string> &warnings)
{
    Timing t;
    std::vector<const std::vector<Attribute> *> levels{&own};
    const std::vector<std::string> groups = ancestors(dataset);
    for (auto it = groups.rbegin(); it != groups.rend(); ++it)
        levels.push_back(&file.groupAttributes(*it).attributes);
    const auto where = [&](std::size_t level) {
        return level == 0 ? dataset : groups[groups.size() - level];
    };
    bool haveDt = false;
    bool haveStart = false;
    for (std::size_t level = 0; level < levels.size(); ++level) {
        const std::vector<Attribute> &attrs = *levels[level];
        if (!haveDt) {
            const Attribute *dt = findAttribute(
                attrs, {"dt", "dt_s", "wf_increment", "sample_interval", "sampling_interval"});
            const Attribute *rate =
                findAttribute(attrs, {"sampling_rate", "sample_rate", "fs", "sampling_frequency"});
            if (dt || rate) {
                haveDt = true;
                const Attribute *a = dt ? dt : rate;
                if (a->value.number && *a->value.number > 0.0) {
                    t.dt_s = dt ? *a->value.number : 1.0 / *a->value.number;
                    if (!std::isfinite(*t.dt_s) || *t.dt_s <= 0.0)
                        t.dt_s.reset();
                }
                if (!t.dt_s)
                    warnings.push_back(where(level) + ": attribute " + a->name + " = " +
                                       a->value.text + " is not a positive number; " + dataset +
                                       " has no sample interval");
            }
        }
        if (!haveStart) {
            if (const Attribute *a = findAttribute(attrs, {"t0", "t0_s", "wf_start_offset"})) {
                haveStart = true;
                if (a->value.number)
                    t.start_s = *a->value.number;
                else
                    warnings.push_back(where(level) + ": attribute " + a->name + " = " +
                                       a->value.text + " is not a number; start taken as 0 s");
            }
        }
    }
    return t;
}

Listing listFile(Hdf5File &file, const ReaderOptions &options)
{
    std::string orientation = readerOption(options, "matrix_channels").value_or("auto");
    if (orientation != "auto" && orientation != "columns" && orientation != "rows")
        fail(file.path(), "matrix_channels",
             "reader option matrix_channels = '" + orientation +
                 "': expected auto, columns or rows");

    Listing L;
    ChannelCatalogue &cat = L.catalogue;
    cat.reader = "hdf5";
    cat.file = file.path();

    const AttributeWalk &root = file.groupAttributes("/");
    for (const Attribute &a : root.attributes)
        cat.metadata.push_back({a.name, a.value.text});
    for (const std::string &p : root.problems)
        cat.warnings.push_back("/: " + p);

    Visit visit;
#if H5_VERSION_GE(1, 12, 0)
    const herr_t status =
        H5Ovisit3(file.id(), H5_INDEX_NAME, H5_ITER_INC, visitObject, &visit, H5O_INFO_BASIC);
#else
    const herr_t status =
        H5Ovisit2(file.id(), H5_INDEX_NAME, H5_ITER_INC, visitObject, &visit, H5O_INFO_BASIC);
#endif
    if (status < 0)
        fail(file.path(), {},
             "the group structure cannot be walked (corrupt file?): libhdf5 says \"" +
                 errorStackText() + "\"");
    if (visit.objects > kMaxObjects)
        fail(file.path(), {},
             "more than " + std::to_string(kMaxObjects) + " objects: not a measurement file");

    const auto skip = [&](const std::string &path, const std::string &why) {
        L.skipped[path] = why;
        cat.warnings.push_back("dataset " + path + " skipped: " + why);
    };

    for (const std::string &path : visit.datasets) {
        Hid ds(H5Dopen2(file.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.valid()) {
            skip(path, "it cannot be opened: " + errorStackText());
            continue;
        }
        Hid type(H5Dget_type(ds.get()), H5Tclose);
        Hid space(H5Dget_space(ds.get()), H5Sclose);
        if (!type.valid() || !space.valid()) {
            skip(path, "its type or shape cannot be read: " + errorStackText());
            continue;
        }
        const H5T_class_t cls = H5Tget_class(type.get());
        const H5S_class_t spaceClass = H5Sget_simple_extent_type(space.get());
        const hid_t d = ds.get();
        const auto readDataset = [d](hid_t memType, void *buf) {
            return H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
        };
        if (spaceClass == H5S_SCALAR &&
            (cls == H5T_INTEGER || cls == H5T_FLOAT || cls == H5T_STRING)) {
            cat.metadata.push_back({path, readValue(type.get(), space.get(), readDataset).text});
            L.skipped[path] = "it is a single value (listed in the file metadata)";
            continue;
        }
        if (cls != H5T_INTEGER && cls != H5T_FLOAT) {
            skip(path, "its " + classText(cls) + " data are not numbers" +
                           (cls == H5T_ENUM ? " (enum, e.g. h5py booleans)" : ""));
            continue;
        }
        if (spaceClass != H5S_SIMPLE) {
            skip(path, "it has no data (null dataspace)");
            continue;
        }
        const int rank = H5Sget_simple_extent_ndims(space.get());
        if (rank < 1 || rank > 2) {
            skip(path, "it has " + std::to_string(rank) +
                           " dimensions (only 1-D channels and 2-D channel tables are read)");
            continue;
        }
        hsize_t dims[2] = {0, 0};
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        std::string layoutText;
        std::string filterText;
        const std::string problem = storageProblem(ds.get(), layoutText, filterText);
        if (!problem.empty()) {
            skip(path, problem);
            continue;
        }
        if (const std::string unwritten = unwrittenData(ds.get(), rank, dims); !unwritten.empty())
            cat.warnings.push_back("dataset " + path + ": " + unwritten);

        const AttributeWalk own = attributesOf(ds.get());
        for (const std::string &p : own.problems)
            cat.warnings.push_back(path + ": " + p);
        std::vector<SourceProperty> props;
        for (const Attribute &a : own.attributes)
            props.push_back({a.name, a.value.text});
        const std::vector<std::string> groups = ancestors(path);
        for (std::size_t g = 1; g < groups.size(); ++g) {
            const AttributeWalk &ga = file.groupAttributes(groups[g]);
            for (const Attribute &a : ga.attributes)
                props.push_back({groups[g] + "@" + a.name, a.value.text});
        }
        props.push_back({"hdf5_datatype", datatypeText(type.get())});
        props.push_back({"hdf5_shape", rank == 1 ? "[" + std::to_string(dims[0]) + "]"
                                                 : "[" + std::to_string(dims[0]) + ", " +
                                                       std::to_string(dims[1]) + "]"});
        props.push_back({"hdf5_layout", layoutText});
        if (!filterText.empty())
            props.push_back({"hdf5_filters", filterText});

        const Timing timing = timingOf(file, own.attributes, path, cat.warnings);
        const Attribute *unitAttr = findAttribute(own.attributes, {"unit", "units", "unit_string"});

        Slot slot;
        slot.dataset = path;
        slot.rank = rank;
        slot.rows = dims[0];
        slot.cols = rank == 2 ? dims[1] : 1;
        slot.rowsAreChannels = rank == 2 && (orientation == "rows" ||
                                             (orientation == "auto" && slot.rows < slot.cols));
        const hsize_t channels = rank == 1 ? 1 : (slot.rowsAreChannels ? slot.rows : slot.cols);
        const hsize_t samples =
            rank == 1 ? dims[0] : (slot.rowsAreChannels ? slot.cols : slot.rows);
        if (rank == 2 && channels == 0) {
            skip(path, "it has no " + std::string(slot.rowsAreChannels ? "rows" : "columns"));
            continue;
        }
        if (channels > 100'000) {
            skip(path, std::to_string(channels) + " channels in one table (more than 100000)");
            continue;
        }
        std::vector<std::string> units;
        if (unitAttr) {
            const std::vector<std::string> &texts = unitAttr->value.strings;
            if (texts.size() == 1 || (rank == 2 && texts.size() == channels))
                units = texts;
            else
                cat.warnings.push_back(path + ": attribute " + unitAttr->name + " = " +
                                       unitAttr->value.text +
                                       " is not one unit text (or one per channel); unit left "
                                       "empty");
        }
        for (hsize_t k = 0; k < channels; ++k) {
            SourceChannel ch;
            const std::string suffix =
                rank == 1 ? std::string()
                          : (slot.rowsAreChannels ? "[" + std::to_string(k) + ",:]"
                                                  : "[:," + std::to_string(k) + "]");
            ch.id = path + suffix;
            ch.group = parentOf(path);
            ch.name = baseName(path) + suffix;
            ch.unit = units.size() == 1
                          ? units.front()
                          : (units.empty() ? std::string() : units[static_cast<std::size_t>(k)]);
            ch.unit = std::string(detail::trimmed(ch.unit));
            if (ch.unit.size() >= 2 && ((ch.unit.front() == '[' && ch.unit.back() == ']') ||
                                        (ch.unit.front() == '(' && ch.unit.back() == ')')))
                ch.unit = ch.unit.substr(1, ch.unit.size() - 2);
            ch.samples = static_cast<std::int64_t>(samples);
            ch.dt_s = timing.dt_s;
            ch.start_s = timing.dt_s ? timing.start_s : 0.0;
            ch.guess = guessFromUnit(ch.unit);
            ch.properties = props;
            slot.index = k;
            cat.channels.push_back(std::move(ch));
            L.channelSlots.push_back(slot);
        }
    }

    // Time datasets and the siblings sampled against them.
    static const char *const kTimeNames[] = {"time_s", "time", "Time", "t"};
    std::map<std::string, std::size_t> timeOfGroup; // group -> index of its time channel
    for (const char *timeName : kTimeNames)
        for (std::size_t i = 0; i < cat.channels.size(); ++i) {
            const SourceChannel &c = cat.channels[i];
            if (L.channelSlots[i].rank == 1 && c.name == timeName && !timeOfGroup.count(c.group))
                timeOfGroup[c.group] = i;
        }
    for (const auto &[group, ti] : timeOfGroup) {
        cat.channels[ti].guess = QuantityGuess::Time;
        const SourceChannel time = cat.channels[ti];
        for (std::size_t i = 0; i < cat.channels.size(); ++i) {
            SourceChannel &c = cat.channels[i];
            if (i == ti || c.group != group || c.dt_s)
                continue;
            if (c.samples == time.samples)
                c.timeChannel = time.id;
            else
                cat.warnings.push_back(c.id + " has " + std::to_string(c.samples) +
                                       " samples, the time dataset " + time.id + " " +
                                       std::to_string(time.samples) +
                                       ": not sampled against it, no time base");
        }
    }
    return L;
}

void requireFinite(const std::vector<double> &v, const std::string &file, const std::string &id)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            fail(file, id,
                 "value " + std::to_string(i) + " of " + id + " is " +
                     (std::isnan(v[i]) ? "NaN" : "infinite") + ": expected a finite number");
}

/// Reads the requested channels of one dataset (all channelSlots refer to it).
void readDataset(Hdf5File &file, const std::vector<std::pair<std::size_t, const Slot *>> &wanted,
                 std::vector<ChannelData> &out)
{
    const Slot &first = *wanted.front().second;
    const std::string &path = first.dataset;
    Hid ds(H5Dopen2(file.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid())
        fail(file.path(), path, "dataset " + path + " cannot be opened: " + errorStackText());
    Hid type(H5Dget_type(ds.get()), H5Tclose);
    const std::size_t typeSize = type.valid() ? H5Tget_size(type.get()) : 8;
    const double elements = static_cast<double>(first.rows) * static_cast<double>(first.cols);
    // Deflate cannot expand more than ~1032:1; unwritten chunks read as fill values but are
    // bounded the same way so that a header cannot ask for terabytes.
    const double limit = 1100.0 * static_cast<double>(std::max<std::int64_t>(file.size_bytes(), 1));
    if (elements * static_cast<double>(std::max<std::size_t>(typeSize, 1)) > limit ||
        elements * 8.0 > limit)
        fail(file.path(), path,
             "dataset " + path + " declares " + formatDouble(elements) + " values of " +
                 std::to_string(typeSize) + " bytes, more than a file of " +
                 std::to_string(file.size_bytes()) + " bytes can hold");

    // libhdf5 allocates a chunk's buffer from the sizes in the chunk index before it reads
    // (a fuzzed index asked for 1.8 GB in a 3.5 kB file): the stored bytes must fit in the file,
    // one chunk uncompressed within the expansion bound.
    const hsize_t stored = H5Dget_storage_size(ds.get());
    if (static_cast<double>(stored) > static_cast<double>(file.size_bytes()))
        fail(file.path(), path,
             "dataset " + path + " claims " + std::to_string(stored) +
                 " bytes of stored data, more than the whole file (" +
                 std::to_string(file.size_bytes()) + " bytes): corrupt chunk index or size");
    {
        Hid dcpl(H5Dget_create_plist(ds.get()), H5Pclose);
        hsize_t chunk[2] = {0, 0};
        if (dcpl.valid() && H5Pget_layout(dcpl.get()) == H5D_CHUNKED &&
            H5Pget_chunk(dcpl.get(), first.rank, chunk) == first.rank) {
            const double chunkBytes = static_cast<double>(chunk[0]) *
                                      static_cast<double>(first.rank == 2 ? chunk[1] : 1) *
                                      static_cast<double>(std::max<std::size_t>(typeSize, 1));
            if (chunkBytes > limit)
                fail(file.path(), path,
                     "dataset " + path + " declares chunks of " + formatDouble(chunkBytes) +
                         " bytes, more than a file of " + std::to_string(file.size_bytes()) +
                         " bytes can hold");
        }
    }

    const auto readFailed = [&]() {
        fail(file.path(), path,
             "reading dataset " + path + " failed: libhdf5 says \"" + errorStackText() + "\"");
    };
    const auto samplesOf = [](const Slot &s) {
        return s.rank == 1 ? s.rows : (s.rowsAreChannels ? s.cols : s.rows);
    };
    const std::size_t n = static_cast<std::size_t>(samplesOf(first));

    if (first.rank == 1) {
        std::vector<double> v(n);
        if (n > 0 &&
            H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            readFailed();
        requireFinite(v, file.path(), out[wanted.front().first].id);
        for (std::size_t w = 1; w < wanted.size(); ++w)
            out[wanted[w].first].values = v;
        out[wanted.front().first].values = std::move(v);
        return;
    }

    Hid fileSpace(H5Dget_space(ds.get()), H5Sclose);
    if (!fileSpace.valid())
        readFailed();
    if (first.rowsAreChannels) {
        // A row of a C-order table is contiguous in the file: one hyperslab per channel.
        const hsize_t count1[1] = {static_cast<hsize_t>(n)};
        Hid memSpace(H5Screate_simple(1, count1, nullptr), H5Sclose);
        if (!memSpace.valid())
            readFailed();
        for (const auto &[k, slot] : wanted) {
            const hsize_t start[2] = {slot->index, 0};
            const hsize_t count[2] = {1, static_cast<hsize_t>(n)};
            std::vector<double> &v = out[k].values;
            v.resize(n);
            if (n > 0 && (H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr,
                                              count, nullptr) < 0 ||
                          H5Dread(ds.get(), H5T_NATIVE_DOUBLE, memSpace.get(), fileSpace.get(),
                                  H5P_DEFAULT, v.data()) < 0))
                readFailed();
            requireFinite(v, file.path(), out[k].id);
        }
        return;
    }

    // Column channels: one pass over blocks of whole rows (a small buffer, aligned to the chunk
    // rows so that each chunk is decompressed once), each block spread into the wanted columns.
    const std::size_t cols = static_cast<std::size_t>(first.cols);
    hsize_t blockRows = std::max<hsize_t>(1, (1u << 18) / cols);
    {
        Hid dcpl(H5Dget_create_plist(ds.get()), H5Pclose);
        hsize_t chunk[2] = {0, 0};
        if (dcpl.valid() && H5Pget_layout(dcpl.get()) == H5D_CHUNKED &&
            H5Pget_chunk(dcpl.get(), 2, chunk) == 2 && chunk[0] > 0) {
            const hsize_t aligned = (blockRows + chunk[0] - 1) / chunk[0] * chunk[0];
            if (static_cast<double>(aligned) * static_cast<double>(cols) <= (1 << 24))
                blockRows = aligned;
        }
    }
    for (const auto &[k, slot] : wanted)
        out[k].values.resize(n);
    std::vector<double> buffer(
        static_cast<std::size_t>(std::min<hsize_t>(blockRows, static_cast<hsize_t>(n))) * cols);
    for (std::size_t r0 = 0; r0 < n; r0 += static_cast<std::size_t>(blockRows)) {
        const std::size_t rowsHere =
            std::min<std::size_t>(static_cast<std::size_t>(blockRows), n - r0);
        const hsize_t start[2] = {static_cast<hsize_t>(r0), 0};
        const hsize_t count[2] = {static_cast<hsize_t>(rowsHere), static_cast<hsize_t>(cols)};
        const hsize_t memCount[1] = {static_cast<hsize_t>(rowsHere * cols)};
        Hid memSpace(H5Screate_simple(1, memCount, nullptr), H5Sclose);
        if (!memSpace.valid() ||
            H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) <
                0 ||
            H5Dread(ds.get(), H5T_NATIVE_DOUBLE, memSpace.get(), fileSpace.get(), H5P_DEFAULT,
                    buffer.data()) < 0)
            readFailed();
        for (const auto &[k, slot] : wanted) {
            double *dst = out[k].values.data() + r0;
            const double *src = buffer.data() + slot->index;
            for (std::size_t i = 0; i < rowsHere; ++i, src += cols)
                dst[i] = *src;
        }
    }
    for (const auto &[k, slot] : wanted)
        requireFinite(out[k].values, file.path(), out[k].id);
}

bool startsWith(std::span<const std::byte> head, std::size_t offset, const char *magic,
                std::size_t len)
{
    return head.size() >= offset + len && std::memcmp(head.data() + offset, magic, len) == 0;
}

class Hdf5Reader final : public RunReader
{
public:
    std::string name() const override { return "hdf5"; }
    std::string displayName() const override { return "HDF5"; }
    std::vector<std::string> extensions() const override { return {"h5", "hdf5", "hdf"}; }

    int sniff(std::span<const std::byte> head, std::string_view fileName) const override
    {
        static constexpr char kSignature[] = "\x89HDF\r\n\x1a\n";
        for (std::size_t offset : {0u, 512u, 1024u, 2048u}) {
            if (!startsWith(head, offset, kSignature, 8))
                continue;
            // MATLAB v7.3: HDF5 behind a 512-byte user block holding the MAT header. The MAT
            // reader knows the variable layout (and TorsionBench's own names): let it win.
            if (offset > 0 && startsWith(head, 0, "MATLAB 7.3 MAT-file", 19))
                return 15;
            return 100;
        }
        const std::size_t dot = fileName.rfind('.');
        if (dot == std::string_view::npos)
            return 0;
        const std::string ext = lower(std::string(fileName.substr(dot + 1)));
        // A user block of 4096 bytes or more puts the signature beyond the sniffed head.
        return ext == "h5" || ext == "hdf5" || ext == "hdf" ? 20 : 0;
    }

    ChannelCatalogue listChannels(const QString &path, const ReaderOptions &options) const override
    {
        const LibraryCall call;
        Hdf5File file(path);
        return listFile(file, options).catalogue;
    }

    std::vector<ChannelData> read(const QString &path, std::span<const std::string> ids,
                                  const ReaderOptions &options) const override
    {
        const LibraryCall call;
        Hdf5File file(path);
        const Listing L = listFile(file, options);
        const ChannelCatalogue &cat = L.catalogue;

        std::vector<std::size_t> picks;
        if (ids.empty()) {
            for (std::size_t i = 0; i < cat.channels.size(); ++i)
                picks.push_back(i);
        }
        for (const std::string &id : ids) {
            const auto it = std::find_if(cat.channels.begin(), cat.channels.end(),
                                         [&](const SourceChannel &c) { return c.id == id; });
            if (it != cat.channels.end()) {
                picks.push_back(static_cast<std::size_t>(it - cat.channels.begin()));
                continue;
            }
            std::string dataset = id;
            if (const std::size_t bracket = id.find('['); bracket != std::string::npos)
                dataset = id.substr(0, bracket);
            const auto why = L.skipped.find(dataset);
            if (why != L.skipped.end())
                fail(file.path(), id,
                     "dataset " + dataset + " cannot be read as a channel: " + why->second);
            std::string known;
            for (std::size_t i = 0; i < cat.channels.size() && i < 8; ++i)
                known += (i ? ", " : "") + cat.channels[i].id;
            if (cat.channels.size() > 8)
                known += ", ...";
            fail(file.path(), id,
                 "no channel '" + id +
                     "' in this file (channels: " + (known.empty() ? "none" : known) + ")");
        }

        std::vector<ChannelData> out(picks.size());
        std::map<std::string, std::vector<std::pair<std::size_t, const Slot *>>> byDataset;
        std::vector<std::string> order;
        for (std::size_t k = 0; k < picks.size(); ++k) {
            const SourceChannel &c = cat.channels[picks[k]];
            out[k].id = c.id;
            out[k].dt_s = c.dt_s;
            out[k].start_s = c.start_s;
            const Slot &slot = L.channelSlots[picks[k]];
            auto &list = byDataset[slot.dataset];
            if (list.empty())
                order.push_back(slot.dataset);
            list.emplace_back(k, &slot);
        }
        for (const std::string &dataset : order)
            readDataset(file, byDataset[dataset], out);
        for (std::size_t k = 0; k < picks.size(); ++k)
            if (out[k].values.size() != static_cast<std::size_t>(cat.channels[picks[k]].samples))
                fail(file.path(), out[k].id,
                     "read " + std::to_string(out[k].values.size()) + " values of " + out[k].id +
                         ", the file declares " + std::to_string(cat.channels[picks[k]].samples));
        return out;
    }
};

} // namespace

std::unique_ptr<RunReader> makeHdf5Reader()
{
    return std::make_unique<Hdf5Reader>();
}

} // namespace torsion::core
