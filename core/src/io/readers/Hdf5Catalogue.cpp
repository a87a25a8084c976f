// The listing of an HDF5 file: every dataset reachable by hard links, its channels, units,
// sampling and properties, and the time datasets (Hdf5Support.h; rules in Hdf5Reader.cpp).

#include "Hdf5Support.h"

#include "../NumberText.h"

#include <cmath>
#include <cstring>

namespace torsion::core::hdf5 {

namespace {

using detail::formatDouble;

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
                if (a->value.number)
                    t.dt_s = sampleIntervalFrom(*a->value.number, !dt);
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

void skipDataset(Listing &L, const std::string &path, const std::string &why)
{
    L.skipped[path] = why;
    L.catalogue.warnings.push_back("dataset " + path + " skipped: " + why);
}

/// The channels of one numeric 1-D or 2-D dataset whose storage can be read.
void addDatasetChannels(Hdf5File &file, const std::string &path, hid_t ds, hid_t datasetType,
                        int rank, const hsize_t *dims, const std::string &layoutText,
                        const std::string &filterText, const std::string &orientation, Listing &L)
{
    ChannelCatalogue &cat = L.catalogue;
    const AttributeWalk own = attributesOf(ds);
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
    props.push_back({"hdf5_datatype", datatypeText(datasetType)});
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
    slot.rowsAreChannels =
        rank == 2 && (orientation == "rows" || (orientation == "auto" && slot.rows < slot.cols));
    const hsize_t channels = rank == 1 ? 1 : (slot.rowsAreChannels ? slot.rows : slot.cols);
    const hsize_t samples = rank == 1 ? dims[0] : (slot.rowsAreChannels ? slot.cols : slot.rows);
    if (rank == 2 && channels == 0) {
        skipDataset(L, path, "it has no " + std::string(slot.rowsAreChannels ? "rows" : "columns"));
        return;
    }
    if (channels > 100'000) {
        skipDataset(L, path,
                    std::to_string(channels) + " channels in one table (more than 100000)");
        return;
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
        const std::string suffix = rank == 1
                                       ? std::string()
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

/// One dataset: a channel source, file metadata (a scalar) or skipped with a warning.
void listDataset(Hdf5File &file, const std::string &path, const std::string &orientation,
                 Listing &L)
{
    ChannelCatalogue &cat = L.catalogue;
    Hid ds(H5Dopen2(file.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) {
        skipDataset(L, path, "it cannot be opened: " + errorStackText());
        return;
    }
    Hid type(H5Dget_type(ds.get()), H5Tclose);
    Hid space(H5Dget_space(ds.get()), H5Sclose);
    if (!type.valid() || !space.valid()) {
        skipDataset(L, path, "its type or shape cannot be read: " + errorStackText());
        return;
    }
    const H5T_class_t cls = H5Tget_class(type.get());
    const H5S_class_t spaceClass = H5Sget_simple_extent_type(space.get());
    if (spaceClass == H5S_SCALAR && (cls == H5T_INTEGER || cls == H5T_FLOAT || cls == H5T_STRING)) {
        cat.metadata.push_back({path, scalarDatasetValue(ds.get(), type.get(), space.get()).text});
        L.skipped[path] = "it is a single value (listed in the file metadata)";
        return;
    }
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) {
        skipDataset(L, path,
                    "its " + classText(cls) + " data are not numbers" +
                        (cls == H5T_ENUM ? " (enum, e.g. h5py booleans)" : ""));
        return;
    }
    if (spaceClass != H5S_SIMPLE) {
        skipDataset(L, path, "it has no data (null dataspace)");
        return;
    }
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2) {
        skipDataset(L, path,
                    "it has " + std::to_string(rank) +
                        " dimensions (only 1-D channels and 2-D channel tables are read)");
        return;
    }
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    std::string layoutText;
    std::string filterText;
    const std::string problem = storageProblem(ds.get(), layoutText, filterText);
    if (!problem.empty()) {
        skipDataset(L, path, problem);
        return;
    }
    if (const std::string unwritten = unwrittenData(ds.get(), rank, dims); !unwritten.empty())
        cat.warnings.push_back("dataset " + path + ": " + unwritten);

    addDatasetChannels(file, path, ds.get(), type.get(), rank, dims, layoutText, filterText,
                       orientation, L);
}

/// Time datasets and the siblings sampled against them.
void linkTimeChannels(Listing &L)
{
    ChannelCatalogue &cat = L.catalogue;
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
}

} // namespace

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

    for (const std::string &path : visit.datasets)
        listDataset(file, path, orientation, L);
    linkTimeChannels(L);
    return L;
}

} // namespace torsion::core::hdf5
