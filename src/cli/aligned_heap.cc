// The aerial_lift executable's operator new: every heap block of 64 bytes or more starts on a
// 64-byte boundary. Vectorised loops (Eigen's, ours) peel their first elements up to an alignment
// boundary, so a float buffer's address decides the order of its sums; with blocks placed on
// cache lines, a training's floating point results no longer depend on where the allocator put
// its buffers. That is what makes a run reproducible to the bit across processes whose heaps
// differ: a block trained by an MPI rank (MPI_Init changes the heap's layout) equals the same
// block trained by a plain command. Written by hand: the C++ standard's replaceable allocation
// functions are the only way to set this for every std::vector at once.

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kAlignment = 64;

void* allocate(std::size_t size) {
  if (size < kAlignment) return std::malloc(size == 0 ? 1 : size);
  return std::aligned_alloc(kAlignment, (size + kAlignment - 1) / kAlignment * kAlignment);
}

}  // namespace

void* operator new(std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
