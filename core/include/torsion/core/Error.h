#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace torsion::core {

/// Where in an input a problem was found. Every field is optional; what is known is printed.
struct InputLocation
{
    std::string file;        ///< path as given by the user
    std::int64_t line = 0;   ///< 1-based line, 0 = unknown / not applicable
    std::int64_t column = 0; ///< 1-based column (CSV: field number), 0 = unknown
    std::string field; ///< column name, JSON pointer ("/stations/3/inertia_kg_m2"), metadata key
};

/// Bad input: a file, field or value that cannot be used, with where and what was expected.
/// what() is the full human-readable message, e.g.
/// "run.csv:12:3 (ring_rad): expected a number, found 'abc'".
class InputError : public std::runtime_error
{
public:
    InputError(InputLocation where, const std::string &message);

    [[nodiscard]] const InputLocation &location() const noexcept { return m_where; }
    /// The message without the location prefix.
    [[nodiscard]] const std::string &message() const noexcept { return m_message; }

private:
    InputLocation m_where;
    std::string m_message;
};

/// A computation that cannot give a trustworthy number (singular system, too little data ...).
/// Thrown instead of returning a silently wrong value.
class ComputationError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// Formats a location as "file:line:column (field)"; parts that are unknown are left out.
[[nodiscard]] std::string formatLocation(const InputLocation &where);

} // namespace torsion::core
