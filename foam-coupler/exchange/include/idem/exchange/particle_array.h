// Zero-copy views of the per-particle arrays of an exchange, indexed by global atom tag.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace idem::exchange {

/// A global LIGGGHTS atom tag: 1-based, so tag t lives at index t - 1.
using AtomTag = std::int64_t;

/// A view of one per-particle array in the channel's memory. Indexing is by atom tag
/// (1-based); nothing is copied. A view is valid until the next beginWrite()/awaitPeer()
/// of the channel that produced it (capacity growth may move the arrays).
template <class T>
class ParticleArray {
 public:
  ParticleArray() = default;
  ParticleArray(T* data, std::int64_t capacity) : data_(data), capacity_(capacity) {}

  /// Element of atom `tag` (1 <= tag <= capacity(), unchecked).
  T& operator[](AtomTag tag) const { return data_[tag - 1]; }
  /// Element of atom `tag`, checked.
  T& at(AtomTag tag) const {
    if (tag < 1 || tag > capacity_) {
      throw std::out_of_range("atom tag " + std::to_string(tag) + " outside 1.." +
                              std::to_string(capacity_));
    }
    return data_[tag - 1];
  }

  T* data() const { return data_; }
  std::int64_t capacity() const { return capacity_; }
  bool empty() const { return data_ == nullptr; }
  T* begin() const { return data_; }
  T* end() const { return data_ + capacity_; }

 private:
  T* data_ = nullptr;
  std::int64_t capacity_ = 0;
};

/// Which tags hold data of the current exchange. Each write stamps a tag with the
/// exchange number, so a tag that was deleted (or not written by any rank) simply keeps an
/// older stamp: nobody has to clear anything, and ranks never race on a shared flag.
class Presence {
 public:
  Presence() = default;
  Presence(ParticleArray<std::uint32_t> stamps, std::uint32_t exchange)
      : stamps_(stamps), exchange_(exchange) {}

  /// True if `tag` was written in the current exchange.
  bool contains(AtomTag tag) const {
    return tag >= 1 && tag <= stamps_.capacity() && stamps_[tag] == exchange_;
  }
  /// Marks `tag` as written in the current exchange (DEM side, between begin/endWrite).
  void mark(AtomTag tag) const { stamps_.at(tag) = exchange_; }

  std::uint32_t exchange() const { return exchange_; }
  std::int64_t capacity() const { return stamps_.capacity(); }

 private:
  ParticleArray<std::uint32_t> stamps_;
  std::uint32_t exchange_ = 0;
};

}  // namespace idem::exchange
