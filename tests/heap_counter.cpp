#include "heap_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> inUse{0}, peak{0};
constexpr std::size_t kHeader = alignof(std::max_align_t); // keeps the block's alignment

void* allocate(std::size_t size) {
    auto* block = static_cast<unsigned char*>(std::malloc(size + kHeader));
    if (!block)
        throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(block) = size;
    std::size_t now = inUse += size;
    for (std::size_t seen = peak; now > seen && !peak.compare_exchange_weak(seen, now);)
        ;
    return block + kHeader;
}

void release(void* pointer) {
    if (!pointer)
        return;
    auto* block = static_cast<unsigned char*>(pointer) - kHeader;
    inUse -= *reinterpret_cast<std::size_t*>(block);
    std::free(block);
}

} // namespace

// Every form that a replaced delete may receive must be replaced too: std::stable_sort's
// temporary buffer comes from the nothrow new and goes back through the sized delete, which would
// otherwise step back kHeader bytes from a block that has no header (ASan found it).
void* operator new(std::size_t size) {
    return allocate(size);
}
void* operator new[](std::size_t size) {
    return allocate(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
    return operator new(size, tag);
}
void operator delete(void* pointer) noexcept {
    release(pointer);
}
void operator delete[](void* pointer) noexcept {
    release(pointer);
}
void operator delete(void* pointer, std::size_t) noexcept {
    release(pointer);
}
void operator delete[](void* pointer, std::size_t) noexcept {
    release(pointer);
}
void operator delete(void* pointer, const std::nothrow_t&) noexcept {
    release(pointer);
}
void operator delete[](void* pointer, const std::nothrow_t&) noexcept {
    release(pointer);
}

namespace illum::test {

std::size_t heapInUse() {
    return inUse;
}
std::size_t resetHeapPeak() {
    return peak = inUse.load();
}
std::size_t heapPeak() {
    return peak;
}

} // namespace illum::test
