#pragma once
// A vector whose resize leaves its new elements unwritten instead of zeroing them: for the large
// arrays that a loop on all cores then fills, element by element. A resize of a std::vector
// writes every new element first, on one core, and on a small virtual machine it is the first
// touch of fresh memory, with the page faults that brings: the 5 MB of a crown's triangles in
// its hierarchy took some 3 ms to be zeroed, twice what the loop that fills them takes.
//
// Only for types with nothing to destroy. Every element must be made before it is read: written
// (a trivially copyable type, which any bytes make an object of) or made in place
// (`makeAt`).

#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace opal {

template <class T>
class LeftUnwritten : public std::allocator<T> {
    static_assert(std::is_trivially_destructible_v<T>, "an element left unwritten must need no destruction");

public:
    template <class U>
    struct rebind {
        using other = LeftUnwritten<U>;
    };
    LeftUnwritten() = default;
    template <class U>
    LeftUnwritten(const LeftUnwritten<U>&) noexcept {}

    // A new element without a value: left as the memory was.
    template <class U>
    void construct(U*) noexcept {}
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

template <class T>
using UnfilledVector = std::vector<T, LeftUnwritten<T>>;

// Makes element `index` of `vector` from `args`, over whatever its memory held.
template <class T, class... Args>
void makeAt(UnfilledVector<T>& vector, std::size_t index, Args&&... args) {
    ::new (static_cast<void*>(vector.data() + index)) T(std::forward<Args>(args)...);
}

}  // namespace opal
