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

/// Points of R^N stored one after another in one flat array of doubles.
class PointArray {
 public:
  using ConstPoint = Eigen::Map<const Vec>;  ///< a read-only view of one point
  using Point = Eigen::Map<Vec>;             ///< a writable view of one point

  /// An empty array whose first push_back() fixes the dimension.
  PointArray() = default;
  /// \param dimension N of the points (>= 1), fixed for the array's life
  explicit PointArray(int dimension) : dim_(dimension) {}

  /// The dimension of the points.
  /// \return N (0 for a default-constructed array before its first push_back)
  int dimension() const { return dim_; }
  /// \return the number of points
  size_t size() const { return dim_ > 0 ? data_.size() / size_t(dim_) : 0; }
  /// \return whether the array holds no point
  bool empty() const { return data_.empty(); }
  /// Make room for `points` points without reallocating.
  /// \param points  the number of points to hold
  void reserve(size_t points) { data_.reserve(points * size_t(dim_ > 0 ? dim_ : 1)); }
  /// Remove every point; the dimension stays.
  void clear() { data_.clear(); }

  /// Append a point; the first one fixes the dimension of a default-constructed array.
  /// \throw ArgumentError when x has another dimension than the points already held
  /// \param x  the point
  void push_back(const Eigen::Ref<const Vec>& x) {
    if (dim_ == 0) dim_ = int(x.size());
    if (x.size() != dim_)
      throw ArgumentError("point of dimension " + std::to_string(x.size()) +
                          " added to a path in R^" + std::to_string(dim_));
    data_.insert(data_.end(), x.data(), x.data() + dim_);
  }

  /// Append a zero point and return it for filling in (no temporary Vec).
  /// \pre dimension() >= 1
  /// \return a writable view of the new point
  Point emplace_back() { return Point(grow(1), dim_); }

  /// Append `points` zero points; returns their coordinates (points · dimension() doubles)
  /// for filling in. \pre dimension() >= 1
  /// \param points  how many points to append
  /// \return the first coordinate of the first new point
  double* grow(size_t points) {
    const size_t old = data_.size();
    data_.resize(old + points * size_t(dim_), 0.0);
    return data_.data() + old;
  }

  /// \param k  the point's index
  /// \return a read-only view of point k
  /// \pre k < size()
  ConstPoint operator[](size_t k) const {
    return ConstPoint(data_.data() + k * size_t(dim_), dim_);
  }
  /// \param k  the point's index
  /// \return a writable view of point k
  /// \pre k < size()
  Point operator[](size_t k) { return Point(data_.data() + k * size_t(dim_), dim_); }
  /// \return the first point
  /// \pre !empty()
  ConstPoint front() const { return (*this)[0]; }
  /// \return the last point
  /// \pre !empty()
  ConstPoint back() const { return (*this)[size() - 1]; }

  /// Coordinates of all points, point after point (size() · dimension() doubles).
  /// \return the first coordinate of the first point
  const double* data() const { return data_.data(); }

  /// The same points as separate vectors (for callers that keep them one by one).
  /// \return one Vec per point, in order
  std::vector<Vec> to_vectors() const {
    std::vector<Vec> v;
    v.reserve(size());
    for (size_t k = 0; k < size(); ++k) v.emplace_back((*this)[k]);
    return v;
  }

  /// Read-only iteration: `for (const auto& p : path)` gives each point as an Eigen view.
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;  ///< as for a random-access iterator
                                                                ///< (only ++, - and == are given)
    using value_type = ConstPoint;                              ///< a read-only view of a point
    using difference_type = std::ptrdiff_t;                     ///< a count of points
    using pointer = void;          ///< no pointer: a point is a view made on demand
    using reference = ConstPoint;  ///< dereferencing makes a view
    /// A singular iterator (compares equal only to another singular one).
    const_iterator() = default;
    /// \param p    the first coordinate of the point it stands at
    /// \param dim  N of the points
    const_iterator(const double* p, int dim) : p_(p), dim_(dim) {}
    /// \return a view of the point it stands at
    ConstPoint operator*() const { return ConstPoint(p_, dim_); }
    /// Step to the next point.
    /// \return this iterator
    const_iterator& operator++() {
      p_ += dim_;
      return *this;
    }
    /// Step to the next point.
    /// \return the iterator as it was before the step
    const_iterator operator++(int) {
      const_iterator old = *this;
      p_ += dim_;
      return old;
    }
    /// \param o  an iterator of the same array
    /// \return the number of points from o to this one
    difference_type operator-(const const_iterator& o) const {
      return dim_ ? (p_ - o.p_) / dim_ : 0;
    }
    /// \param o  an iterator of the same array
    /// \return whether both stand at the same point
    bool operator==(const const_iterator& o) const { return p_ == o.p_; }
    /// \param o  an iterator of the same array
    /// \return whether they stand at different points
    bool operator!=(const const_iterator& o) const { return p_ != o.p_; }

   private:
    const double* p_ = nullptr;
    int dim_ = 0;
  };
  /// \return an iterator at the first point
  const_iterator begin() const { return {data_.data(), dim_}; }
  /// \return an iterator past the last point
  const_iterator end() const { return {data_.data() + data_.size(), dim_}; }

 private:
  int dim_ = 0;
  std::vector<double> data_;
};

}  // namespace sw
