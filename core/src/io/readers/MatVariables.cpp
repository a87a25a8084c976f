// Helpers over libmatio variables for the MATLAB reader (MatListing.h).

#include "MatListing.h"

#include <cstring>

namespace torsion::core::mat {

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
    const std::optional<QString> text = detail::matCharData(v, n);
    if (!text)
        return std::nullopt;
    return text->trimmed().toStdString();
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

} // namespace torsion::core::mat
