// An allocator whose arrays start at a 64-byte cache line, for data read in line-sized
// pieces (the obstacle grid's lane blocks): std::allocator gives 16 bytes, and a 64-byte
// piece at a 16-byte offset straddles two lines.
#pragma once

#include <cstddef>
#include <new>

namespace eulerlab {

inline constexpr std::size_t cache_line_bytes = 64;

template <class T>
struct LineAllocator {
    using value_type = T;
    LineAllocator() = default;
    template <class U>
    LineAllocator(const LineAllocator<U>&) {}
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{cache_line_bytes}));
    }
    void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{cache_line_bytes}); }
    template <class U>
    bool operator==(const LineAllocator<U>&) const {
        return true;
    }
};

}  // namespace eulerlab
