// jemalloc's configuration, read once when the allocator starts (before main). Linked into the
// executables only (cmake/TorsionAllocator.cmake); libraries never choose the allocator.
//
// thp:always        back jemalloc's memory with transparent huge pages (MADV_HUGEPAGE), so an
//                   array of a million doubles costs a few page faults instead of two thousand;
// metadata_thp:auto the same for jemalloc's own metadata once it grows.
// MALLOC_CONF in the environment still overrides these for experiments.
extern "C" {
// The name and type are jemalloc's documented interface (a weak symbol in libjemalloc).
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables)
const char *malloc_conf = "thp:always,metadata_thp:auto";
}
