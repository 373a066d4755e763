// The MPI transport (transport.hpp). Compiled with SUSPENSION_CAMPAIGN_HAVE_MPI when CMake
// finds MPI; without it the campaign runs in one process and refuses a multi-rank launch.
#include "transport.hpp"

#include <suspension/core/error.hpp>

#include <cstdlib>
#include <string>

#if defined(SUSPENSION_CAMPAIGN_HAVE_MPI)
#include <mpi.h>
#endif

namespace suspension::campaign::detail {

namespace {
int environment_int(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : 0;
}
}  // namespace

bool launched_by_mpirun() {
  // Open MPI sets OMPI_COMM_WORLD_SIZE; PMIx and Hydra launchers set PMIX_RANK / PMI_SIZE.
  return environment_int("OMPI_COMM_WORLD_SIZE") > 0 || std::getenv("PMIX_RANK") != nullptr ||
         environment_int("PMI_SIZE") > 0;
}

#if defined(SUSPENSION_CAMPAIGN_HAVE_MPI)

bool built_with_mpi() { return true; }

namespace {

void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void initialize_once() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw Error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    throw Error("the MPI library does not provide MPI_THREAD_FUNNELED (the campaign's run workers are threads)");
  }
  std::atexit(finalize_at_exit);
}

class MpiTransport final : public Transport {
 public:
  MpiTransport() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }

  bool poll(Message& m) override {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    m.source = status.MPI_SOURCE;
    m.tag = status.MPI_TAG;
    m.data.assign(static_cast<std::size_t>(count), 0.0);
    MPI_Recv(m.data.data(), count, MPI_DOUBLE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return true;
  }

  void send(int destination, int tag, const std::vector<double>& data) override {
    MPI_Send(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, destination, tag, MPI_COMM_WORLD);
  }

  std::string broadcast(const std::string& text) override {
    int length = static_cast<int>(text.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
    if (length > 0) MPI_Bcast(out.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    return out;
  }

  bool all_equal(std::uint64_t value) override {
    unsigned long long v = value, low = 0, high = 0;
    MPI_Allreduce(&v, &low, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&v, &high, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
    return low == high;
  }

  [[noreturn]] void abort(int code) override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();
  }

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

}  // namespace

std::unique_ptr<Transport> make_mpi_transport() {
  if (!launched_by_mpirun()) return nullptr;
  initialize_once();
  auto t = std::make_unique<MpiTransport>();
  if (t->size() < 2) return nullptr;
  return t;
}

#else

bool built_with_mpi() { return false; }

std::unique_ptr<Transport> make_mpi_transport() {
  const int ranks = environment_int("OMPI_COMM_WORLD_SIZE") > 0 ? environment_int("OMPI_COMM_WORLD_SIZE")
                                                               : environment_int("PMI_SIZE");
  if (ranks > 1) {
    throw Error("launched by mpirun with " + std::to_string(ranks) +
                " ranks, but this build of suspension has no MPI (CMake found no MPI C++ library): every rank "
                "would run the whole campaign. Run it without mpirun, or rebuild with Open MPI (libopenmpi-dev)");
  }
  return nullptr;
}

#endif

}  // namespace suspension::campaign::detail
