#pragma once
// Work spread over threads, the one place QNav starts worker threads for it: each index is
// handed to exactly one thread, so results stored by index are the same for any thread count
// (batches, comparisons and sweeps; a saved run's stretches replayed on every core).

#include <cstddef>
#include <functional>

namespace qnav {

/// Calls `work(i)` once for every i in [0, count), on `threads` threads (0: all cores; never more
/// than `count`; the calling thread is one of them), and returns when all are done. `work` must
/// be safe to call concurrently for different i. An exception thrown by `work` is rethrown here
/// after the threads have stopped taking new indices.
void forEachInParallel(std::size_t count, unsigned threads,
                       const std::function<void(std::size_t)>& work);

/// As forEachInParallel, and `consume(i)` is called on the calling thread for i = 0, 1, ... in
/// order, each once `produce(i)` has returned. An index is begun only while it is fewer than
/// `aheadPerThread` (at least 1) times the thread count past the next one to consume, so that
/// at most that many results wait at once: a caller that keeps each result until it is consumed
/// bounds its memory. While
/// it waits, the calling thread produces too. `consume` returning false stops the work: no
/// index is begun after that, and the call returns false once the threads have finished (true
/// when every index was consumed). An exception from `produce` or `consume` is rethrown after
/// the threads have stopped.
bool forEachInParallelInOrder(std::size_t count, unsigned threads, std::size_t aheadPerThread,
                              const std::function<void(std::size_t)>& produce,
                              const std::function<bool(std::size_t)>& consume);

}  // namespace qnav
