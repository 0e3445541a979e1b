// Process-wide allocator advice for programs that render many frames.
//
// Mesa's draw path (llvmpipe, lavapipe and OSMesa alike) and glint's readback allocate and free
// buffers of several megabytes per frame. Under glibc's defaults such blocks are returned to the
// kernel on free (heap trim, or munmap for blocks above the dynamic mmap threshold) and faulted in
// again, page by page, on the next frame. keep_heap_resident() asks glibc to keep them: it raises
// M_TRIM_THRESHOLD and M_TOP_PAD and fixes M_MMAP_THRESHOLD at its 32 MiB maximum. The `glint` CLI
// calls it first thing; an embedder that renders in a loop can call it, or set the same through
// the environment:
// GLIBC_TUNABLES=glibc.malloc.trim_threshold=268435456:glibc.malloc.top_pad=67108864:glibc.malloc.mmap_threshold=33554432
// It changes allocation policy only, never results; it returns false where the C library does not
// support it (not glibc), which is harmless.
#pragma once

namespace glint {

bool keep_heap_resident();

} // namespace glint
