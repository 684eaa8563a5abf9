// keepFreedMemory() must change how glibc's allocator serves the per-point buffers of a detection.
#include <gtest/gtest.h>

#include <cstdlib>

#include "arsurf/core/memory.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace arsurf::core {
namespace {

// A 640×480 frame's per-point buffer of floats is 1.2 MB: glibc's default (a 128 KB mmap threshold, growing only
// as mmapped blocks are freed) would map it afresh and unmap it on free, so every frame would fault its pages in
// again. After keepFreedMemory() it must come from the heap: the count of mmapped blocks does not change.
TEST(Memory, KeepFreedMemoryServesFrameBuffersFromTheHeap) {
#if defined(__GLIBC__)
  keepFreedMemory();
  const std::size_t before = mallinfo2().hblks;
  void* p = std::malloc(std::size_t{640} * 480 * sizeof(float));
  ASSERT_NE(p, nullptr);
  const std::size_t during = mallinfo2().hblks;
  std::free(p);
  EXPECT_EQ(during, before);
#else
  GTEST_SKIP() << "keepFreedMemory() only changes glibc's allocator";
#endif
}

}  // namespace
}  // namespace arsurf::core
