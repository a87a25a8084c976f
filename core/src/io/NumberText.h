#pragma once
// Locale-independent number parsing/formatting shared by the run readers and writers.

#include <charconv>
#include <string>
#include <string_view>
#include <system_error>

namespace torsion::core::detail {

enum class NumberStatus { Ok, NotANumber, NonFinite, OutOfRange };

/// Parses the whole of `text` (no surrounding blanks) as a decimal double with '.' as decimal
/// point. A leading '+' is accepted. "nan", "inf" ... are reported as NonFinite, not parsed.
inline NumberStatus parseDouble(std::string_view text, double &value) noexcept
{
    const char *first = text.data();
    const char *last = first + text.size();
    if (first != last && *first == '+')
        ++first;
    if (first == last)
        return NumberStatus::NotANumber;
    const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
    if (ec == std::errc::result_out_of_range)
        return NumberStatus::OutOfRange;
    if (ec != std::errc() || ptr != last)
        return NumberStatus::NotANumber;
    // from_chars accepts "nan", "inf", "infinity": a measurement never contains them.
    const char c = (*first == '-') ? (first + 1 < last ? first[1] : '\0') : *first;
    if (c == 'n' || c == 'N' || c == 'i' || c == 'I')
        return NumberStatus::NonFinite;
    return NumberStatus::Ok;
}

inline std::string_view trimmed(std::string_view s) noexcept
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

/// Appends the shortest representation of `value` that reads back exactly.
inline void appendDouble(std::string &out, double value)
{
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? static_cast<std::size_t>(ptr - buffer) : 0);
}

inline std::string formatDouble(double value)
{
    std::string s;
    appendDouble(s, value);
    return s;
}

} // namespace torsion::core::detail
