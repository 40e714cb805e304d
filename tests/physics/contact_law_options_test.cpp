// The optional parts of the contact law against closed forms:
//   Hertz–Mindlin normal impact: duration 2.9432·δ_max/v with
//     δ_max = (15·m*·v²/(16·E*·√R*))^{2/5}, restitution 1 without damping;
//   twisting moment: −K_tw·(relative spin about n)·t, capped at η_tw·(R_A+R_B)/2·|F_n|;
//   rolling limit with rolling_limit_radius = min: η·min(R_A, R_B)·|F_n|.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sandwall/core/error.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

TEST(HertzMindlin, NormalImpactDurationAndRestitution) {
  const double r = 1e-3, v = 0.05;
  Material m = table1();
  m.normal_model = NormalModel::hertz_mindlin;
  const double e_star = 1.0 / (2.0 * (1.0 - 0.3 * 0.3) / m.contact_modulus);
  const double r_star = 0.5 * r, m_star = 0.5 * sphere_mass(r);
  const double v_rel = 2.0 * v;
  const double max_overlap = std::pow(15.0 * m_star * v_rel * v_rel / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  const double duration = 2.9432 * max_overlap / v_rel;

  World world;
  world.settings.threads = 1;
  world.settings.local_damping = 0.0;
  world.settings.time_step = duration / 2000.0;
  world.add_material(m);
  world.add_sphere({0, 0, 0}, r);
  world.add_sphere({2 * r + 3 * v * world.settings.time_step, 0, 0}, r);
  world.particles.velocity[0] = {v, 0, 0};
  world.particles.velocity[1] = {-v, 0, 0};
  world.prepare();
  std::uint64_t touching = 0;
  bool started = false;
  double deepest = 0.0;
  for (int k = 0; k < 10000; ++k) {
    world.step();
    if (world.contact_count() == 1) {
      started = true;
      ++touching;
      deepest = std::max(deepest, 2 * r - norm(world.particles.position[1] - world.particles.position[0]));
    } else if (started) {
      break;
    }
  }
  // ±1 step at each end, plus the 4-digit constant of the closed form (5e-5).
  EXPECT_NEAR(touching * world.time_step(), duration, 2.0 * world.time_step() + 1e-4 * duration);
  EXPECT_NEAR(deepest, max_overlap, 1e-3 * max_overlap);
  const double restitution = -(world.particles.velocity[0].x - world.particles.velocity[1].x) / v_rel;
  EXPECT_NEAR(restitution, 1.0, 1e-6);
}

namespace {

// Two touching spheres held in place, sphere 1 spinning about `spin` (rad/s);
// returns the pure moment on sphere 1 (rolling + twisting) after `steps` steps.
struct HeldPair {
  World world;
  double ra, rb, overlap = 2e-6;
  HeldPair(const Material& m, double ra_, double rb_, RollingLimitRadius lever) : ra(ra_), rb(rb_) {
    world.settings.threads = 1;
    world.settings.local_damping = 0.0;
    world.settings.time_step = 1e-7;
    Material with_lever = m;
    with_lever.rolling_limit_radius = lever;
    world.add_material(with_lever);
    world.add_sphere({0, 0, 0}, ra);
    world.add_sphere({ra + rb - overlap, 0, 0}, rb);
    world.prepare();
  }
  ContactHistory spin(const Vec3& spin, int steps) {
    for (int k = 0; k < steps; ++k) {
      world.particles.position[0] = {0, 0, 0};
      world.particles.position[1] = {ra + rb - overlap, 0, 0};
      world.particles.velocity[0] = world.particles.velocity[1] = {};
      world.particles.angular_velocity[0] = {};
      world.particles.angular_velocity[1] = spin;
      world.step();
    }
    return world.pairs.history.get(0);
  }
  double normal_force() const { return pair_stiffness(ra, rb) * overlap; }
};

}  // namespace

TEST(Twisting, MomentGrowsWithRelativeSpinThenCaps) {
  Material m = table1();
  m.twisting = true;
  m.twisting_stiffness = 0.5;
  m.twisting_limit = 0.05;
  const double r = 1e-3;
  HeldPair pair(m, r, r, RollingLimitRadius::mean);
  const double spin = 2.0;  // rad/s about the normal (+x)
  const ContactHistory early = pair.spin({spin, 0, 0}, 5);
  const double ks = 0.3 * pair_stiffness(r, r);
  const double k_tw = 0.5 * ks * r * r;
  EXPECT_NEAR(early.twisting_moment, -k_tw * spin * 5 * 1e-7, 1e-9 * k_tw * spin * 5e-7);
  EXPECT_NEAR(norm(early.rolling_moment), 0.0, 1e-30);  // spin about n is not rolling
  const ContactHistory late = pair.spin({spin, 0, 0}, 20000);
  EXPECT_NEAR(late.twisting_moment, -0.05 * r * pair.normal_force(), 1e-12 * r * pair.normal_force());
}

// YADE's CohFrictMat default (material.twisting_unlimited): K_tw = 2·K_s·R_A·R_B and
// no limit — the moment keeps growing linearly where η_tw = 0.05 capped it.
TEST(Twisting, UnlimitedMomentGrowsWithoutCap) {
  Material m = table1();
  m.twisting = true;
  m.twisting_stiffness = 2.0;
  m.twisting_limit = std::numeric_limits<double>::infinity();
  const double r = 1e-3;
  HeldPair pair(m, r, r, RollingLimitRadius::mean);
  const double spin = 2.0;
  const int steps = 20000;
  const ContactHistory late = pair.spin({spin, 0, 0}, steps);
  const double k_tw = 2.0 * 0.3 * pair_stiffness(r, r) * r * r;
  const double elastic = -k_tw * spin * steps * 1e-7;
  EXPECT_NEAR(late.twisting_moment, elastic, 1e-9 * std::abs(elastic));
  EXPECT_GT(std::abs(late.twisting_moment), 10.0 * 0.05 * r * pair.normal_force());  // far past a capped one
}

TEST(RollingLimit, MinRadiusOptionUsesTheSmallerSphere) {
  const double ra = 1e-3, rb = 0.5e-3;
  for (const auto lever : {RollingLimitRadius::mean, RollingLimitRadius::min}) {
    HeldPair pair(table1(), ra, rb, lever);
    const ContactHistory h = pair.spin({0, 0, 5.0}, 20000);  // rolling about z
    const double arm = lever == RollingLimitRadius::mean ? 0.5 * (ra + rb) : rb;
    EXPECT_NEAR(norm(h.rolling_moment), 0.4 * arm * pair.normal_force(), 1e-12 * arm * pair.normal_force());
  }
}

// The lever is the law's (a material's): a pair of materials that disagree on it has
// no law, and says so before the first step.
TEST(RollingLimit, MaterialsWithDifferentLeversAreRefused) {
  Material mean = table1(), min = table1();
  mean.name = "mean";
  min.name = "min";
  min.rolling_limit_radius = RollingLimitRadius::min;
  try {
    make_pair_law(mean, min);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'mean' and 'min' limit the rolling moment with different levers"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(make_pair_law(min, min));
}
