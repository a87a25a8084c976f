// libhdf5 errors and attribute values for the HDF5 reader (Hdf5Support.h).

#include "Hdf5Support.h"

#include "../NumberText.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <new>

namespace torsion::core::hdf5 {

namespace {

using detail::formatDouble;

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

constexpr hssize_t kMaxValueElements = 1 << 16;
constexpr std::size_t kShownElements = 16;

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

} // namespace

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

Value scalarDatasetValue(hid_t dataset, hid_t type, hid_t space)
{
    // A scalar is stored compact or contiguous: HDF5 allows chunks only for simple dataspaces,
    // so a chunked scalar comes from a corrupt layout message, and libhdf5 1.10.8 spends minutes
    // in H5Dread on one (H5D__chunk_io_init; a fuzzed 3.5 kB file).
    Hid dcpl(H5Dget_create_plist(dataset), H5Pclose);
    const H5D_layout_t layout = dcpl.valid() ? H5Pget_layout(dcpl.get()) : H5D_LAYOUT_ERROR;
    if (layout != H5D_COMPACT && layout != H5D_CONTIGUOUS)
        return {std::string("(unreadable: a single value stored ") +
                    (layout == H5D_CHUNKED ? "in chunks" : "in no known layout") +
                    ", a corrupt layout message)",
                std::nullopt,
                {}};
    return readValue(type, space, [dataset](hid_t memType, void *buf) {
        return H5Dread(dataset, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    });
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

} // namespace torsion::core::hdf5
