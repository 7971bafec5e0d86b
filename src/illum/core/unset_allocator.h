// An allocator that leaves a trivially constructible value unset when a container makes it with
// no initialiser (std::vector's resize), so that an array every element of which is about to be
// written over is not filled first. In: a size. Out: memory that std::vector can use.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace illum {

/// std::allocator, except that a value made with no arguments is default-initialised (for a
/// trivial type: left as the memory holds it) rather than value-initialised (zeroed).
template <class T> struct UnsetAllocator : std::allocator<T> {
    static_assert(std::is_trivially_default_constructible_v<T>);
    template <class U> struct rebind { using other = UnsetAllocator<U>; };
    UnsetAllocator() = default;
    template <class U> UnsetAllocator(const UnsetAllocator<U>&) noexcept {}
    template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

} // namespace illum
