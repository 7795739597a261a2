#include "framework/core/allocator_tuning.hpp"

#include <malloc.h>

namespace xefg {

void keep_freed_blocks() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace xefg
