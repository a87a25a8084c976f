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

#include "Hdf5Support.h"

#include "../NumberText.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace torsion::core {

namespace {

using namespace hdf5;
using detail::formatDouble;

void requireFinite(const std::vector<double> &v, const std::string &file, const std::string &id)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            fail(file, id,
                 "value " + std::to_string(i) + " of " + id + " is " +
                     (std::isnan(v[i]) ? "NaN" : "infinite") + ": expected a finite number");
}

/// Column channels of a 2-D dataset: one pass over blocks of whole rows (a small buffer,
/// aligned to the chunk rows so that each chunk is decompressed once), each block spread into
/// the wanted columns.
void readColumnChannels(const Hdf5File &file, hid_t dataset, hid_t fileSpace, std::size_t n,
                        const std::vector<std::pair<std::size_t, const Slot *>> &wanted,
                        std::vector<ChannelData> &out)
{
    const Slot &first = *wanted.front().second;
    const auto readFailed = [&]() {
        fail(file.path(), first.dataset,
             "reading dataset " + first.dataset + " failed: libhdf5 says \"" + errorStackText() +
                 "\"");
    };
    const std::size_t cols = static_cast<std::size_t>(first.cols);
    hsize_t blockRows = std::max<hsize_t>(1, (1u << 18) / cols);
    {
        Hid dcpl(H5Dget_create_plist(dataset), H5Pclose);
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
            H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
            H5Dread(dataset, H5T_NATIVE_DOUBLE, memSpace.get(), fileSpace, H5P_DEFAULT,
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

/// Refuses a dataset whose declared size (or chunk size) is more than the file can hold:
/// libhdf5 would allocate it before reading.
void checkDeclaredSize(const Hdf5File &file, hid_t dataset, const Slot &first)
{
    const std::string &path = first.dataset;
    Hid type(H5Dget_type(dataset), H5Tclose);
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
    const hsize_t stored = H5Dget_storage_size(dataset);
    if (static_cast<double>(stored) > static_cast<double>(file.size_bytes()))
        fail(file.path(), path,
             "dataset " + path + " claims " + std::to_string(stored) +
                 " bytes of stored data, more than the whole file (" +
                 std::to_string(file.size_bytes()) + " bytes): corrupt chunk index or size");
    {
        Hid dcpl(H5Dget_create_plist(dataset), H5Pclose);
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
    checkDeclaredSize(file, ds.get(), first);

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

    readColumnChannels(file, ds.get(), fileSpace.get(), n, wanted, out);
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
