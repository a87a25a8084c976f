#pragma once
// libsndfile, loaded the first time an audio file is read (QLibrary, libsndfile.so.1) rather than
// linked: with its seven codec libraries it would add about 1.5 ms to the start of every process
// (the CLI's one-run commands take about 60 ms in all), most of which never read audio. The
// functions are libsndfile's own (sf_open() ...), under the names below; the header's types and
// constants are used as they are.
// Thread-safety: any thread (the library is loaded once).

#include <sndfile.h>

namespace torsion::core::detail::sndfile {

/// Loads the library if it is not yet; throws std::runtime_error naming it and the loader's
/// reason when it cannot be loaded or lacks a function.
void load();

// libsndfile's functions; each but close() loads the library first (and throws what load()
// throws).
SNDFILE *open(const char *path, int mode, SF_INFO *info);
int close(SNDFILE *file) noexcept;
int command(SNDFILE *file, int command, void *data, int size);
sf_count_t readfDouble(SNDFILE *file, double *frames, sf_count_t count);
int error(SNDFILE *file);
const char *strerror(SNDFILE *file);
const char *getString(SNDFILE *file, int type);

} // namespace torsion::core::detail::sndfile
