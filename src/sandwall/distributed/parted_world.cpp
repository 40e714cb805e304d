#include "sandwall/distributed/parted_world.hpp"

#if SANDWALL_HAVE_MPI

#include <utility>

namespace sandwall {

PartedWorld::PartedWorld(World& world, const Communicator& ranks)
    : world_(world), ranks_(ranks), part_(split_world(world, ranks)) {
  std::swap(world_, part_->world);  // `world`: this rank's part
  part_->world = World{};           // the whole it was cut from, no longer needed
}

void PartedWorld::on_whole(bool changes_rows, const std::function<void()>& f) {
  World whole = unite_world(world_, *part_->exchange);
  std::swap(world_, whole);
  f();
  if (!changes_rows) {
    std::swap(world_, whole);
    return;
  }
  part_ = split_world(world_, ranks_, part_->exchange.get());
  std::swap(world_, part_->world);
  part_->world = World{};
}

void PartedWorld::unite() {
  world_ = unite_world(world_, *part_->exchange);
  part_.reset();
}

}  // namespace sandwall

#endif  // SANDWALL_HAVE_MPI
