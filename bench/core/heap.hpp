#pragma once
// The C library's heap, set up for measuring (docs/driver-behaviour.md).
// glibc gives freed memory at the top of its heap back to the kernel once
// more than a threshold of it is free, and that threshold only grows as the
// process frees large blocks. llvmpipe allocates and frees its binning memory
// every frame, so until the threshold had grown each frame faulted in fresh
// zeroed pages: the first seconds of a run drew frames four times slower than
// the rest. Fixed thresholds keep freed memory mapped instead, and the heap
// stays at its peak size.
namespace litbench {

void keep_freed_memory_mapped();

}  // namespace litbench
