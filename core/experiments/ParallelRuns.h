#pragma once
// Independent runs spread over threads: each index is handed to exactly one thread, so results
// stored by index are the same for any thread count (batches, comparisons, sweeps).

#include <cstddef>
#include <functional>

namespace qnav {

/// Calls `work(i)` once for every i in [0, count), on `threads` threads (0: all cores; never more
/// than `count`), and returns when all are done. `work` must be safe to call concurrently for
/// different i. An exception thrown by `work` is rethrown here after the threads have stopped
/// taking new indices.
void forEachInParallel(std::size_t count, unsigned threads,
                       const std::function<void(std::size_t)>& work);

}  // namespace qnav
