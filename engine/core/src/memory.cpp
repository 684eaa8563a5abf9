#include "arsurf/core/memory.h"

// Any C library header defines __GLIBC__ on glibc; the test below needs one first, or it is silently false.
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace arsurf::core {

void keepFreedMemory() {
#if defined(__GLIBC__)
  // 32 MB is glibc's largest mmap threshold (HEAP_MAX_SIZE / 2 on 64-bit); setting it also stops glibc from
  // moving the threshold and the trim threshold by itself.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace arsurf::core
