// PartedWorld: while it lives, a World holds this rank's part of a specimen cut into
// slabs along x over MPI ranks (docs/engine.md "Domain decomposition"), and steps as
// the whole would, bit for bit; the whole is put together where a caller needs it —
// for a record, a checkpoint, or a change of its spheres — and at the end. The
// lab tests' loading and preparation step through it. Built only with MPI
// (SANDWALL_HAVE_MPI).
#pragma once

#include <functional>
#include <memory>

#include "sandwall/distributed/communicator.hpp"
#include "sandwall/distributed/world_part.hpp"

namespace sandwall {

class PartedWorld {
 public:
  // Collective. `world`, the whole specimen alike on every rank, becomes this
  // rank's part.
  PartedWorld(World& world, const Communicator& ranks);
  PartedWorld(const PartedWorld&) = delete;
  PartedWorld& operator=(const PartedWorld&) = delete;

  // Collective. Runs `f` with the World the whole specimen; `changes_rows`: f may
  // change its spheres or contacts, and the whole is cut into slabs again after it,
  // by the work each rank measured since the last cut (load balance).
  void on_whole(bool changes_rows, const std::function<void()>& f);
  // Collective. The whole specimen put together, as a value; the World stays a part.
  World whole() const { return unite_world(world_, *part_->exchange); }
  // Collective. The World the whole specimen again; the parting ends (nothing else
  // may be called after it).
  void unite();

  SlabExchange& exchange() { return *part_->exchange; }
  const Communicator& ranks() const { return ranks_; }

 private:
  World& world_;
  const Communicator& ranks_;
  std::unique_ptr<WorldPart> part_;
};

}  // namespace sandwall
