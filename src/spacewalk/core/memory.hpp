#pragma once
/// \file memory.hpp
/// Large flat arrays backed by transparent huge pages.
///
/// Why: the first touch of a fresh 4 KiB page is a page fault (a trap through the
/// hypervisor on a virtual machine), so filling a fresh large array can cost far more than
/// rewriting it, and the faults, not the arithmetic, can set the cost of loading a mesh and
/// building its adjacency. Advising the range as huge pages (2 MiB) before the first touch
/// takes one fault per 2 MiB instead of per 4 KiB (docs/BENCHMARKS.md, "Load", has the
/// figures). The advice is a hint: where transparent huge pages are off, or on other
/// systems, nothing changes.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sw {

/// Ranges smaller than this are not advised: they hold less than two huge pages.
inline constexpr std::size_t kHugePageAdviceMinBytes = std::size_t(4) << 20;

/// Ask the kernel to back [p, p+bytes) with huge pages when it is first touched.
/// Harmless on memory already touched, and a no-op where unsupported.
/// \param p      start of the range (nullptr: nothing is done)
/// \param bytes  length of the range; below kHugePageAdviceMinBytes nothing is done
inline void advise_huge_pages(const void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kHugePageAdviceMinBytes || p == nullptr) return;
  constexpr std::uintptr_t kPage = 4096;
  std::uintptr_t a = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (b > a) (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// v.reserve(n), with the new storage advised as huge pages before anything touches it.
/// Call it on an empty vector, before the first element is written, for the full effect.
/// \param v  the vector; unchanged when its capacity is already at least n
/// \param n  the capacity wanted, in elements
template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

/// Room in `v` for at least n elements: on growth, the new storage is advised as huge pages
/// before the elements are copied into it (then by at least doubling: amortised O(1) growth).
/// \param v  the vector; its elements are kept, in order
/// \param n  the capacity wanted, in elements
template <class T, class A>
void grow_huge(std::vector<T, A>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T, A> w;
  reserve_huge(w, n > 2 * v.capacity() ? n : 2 * v.capacity());
  w.insert(w.end(), v.begin(), v.end());
  v.swap(w);
}

/// An allocator whose resize() leaves new elements of trivial types uninitialised (default-
/// initialised), for arrays that are written right after they grow: no pass of zeros first.
template <class T>
struct UninitAllocator : std::allocator<T> {
  /// The same allocator for elements of type U (what std::allocator_traits rebinds to).
  template <class U>
  struct rebind {
    using other = UninitAllocator<U>;  ///< UninitAllocator of U
  };
  UninitAllocator() = default;
  /// From an allocator of another element type (stateless: nothing to copy).
  template <class U>
  UninitAllocator(const UninitAllocator<U>&) noexcept {}
  /// Default-initialise the element at p: trivial types are left uninitialised.
  /// \param p  storage for one U
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  /// Construct the element at p from `args`, as std::allocator does.
  /// \param p     storage for one U
  /// \param args  the arguments of U's constructor
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A vector of n copies of `value` on huge pages (see reserve_huge).
/// \param n      number of elements
/// \param value  the value of each element
/// \return the vector of n copies of value
template <class T>
std::vector<T> make_huge_vector(std::size_t n, const T& value = T()) {
  std::vector<T> v;
  reserve_huge(v, n);
  v.assign(n, value);
  return v;
}

}  // namespace sw
