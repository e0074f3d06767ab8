#pragma once
// An append-only sequence stored in fixed-size chunks: appending never moves what is already
// stored. A run's step history grows to millions of records while the GUI reads it every frame;
// a std::vector would, on growing, copy the whole history (56 MB at 10^6 steps: a pause of
// ~0.1-0.25 s on the GUI thread, measured by qnav-gui-bench). std::deque also never moves
// elements, but its block size is the library's choice (9 records a block in libstdc++, so
// ~10^5 allocations per 10^6 steps) and its memory cannot be reported; here a chunk holds 2^12
// records and memoryBytes() is exact up to the allocator's bookkeeping. A log may keep its old
// chunks out of resident memory (useStore, MappedChunkStore) or let a streamed-out front go
// (releaseBefore). A log that can make its records again (setRefill: a run's steps, re-created
// from its journal's checkpoints) also lets its oldest stored chunks go when the store is full,
// reusing their room, and reads a chunk let go by making it again: then only the source bounds
// how long it grows.

#include "core/common/MappedChunkStore.h"

#include <algorithm>
#include <compare>
#include <cstddef>
#include <functional>
#include <iterator>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace qnav {

template <typename T, std::size_t kChunkBits = 12>
class ChunkedLog {
  public:
    static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;

    /// Random access, so that std::upper_bound and friends search a log in O(log n).
    class const_iterator {
      public:
        using iterator_category = std::random_access_iterator_tag;
        using value_type = T;
        using difference_type = std::ptrdiff_t;
        using pointer = const T*;
        using reference = const T&;
        const_iterator() = default;
        const_iterator(const ChunkedLog* log, std::size_t index) : log_(log), index_(index) {}
        reference operator*() const { return (*log_)[index_]; }
        pointer operator->() const { return &(*log_)[index_]; }
        reference operator[](difference_type n) const { return *(*this + n); }
        const_iterator& operator++() { return *this += 1; }
        const_iterator operator++(int) {
            const_iterator before = *this;
            ++*this;
            return before;
        }
        const_iterator& operator--() { return *this -= 1; }
        const_iterator operator--(int) {
            const_iterator before = *this;
            --*this;
            return before;
        }
        const_iterator& operator+=(difference_type n) {
            index_ = static_cast<std::size_t>(static_cast<difference_type>(index_) + n);
            return *this;
        }
        const_iterator& operator-=(difference_type n) { return *this += -n; }
        friend const_iterator operator+(const_iterator i, difference_type n) { return i += n; }
        friend const_iterator operator+(difference_type n, const_iterator i) { return i += n; }
        friend const_iterator operator-(const_iterator i, difference_type n) { return i -= n; }
        friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
            return static_cast<difference_type>(a.index_) - static_cast<difference_type>(b.index_);
        }
        friend bool operator==(const const_iterator& a, const const_iterator& b) {
            return a.index_ == b.index_;
        }
        friend auto operator<=>(const const_iterator& a, const const_iterator& b) {
            return a.index_ <=> b.index_;
        }

      private:
        const ChunkedLog* log_ = nullptr;
        std::size_t index_ = 0;
    };

    void push_back(const T& value) {
        if (size_ == chunks_.size() * kChunkSize)
            addChunk();
        chunks_.back()[size_ & (kChunkSize - 1)] = value;
        ++size_;
    }
    /// Removes the last record (its slot is reused by the next push_back).
    void pop_back() { --size_; }
    void clear() {
        chunks_.clear();
        owned_.clear();
        if (store_)
            store_->reset();
        size_ = 0;
        firstHeld_ = 0;
        firstMapped_ = kNone;
        mappedBase_ = nullptr;
        mappedEnd_ = 0;
        storeFull_ = false;
        nextToLetGo_ = 0;
        chunksLetGo_ = 0;
        refilled_.clear();
        lastRefilled_ = nullptr;
    }
    /// Frees the chunks that hold only records before `index` (never the last chunk), so that a
    /// reader streaming the log out keeps its memory flat; indices stay as they were. Reading a
    /// released record is an error.
    void releaseBefore(std::size_t index) {
        const std::size_t chunks = std::min(index, size_) >> kChunkBits;
        for (std::size_t c = firstHeld_ >> kChunkBits; c < chunks && c + 1 < chunks_.size(); ++c) {
            if (owned_[c])
                owned_[c].reset();
            else if (chunks_[c])
                store_->evict(chunks_[c], kChunkBytes);
            chunks_[c] = nullptr;
            firstHeld_ = (c + 1) << kChunkBits;
        }
    }
    /// The first record not released (0 unless releaseBefore freed some).
    std::size_t firstHeld() const { return firstHeld_; }

    /// From now on, new chunks go into `store` (see MappedChunkStore), and only the last
    /// `residentChunks` of them stay in resident memory; the others are evicted as the log grows,
    /// and read back from the store when asked for. Records stay where they are. T must be
    /// trivially copyable (its bytes are all there is to it).
    void useStore(std::unique_ptr<MappedChunkStore> store, std::size_t residentChunks) {
        static_assert(std::is_trivially_copyable_v<T>);
        store_ = std::move(store);
        residentChunks_ = std::max<std::size_t>(residentChunks, 1);
    }
    bool usesStore() const { return store_ != nullptr; }
    /// How many of the last chunks stay resident from now on (a log that uses a store).
    void setResidentChunks(std::size_t residentChunks) {
        residentChunks_ = std::max<std::size_t>(residentChunks, 1);
    }
    /// Makes records [first, first + records.size()) again, exactly as they were appended
    /// (records.size() is kChunkSize: only whole chunks are let go).
    using Refill = std::function<void(std::size_t first, std::span<T> records)>;
    /// From now on a chunk that was let go (releaseBefore, or a full store) is read by making
    /// it again with `refill`, and a full store lets its oldest chunk go to make room for the
    /// next one instead of filling the heap. The last kRefilledChunks chunks made again are
    /// kept, so that walking through them costs one refill each. An empty `refill` turns this
    /// off.
    void setRefill(Refill refill) {
        refill_ = std::move(refill);
        refilled_.clear();
        lastRefilled_ = nullptr;
    }
    /// Chunks made again that are kept at once (about 1.8 MB of 56-byte records).
    static constexpr std::size_t kRefilledChunks = 8;
    /// The store ran out of room (its capacity, or the disk) and nothing could be let go:
    /// later chunks are on the heap.
    bool storeFull() const { return storeFull_; }
    /// Chunks let go from a full store so far (read back through the refill).
    std::size_t chunksLetGo() const { return chunksLetGo_; }
    /// The first record still in the log's own memory (heap or store); those before it are
    /// made again when read. 0 unless some were let go.
    std::size_t firstStored() const { return std::max(firstHeld_, nextToLetGo_ << kChunkBits); }
    /// Evicts every stored chunk but the last residentChunks again (after a reader walked the
    /// whole log, e.g. writing steps.csv, and brought them back into memory).
    void evictOldChunks() {
        if (firstMapped_ == kNone || chunks_.size() <= residentChunks_)
            return;
        const std::size_t last = std::min(chunks_.size() - residentChunks_, mappedEnd_);
        if (chunksLetGo_ == 0) {
            // The stored chunks are contiguous in the store, in order: one call.
            if (last > firstMapped_)
                store_->evict(mappedBase_, (last - firstMapped_) * kChunkBytes);
            return;
        }
        // Chunks reuse the room of those let go, so they are in the store in no order.
        for (std::size_t c = std::max(firstMapped_, nextToLetGo_); c < last; ++c)
            if (chunks_[c] && !owned_[c])
                store_->evict(chunks_[c], kChunkBytes);
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    const T& operator[](std::size_t index) const {
        const T* chunk = chunks_[index >> kChunkBits];
        if (!chunk) [[unlikely]]
            chunk = refilledChunk(index >> kChunkBits);
        return chunk[index & (kChunkSize - 1)];
    }
    const T& back() const { return (*this)[size_ - 1]; }
    /// The last record, to complete it: the last chunk is always resident.
    T& back() { return chunks_[(size_ - 1) >> kChunkBits][(size_ - 1) & (kChunkSize - 1)]; }
    const T& front() const { return (*this)[0]; }
    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size_}; }
    /// Bytes held in resident memory: whole heap chunks, the resident window of stored chunks,
    /// and the table of chunk pointers (the evicted chunks are on disk, not counted).
    std::size_t memoryBytes() const {
        std::size_t chunks = refilled_.size();
        for (std::size_t c = firstHeld_ >> kChunkBits; c < owned_.size(); ++c)
            chunks += owned_[c] ? 1 : 0;
        if (firstMapped_ != kNone) {
            // The stored chunks within the resident window (the last residentChunks_ chunks).
            const std::size_t windowStart =
                std::max({firstMapped_, firstHeld_ >> kChunkBits,
                          chunks_.size() - std::min(chunks_.size(), residentChunks_)});
            for (std::size_t c = windowStart; c < mappedEnd_; ++c)
                chunks += chunks_[c] && !owned_[c] ? 1 : 0;
        }
        return chunks * kChunkBytes + chunks_.capacity() * sizeof(T*) +
               owned_.capacity() * sizeof(std::unique_ptr<T[]>);
    }

  private:
    static constexpr std::size_t kChunkBytes = kChunkSize * sizeof(T);
    static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

    void addChunk() {
        // Into the store while there is one and it has room (a store's chunks are whole pages).
        if (store_ && !storeFull_ && kChunkBytes % MappedChunkStore::pageBytes() == 0) {
            T* chunk = static_cast<T*>(store_->extend(kChunkBytes));
            if (!chunk && refill_)
                chunk = letOldestGo();
            if (chunk) {
                std::uninitialized_default_construct_n(chunk, kChunkSize);
                if (firstMapped_ == kNone) {
                    firstMapped_ = chunks_.size();
                    mappedBase_ = chunk;
                }
                chunks_.push_back(chunk);
                owned_.emplace_back();
                mappedEnd_ = chunks_.size();
                // The chunk that just left the resident window.
                if (chunks_.size() - firstMapped_ > residentChunks_) {
                    const std::size_t out = chunks_.size() - 1 - residentChunks_;
                    if (chunks_[out])
                        store_->evict(chunks_[out], kChunkBytes);
                }
                return;
            }
            // The disk or the address range is full, and nothing may be let go: the heap from
            // here on (memory grows again, but nothing is lost).
            storeFull_ = true;
        }
        owned_.push_back(std::make_unique<T[]>(kChunkSize));
        chunks_.push_back(owned_.back().get());
    }

    /// The store is full: the oldest stored chunk is let go (it can be made again), and its
    /// room is returned for the next chunk. Null when every stored chunk is in the resident
    /// window (the store is smaller than the window).
    T* letOldestGo() {
        const std::size_t windowStart = chunks_.size() - std::min(chunks_.size(), residentChunks_);
        std::size_t c = std::max(nextToLetGo_, firstMapped_);
        while (c < mappedEnd_ && c < windowStart && (!chunks_[c] || owned_[c]))
            ++c;
        if (c >= mappedEnd_ || c >= windowStart)
            return nullptr;
        T* room = chunks_[c];
        chunks_[c] = nullptr;
        nextToLetGo_ = c + 1;
        ++chunksLetGo_;
        return room;
    }
    /// Chunk `c`, which was let go, made again (or kept from when it last was).
    const T* refilledChunk(std::size_t c) const {
        if (lastRefilled_ && lastRefilledIndex_ == c)
            return lastRefilled_;
        for (auto& [index, records] : refilled_)
            if (index == c) {
                lastRefilledIndex_ = c;
                lastRefilled_ = records.get();
                return lastRefilled_;
            }
        if (!refill_)
            return nullptr;  // released for good (releaseBefore without a refill): an error
        // The oldest kept chunk makes room (kept in the order they were made).
        std::unique_ptr<T[]> records;
        if (refilled_.size() >= kRefilledChunks) {
            records = std::move(refilled_.front().second);
            refilled_.erase(refilled_.begin());
        } else {
            records = std::make_unique<T[]>(kChunkSize);
        }
        refill_(c << kChunkBits, std::span<T>(records.get(), kChunkSize));
        lastRefilledIndex_ = c;
        lastRefilled_ = records.get();
        refilled_.emplace_back(c, std::move(records));
        return lastRefilled_;
    }

    std::vector<T*> chunks_;                   ///< every chunk's records, in order
    std::vector<std::unique_ptr<T[]>> owned_;  ///< per chunk: its heap memory, or null (stored)
    std::unique_ptr<MappedChunkStore> store_;
    bool storeFull_ = false;
    std::size_t mappedEnd_ = 0;  ///< one past the last stored chunk
    std::size_t residentChunks_ = 0;
    std::size_t firstMapped_ = kNone;  ///< the first chunk in the store
    T* mappedBase_ = nullptr;          ///< its records (the stored chunks follow it)
    std::size_t size_ = 0;
    std::size_t firstHeld_ = 0;  ///< a multiple of kChunkSize
    Refill refill_;
    std::size_t nextToLetGo_ = 0;  ///< the first chunk a full store may still let go
    std::size_t chunksLetGo_ = 0;
    /// Chunks made again (index, records), oldest first; reading never changes the log itself.
    mutable std::vector<std::pair<std::size_t, std::unique_ptr<T[]>>> refilled_;
    mutable const T* lastRefilled_ = nullptr;  ///< the one read last, found without a search
    mutable std::size_t lastRefilledIndex_ = 0;
};

}  // namespace qnav
