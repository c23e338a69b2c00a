// Cache-line-aligned storage for arrays that several threads write in disjoint chunks.
#pragma once
#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace sizetopo {

/// An allocator whose blocks start on a 64-byte cache line: chunks of a multiple of 8 doubles
/// then never share a line, so threads writing neighbouring chunks do not contend for it.
/// resize() leaves new elements default-initialised (numbers unset, not zeroed): the users fill
/// every new element anyway, and zeroing a rebuilt contact table of ~40 arrays first was ~3 %
/// of a deposition's fill.
template <class T> struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{64};
    CacheLineAllocator() = default;
    template <class U> CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, alignment); }
    template <class U> void construct(U* p) { ::new (static_cast<void*>(p)) U; }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <class U> bool operator==(const CacheLineAllocator<U>&) const { return true; }
};
template <class T> using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace sizetopo
