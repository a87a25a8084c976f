#include <torsion/core/Error.h>

namespace torsion::core {

std::string formatLocation(const InputLocation &where)
{
    std::string s = where.file;
    if (where.line > 0) {
        s += ':' + std::to_string(where.line);
        if (where.column > 0)
            s += ':' + std::to_string(where.column);
    }
    if (!where.field.empty())
        s += (s.empty() ? "" : " ") + ("(" + where.field + ")");
    return s;
}

InputError::InputError(InputLocation where, const std::string &message)
    : std::runtime_error([&] {
          const std::string loc = formatLocation(where);
          return loc.empty() ? message : loc + ": " + message;
      }()),
      m_where(std::move(where)), m_message(message)
{}

} // namespace torsion::core
