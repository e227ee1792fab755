// How the process's allocator keeps memory between the phases of a run (both executables call
// keepFreedMemoryForReuse() first thing in main).
//
// A run allocates and frees many blocks of 0.1–2 MB in its set-up (the statics' rounds of
// assembly, the factorizations tried, the triplet lists) and grows its records during the time
// steps. glibc's defaults hand every block above 128 KB back to the kernel as soon as it is
// freed (mmap threshold) and trim the heap above 128 KB of free space, so the next allocation
// takes fresh pages again, one page fault per 4 KiB touched. Measured on the EN 50318 run
// (0.5 m, 0.5 ms): 6 500 minor faults in the first run of a process, ~670 in each later one; on
// the development VM a fault costs ~7 µs, i.e. 0.045 s, a tenth of the run. Keeping blocks up to
// 32 MiB on the heap and trimming only above 256 MiB of free space leaves ~2 600 faults in the
// first run (the memory the run really needs) and ~50 in later ones. Larger blocks (the records
// of very long runs) are still mapped and returned.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace catenaria::app {

inline void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

}  // namespace catenaria::app
