#include <glint/heap.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace glint {

bool keep_heap_resident() {
#if defined(__GLIBC__)
    // Values from measurement (docs/benchmarks.md, "allocator"): a 2048x2048 RGBA8 frame is 16 MiB,
    // so blocks up to 32 MiB (glibc's largest mmap threshold on 64-bit) stay in the heap, and up to
    // 256 MiB of free heap top is kept instead of trimmed.
    bool ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
    ok = mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1 && ok;
    ok = mallopt(M_TOP_PAD, 64 << 20) == 1 && ok;
    return ok;
#else
    return false;
#endif
}

} // namespace glint
