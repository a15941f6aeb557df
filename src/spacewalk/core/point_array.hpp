#pragma once
/// \file point_array.hpp
/// A list of points of R^N in one flat array (a walker's path).
///
/// Why not std::vector<Vec>: every Vec is its own heap block. A family of 256 geodesics on
/// the 1M torus holds ~140 k path points; allocating them inside the worker threads and
/// freeing them afterwards (serially, ~3 ms) kept `trace_family` from scaling.
/// Here a path is one block, point k at data() + k·N; operator[] gives an Eigen view.
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/linalg.hpp>

#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

namespace sw {

class PointArray {
 public:
  using ConstPoint = Eigen::Map<const Vec>;
  using Point = Eigen::Map<Vec>;

  PointArray() = default;
  /// \param dimension N of the points (>= 1), fixed for the array's life
  explicit PointArray(int dimension) : dim_(dimension) {}

  /// N (0 for a default-constructed array before its first push_back).
  int dimension() const { return dim_; }
  size_t size() const { return dim_ > 0 ? data_.size() / size_t(dim_) : 0; }
  bool empty() const { return data_.empty(); }
  void reserve(size_t points) { data_.reserve(points * size_t(dim_ > 0 ? dim_ : 1)); }
  void clear() { data_.clear(); }

  /// Append a point; the first one fixes the dimension of a default-constructed array.
  /// \throw ArgumentError when x has another dimension than the points already held
  void push_back(const Eigen::Ref<const Vec>& x) {
    if (dim_ == 0) dim_ = int(x.size());
    if (x.size() != dim_)
      throw ArgumentError("point of dimension " + std::to_string(x.size()) +
                          " added to a path in R^" + std::to_string(dim_));
    data_.insert(data_.end(), x.data(), x.data() + dim_);
  }

  /// Append a zero point and return it for filling in (no temporary Vec).
  /// \pre dimension() >= 1
  Point emplace_back() { return Point(grow(1), dim_); }

  /// Append `points` zero points; returns their coordinates (points · dimension() doubles)
  /// for filling in. \pre dimension() >= 1
  double* grow(size_t points) {
    const size_t old = data_.size();
    data_.resize(old + points * size_t(dim_), 0.0);
    return data_.data() + old;
  }

  ConstPoint operator[](size_t k) const {
    return ConstPoint(data_.data() + k * size_t(dim_), dim_);
  }
  Point operator[](size_t k) { return Point(data_.data() + k * size_t(dim_), dim_); }
  ConstPoint front() const { return (*this)[0]; }
  ConstPoint back() const { return (*this)[size() - 1]; }

  /// Coordinates of all points, point after point (size() · dimension() doubles).
  const double* data() const { return data_.data(); }

  /// The same points as separate vectors (for callers that keep them one by one).
  std::vector<Vec> to_vectors() const {
    std::vector<Vec> v;
    v.reserve(size());
    for (size_t k = 0; k < size(); ++k) v.emplace_back((*this)[k]);
    return v;
  }

  /// Read-only iteration: `for (const auto& p : path)` gives each point as an Eigen view.
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = ConstPoint;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = ConstPoint;
    const_iterator() = default;
    const_iterator(const double* p, int dim) : p_(p), dim_(dim) {}
    ConstPoint operator*() const { return ConstPoint(p_, dim_); }
    const_iterator& operator++() {
      p_ += dim_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator old = *this;
      p_ += dim_;
      return old;
    }
    difference_type operator-(const const_iterator& o) const {
      return dim_ ? (p_ - o.p_) / dim_ : 0;
    }
    bool operator==(const const_iterator& o) const { return p_ == o.p_; }
    bool operator!=(const const_iterator& o) const { return p_ != o.p_; }

   private:
    const double* p_ = nullptr;
    int dim_ = 0;
  };
  const_iterator begin() const { return {data_.data(), dim_}; }
  const_iterator end() const { return {data_.data() + data_.size(), dim_}; }

 private:
  int dim_ = 0;
  std::vector<double> data_;
};

}  // namespace sw
