#include "flail/calib/share.hpp"

#include <cstdlib>

#include "flail/core/error.hpp"

#ifdef FLAIL_HAVE_MPI
#include <mpi.h>
#endif

namespace flail::calib {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

bool built_with_mpi() {
#ifdef FLAIL_HAVE_MPI
  return true;
#else
  return false;
#endif
}

#ifdef FLAIL_HAVE_MPI
namespace {

class MpiCommunicator : public Communicator {
 public:
  MpiCommunicator() {
    int provided = 0;
    // Only the main thread calls MPI; the worker threads run simulations.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiCommunicator() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::vector<std::string> all_gather(const std::string& mine) override {
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
    MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size_; ++r) offsets[r] = total, total += lengths[r];
    std::string all(static_cast<std::size_t>(total), '\0');
    MPI_Allgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r) out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    return out;
  }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }
  bool any(bool mine) override {
    int in = mine ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out != 0;
  }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace
#endif

std::unique_ptr<Communicator> open_communicator() {
  if (launched_by_mpi()) {
#ifdef FLAIL_HAVE_MPI
    return std::make_unique<MpiCommunicator>();
#else
    const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (n && std::string(n) != "1")
      throw InputError("flail calibrate: started by mpirun, but this flail was built without MPI (install libopenmpi-dev and rebuild)");
#endif
  }
  return std::make_unique<Communicator>();
}

}  // namespace flail::calib
