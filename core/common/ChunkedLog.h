#pragma once
// An append-only sequence stored in fixed-size chunks: appending never moves what is already
// stored. A run's step history grows to millions of records while the GUI reads it every frame;
// a std::vector would, on growing, copy the whole history (56 MB at 10^6 steps: a pause of
// ~0.1-0.25 s on the GUI thread, measured by qnav-gui-bench). std::deque also never moves
// elements, but its block size is the library's choice (9 records a block in libstdc++, so
// ~10^5 allocations per 10^6 steps) and its memory cannot be reported; here a chunk holds 2^12
// records and memoryBytes() is exact up to the allocator's bookkeeping.

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

namespace qnav {

template <typename T, std::size_t kChunkBits = 12>
class ChunkedLog {
  public:
    static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;

    class const_iterator {
      public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = T;
        using difference_type = std::ptrdiff_t;
        using pointer = const T*;
        using reference = const T&;
        const_iterator() = default;
        const_iterator(const ChunkedLog* log, std::size_t index) : log_(log), index_(index) {}
        reference operator*() const { return (*log_)[index_]; }
        pointer operator->() const { return &(*log_)[index_]; }
        const_iterator& operator++() {
            ++index_;
            return *this;
        }
        const_iterator operator++(int) {
            const_iterator before = *this;
            ++index_;
            return before;
        }
        bool operator==(const const_iterator& other) const { return index_ == other.index_; }
        bool operator!=(const const_iterator& other) const { return index_ != other.index_; }

      private:
        const ChunkedLog* log_ = nullptr;
        std::size_t index_ = 0;
    };

    void push_back(const T& value) {
        if (size_ == chunks_.size() * kChunkSize)
            chunks_.push_back(std::make_unique<T[]>(kChunkSize));
        chunks_.back()[size_ & (kChunkSize - 1)] = value;
        ++size_;
    }
    void clear() {
        chunks_.clear();
        size_ = 0;
        firstHeld_ = 0;
    }
    /// Frees the chunks that hold only records before `index` (never the last chunk), so that a
    /// reader streaming the log out keeps its memory flat; indices stay as they were. Reading a
    /// released record is an error.
    void releaseBefore(std::size_t index) {
        const std::size_t chunks = std::min(index, size_) >> kChunkBits;
        for (std::size_t c = firstHeld_ >> kChunkBits; c < chunks && c + 1 < chunks_.size(); ++c) {
            chunks_[c].reset();
            firstHeld_ = (c + 1) << kChunkBits;
        }
    }
    /// The first record not released (0 unless releaseBefore freed some).
    std::size_t firstHeld() const { return firstHeld_; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    const T& operator[](std::size_t index) const {
        return chunks_[index >> kChunkBits][index & (kChunkSize - 1)];
    }
    const T& back() const { return (*this)[size_ - 1]; }
    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size_}; }
    /// Bytes held: whole chunks plus the table of chunk pointers.
    std::size_t memoryBytes() const {
        return (chunks_.size() - (firstHeld_ >> kChunkBits)) * kChunkSize * sizeof(T) +
               chunks_.capacity() * sizeof(std::unique_ptr<T[]>);
    }

  private:
    std::vector<std::unique_ptr<T[]>> chunks_;
    std::size_t size_ = 0;
    std::size_t firstHeld_ = 0;  ///< a multiple of kChunkSize
};

}  // namespace qnav
