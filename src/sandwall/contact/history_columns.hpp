// HistoryColumns: the contact histories of a table, one column per component
// (the layout of Vec3Columns), so that the lane kernels stream them.
#pragma once

#include <cstddef>
#include <vector>

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/core/vec3_columns.hpp"

namespace sandwall {

struct HistoryColumns {
  Vec3Columns shear_force;
  Vec3Columns rolling_moment;
  std::vector<double> twisting_moment;
  Vec3Columns previous_normal;

  std::size_t size() const { return twisting_moment.size(); }
  ContactHistory get(std::size_t i) const {
    return {shear_force.get(i), rolling_moment.get(i), twisting_moment[i], previous_normal.get(i)};
  }
  void set(std::size_t i, const ContactHistory& h) {
    shear_force.set(i, h.shear_force);
    rolling_moment.set(i, h.rolling_moment);
    twisting_moment[i] = h.twisting_moment;
    previous_normal.set(i, h.previous_normal);
  }
  void resize(std::size_t n) {
    shear_force.resize(n);
    rolling_moment.resize(n);
    twisting_moment.resize(n);
    previous_normal.resize(n);
  }

  // The rows as an array of ContactHistory (state files keep that layout) and back.
  std::vector<ContactHistory> rows() const {
    std::vector<ContactHistory> r(size());
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = get(i);
    return r;
  }
  void set_rows(const std::vector<ContactHistory>& r) {
    resize(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) set(i, r[i]);
  }
};

}  // namespace sandwall
