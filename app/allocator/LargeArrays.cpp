// Global operator new for the executables (cmake/TorsionAllocator.cmake): an allocation of
// kLargeBytes or more starts on a 2 MiB boundary, so that every page of it can be a transparent
// huge page.
//
// Why: jemalloc marks its mappings MADV_HUGEPAGE (MallocConfig.cpp), but a large array placed at
// an arbitrary 4 KiB boundary begins inside a 2 MiB frame that is only partly its own, and the
// kernel maps that frame 4 KiB at a time. On this kind of virtual machine a 4 KiB fault costs
// about 9 us: the 60 s run-up's edge, angle and time arrays took about 1 100 such faults (10 ms
// of its 85 ms), against about 30 huge-page faults for the aligned rest. Aligned, the process
// takes about 600 faults in all, most of them the dynamic loader's.
//
// The alignment costs address space only: jemalloc keeps the space before the boundary for
// smaller allocations. Freeing is unchanged (the default operator delete calls free(), which
// takes aligned memory too), so only the allocating forms are replaced here.
#include <stdlib.h> // posix_memalign

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
/// From half a huge page up: a smaller array is mostly inside frames shared with others.
constexpr std::size_t kLargeBytes = std::size_t{1} << 20;

void *tryAllocate(std::size_t bytes) noexcept
{
    if (bytes < kLargeBytes)
        return std::malloc(bytes == 0 ? 1 : bytes);
    void *p = nullptr; // posix_memalign: any size (aligned_alloc wants a multiple of the alignment)
    return posix_memalign(&p, kHugePageBytes, bytes) == 0 ? p : nullptr;
}

/// The standard's loop: on failure call the new-handler until there is none.
void *allocate(std::size_t bytes)
{
    while (true) {
        if (void *p = tryAllocate(bytes))
            return p;
        const std::new_handler handler = std::get_new_handler();
        if (!handler)
            throw std::bad_alloc();
        handler();
    }
}

void *allocateNoThrow(std::size_t bytes) noexcept
{
    try {
        return allocate(bytes);
    } catch (...) {
        return nullptr;
    }
}

} // namespace

void *operator new(std::size_t bytes)
{
    return allocate(bytes);
}

void *operator new[](std::size_t bytes)
{
    return allocate(bytes);
}

void *operator new(std::size_t bytes, const std::nothrow_t &) noexcept
{
    return allocateNoThrow(bytes);
}

void *operator new[](std::size_t bytes, const std::nothrow_t &) noexcept
{
    return allocateNoThrow(bytes);
}
