#pragma once
// Real-to-complex FFT on FFTW 3 (double), safe to use from several threads at once.
//
// Plans: one per transform size, created once with FFTW_ESTIMATE under a process-wide mutex
// (the FFTW planner is not thread-safe) and kept in a cache for the life of the process
// (FFTW_ESTIMATE: planning costs microseconds and needs no wisdom; FFTW_MEASURE would cost
// 0.15-12 s per size). Execution uses fftw_execute_dft_r2c on the caller's arrays, which FFTW
// documents as thread-safe for distinct arrays. Arrays that do not have the SIMD alignment the
// plan was made for are copied through aligned per-thread scratch buffers, so any std::vector
// works; FftwRealBuffer / FftwComplexBuffer (fftw_malloc) avoid the copy.
//
// Output convention (FFTW's): X_b = sum_{j=0}^{n-1} x_j exp(-2 pi i j b / n), b = 0 .. n/2.

#include <complex>
#include <cstddef>
#include <span>

namespace torsion::core {

/// RAII array from fftw_malloc (SIMD-aligned), not copyable, movable.
template <typename T> class FftwBuffer
{
public:
    FftwBuffer() = default;
    explicit FftwBuffer(std::size_t size);
    ~FftwBuffer();
    FftwBuffer(const FftwBuffer &) = delete;
    FftwBuffer &operator=(const FftwBuffer &) = delete;
    FftwBuffer(FftwBuffer &&other) noexcept;
    FftwBuffer &operator=(FftwBuffer &&other) noexcept;

    [[nodiscard]] T *data() noexcept { return m_data; }
    [[nodiscard]] const T *data() const noexcept { return m_data; }
    [[nodiscard]] std::size_t size() const noexcept { return m_size; }
    [[nodiscard]] std::span<T> span() noexcept { return {m_data, m_size}; }
    [[nodiscard]] std::span<const T> span() const noexcept { return {m_data, m_size}; }
    T &operator[](std::size_t i) noexcept { return m_data[i]; }
    const T &operator[](std::size_t i) const noexcept { return m_data[i]; }

private:
    T *m_data = nullptr;
    std::size_t m_size = 0;
};

using FftwRealBuffer = FftwBuffer<double>;
using FftwComplexBuffer = FftwBuffer<std::complex<double>>;

/// A real-to-complex transform of one size. Cheap to construct (looks up the plan cache);
/// const member functions are thread-safe.
class RealFft
{
public:
    /// n >= 1. Throws InputError for n == 0, ComputationError if FFTW cannot plan.
    explicit RealFft(std::size_t n);

    [[nodiscard]] std::size_t size() const noexcept { return m_n; }
    [[nodiscard]] std::size_t outputSize() const noexcept { return m_n / 2 + 1; }

    /// out[b] = X_b for b = 0 .. n/2. in.size() must be n and out.size() at least n/2 + 1
    /// (only the first n/2 + 1 entries are written). `in` is not modified.
    /// Throws InputError on wrong sizes.
    void forward(std::span<const double> in, std::span<std::complex<double>> out) const;

    /// Number of plans in the process-wide cache (diagnostics, tests).
    [[nodiscard]] static std::size_t cachedPlanCount();

private:
    std::size_t m_n;
    const void *m_plan; ///< fftw_plan owned by the cache
};

} // namespace torsion::core
