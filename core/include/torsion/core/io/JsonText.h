#pragma once
// JSON text written as it is produced, in exactly the layout of
// QJsonDocument::toJson(QJsonDocument::Indented): four spaces per level, `"key": value`, one
// array element per line, numbers in Qt's form (integral values up to 2^53 as integers, others
// in the shorter of fixed and exponent notation with the fewest digits that read back to the
// same double; NaN and infinities as null). A large result (the order tracks of a run-up: about
// 10^5 numbers) is so written without building a QJsonObject first, and reads the same as the
// document would. Keys are written in the order given: QJsonObject sorts its keys, so give them
// sorted to get a document's text.
// Thread-safety: one writer per thread.

#include <QJsonObject>
#include <QJsonValue>

#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// Appends `value` as Qt's JSON writer prints it.
void appendJsonNumber(std::string &out, double value);
/// Appends `utf8` as a quoted JSON string, escaped as Qt's JSON writer escapes it.
void appendJsonString(std::string &out, std::string_view utf8);

class JsonTextWriter
{
public:
    /// Writes to `out` (not owned) in blocks of about 64 KiB.
    explicit JsonTextWriter(std::FILE *out);
    /// Keeps the text in memory (text()): one value laid out as it would be `depth` levels
    /// deep in a document (depth() of the writer it goes to), for that writer's rawValue().
    explicit JsonTextWriter(std::size_t depth);
    JsonTextWriter(const JsonTextWriter &) = delete;
    JsonTextWriter &operator=(const JsonTextWriter &) = delete;
    ~JsonTextWriter();

    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    /// The next member's key (inside an object only).
    void key(std::string_view utf8);
    void number(double value);
    /// An array of numbers.
    void numbers(std::span<const double> values);
    void string(std::string_view utf8);
    /// Any Qt JSON value (objects with their keys in QJsonObject's order).
    void value(const QJsonValue &value);
    /// A value laid out by an in-memory writer of this one's depth(), as it is.
    void rawValue(std::string_view text);
    /// Levels of objects and arrays open (with the in-memory writer's own depth).
    [[nodiscard]] std::size_t depth() const noexcept { return m_depth + m_levels.size(); }
    /// The text of an in-memory writer.
    [[nodiscard]] const std::string &text() const noexcept { return m_buffer; }
    /// The object `members` with one more member, `streamedKey`, whose value `streamValue`
    /// writes (one value, through this writer), placed where QJsonObject would sort it.
    void objectWith(const QJsonObject &members, std::string_view streamedKey,
                    const std::function<void()> &streamValue);
    /// Closes the document (the final newline) and writes what is buffered. Throws
    /// std::runtime_error when the stream reports a write error.
    void finish();

private:
    struct Level
    {
        bool object = false;
        bool empty = true;
    };
    void beforeValue();
    void close(char bracket);
    void flushIfFull();

    std::FILE *m_out = nullptr; ///< null: in memory
    std::size_t m_depth = 0;    ///< levels around the in-memory writer's value
    std::string m_buffer;
    std::vector<Level> m_levels;
    bool m_afterKey = false;
};

} // namespace torsion::core
