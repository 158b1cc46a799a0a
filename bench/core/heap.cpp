#include "core/heap.hpp"

#include <malloc.h>

namespace litbench {

void keep_freed_memory_mapped() {
#ifdef __GLIBC__
    mallopt(M_TRIM_THRESHOLD, 1 << 30);   // up to 1 GiB free at the top before any goes back
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks below 32 MiB from the heap, reused when freed (glibc's maximum)
#endif
}

}  // namespace litbench
