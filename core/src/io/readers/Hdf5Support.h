#pragma once
// Private to the HDF5 reader (Hdf5Reader.cpp, which states its decisions): owned libhdf5
// identifiers, the library guard, attribute values (Hdf5Support.cpp), the open file with its
// cached group attributes, and the listing (Hdf5Catalogue.cpp) that maps channels onto datasets.

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>
#include <torsion/core/io/SourceChannels.h>

#include <QFile>
#include <QFileInfo>
#include <QString>

#include <hdf5.h>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace torsion::core::hdf5 {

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

/// The current libhdf5 error stack as one line (outermost call first), and clears it.
[[nodiscard]] std::string errorStackText();

[[noreturn]] void fail(const std::string &file, const std::string &field,
                       const std::string &message);

[[nodiscard]] std::string lower(std::string s);

// --- values of attributes and scalar datasets -------------------------------------------------

/// One attribute (or scalar dataset) value, as text and, when it is one number, as a number.
struct Value
{
    std::string text;
    std::optional<double> number;     ///< set for a single finite number
    std::vector<std::string> strings; ///< the elements of a string value
};

/// "integer", "floating-point", "string", ... for messages.
[[nodiscard]] std::string classText(H5T_class_t cls);

/// The value of a scalar dataset (read whole).
[[nodiscard]] Value scalarDatasetValue(hid_t dataset, hid_t type, hid_t space);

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

/// The attributes of an object, in name order. Unreadable ones become `problems`.
[[nodiscard]] AttributeWalk attributesOf(hid_t obj);

/// The first attribute whose lower-case name is one of `names` (tried in that order).
[[nodiscard]] const Attribute *findAttribute(const std::vector<Attribute> &attrs,
                                             std::initializer_list<const char *> names);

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

// --- the listing (Hdf5Catalogue.cpp) -----------------------------------------------------------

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

/// Lists the channels of the file (see Hdf5Reader.cpp for the rules); `options` may hold
/// "matrix_channels" = auto | columns | rows.
[[nodiscard]] Listing listFile(Hdf5File &file, const ReaderOptions &options);

} // namespace torsion::core::hdf5
