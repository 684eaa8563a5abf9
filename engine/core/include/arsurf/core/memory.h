// How the process's allocator treats the large per-point buffers every detection allocates and frees.
#pragma once

namespace arsurf::core {

// Lets the allocator keep memory that was freed for the next request instead of returning it to the system (glibc:
// blocks below 32 MB come from the heap, and up to 512 MB of free heap is kept; elsewhere, nothing changes). A
// detection allocates its per-point buffers afresh, and on a virtual machine the first touch of each 4 KB page
// costs about 16 µs (this project's: 64 MB take 265 ms to fault in, 4 ms to write again), so a stream of frames
// or repeated detections would spend more time faulting pages in than detecting. The cost: the process's resident
// memory stays at its high-water mark. Call once, first thing in main().
void keepFreedMemory();

}  // namespace arsurf::core
