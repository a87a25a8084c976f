// Text fields and integers of a universal file (Uff58Format.h).

#include "Uff58Format.h"

#include <QStringDecoder>

#include <charconv>

namespace torsion::core::uff58 {

constexpr std::string_view kBlanks = " \t\r\v\f";

std::string_view trim(std::string_view s)
{
    const std::size_t b = s.find_first_not_of(kBlanks);
    if (b == std::string_view::npos)
        return {};
    const std::size_t e = s.find_last_not_of(kBlanks);
    return s.substr(b, e - b + 1);
}

/// A text field of the file as UTF-8: kept when valid UTF-8, else read as Latin-1 (older
/// exports write "°" as the single byte 0xB0).
std::string textField(std::string_view raw)
{
    const std::string_view t = trim(raw);
    QStringDecoder utf8(QStringDecoder::Utf8);
    const QString s = utf8(QByteArrayView(t.data(), static_cast<qsizetype>(t.size())));
    if (!utf8.hasError())
        return std::string(t);
    return QString::fromLatin1(t.data(), static_cast<qsizetype>(t.size())).toStdString();
}

/// "NONE" (the description's "not used") and blanks give an empty text.
std::string labelField(std::string_view raw)
{
    std::string s = textField(raw);
    return s == "NONE" || s == "none" ? std::string() : s;
}

/// A short printable excerpt of a line for messages.
std::string excerpt(std::string_view line)
{
    std::string out;
    for (const char c : trim(line).substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7F) {
            out += c;
        } else {
            static const char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        }
    }
    if (trim(line).size() > 40)
        out += "...";
    return out;
}

/// The blank-delimited field starting at p, for messages.
std::string_view fieldAt(const char *p, const char *end)
{
    const char *q = p;
    while (q < end && *q != ' ' && *q != '\t' && *q != '\r' && *q != '\n')
        ++q;
    return std::string_view(p, static_cast<std::size_t>(q - p));
}

std::string numberText(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::optional<std::int64_t> parseInteger(std::string_view s)
{
    s = trim(s);
    if (s.empty())
        return std::nullopt;
    if (s.front() == '+')
        s.remove_prefix(1);
    std::int64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return std::nullopt;
    return v;
}

std::vector<std::string_view> splitBlanks(std::string_view s)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isBlank(s[i]))
            ++i;
        const std::size_t b = i;
        while (i < s.size() && !isBlank(s[i]))
            ++i;
        if (i > b)
            out.push_back(s.substr(b, i - b));
    }
    return out;
}

bool isDelimiter(std::string_view line)
{
    return trim(line) == "-1";
}

} // namespace torsion::core::uff58
