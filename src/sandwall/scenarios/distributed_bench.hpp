// The throughput benchmark on a specimen decomposed into slabs over MPI ranks
// (`mpirun -np R sandwall bench …`): the same work, packing and state hash as the
// one-process benchmark (throughput_bench.hpp), which it must reproduce bit for bit
// for any number of ranks. Built only with MPI (SANDWALL_HAVE_MPI).
#pragma once

#include "sandwall/distributed/communicator.hpp"
#include "sandwall/scenarios/throughput_bench.hpp"

namespace sandwall {

struct DistributedBenchResult {
  BenchResult whole;                 // over the whole specimen (seconds: the slowest rank)
  std::vector<double> cuts;          // m, the slabs' bounds along x (±∞ outside)
  std::size_t max_ghosts = 0;        // on any rank, at the end
  std::size_t max_ghost_bytes = 0;   // sent by any rank in one step's ghost update
  std::size_t max_rank_spheres = 0;  // owned by any rank, at the end
  std::size_t wall_bytes = 0;        // the walls' shares every rank received in the last step
};

// Collective: every rank calls it with the same options.
DistributedBenchResult run_distributed_bench(const BenchOptions& options, const Communicator& comm);

}  // namespace sandwall
