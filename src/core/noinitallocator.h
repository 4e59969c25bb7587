// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <new>

namespace pipestep {

// An allocator whose resize() leaves new elements of trivial types uninitialised: the write
// log grows by a whole span and is then filled, so zeroing it first would write it twice.
template <class T>
struct NoInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = NoInitAllocator<U>;
    };
    NoInitAllocator() = default;
    template <class U>
    NoInitAllocator(const NoInitAllocator<U>&) noexcept
    {
    }
    template <class U>
    void construct(U* p) noexcept
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

} // namespace pipestep
