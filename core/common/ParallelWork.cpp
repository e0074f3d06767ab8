#include "core/common/ParallelWork.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace qnav {

namespace {

/// The shared state of one forEachInParallelInOrder call: which index is begun next, which are
/// produced, how far the caller has consumed, and the first failure.
class InOrderWork {
  public:
    InOrderWork(std::size_t count, std::size_t aheadLimit,
                const std::function<void(std::size_t)>& produce)
        : count_(count), aheadLimit_(aheadLimit), produce_(produce), produced_(count, false) {}

    /// A helper thread's loop: produces indices until none is left to begin or the work stops.
    void help() {
        for (;;) {
            std::size_t index = 0;
            {
                std::unique_lock lock(mutex_);
                changed_.wait(lock, [&] { return stopped_ || next_ >= count_ || mayBegin(); });
                if (stopped_ || next_ >= count_)
                    return;
                index = next_++;
            }
            produce(index);
        }
    }

    /// The calling thread: waits for `index` to be produced, producing others meanwhile. False
    /// when the work stopped first.
    bool waitFor(std::size_t index) {
        std::unique_lock lock(mutex_);
        for (;;) {
            if (stopped_)
                return false;
            if (produced_[index])
                return true;
            if (mayBegin()) {
                const std::size_t mine = next_++;
                lock.unlock();
                produce(mine);
                lock.lock();
            } else {
                changed_.wait(lock);
            }
        }
    }

    void consumed(std::size_t index) {
        std::lock_guard lock(mutex_);
        consumed_ = index + 1;
        changed_.notify_all();
    }

    void fail(std::exception_ptr failure) {
        std::lock_guard lock(mutex_);
        if (!failure_)
            failure_ = failure;
        stopped_ = true;
        changed_.notify_all();
    }

    void stop() {
        std::lock_guard lock(mutex_);
        stopped_ = true;
        changed_.notify_all();
    }

    /// Only once every helper has been joined.
    std::exception_ptr failure() const { return failure_; }

  private:
    bool mayBegin() const { return next_ < count_ && next_ < consumed_ + aheadLimit_; }

    void produce(std::size_t index) {
        try {
            produce_(index);
        } catch (...) {
            fail(std::current_exception());
            return;
        }
        std::lock_guard lock(mutex_);
        produced_[index] = true;
        changed_.notify_all();
    }

    const std::size_t count_;
    const std::size_t aheadLimit_;
    const std::function<void(std::size_t)>& produce_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<bool> produced_;
    std::size_t next_ = 0;      ///< the next index to begin
    std::size_t consumed_ = 0;  ///< indices [0, consumed_) are consumed
    bool stopped_ = false;
    std::exception_ptr failure_;
};

}  // namespace

bool forEachInParallelInOrder(std::size_t count, unsigned threads, std::size_t aheadPerThread,
                              const std::function<void(std::size_t)>& produce,
                              const std::function<bool(std::size_t)>& consume) {
    if (count == 0)
        return true;
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));
    InOrderWork work(count, std::max<std::size_t>(1, aheadPerThread) * threads, produce);
    bool everyIndexConsumed = true;
    {
        std::vector<std::jthread> helpers;
        for (unsigned t = 1; t < threads; ++t)
            helpers.emplace_back([&work] { work.help(); });
        for (std::size_t i = 0; i < count; ++i) {
            if (!work.waitFor(i)) {
                everyIndexConsumed = false;
                break;
            }
            bool goOn = false;
            try {
                goOn = consume(i);
            } catch (...) {
                work.fail(std::current_exception());
                everyIndexConsumed = false;
                break;
            }
            work.consumed(i);
            if (!goOn) {
                everyIndexConsumed = false;
                break;
            }
        }
        work.stop();  // the helpers leave their loops before they are joined
    }
    if (auto failure = work.failure())
        std::rethrow_exception(failure);
    return everyIndexConsumed;
}

void forEachInParallel(std::size_t count, unsigned threads,
                       const std::function<void(std::size_t)>& work) {
    // Nothing to put in order: every index may begin at once.
    forEachInParallelInOrder(count, threads, count, work, [](std::size_t) { return true; });
}

}  // namespace qnav
