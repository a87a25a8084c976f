// The executables' allocator (cmake/TorsionAllocator.cmake): a large array starts on a 2 MiB
// boundary (app/allocator/LargeArrays.cpp), small ones are as malloc gives them, an array freed
// on another thread is reused (one arena, MallocConfig.cpp), and the allocating operators keep
// the standard's failure contract. Linked like the executables; in a sanitizer build the
// sanitizers keep their own allocator and only the contract is checked.
#include <QTest>

#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <thread>
#include <vector>

namespace {

bool onHugePageBoundary(const void *p)
{
    return reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t{2} << 20) == 0;
}

int g_handlerCalls = 0;

} // namespace

class TestAllocator : public QObject
{
    Q_OBJECT

private slots:
    void largeArraysStartOnAHugePage()
    {
#ifndef TORSION_ALLOCATOR_LINKED
        QSKIP("the sanitizers' allocator (no TorsionAllocator in this build)");
#endif
        for (const std::size_t bytes : {std::size_t{1} << 20, std::size_t{3} << 20,
                                        std::size_t{5'760'000}, std::size_t{64} << 20}) {
            std::vector<double> v;
            v.reserve(bytes / sizeof(double));
            QVERIFY2(onHugePageBoundary(v.data()), qPrintable(QString::number(bytes)));
            v.assign(bytes / sizeof(double), 1.5); // the memory is usable to its end
            QCOMPARE(v.back(), 1.5);
            const std::unique_ptr<char[]> raw(new char[bytes]);
            QVERIFY(onHugePageBoundary(raw.get()));
        }
        // Small ones are packed as malloc packs them: not all on a 2 MiB boundary.
        std::vector<std::unique_ptr<double[]>> small;
        int aligned = 0;
        for (int k = 0; k < 64; ++k) {
            small.emplace_back(new double[1000]);
            aligned += onHugePageBoundary(small.back().get()) ? 1 : 0;
        }
        QVERIFY(aligned < 4);
    }

    void anArrayFreedOnAnotherThreadIsReused()
    {
#ifndef TORSION_ALLOCATOR_LINKED
        QSKIP("the sanitizers' allocator (no TorsionAllocator in this build)");
#endif
        // An array made on a worker and freed on this thread (a parsed chunk joined here): the
        // next array of that size made here gets its pages back (one arena for every thread)
        // instead of fresh ones the kernel has to zero.
        constexpr std::size_t bytes = std::size_t{6} << 20;
        int reused = 0;
        for (int k = 0; k < 4; ++k) {
            char *made = nullptr;
            std::thread([&] {
                made = new char[bytes];
                made[0] = made[bytes - 1] = 1;
            }).join();
            delete[] made;
            const std::unique_ptr<char[]> again(new char[bytes]);
            reused += again.get() == made ? 1 : 0;
        }
        QVERIFY2(reused >= 3, qPrintable(QString::number(reused)));
    }

    void failuresKeepTheStandardContract()
    {
#ifndef TORSION_ALLOCATOR_LINKED
        QSKIP("the sanitizers' allocator (no TorsionAllocator in this build)");
#endif
        const std::size_t absurd = std::numeric_limits<std::size_t>::max() / 4;
        // nothrow: null; throwing: std::bad_alloc after the new-handler had its say.
        QCOMPARE(static_cast<void *>(new (std::nothrow) char[absurd]), nullptr);
        g_handlerCalls = 0;
        std::set_new_handler([] {
            if (++g_handlerCalls == 2)
                std::set_new_handler(nullptr); // gives up: the next failure throws
        });
        QVERIFY_THROWS_EXCEPTION(std::bad_alloc, {
            void *volatile p = ::operator new(absurd); // volatile: the call is made
            ::operator delete(p);
        });
        QCOMPARE(g_handlerCalls, 2);
        std::set_new_handler(nullptr);
        // Zero bytes: a unique, valid pointer.
        void *a = ::operator new(0);
        void *b = ::operator new(0);
        QVERIFY(a && b && a != b);
        ::operator delete(a);
        ::operator delete(b);
    }
};

QTEST_GUILESS_MAIN(TestAllocator)
#include "tst_allocator.moc"
