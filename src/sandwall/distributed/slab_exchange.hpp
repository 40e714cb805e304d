// SlabExchange: the DomainExchange of a specimen cut into slabs along x over MPI ranks
// (docs/engine.md "Domain decomposition"). Each rank's World holds the spheres of its
// slab and the ghosts within the halo, in the order of the whole specimen's index
// (`global_index`), so that a pair is the same pair, oriented the same way, on every
// rank that computes it, and a sphere's sum runs over its partners in the same order
// as in one process: the bits of the whole specimen do not depend on the number of
// ranks. A pair with spheres on two ranks is computed on both, from the same inputs.
//
// At a rebuild (redistribute) every rank sends its own spheres to the ranks that will
// own or hold them, the history of every pair whose first sphere it owns to the ranks
// that will own either sphere, and its spheres' wall contacts to their new owners.
// Between rebuilds the ghost lists are fixed and only the ghosts' positions and
// velocities travel, each step. Built only with MPI (SANDWALL_HAVE_MPI).
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/core/vec3.hpp"
#include "sandwall/distributed/communicator.hpp"
#include "sandwall/distributed/slab_decomposition.hpp"
#include "sandwall/world/domain_exchange.hpp"

namespace sandwall {

class World;

class SlabExchange final : public DomainExchange {
 public:
  // `global_index[i]` is the whole specimen's index of the World's sphere i (those the
  // rank owns at the start, ascending); the first rebuild adds the ghosts.
  SlabExchange(const Communicator& comm, SlabDecomposition slabs, std::vector<std::uint32_t> global_index);
  // A part cut from a whole specimen mid-run (split_world): `global_index` are the
  // whole's indices of the part's spheres, own and ghosts, ascending, and `place`
  // their places at the last rebuild, which decide — as that rebuild did — who owns
  // each and who holds it within `halo` (m).
  SlabExchange(const Communicator& comm, SlabDecomposition slabs, std::vector<std::uint32_t> global_index,
               const std::vector<Vec3>& place, double halo);

  bool agree_rebuild(bool local) override { return comm_.any(local); }
  void redistribute(World& world) override;
  bool owns(std::uint32_t sphere) const override { return ghost_[sphere] == 0; }
  bool keeps_pair(std::uint32_t first, std::uint32_t second) const override {
    return ghost_[first] == 0 || ghost_[second] == 0;
  }
  void update_ghosts(World& world) override;
  double max(double local) override { return comm_.max(local); }
  double min(double local) override { return comm_.min(local); }
  bool any(bool local) override { return comm_.any(local); }
  std::uint64_t sum(std::uint64_t local) override { return comm_.sum(local); }
  double sum_in_order(std::vector<OrderedTerm> terms) override;
  std::uint64_t global_index(std::uint32_t sphere) const override { return global_index_[sphere]; }
  void sum_walls(World& world) override;
  void add_work(double seconds) override { work_seconds_ += seconds; }

  // Collective. Every rank's measured work since this exchange began (s), by rank.
  std::vector<double> work_by_rank() const;
  // The rank that owns a sphere placed at x in this decomposition.
  int owner_of(double x) const { return slabs_.owner(x); }

  const Communicator& communicator() const { return comm_; }

  // The whole specimen's World::state_hash(), the same on every rank.
  std::uint64_t state_hash(const World& world) const;
  // Over the whole specimen: each pair counted once (on the rank owning its first sphere).
  std::uint64_t neighbor_pairs(const World& world) const;
  std::uint64_t touching_pairs(const World& world) const;

  const std::vector<std::uint32_t>& global_index() const { return global_index_; }
  const std::vector<double>& cuts() const { return slabs_.cuts(); }  // m
  std::size_t ghost_count() const;
  // Bytes this rank sent in the last ghost update (positions and velocities).
  std::size_t ghost_bytes_sent() const { return ghost_bytes_sent_; }
  // Bytes of wall shares every rank received in the last step's wall sums (all ranks').
  std::size_t wall_bytes_gathered() const { return wall_bytes_gathered_; }

 private:
  const Communicator& comm_;
  SlabDecomposition slabs_;
  std::vector<std::uint32_t> global_index_;
  std::vector<std::uint8_t> ghost_;
  double halo_ = 0.0;                                     // m
  std::vector<std::vector<std::uint32_t>> send_list_;     // by rank: own spheres it holds as ghosts
  std::vector<std::vector<std::uint32_t>> receive_list_;  // by rank: its spheres held here
  std::vector<std::vector<char>> send_buffer_, receive_buffer_;
  std::size_t ghost_bytes_sent_ = 0;
  std::size_t wall_bytes_gathered_ = 0;
  double work_seconds_ = 0.0;

  // Ownership and ghost traffic of the part's spheres from their places at a
  // rebuild: ghost_, and which own spheres go to which ranks, which ghosts come
  // from where, in the local order.
  void take_places(const std::vector<Vec3>& place);
};

}  // namespace sandwall
