// Owning device arrays for the CUDA backend (no copies, explicit transfers) and the CUDA error check.
#pragma once
#include <cuda_runtime.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shoal::cuda {

inline void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA: ") + what + ": " + cudaGetErrorString(e));
}

template <class T>
class DeviceArray {
 public:
  using value_type = T;
  DeviceArray() = default;
  explicit DeviceArray(std::size_t n) { resize(n); }
  ~DeviceArray() { release(); }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  DeviceArray(DeviceArray&& o) noexcept { swap(o); }
  DeviceArray& operator=(DeviceArray&& o) noexcept { swap(o); return *this; }

  // Keeps the allocation when it is large enough (contents are not preserved on growth).
  void resize(std::size_t n) {
    if (n > capacity_) {
      release();
      check(cudaMalloc(&data_, n * sizeof(T)), "cudaMalloc");
      capacity_ = n;
    }
    size_ = n;
  }
  void release() {
    if (data_) cudaFree(data_);
    data_ = nullptr;
    size_ = capacity_ = 0;
  }
  void shrink(std::size_t n) { size_ = n < size_ ? n : size_; }
  void fill_zero() {
    if (size_) check(cudaMemset(data_, 0, size_ * sizeof(T)), "clear");
  }
  void swap(DeviceArray& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(capacity_, o.capacity_);
  }

  void upload(const std::vector<T>& v) {
    resize(v.size());
    if (!v.empty()) check(cudaMemcpy(data_, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
  }
  void download(std::vector<T>& v) const {
    v.resize(size_);
    if (size_) check(cudaMemcpy(v.data(), data_, size_ * sizeof(T), cudaMemcpyDeviceToHost), "download");
  }
  // k more elements at the end, copied from host memory v (zero when v is null); the others are kept (the
  // allocation grows by half again when it must, so that repeated appends stay amortised).
  void append(const T* v, std::size_t k) {
    const std::size_t old = size_;
    if (old + k > capacity_) {
      DeviceArray grown;
      grown.resize(std::max(old + k, capacity_ + capacity_ / 2));
      if (old) check(cudaMemcpy(grown.data_, data_, old * sizeof(T), cudaMemcpyDeviceToDevice), "grow");
      swap(grown);
    }
    size_ = old + k;
    if (!k) return;
    if (v) check(cudaMemcpy(data_ + old, v, k * sizeof(T), cudaMemcpyHostToDevice), "append");
    else check(cudaMemset(data_ + old, 0, k * sizeof(T)), "append zeros");
  }
  T get(std::size_t i) const {
    T x;
    check(cudaMemcpy(&x, data_ + i, sizeof(T), cudaMemcpyDeviceToHost), "read one element");
    return x;
  }
  void copy_from(const DeviceArray& o) {
    resize(o.size_);
    if (size_) check(cudaMemcpyAsync(data_, o.data_, size_ * sizeof(T), cudaMemcpyDeviceToDevice), "device copy");
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t bytes() const { return capacity_ * sizeof(T); }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace shoal::cuda
