// Process-wide tuning of glibc's allocator for Newton loops, which allocate and free the same
// large sparse matrices every iteration: above its mmap threshold glibc would map each one
// afresh and the kernel zero its pages on first touch (17 % of an EFG forming run, measured
// with perf). keep_freed_blocks() keeps freed blocks for reuse instead. Call it once, early.
#pragma once

namespace xefg {

void keep_freed_blocks();

}  // namespace xefg
