#pragma once
// Private to the MATLAB reader (MatReader.cpp, which states what a channel is): libmatio
// variable helpers (MatVariables.cpp) and the listing (MatLister.cpp) with the recipes read()
// follows to each listed channel.

#include "../MatSupport.h"

#include <torsion/core/io/SourceChannels.h>

#include <QString>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core::mat {

/// Char variables longer than this are not read as metadata.
inline constexpr std::size_t kMaxTextChars = 64 * 1024;

template <std::size_t N>
[[nodiscard]] bool isOneOf(const std::array<const char *, N> &names, std::string_view s)
{
    return std::any_of(names.begin(), names.end(), [&](const char *n) { return s == n; });
}

[[nodiscard]] bool endsWith(std::string_view s, std::string_view suffix);

[[nodiscard]] std::size_t countOf(const matvar_t &v);

[[nodiscard]] bool isNumeric(const matvar_t &v);

[[nodiscard]] bool isRealNumeric(const matvar_t &v);

/// Rows and columns of a 2-D array (false for N-D or missing dimensions).
[[nodiscard]] bool shape2(const matvar_t &v, std::size_t &rows, std::size_t &cols);

[[nodiscard]] bool isVector(const matvar_t &v);

[[nodiscard]] bool isScalar(const matvar_t &v);

/// What a non-channel array is, for messages: "complex double 50x1", "cell 1x2".
[[nodiscard]] std::string describe(const matvar_t &v);

/// The text of a char row of at most kMaxTextChars characters, trimmed; nullopt for anything
/// else.
[[nodiscard]] std::optional<std::string> charValue(const matvar_t &v);

/// Field `name` of element `element` (0-based) of struct `s`; nullptr when there is none. Looks
/// the name up itself: in a corrupt file libmatio can hold a struct with missing field names,
/// which its own Mat_VarGetStructFieldByName dereferences.
[[nodiscard]] matvar_t *structField(matvar_t *s, std::size_t element, const char *name);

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

/// Lists the channels of an open .mat file (see MatReader.cpp for the rules).
[[nodiscard]] Listing listFile(mat_t *mat, const QString &path);

} // namespace torsion::core::mat
