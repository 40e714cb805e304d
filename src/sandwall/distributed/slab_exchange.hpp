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
// velocities travel, each step.
//
// Clumps: a body is owned whole, with all its members, by the rank its first member's
// place falls in (so that its members' forces, and with them the body's, are complete
// there), and travels with them at a rebuild; its members lie up to the clump's
// length from that place, and the halo grows by that reach. On other ranks its
// members are ghosts, spheres of no body, which take their positions and velocities
// from the owner like any ghost. Built only with MPI (SANDWALL_HAVE_MPI).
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
  // their places at the last rebuild, which decide — as that rebuild did — who holds
  // each within `halo` (m); `owner_place` (rank_records::owner_places of them) who
  // owns each.
  SlabExchange(const Communicator& comm, SlabDecomposition slabs, std::vector<std::uint32_t> global_index,
               const std::vector<Vec3>& place, const std::vector<Vec3>& owner_place, double halo);

  // A specimen of clumps: `global_body[b]` is the whole specimen's index of the
  // part's body b (those it owns, ascending). Every rank of a specimen of clumps sets
  // them, even one that owns no body.
  void set_bodies(std::vector<std::uint32_t> global_body);

  bool agree_rebuild(bool local) override { return comm_.any(local); }
  void redistribute(World& world) override;
  bool owns(std::uint32_t sphere) const override { return ghost_[sphere] == 0; }
  bool keeps_pair(std::uint32_t first, std::uint32_t second) const override {
    return ghost_[first] == 0 || ghost_[second] == 0;
  }
  void update_ghosts(World& world) override;
  void update_ghost_radii(World& world) override;
  double max(double local) override { return comm_.max(local); }
  double min(double local) override { return comm_.min(local); }
  bool any(bool local) override { return comm_.any(local); }
  std::uint64_t sum(std::uint64_t local) override { return comm_.sum(local); }
  double sum_in_order(std::vector<OrderedTerm> terms) override;
  std::uint64_t global_index(std::uint32_t sphere) const override { return global_index_[sphere]; }
  std::uint64_t global_body(std::uint32_t body) const override { return global_body_[body]; }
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
  const std::vector<std::uint32_t>& global_body() const { return global_body_; }
  bool has_bodies() const { return bodies_; }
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
  bool bodies_ = false;                                   // a specimen of clumps
  std::vector<std::uint32_t> global_body_;                // of the bodies this rank owns
  double halo_ = 0.0;                                     // m
  std::vector<std::vector<std::uint32_t>> send_list_;     // by rank: own spheres it holds as ghosts
  std::vector<std::vector<std::uint32_t>> receive_list_;  // by rank: its spheres held here
  std::vector<std::vector<char>> send_buffer_, receive_buffer_;
  std::size_t ghost_bytes_sent_ = 0;
  std::size_t wall_bytes_gathered_ = 0;
  double work_seconds_ = 0.0;

  // Ownership and ghost traffic of the part's spheres from their places at a
  // rebuild (`owner_place` deciding the owner, `place` the holders): ghost_, and
  // which own spheres go to which ranks, which ghosts come from where, in the local
  // order.
  void take_places(const std::vector<Vec3>& place, const std::vector<Vec3>& owner_place);
  // Each ghost's `value` set to its owner's.
  void send_to_ghosts(std::vector<double>& value);
};

}  // namespace sandwall
