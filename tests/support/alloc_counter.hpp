// Counting global allocator for tests: include in exactly one test source file; wrap the code
// under test in an AllocationScope and read count(). Used to prove the FDEM step loop allocates nothing.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace jetgroove::testing {
inline std::atomic<long long> g_allocations{0};
inline std::atomic<bool> g_counting{false};

class AllocationScope {
public:
  AllocationScope() { start_ = g_allocations.load(); g_counting = true; }
  ~AllocationScope() { g_counting = false; }
  long long count() const { return g_allocations.load() - start_; }

private:
  long long start_ = 0;
};
}  // namespace jetgroove::testing

inline void* jetgroove_counted_alloc(std::size_t n) {
  if (jetgroove::testing::g_counting) ++jetgroove::testing::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

void* operator new(std::size_t n) { return jetgroove_counted_alloc(n); }
void* operator new[](std::size_t n) { return jetgroove_counted_alloc(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (jetgroove::testing::g_counting) ++jetgroove::testing::g_allocations;
  if (void* p = std::aligned_alloc(static_cast<std::size_t>(a), (n + static_cast<std::size_t>(a) - 1) /
                                                                    static_cast<std::size_t>(a) * static_cast<std::size_t>(a)))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
