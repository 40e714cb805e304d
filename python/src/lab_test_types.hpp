// How a lab test reaches Python: as its interface (TriaxialTest, WallShearTest,
// OedometerTest), wherever a binding returns a LabTest (the stages, a loading of
// one's own). Included by every file that returns one.
#pragma once

#include <pybind11/pybind11.h>

#include <typeinfo>

#include "sandwall/scenarios/lab_test.hpp"
#include "sandwall/scenarios/oedometer.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

// A test reaches Python as its interface (TriaxialTest, WallShearTest, OedometerTest):
// the class that runs it is the registry's own and unregistered here, and pybind11
// would otherwise fall back to LabTest.
template <>
struct pybind11::polymorphic_type_hook<sandwall::LabTest> {
  template <class Interface>
  static const Interface* as(const sandwall::LabTest* src, const std::type_info*& type) {
    const auto* t = dynamic_cast<const Interface*>(src);
    if (t) type = &typeid(Interface);
    return t;
  }
  static const void* get(const sandwall::LabTest* src, const std::type_info*& type) {
    type = src ? &typeid(sandwall::LabTest) : nullptr;
    if (const auto* t = as<sandwall::TriaxialTest>(src, type)) return t;
    if (const auto* t = as<sandwall::WallShearTest>(src, type)) return t;
    if (const auto* t = as<sandwall::OedometerTest>(src, type)) return t;
    return src;
  }
};
