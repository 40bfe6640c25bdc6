// The ranks of a run and what they say to each other: a serial communicator (one rank, every call a no-op or a
// copy) and, in a build with Open MPI (SHOAL_MPI), one over MPI_COMM_WORLD (parallel/mpi_comm.cpp). The solver
// and the decomposed backend (parallel/decomposed_backend.hpp) talk through this interface only, so that a
// build without MPI compiles the same code and `shoal run` without mpirun never initialises MPI.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

namespace shoal {

using Bytes = std::vector<std::uint8_t>;

class Comm {
 public:
  virtual ~Comm() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  virtual const char* library() const { return "none (one process)"; }
  // The ranks on this machine, and this one's place among them (the cores and GPUs are shared by them).
  virtual int local_rank() const { return 0; }
  virtual int local_size() const { return 1; }
  // In place over every rank: the maximum, the sum.
  virtual void max(double* v, int n) { (void)v; (void)n; }
  virtual void sum(double* v, int n) { (void)v; (void)n; }
  virtual void sum(std::uint64_t* v, int n) { (void)v; (void)n; }
  // true on every rank when it is true on one.
  bool any(bool mine) {
    double v = mine ? 1 : 0;
    max(&v, 1);
    return v > 0;
  }
  // The bytes of `root` to every rank (`data` is resized on the others).
  virtual void broadcast(Bytes& data, int root) { (void)data; (void)root; }
  // send[r]: the bytes for rank r; returns recv[r]: the bytes from rank r (its own send[rank()] included).
  virtual std::vector<Bytes> exchange(const std::vector<Bytes>& send) { return send; }
  // Every rank's bytes, in rank order, on every rank.
  virtual std::vector<Bytes> all_gather(const Bytes& mine) { return {mine}; }
  // Every rank's bytes on `root` (in rank order); the others get an empty list.
  virtual std::vector<Bytes> gather(const Bytes& mine, int root) { (void)root; return {mine}; }
  // Stops every rank of the run (one failed where the others cannot know): MPI_Abort. Serial: returns.
  virtual void abort(int code) { (void)code; }
};

// Whether this process was started by mpirun (or another MPI launcher): only then is MPI initialised. (Open
// MPI's launcher sets OMPI_COMM_WORLD_SIZE; PMIx and the PMI of other launchers set the others.)
inline bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
// The communicator of this process: MPI's when launched by mpirun in a build with MPI, else the serial one.
// Throws std::runtime_error when mpirun started a build without MPI with more than one rank.
std::unique_ptr<Comm> make_comm(int* argc, char*** argv);
bool mpi_compiled();

// Packing plain values into Bytes and out again.
template <class T>
void put(Bytes& b, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}
template <class T>
void put_array(Bytes& b, const std::vector<T>& v) {
  put(b, std::uint64_t(v.size()));
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  b.insert(b.end(), p, p + v.size() * sizeof(T));
}
struct ByteReader {
  const Bytes& b;
  std::size_t at = 0;
  template <class T>
  T get();
  template <class T>
  void get_array(std::vector<T>& v);
};

}  // namespace shoal

#include <cstring>
#include <stdexcept>

namespace shoal {
template <class T>
T ByteReader::get() {
  if (at + sizeof(T) > b.size()) throw std::logic_error("a message is shorter than its contents");
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}
template <class T>
void ByteReader::get_array(std::vector<T>& v) {
  const auto n = get<std::uint64_t>();
  if (at + n * sizeof(T) > b.size()) throw std::logic_error("a message is shorter than its contents");
  v.resize(n);
  if (n) std::memcpy(v.data(), b.data() + at, n * sizeof(T));
  at += n * sizeof(T);
}
}  // namespace shoal
