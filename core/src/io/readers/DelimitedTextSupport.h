#pragma once
// Helpers shared by the delimited-text layout detection and row parser (internal).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core::detail::delim {

inline constexpr std::size_t kMaxNumberChars = 63; ///< longest number cell accepted

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}

/// A text in [brackets] or (parentheses), as units are written.
[[nodiscard]] inline bool bracketed(std::string_view s)
{
    return s.size() >= 2 &&
           ((s.front() == '[' && s.back() == ']') || (s.front() == '(' && s.back() == ')'));
}

/// 's' quoted for a message, cut after 40 characters.
[[nodiscard]] std::string quotedForMessage(std::string_view s);
/// ASCII lower case.
[[nodiscard]] std::string lower(std::string_view s);
/// "';'", "tab", "blanks", "','" for messages.
[[nodiscard]] std::string delimiterName(char d);
/// The reader-option text of a delimiter (";", "tab", "whitespace", ",").
[[nodiscard]] std::string delimiterOptionText(char d);
/// A cell without surrounding blanks and quotes ("" inside quotes becomes ").
[[nodiscard]] std::string unquoted(std::string_view cell);
/// Splits one line at `delimiter` outside double quotes, or at runs of blanks for ' '.
[[nodiscard]] std::vector<std::string> splitFields(std::string_view line, char delimiter);
/// Parses a whole cell (no blanks, no quotes) as a finite number with `decimal`.
[[nodiscard]] bool parseNumber(std::string_view text, char decimal, double &value);
[[nodiscard]] bool isNumberCell(std::string_view text, char decimal);
/// A date, a time of day or both, in either date order.
[[nodiscard]] bool isDateTimeCell(std::string_view text);
/// Reads minDigits..maxDigits decimal digits at `pos`.
[[nodiscard]] bool readDigits(std::string_view s, std::size_t &pos, std::size_t minDigits,
                              std::size_t maxDigits, int &out);

} // namespace torsion::core::detail::delim
