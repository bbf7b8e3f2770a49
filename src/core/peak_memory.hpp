// Peak resident memory of this process, for summary.json.
#pragma once

#include <cstdint>

namespace otm {

// The largest resident set size of the process so far [bytes]: VmHWM of /proc/self/status
// (Linux, printed in kB = KiB), else getrusage ru_maxrss (KiB on Linux; it can lag VmHWM by a
// few hundred KiB, the kernel's per-thread RSS counters being folded in lazily). 0 if neither
// is available.
std::int64_t peak_resident_bytes();

}  // namespace otm
