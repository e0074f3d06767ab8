#pragma once
// An append-only sequence stored in fixed-size chunks: appending never moves what is already
// stored. A run's step history grows to millions of records while the GUI reads it every frame;
// a std::vector would, on growing, copy the whole history (56 MB at 10^6 steps: a pause of
// ~0.1-0.25 s on the GUI thread, measured by qnav-gui-bench). std::deque also never moves
// elements, but its block size is the library's choice (9 records a block in libstdc++, so
// ~10^5 allocations per 10^6 steps) and its memory cannot be reported; here a chunk holds 2^12
// records and memoryBytes() is exact up to the allocator's bookkeeping. A log may keep its old
// chunks out of resident memory (useStore, MappedChunkStore) or let a streamed-out front go
// (releaseBefore).

#include "core/common/MappedChunkStore.h"

#include <algorithm>
#include <compare>
#include <cstddef>
#include <iterator>
#include <memory>
#include <type_traits>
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
    }
    /// Frees the chunks that hold only records before `index` (never the last chunk), so that a
    /// reader streaming the log out keeps its memory flat; indices stay as they were. Reading a
    /// released record is an error.
    void releaseBefore(std::size_t index) {
        const std::size_t chunks = std::min(index, size_) >> kChunkBits;
        for (std::size_t c = firstHeld_ >> kChunkBits; c < chunks && c + 1 < chunks_.size(); ++c) {
            if (owned_[c])
                owned_[c].reset();
            else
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
    /// The store ran out of room (its capacity, or the disk): later chunks are on the heap.
    bool storeFull() const { return storeFull_; }
    /// Evicts every stored chunk but the last residentChunks again (after a reader walked the
    /// whole log, e.g. writing steps.csv, and brought them back into memory).
    void evictOldChunks() {
        if (firstMapped_ == kNone || chunks_.size() <= residentChunks_)
            return;
        const std::size_t last = std::min(chunks_.size() - residentChunks_, mappedEnd_);
        // The stored chunks are contiguous in the store: one call.
        if (last > firstMapped_)
            store_->evict(mappedBase_, (last - firstMapped_) * kChunkBytes);
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    const T& operator[](std::size_t index) const {
        return chunks_[index >> kChunkBits][index & (kChunkSize - 1)];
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
        std::size_t chunks = 0;
        for (std::size_t c = firstHeld_ >> kChunkBits; c < owned_.size(); ++c)
            chunks += owned_[c] ? 1 : 0;
        if (firstMapped_ != kNone) {
            // The stored chunks within the resident window (the last residentChunks_ chunks).
            const std::size_t windowStart =
                std::max({firstMapped_, firstHeld_ >> kChunkBits,
                          chunks_.size() - std::min(chunks_.size(), residentChunks_)});
            chunks += mappedEnd_ > windowStart ? mappedEnd_ - windowStart : 0;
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
            if (void* memory = store_->extend(kChunkBytes)) {
                T* chunk = static_cast<T*>(memory);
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
            // The disk or the address range is full: the heap from here on (memory grows
            // again, but nothing is lost).
            storeFull_ = true;
        }
        owned_.push_back(std::make_unique<T[]>(kChunkSize));
        chunks_.push_back(owned_.back().get());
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
};

}  // namespace qnav
