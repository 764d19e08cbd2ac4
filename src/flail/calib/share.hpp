#pragma once
// Sharing a campaign's runs between processes (docs/calibration.md §5.3). One process: a
// communicator of size 1. Under `mpirun -np K` (flail built with MPI): rank r takes the
// pending runs r, r + K, r + 2K, ...; the results are exchanged between all ranks so each
// can run the analysis, and rank 0 writes results.csv and the report.
#include <memory>
#include <string>
#include <vector>

namespace flail::calib {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  // Every rank's string, in rank order, on every rank.
  virtual std::vector<std::string> all_gather(const std::string& mine) { return {mine}; }
  virtual void barrier() {}
  // True on every rank when it is true on any.
  virtual bool any(bool mine) { return mine; }
};

// True when this process was started by an MPI launcher (mpirun/mpiexec: OpenMPI, MPICH, PMIx).
bool launched_by_mpi();
// True when flail was built with MPI.
bool built_with_mpi();

// MPI (initialised here, finalised when the communicator is destroyed) when launched by
// an MPI launcher and built with it; else the single-process communicator. Throws
// InputError when launched by mpirun into a build without MPI.
std::unique_ptr<Communicator> open_communicator();

}  // namespace flail::calib
