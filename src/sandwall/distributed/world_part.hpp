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

// Slabs of equal sphere counts. A `whole` not yet prepared is cut by its positions
// and its first step distributes the spheres and lists the neighbours; the skin is
// the whole World's (its automatic one if settings.skin is 0), since a part's mean
// radius is not the whole's. A prepared `whole` — stepped, or loaded from a state
// file, on any number of ranks — is cut as its last rebuild left it, neighbour
// lists and histories kept: the parts step on as the whole would have, bit for bit
// (a resume on another number of ranks). The controllers are copied: they must act
// through the World they are called with, not through references into `whole`.
// With `previous` (collective then) — the parts `whole` was put together from — a
// prepared `whole` is cut by the work each rank measured since that cut instead
// (load balance): a sphere weighs the seconds per sphere of the rank that owned
// it. Where the cuts fall changes no bit.
std::unique_ptr<WorldPart> split_world(const World& whole, const Communicator& comm,
                                       const SlabExchange* previous = nullptr);

// Collective. The whole specimen on every rank, put together from the parts' own
// spheres, the pairs of which they own the first sphere and their spheres' wall
// contacts, with every history, force row and place at the last rebuild: the World
// one process would hold at this step (its state file is the same, byte for byte),
// without an exchange. `part` is this rank's World, stepped through `exchange`.
World unite_world(const World& part, const SlabExchange& exchange);
inline World unite_world(const WorldPart& part) { return unite_world(part.world, *part.exchange); }

}  // namespace sandwall
