// Communicator: the few collective operations the decomposed step needs, over MPI
// (docs/engine.md "Domain decomposition"). Every operation here is one whose
// result does not depend on the order in which the ranks' values arrive — maxima,
// minima, logical or, integer sums, and exchanges of bytes that the receiver puts in
// order itself — so that no bit of a run depends on the number of ranks.
// Built only with MPI (SANDWALL_HAVE_MPI); a process not started by an MPI launcher
// never initialises MPI (launched_by_mpi_launcher).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sandwall {

class Communicator {
 public:
  // Whether this process was started by mpirun / mpiexec (their environment), so
  // that a plain `sandwall …` neither starts nor needs an MPI runtime.
  static bool launched_by_mpi_launcher();
  // The number of processes the launcher started, where its environment says (Open
  // MPI, MPICH); 1 otherwise.
  static int launcher_process_count();

  Communicator(int& argc, char**& argv);  // MPI_Init
  ~Communicator();                        // MPI_Finalize
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  void barrier() const;
  double max(double local) const;
  double min(double local) const;
  bool any(bool local) const;
  std::uint64_t sum(std::uint64_t local) const;

  // send[r] goes to rank r; the result's [r] is what rank r sent to this one.
  std::vector<std::vector<char>> all_to_all(const std::vector<std::vector<char>>& send) const;
  // Every rank's bytes, by rank.
  std::vector<std::vector<char>> all_gather(const std::vector<char>& local) const;
  // Point to point among neighbours: send[r] to rank r for each r with a non-empty
  // buffer, and receive[r] (sized by the caller) from each r expecting bytes.
  void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& receive) const;

  // Stops every rank: an error on one rank ends the run on all, with its message
  // printed once by the rank that met it.
  [[noreturn]] void abort(const std::string& message, int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace sandwall
