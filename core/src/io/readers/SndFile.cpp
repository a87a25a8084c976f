#include "io/readers/SndFile.h"

#include <QLibrary>

#include <stdexcept>
#include <string>

namespace torsion::core::detail::sndfile {

namespace {

/// The library's functions, resolved once.
struct Api
{
    decltype(&::sf_open) open = nullptr;
    decltype(&::sf_close) close = nullptr;
    decltype(&::sf_command) command = nullptr;
    decltype(&::sf_readf_double) readfDouble = nullptr;
    decltype(&::sf_error) error = nullptr;
    decltype(&::sf_strerror) strerror = nullptr;
    decltype(&::sf_get_string) getString = nullptr;
    std::string failure; ///< why it could not be loaded, empty when it was
};

template <typename F> bool resolve(QLibrary &library, const char *name, F &function)
{
    function = reinterpret_cast<F>(library.resolve(name));
    return function != nullptr;
}

Api loadApi()
{
    Api api;
    // The soname libsndfile.so.1 (the ABI sndfile.h describes), not the development link.
    QLibrary library(QStringLiteral("sndfile"), 1);
    if (!library.load()) {
        api.failure = library.errorString().toStdString();
        return api;
    }
    // The library stays loaded for the process (QLibrary's destructor does not unload it).
    const bool all =
        resolve(library, "sf_open", api.open) && resolve(library, "sf_close", api.close) &&
        resolve(library, "sf_command", api.command) &&
        resolve(library, "sf_readf_double", api.readfDouble) &&
        resolve(library, "sf_error", api.error) && resolve(library, "sf_strerror", api.strerror) &&
        resolve(library, "sf_get_string", api.getString);
    if (!all)
        api.failure = library.errorString().toStdString();
    return api;
}

const Api &api()
{
    static const Api loaded = loadApi();
    return loaded;
}

} // namespace

void load()
{
    if (!api().failure.empty())
        throw std::runtime_error("audio files are read with libsndfile (libsndfile.so.1), which "
                                 "could not be loaded: " +
                                 api().failure);
}

SNDFILE *open(const char *path, int mode, SF_INFO *info)
{
    load();
    return api().open(path, mode, info);
}

int close(SNDFILE *file) noexcept
{
    return api().close(file);
}

int command(SNDFILE *file, int command, void *data, int size)
{
    load();
    return api().command(file, command, data, size);
}

sf_count_t readfDouble(SNDFILE *file, double *frames, sf_count_t count)
{
    load();
    return api().readfDouble(file, frames, count);
}

int error(SNDFILE *file)
{
    load();
    return api().error(file);
}

const char *strerror(SNDFILE *file)
{
    load();
    load();
    return api().strerror(file);
}

const char *getString(SNDFILE *file, int type)
{
    load();
    return api().getString(file, type);
}

} // namespace torsion::core::detail::sndfile
