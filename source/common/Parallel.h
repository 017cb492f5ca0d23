#pragma once
// OpenMP regions that cost nothing when they would run on one thread.
//
// A `#pragma omp parallel` whose `if` clause is false, or that runs with one thread, still goes
// through the runtime: libgomp builds a team and ends it with a futex wake-up, a system call
// (about 2-3 us per region on the shared 2-core VM; a DEM-only step enters 5-10 regions for a
// few hundred spheres: doc/performance.md "DEM-only runs"). inParallelRegion calls the body
// directly in that case; the body's orphaned `#pragma omp for` then runs every iteration on the
// calling thread, in order, exactly as a team of one would.
#include <omp.h>

namespace blocksph {

/// Runs body() in a parallel region when `parallel` holds and more than one thread is
/// available, else on the calling thread. body may contain orphaned worksharing constructs
/// (`#pragma omp for`) and use omp_get_thread_num() (0 when serial).
template <class Body>
void inParallelRegion(bool parallel, Body&& body) {
    if (parallel && omp_get_max_threads() > 1) {
#pragma omp parallel
        body();
    } else {
        body();
    }
}

}  // namespace blocksph
