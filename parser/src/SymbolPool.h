#pragma once
// Symbols are made and dropped at the rate of macro calls (one per argument and per #local),
// far faster than anything else the parser allocates. A per-thread free list of symbol-sized
// blocks, handed to std::allocate_shared, turns each of those into a pop and a push instead of
// a trip through malloc; the blocks are ordinary operator-new blocks, so one freed on another
// thread is still freed correctly (it joins that thread's list).
#include "Value.h"

#include <cstddef>
#include <memory>
#include <new>

namespace pencil::sdl {

namespace detail {

// The free blocks of one size, returned to operator delete when the thread ends.
template <std::size_t Size> class FreeBlocks {
public:
    ~FreeBlocks() {
        while (head_) {
            Node* n = head_;
            head_ = n->next;
            ::operator delete(n);
        }
    }
    void* take() {
        if (!head_) return ::operator new(Size);
        Node* n = head_;
        head_ = n->next;
        return n;
    }
    void give(void* p) {
        Node* n = static_cast<Node*>(p);
        n->next = head_;
        head_ = n;
    }
    static FreeBlocks& local() {
        static thread_local FreeBlocks blocks;
        return blocks;
    }

private:
    struct Node {
        Node* next;
    };
    static_assert(Size >= sizeof(Node));
    Node* head_ = nullptr;
};

} // namespace detail

// A standard allocator over the free lists; single objects only (what allocate_shared asks for).
template <class T> struct PoolAllocator {
    using value_type = T;
    PoolAllocator() = default;
    template <class U> PoolAllocator(const PoolAllocator<U>&) {}
    T* allocate(std::size_t n) {
        if (n != 1) return static_cast<T*>(::operator new(n * sizeof(T)));
        return static_cast<T*>(detail::FreeBlocks<sizeof(T)>::local().take());
    }
    void deallocate(T* p, std::size_t n) {
        if (n != 1) return ::operator delete(p);
        detail::FreeBlocks<sizeof(T)>::local().give(p);
    }
    template <class U> bool operator==(const PoolAllocator<U>&) const { return true; }
};

// Under AddressSanitizer symbols come from malloc, so that a symbol used after it was dropped is
// still caught (a free list would hand its block straight to the next symbol).
#if defined(__SANITIZE_ADDRESS__)
#define PENCIL_SYMBOLS_FROM_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PENCIL_SYMBOLS_FROM_MALLOC 1
#endif
#endif

inline std::shared_ptr<Symbol> newSymbol() {
#ifdef PENCIL_SYMBOLS_FROM_MALLOC
    return std::make_shared<Symbol>();
#else
    return std::allocate_shared<Symbol>(PoolAllocator<Symbol>{});
#endif
}

} // namespace pencil::sdl
