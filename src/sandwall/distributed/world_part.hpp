// WorldPart: one rank's part of a specimen decomposed into slabs along x
// (docs/engine.md "Domain decomposition"). Every rank builds the whole World as one
// process would — spheres in their final order (after sort_spatially), walls,
// materials, domain and settings, not yet prepared — and keeps its own part of it:
// the spheres of its slab with their whole state, everything else as it is. From then
// on the part steps like the whole specimen would, bit for bit.
// Built only with MPI (SANDWALL_HAVE_MPI).
#pragma once

#include <memory>

#include "sandwall/distributed/communicator.hpp"
#include "sandwall/distributed/slab_exchange.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

struct WorldPart {
  World world;
  std::unique_ptr<SlabExchange> exchange;  // set as world's exchange
};

// Collective. Slabs of equal sphere counts; the skin is the whole World's (its
// automatic one if settings.skin is 0), since a part's mean radius is not the whole's.
// The controllers are copied: they must act through the World they are called with,
// not through references into `whole`.
std::unique_ptr<WorldPart> split_world(const World& whole, const Communicator& comm);

}  // namespace sandwall
