#include "sandwall/scenarios/distributed_bench.hpp"

#if SANDWALL_HAVE_MPI

#include <chrono>

#include "sandwall/distributed/world_part.hpp"
#include "sandwall/io/packing_file.hpp"
#include "sandwall/scenarios/packing_specimen.hpp"
#include "sandwall/world/time_step.hpp"

namespace sandwall {

DistributedBenchResult run_distributed_bench(const BenchOptions& options, const Communicator& comm) {
  // Every rank builds the whole specimen as one process does, then keeps its slab.
  // A packing of clumps benchmarks its bodies, each owned whole by one rank; the
  // walls stand on [0, box], as in run_throughput_bench.
  Packing packing = read_packing(options.packing);
  for (Vec3& x : packing.centres) x = x - packing.lower;
  const std::size_t n = packing.centres.size();
  std::unique_ptr<WorldPart> part;
  std::size_t clumps = 0;
  {
    World whole;
    configure_bench_world(whole, options, packing.box);
    add_packing_grains(whole, packing, {false, false, false}, [](double) { return 0.0; });
    clumps = whole.clumps.size();
    whole.sort_spatially();
    part = split_world(whole, comm);
  }
  World& world = part->world;
  SlabExchange& exchange = *part->exchange;
  DistributedBenchResult result;
  result.cuts = exchange.cuts();
  world.prepare();
  world.run(options.warmup_steps);

  const std::uint64_t rebuilds_before = world.rebuild_count();
  const auto start = std::chrono::steady_clock::now();
  world.run(options.steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  BenchResult& r = result.whole;
  r.spheres = n;
  r.clumps = clumps;
  r.steps = options.steps;
  r.threads = options.threads;
  r.seconds = comm.max(seconds);
  r.particle_steps_per_s = static_cast<double>(n) * static_cast<double>(r.steps) / r.seconds;
  r.contacts = exchange.touching_pairs(world);
  r.neighbor_pairs = exchange.neighbor_pairs(world);
  r.rebuilds = world.rebuild_count() - rebuilds_before;
  r.time_step_fraction = world.time_step() / estimate_critical_time_step(world);
  r.streamed_force_rows = world.stream_force_rows();
  r.summed_in_pair_pass = world.sums_in_pair_pass();
  r.gathered_spheres = world.gathered_sphere_count();
  r.state_hash = exchange.state_hash(world);
  r.peak_resident_bytes = comm.sum(peak_resident_bytes());  // of all ranks together
  const std::size_t ghosts = exchange.ghost_count();
  result.max_ghosts = static_cast<std::size_t>(comm.max(static_cast<double>(ghosts)));
  result.max_ghost_bytes = static_cast<std::size_t>(comm.max(static_cast<double>(exchange.ghost_bytes_sent())));
  result.wall_bytes = exchange.wall_bytes_gathered();
  result.max_rank_spheres = static_cast<std::size_t>(comm.max(static_cast<double>(world.particles.size() - ghosts)));
  return result;
}

}  // namespace sandwall

#endif  // SANDWALL_HAVE_MPI
