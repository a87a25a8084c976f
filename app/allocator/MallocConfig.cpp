// jemalloc's configuration, read once when the allocator starts (before main). Linked into the
// executables only (cmake/TorsionAllocator.cmake); libraries never choose the allocator.
//
// thp:always        back jemalloc's memory with transparent huge pages (MADV_HUGEPAGE), so an
//                   array of a million doubles costs a few page faults instead of two thousand;
// metadata_thp:auto the same for jemalloc's own metadata once it grows;
// narenas:1         one arena for every thread. The analysis hands large arrays from thread
//                   to thread (a chunk parsed on a worker, joined on the main thread), and an
//                   array goes back to the arena of the thread that allocated it: with an arena
//                   per thread the next array on another thread could not reuse its pages and
//                   got fresh ones, which the kernel zeroes (14 of the 56 MiB the 60 s track
//                   touched). Large allocations are a few hundred a run and small ones come
//                   from each thread's cache, so the one arena's lock is not contended.
// MALLOC_CONF in the environment still overrides these for experiments.
extern "C" {
// The name and type are jemalloc's documented interface (a weak symbol in libjemalloc).
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables)
const char *malloc_conf = "thp:always,metadata_thp:auto,narenas:1";
}
