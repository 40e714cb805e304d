#include "sandwall/particles/particle_store.hpp"

#include <algorithm>
#include <numbers>

namespace sandwall {

std::size_t ParticleStore::add(const Vec3& centre, double sphere_radius, double density, std::uint16_t material_index) {
  position.push_back(centre);
  velocity.push_back({});
  angular_velocity.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(0.0);
  mass.push_back(0.0);
  inverse_mass.push_back(0.0);
  inverse_inertia.push_back(0.0);
  set_radius(radius.size() - 1, sphere_radius, density);
  material.push_back(material_index);
  id.push_back(static_cast<std::uint32_t>(id.size()));
  rotation.push_back({});
  displacement.push_back({});
  orientation.push_back({});
  return position.size() - 1;
}

void ParticleStore::set_radius(std::size_t i, double sphere_radius, double density) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * sphere_radius * sphere_radius * sphere_radius;
  const double inertia = 0.4 * m * sphere_radius * sphere_radius;
  radius[i] = sphere_radius;
  mass[i] = m;
  inverse_mass[i] = 1.0 / m;
  inverse_inertia[i] = 1.0 / inertia;
}

namespace {
template <class T>
void reorder(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  values = std::move(out);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  reorder(position, order);
  reorder(velocity, order);
  reorder(angular_velocity, order);
  reorder(force, order);
  reorder(torque, order);
  reorder(radius, order);
  reorder(mass, order);
  reorder(inverse_mass, order);
  reorder(inverse_inertia, order);
  reorder(material, order);
  reorder(id, order);
  reorder(rotation, order);
  reorder(displacement, order);
  reorder(orientation, order);
}

void ParticleStore::clear_forces() {
  std::fill(force.begin(), force.end(), Vec3{});
  std::fill(torque.begin(), torque.end(), Vec3{});
}

void ParticleStore::reset_displacement() { std::fill(displacement.begin(), displacement.end(), Vec3{}); }

double ParticleStore::solid_volume() const {
  double v = 0.0;
  for (double r : radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

}  // namespace sandwall
