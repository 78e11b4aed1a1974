// The long jobs (pds_fit, pds_diagnose, the fit benchmarks) run thousands of simulations that each
// allocate and free the same large blocks (a 120 s run's samples, a sensitivity run's ~20 MB of
// sensitivities). glibc returns a freed block above 128 KiB to the kernel, so every run
// page-faulted its memory back in: in bench_fit 288 000 faults and 2.9 s of system time out of
// 18 s of CPU; with the memory retained, 32 000 and 0.3 s.
#pragma once

namespace pds {

// Process-wide: freed memory stays in the process (up to the peak in use) for the next run.
// Call once at the start of main. No effect outside glibc.
void retainFreedHeapMemory();

}  // namespace pds
