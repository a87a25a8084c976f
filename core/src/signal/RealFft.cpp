#include <torsion/core/signal/RealFft.h>

#include <torsion/core/Error.h>

#include <fftw3.h>

#include <map>
#include <mutex>
#include <new>
#include <string>
#include <utility>

namespace torsion::core {

template <typename T> FftwBuffer<T>::FftwBuffer(std::size_t size) : m_size(size)
{
    if (size == 0)
        return;
    m_data = static_cast<T *>(fftw_malloc(sizeof(T) * size));
    if (!m_data)
        throw std::bad_alloc();
    for (std::size_t i = 0; i < size; ++i)
        new (m_data + i) T{};
}

template <typename T> FftwBuffer<T>::~FftwBuffer()
{
    fftw_free(m_data); // T is trivially destructible (double, std::complex<double>)
}

template <typename T>
FftwBuffer<T>::FftwBuffer(FftwBuffer &&other) noexcept
    : m_data(std::exchange(other.m_data, nullptr)), m_size(std::exchange(other.m_size, 0))
{}

template <typename T> FftwBuffer<T> &FftwBuffer<T>::operator=(FftwBuffer &&other) noexcept
{
    if (this != &other) {
        fftw_free(m_data);
        m_data = std::exchange(other.m_data, nullptr);
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

template class FftwBuffer<double>;
template class FftwBuffer<std::complex<double>>;

namespace {

// Process-wide plan cache. Plans are created (FFTW planner: not thread-safe) and looked up
// under one mutex; executing a plan with the new-array interface is thread-safe.
class PlanCache
{
public:
    static PlanCache &instance()
    {
        static PlanCache cache;
        return cache;
    }

    fftw_plan plan(std::size_t n)
    {
        const std::lock_guard lock(m_mutex);
        if (auto it = m_plans.find(n); it != m_plans.end())
            return it->second;
        // Plan on fftw_malloc'ed arrays (SIMD-aligned); callers' arrays with the same alignment
        // are executed directly, others go through aligned scratch.
        FftwRealBuffer in(n);
        FftwComplexBuffer out(n / 2 + 1);
        fftw_plan p =
            fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(),
                                 reinterpret_cast<fftw_complex *>(out.data()), FFTW_ESTIMATE);
        if (!p)
            throw ComputationError("FFTW could not plan a real transform of size " +
                                   std::to_string(n));
        m_plans.emplace(n, p);
        return p;
    }

    std::size_t size()
    {
        const std::lock_guard lock(m_mutex);
        return m_plans.size();
    }

    PlanCache(const PlanCache &) = delete;
    PlanCache &operator=(const PlanCache &) = delete;

private:
    PlanCache() = default;
    ~PlanCache()
    {
        for (auto &entry : m_plans)
            fftw_destroy_plan(entry.second);
    }
    std::mutex m_mutex;
    std::map<std::size_t, fftw_plan> m_plans;
};

bool aligned(const void *p)
{
    // fftw_alignment_of is 0 for the alignment FFTW's own allocator gives.
    return fftw_alignment_of(const_cast<double *>(static_cast<const double *>(p))) == 0;
}

} // namespace

RealFft::RealFft(std::size_t n) : m_n(n), m_plan(nullptr)
{
    if (n == 0)
        throw InputError(InputLocation{{}, 0, 0, "n"}, "FFT size must be at least 1");
    if (n > static_cast<std::size_t>(1) << 30)
        throw InputError(InputLocation{{}, 0, 0, "n"}, "FFT size too large");
    m_plan = PlanCache::instance().plan(n);
}

void RealFft::forward(std::span<const double> in, std::span<std::complex<double>> out) const
{
    if (in.size() != m_n)
        throw InputError(InputLocation{{}, 0, 0, "in"},
                         "FFT input has " + std::to_string(in.size()) + " samples, expected " +
                             std::to_string(m_n));
    if (out.size() < outputSize())
        throw InputError(InputLocation{{}, 0, 0, "out"},
                         "FFT output has room for " + std::to_string(out.size()) +
                             " bins, expected " + std::to_string(outputSize()));
    auto *plan = static_cast<fftw_plan>(const_cast<void *>(m_plan));
    if (aligned(in.data()) && aligned(out.data())) {
        // r2c out of place does not write its input (FFTW_PRESERVE_INPUT is the r2c default).
        fftw_execute_dft_r2c(plan, const_cast<double *>(in.data()),
                             reinterpret_cast<fftw_complex *>(out.data()));
        return;
    }
    thread_local FftwRealBuffer scratchIn;
    thread_local FftwComplexBuffer scratchOut;
    if (scratchIn.size() < m_n)
        scratchIn = FftwRealBuffer(m_n);
    if (scratchOut.size() < outputSize())
        scratchOut = FftwComplexBuffer(outputSize());
    std::copy(in.begin(), in.end(), scratchIn.data());
    fftw_execute_dft_r2c(plan, scratchIn.data(),
                         reinterpret_cast<fftw_complex *>(scratchOut.data()));
    std::copy(scratchOut.data(), scratchOut.data() + outputSize(), out.data());
}

std::size_t RealFft::cachedPlanCount()
{
    return PlanCache::instance().size();
}

} // namespace torsion::core
