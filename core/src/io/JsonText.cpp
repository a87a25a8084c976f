#include <torsion/core/io/JsonText.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QVariant>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace torsion::core {

namespace {

constexpr std::size_t kFlushBytes = 64 * 1024;
constexpr double kLargestExactInteger = 9007199254740992.0; // 2^53

void appendIndent(std::string &out, std::size_t levels)
{
    out.append(4 * levels, ' ');
}

} // namespace

void appendJsonNumber(std::string &out, double value)
{
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    char buf[40];
    if (value == std::trunc(value) && std::abs(value) <= kLargestExactInteger) {
        // Qt writes an integral double as the integer (so -0 as 0).
        const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(value));
        out.append(buf, r.ptr);
        return;
    }
    // The shortest round-trip digits, then Qt's layout: the shorter of fixed notation (the
    // digits padded with zeros, never more digits than these) and d.ddde+XX; fixed on a tie.
    // Built in place: this runs for every number of a run-up's tracks (about 10^5).
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
    const std::string_view sci(buf, static_cast<std::size_t>(r.ptr - buf));
    const bool negative = sci.front() == '-';
    // d[.ddd]e+XX: the exponent has two or three digits (a loop, not a call to memchr).
    std::size_t e = sci.size() - 3;
    while (sci[e] != 'e')
        --e;
    char digits[20]; // at most 17 significant digits
    int n = 0;
    for (std::size_t k = negative ? 1 : 0; k < e; ++k)
        if (sci[k] != '.')
            digits[n++] = sci[k];
    int exponent = 0;
    for (std::size_t k = e + 2; k < sci.size(); ++k) // to_chars always signs the exponent
        exponent = 10 * exponent + (sci[k] - '0');
    if (sci[e + 1] == '-')
        exponent = -exponent;
    std::size_t fixedLength;
    if (exponent < 0)
        fixedLength = static_cast<std::size_t>(2 - exponent - 1 + n);
    else if (exponent + 1 >= n)
        fixedLength = static_cast<std::size_t>(exponent + 1);
    else
        fixedLength = static_cast<std::size_t>(n + 1);
    fixedLength += negative ? 1 : 0;
    if (sci.size() < fixedLength) {
        out.append(sci);
        return;
    }
    // Fixed notation is at most as long as `sci` (< 40 characters) here.
    char fixed[40];
    char *p = fixed;
    if (negative)
        *p++ = '-';
    if (exponent < 0) {
        *p++ = '0';
        *p++ = '.';
        for (int k = 0; k < -exponent - 1; ++k)
            *p++ = '0';
        p = std::copy(digits, digits + n, p);
    } else if (exponent + 1 >= n) {
        p = std::copy(digits, digits + n, p);
        for (int k = 0; k < exponent + 1 - n; ++k)
            *p++ = '0';
    } else {
        p = std::copy(digits, digits + exponent + 1, p);
        *p++ = '.';
        p = std::copy(digits + exponent + 1, digits + n, p);
    }
    out.append(fixed, p);
}

void appendJsonString(std::string &out, std::string_view utf8)
{
    static constexpr char kHex[] = "0123456789abcdef";
    out += '"';
    for (const char ch : utf8) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (c < 0x20) {
                out += "\\u00";
                out += kHex[c >> 4];
                out += kHex[c & 0xF];
            } else {
                out += ch;
            }
        }
    }
    out += '"';
}

JsonTextWriter::JsonTextWriter(std::FILE *out) : m_out(out)
{
    m_buffer.reserve(kFlushBytes + 4096);
}

JsonTextWriter::JsonTextWriter(std::size_t depth) : m_depth(depth) {}

JsonTextWriter::~JsonTextWriter() = default;

void JsonTextWriter::beforeValue()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_levels.empty())
        return; // the document itself
    Level &level = m_levels.back();
    if (level.object)
        throw std::logic_error("JsonTextWriter: a value inside an object needs a key");
    m_buffer += level.empty ? "" : ",\n";
    level.empty = false;
    appendIndent(m_buffer, depth());
}

void JsonTextWriter::key(std::string_view utf8)
{
    if (m_levels.empty() || !m_levels.back().object || m_afterKey)
        throw std::logic_error("JsonTextWriter: a key outside an object");
    Level &level = m_levels.back();
    m_buffer += level.empty ? "" : ",\n";
    level.empty = false;
    appendIndent(m_buffer, depth());
    appendJsonString(m_buffer, utf8);
    m_buffer += ": ";
    m_afterKey = true;
}

void JsonTextWriter::beginObject()
{
    beforeValue();
    m_buffer += "{\n";
    m_levels.push_back({true, true});
}

void JsonTextWriter::beginArray()
{
    beforeValue();
    m_buffer += "[\n";
    m_levels.push_back({false, true});
}

void JsonTextWriter::close(char bracket)
{
    if (m_levels.empty() || m_levels.back().object != (bracket == '}') || m_afterKey)
        throw std::logic_error("JsonTextWriter: unbalanced close");
    if (!m_levels.back().empty)
        m_buffer += '\n';
    m_levels.pop_back();
    appendIndent(m_buffer, depth());
    m_buffer += bracket;
    flushIfFull();
}

void JsonTextWriter::endObject()
{
    close('}');
}

void JsonTextWriter::endArray()
{
    close(']');
}

void JsonTextWriter::number(double value)
{
    beforeValue();
    appendJsonNumber(m_buffer, value);
    flushIfFull();
}

void JsonTextWriter::numbers(std::span<const double> values)
{
    beginArray();
    for (const double v : values)
        number(v);
    endArray();
}

void JsonTextWriter::string(std::string_view utf8)
{
    beforeValue();
    appendJsonString(m_buffer, utf8);
    flushIfFull();
}

void JsonTextWriter::value(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        beforeValue();
        m_buffer += "null";
        break;
    case QJsonValue::Bool:
        beforeValue();
        m_buffer += v.toBool() ? "true" : "false";
        break;
    case QJsonValue::Double:
        if (v.toVariant().typeId() == QMetaType::LongLong) { // stored as an integer: exact
            beforeValue();
            char buf[24];
            const auto r = std::to_chars(buf, buf + sizeof buf, v.toInteger());
            m_buffer.append(buf, r.ptr);
        } else {
            number(v.toDouble());
        }
        break;
    case QJsonValue::String:
        string(v.toString().toStdString());
        break;
    case QJsonValue::Array: {
        beginArray();
        const QJsonArray a = v.toArray();
        for (const QJsonValue &e : a)
            value(e);
        endArray();
        break;
    }
    case QJsonValue::Object: {
        beginObject();
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            key(it.key().toStdString());
            value(it.value());
        }
        endObject();
        break;
    }
    }
    flushIfFull();
}

void JsonTextWriter::objectWith(const QJsonObject &members, std::string_view streamedKey,
                                const std::function<void()> &streamValue)
{
    beginObject();
    bool streamed = false;
    const QString streamedName =
        QString::fromUtf8(streamedKey.data(), static_cast<qsizetype>(streamedKey.size()));
    for (auto it = members.begin(); it != members.end(); ++it) {
        if (!streamed && streamedName < it.key()) {
            key(streamedKey);
            streamValue();
            streamed = true;
        }
        if (it.key() == streamedName)
            throw std::logic_error("JsonTextWriter: the streamed member is also in the object");
        key(it.key().toStdString());
        value(it.value());
    }
    if (!streamed) {
        key(streamedKey);
        streamValue();
    }
    endObject();
}

void JsonTextWriter::rawValue(std::string_view text)
{
    beforeValue();
    m_buffer += text;
    flushIfFull();
}

void JsonTextWriter::flushIfFull()
{
    if (!m_out || m_buffer.size() < kFlushBytes)
        return;
    if (std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_out) != m_buffer.size())
        throw std::runtime_error("cannot write the JSON output");
    m_buffer.clear();
}

void JsonTextWriter::finish()
{
    if (!m_out)
        throw std::logic_error("JsonTextWriter: finish of an in-memory value");
    if (!m_levels.empty() || m_afterKey)
        throw std::logic_error("JsonTextWriter: finish inside an open object or array");
    m_buffer += '\n';
    if (std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_out) != m_buffer.size() ||
        std::fflush(m_out) != 0)
        throw std::runtime_error("cannot write the JSON output");
    m_buffer.clear();
}

} // namespace torsion::core
