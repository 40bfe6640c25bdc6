// Host memory with the interface of the device arrays (backends/cuda/device_array.hpp), so that one backend
// (backends/common/particle_backend.hpp) runs over either: the CPU backend's storage.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace shoal {

template <class T>
class HostArray {
 public:
  using value_type = T;
  // Keeps the allocation when it is large enough; new elements are value-initialised.
  void resize(std::size_t n) { v_.resize(n); }
  void release() { std::vector<T>().swap(v_); }
  void shrink(std::size_t n) { v_.resize(std::min(n, v_.size())); }
  void swap(HostArray& o) noexcept { v_.swap(o.v_); }
  void upload(const std::vector<T>& v) { v_ = v; }
  void download(std::vector<T>& v) const { v = v_; }
  T get(std::size_t i) const { return v_[i]; }
  void copy_from(const HostArray& o) { v_ = o.v_; }
  void fill_zero() { std::fill(v_.begin(), v_.end(), T{}); }
  // k more elements at the end, copied from v (value-initialised when v is null); the others are kept.
  void append(const T* v, std::size_t k) {
    if (v) v_.insert(v_.end(), v, v + k);
    else v_.resize(v_.size() + k);
  }

  T* data() { return v_.data(); }
  const T* data() const { return v_.data(); }
  std::size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  std::size_t bytes() const { return v_.capacity() * sizeof(T); }
  std::vector<T>& vector() { return v_; }
  const std::vector<T>& vector() const { return v_; }

 private:
  std::vector<T> v_;
};

}  // namespace shoal
