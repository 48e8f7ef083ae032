// Shared by the contact tests: a shape on a body, and what the determinism
// tests compare bit for bit (the system's state and every contact force).
#pragma once

#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace motive::test {

inline void shape_on(System& sys, const std::string& name, BodyId body, ContactShape shape, const ContactMaterial& m) {
  ContactShapeSpec s;
  s.name = name;
  s.body = body;
  s.shape = std::move(shape);
  s.material = m;
  sys.add_contact_shape(s);
}

inline std::vector<double> state_and_contact_forces(const System& sys) {
  std::vector<double> state = sys.save_state();
  for (const ContactPoint& c : sys.contacts()) state.insert(state.end(), c.force_W.data(), c.force_W.data() + 3);
  return state;
}

inline void expect_bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

}  // namespace motive::test
