// The communicator over MPI_COMM_WORLD (Open MPI). Byte messages go as MPI_BYTE with int counts: a message of
// 2 GiB or more is refused (a rank would then hold more than ~10^7 particles of halo).
// The C API only (Open MPI would pull in its deprecated C++ bindings, which need another library).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <stdexcept>
#include <string>

#include "parallel/comm.hpp"

namespace shoal {

namespace {

int checked(std::size_t bytes) {
  if (bytes > std::size_t(INT_MAX)) throw std::runtime_error("an MPI message of " + std::to_string(bytes) + " bytes is over 2 GiB");
  return int(bytes);
}

class MpiComm final : public Comm {
 public:
  MpiComm(int* argc, char*** argv) {
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_rank(node, &local_rank_);
    MPI_Comm_size(node, &local_size_);
    MPI_Comm_free(&node);
    int len = 0;
    char name[MPI_MAX_LIBRARY_VERSION_STRING];
    MPI_Get_library_version(name, &len);
    library_.assign(name, name + len);
    const auto end = library_.find_first_of(",\n");
    if (end != std::string::npos) library_.resize(end);
  }
  ~MpiComm() override {
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_rank() const override { return local_rank_; }
  int local_size() const override { return local_size_; }
  const char* library() const override { return library_.c_str(); }
  void max(double* v, int n) override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD); }
  void sum(double* v, int n) override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD); }
  void sum(std::uint64_t* v, int n) override {
    MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  }
  void broadcast(Bytes& data, int root) override {
    std::uint64_t n = data.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, root, MPI_COMM_WORLD);
    data.resize(n);
    MPI_Bcast(data.data(), checked(n), MPI_BYTE, root, MPI_COMM_WORLD);
  }
  std::vector<Bytes> exchange(const std::vector<Bytes>& send) override {
    std::vector<int> scount(size_), rcount(size_), sdispl(size_), rdispl(size_);
    std::size_t stotal = 0;
    for (int r = 0; r < size_; ++r) {
      sdispl[r] = checked(stotal);
      scount[r] = checked(send[r].size());
      stotal += send[r].size();
    }
    MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::size_t rtotal = 0;
    for (int r = 0; r < size_; ++r) {
      rdispl[r] = checked(rtotal);
      rtotal += std::size_t(rcount[r]);
    }
    Bytes sbuf(stotal), rbuf(rtotal);
    for (int r = 0; r < size_; ++r) std::copy(send[r].begin(), send[r].end(), sbuf.begin() + sdispl[r]);
    MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_BYTE, rbuf.data(), rcount.data(), rdispl.data(),
                  MPI_BYTE, MPI_COMM_WORLD);
    std::vector<Bytes> recv(size_);
    for (int r = 0; r < size_; ++r) recv[r].assign(rbuf.begin() + rdispl[r], rbuf.begin() + rdispl[r] + rcount[r]);
    return recv;
  }
  std::vector<Bytes> all_gather(const Bytes& mine) override { return gathered(mine, -1); }
  std::vector<Bytes> gather(const Bytes& mine, int root) override { return gathered(mine, root); }
  void abort(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

 private:
  // root < 0: to every rank.
  std::vector<Bytes> gathered(const Bytes& mine, int root) {
    int n = checked(mine.size());
    std::vector<int> counts(size_), displ(size_);
    if (root < 0) MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    else MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD);
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r) {
      displ[r] = checked(total);
      total += std::size_t(counts[r]);
    }
    Bytes all(total);
    if (root < 0)
      MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, MPI_COMM_WORLD);
    else
      MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, root, MPI_COMM_WORLD);
    std::vector<Bytes> out;
    if (root >= 0 && rank_ != root) return out;
    out.resize(size_);
    for (int r = 0; r < size_; ++r) out[r].assign(all.begin() + displ[r], all.begin() + displ[r] + counts[r]);
    return out;
  }
  int rank_ = 0, size_ = 1, local_rank_ = 0, local_size_ = 1;
  std::string library_;
};

}  // namespace

bool mpi_compiled() { return true; }

std::unique_ptr<Comm> make_comm(int* argc, char*** argv) {
  if (!launched_by_mpi()) return std::make_unique<Comm>();
  return std::make_unique<MpiComm>(argc, argv);
}

}  // namespace shoal
