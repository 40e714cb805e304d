#include "sandwall/distributed/world_part.hpp"

#if SANDWALL_HAVE_MPI

#include "sandwall/core/error.hpp"

namespace sandwall {

std::unique_ptr<WorldPart> split_world(const World& whole, const Communicator& comm) {
  if (whole.prepared()) throw InputError("a World is split between ranks before it is prepared");
  if (whole.domain.periodic[0]) throw InputError("a specimen periodic along x cannot yet be cut into slabs along x");
  auto part = std::make_unique<WorldPart>();
  World& w = part->world;
  w.materials = whole.materials;
  w.walls = whole.walls;
  w.domain = whole.domain;
  w.settings = whole.settings;
  if (!(w.settings.skin > 0.0)) w.settings.skin = whole.automatic_skin();
  w.controllers = whole.controllers;

  SlabDecomposition slabs = SlabDecomposition::balanced(whole.particles.position, comm.size());
  const ParticleStore& all = whole.particles;
  std::vector<std::uint32_t> own;
  for (std::uint32_t k = 0; k < all.size(); ++k)
    if (slabs.owner(all.position[k].x) == comm.rank()) own.push_back(k);
  ParticleStore mine = all;
  mine.permute(own);  // the rows of `own`, in their order
  w.particles = std::move(mine);
  part->exchange = std::make_unique<SlabExchange>(comm, std::move(slabs), std::move(own));
  w.set_exchange(part->exchange.get());
  return part;
}

}  // namespace sandwall

#endif  // SANDWALL_HAVE_MPI
