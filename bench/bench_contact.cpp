// Cost of the kernel's smooth contact (kernel/src/contact_*): per step of a
// pile of bodies on a plane, serial vs TBB pair loop, over the number of
// candidate pairs; and per contact point, detection (narrow phase) vs force
// law; and a wheel half sunk into a track shoe's plate (the M113's usual
// cylinder-box contact past the face path), libccd's MPR through FCL
// against the separating-axis minimum translation (contact_cylinder_box.h).
// Figures go to notes, never into tests.
#include "contact_cylinder_box.h"
#include "contact_fcl.h"
#include "contact_force.h"
#include "contact_geometry.h"
#include "motive/kernel/system.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace motive;

// side x side spheres (and every fourth a box) resting on a plane, touching
// their neighbours; (side^2)(side^2 + 1)/2 candidate pairs, or with
// body_pairs false (filters: bodies touch only the ground) side^2 pairs and
// no reserved body-body blocks in the KKT matrix.
System pile(int side, bool parallel, bool body_pairs = true) {
  System sys;
  ContactSettings cs;
  cs.parallel = parallel;
  cs.parallel_min_pairs = 1;
  sys.set_contact_settings(cs);
  ContactShapeSpec ground;
  ground.name = "ground";
  ground.shape = ContactShape::plane();
  sys.add_contact_shape(ground);
  int k = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j, ++k) {
      BodySpec b;
      b.name = "b" + std::to_string(k);
      b.mass = 1;
      b.inertia_B = Mat3::Identity() * 0.004;
      b.position_W = Vec3(0.199 * i, 0.199 * j, 0.0995);
      const BodyId id = sys.add_body(b);
      ContactShapeSpec s;
      s.name = b.name;
      s.body = id;
      s.shape = (k % 4 == 3) ? ContactShape::box(Vec3::Constant(0.0995)) : ContactShape::sphere(0.1);
      if (!body_pairs) s.group = kContactGroupVehicle, s.mask = ~kContactGroupVehicle;
      sys.add_contact_shape(s);
    }
  IntegratorSettings is;
  is.fast_mode = true;
  sys.set_integrator(is);
  sys.finalize();
  return sys;
}

void BM_ContactPileStep(benchmark::State& state) {
  System sys = pile(static_cast<int>(state.range(0)), state.range(1) != 0, state.range(2) != 0);
  for (auto _ : state) sys.step(1e-3);
  state.counters["pairs"] = sys.num_contact_pairs();
  state.counters["points"] = static_cast<double>(sys.contacts().size());
}
BENCHMARK(BM_ContactPileStep)->ArgsProduct({{3, 6, 10, 20}, {0, 1}, {0, 1}})->ArgNames({"side", "tbb", "body_pairs"})->Unit(benchmark::kMicrosecond);

// Narrow phase alone: a cylinder (wheel) and a 1586-vertex mesh tire on a bounded plane.
void BM_DetectWheelOnPlane(benchmark::State& state) {
  const bool mesh = state.range(0) != 0;
  ContactShape plane = ContactShape::plane();
  plane.half_extents = Vec3(150, 10, 2);
  ContactShape tire = ContactShape::cylinder(0.467, 0.127);
  if (mesh) {
    std::vector<Vec3> v;
    for (int i = 0; i < 144; ++i)
      for (int j = 0; j < 11; ++j) {
        const double t = 2 * M_PI * i / 144;
        v.emplace_back(0.4699 * std::cos(t), -0.127 + 0.0254 * j, 0.4699 * std::sin(t));
      }
    tire = ContactShape::mesh(v, {{0, 1, 2}});
  }
  const detail::PlacedShape pp{&plane, Vec3::Zero(), Mat3::Identity()};
  const Mat3 R = mesh ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));
  const detail::PlacedShape pt{&tire, Vec3(0, 0, 0.464), R};
  std::vector<detail::RawContact> out;
  out.reserve(256);
  for (auto _ : state) {
    out.clear();
    detail::collide(pt, pp, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["points"] = static_cast<double>(out.size());
}
BENCHMARK(BM_DetectWheelOnPlane)->Arg(0)->Arg(1)->ArgName("mesh");

// Force law alone: Hertz normal force and regularized friction of one point.
void BM_ForceLawPerPoint(benchmark::State& state) {
  ContactSettings s;
  const detail::PairMaterial m = detail::combine(ContactMaterial{}, ContactMaterial{});
  double d = 1e-3;
  for (auto _ : state) {
    const detail::NormalForce nf = detail::normal_force(s, m, 0.467, 40, d, 0.01);
    const detail::FrictionForce ff = detail::friction_force(m.friction, nf.force, Vec3(0.003, 0.001, 0), Vec3::UnitZ(), 0.01);
    benchmark::DoNotOptimize(ff.force_W.data());
    d += 1e-12;
  }
}
BENCHMARK(BM_ForceLawPerPoint);

// An M113 road wheel half (r 0.305 m, half length 0.0325 m) 17 mm into a
// shoe's plate (half extents 0.05 x 0.09 x 0.015 m), deeper than the
// plate's half thickness, so the face path finds no rim point: arg 0 MPR
// (fcl_collide), arg 1 the separating axes.
void BM_CylinderBoxDeep(benchmark::State& state) {
  const bool sat = state.range(0) != 0;
  const ContactShape wheel = ContactShape::cylinder(0.305, 0.0325), plate = ContactShape::box(Vec3(0.05, 0.09, 0.015));
  const auto g_wheel = detail::make_fcl_geometry(wheel, "wheel"), g_plate = detail::make_fcl_geometry(plate, "plate");
  const Mat3 along_y = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  // a small yaw and pitch of the shoe, as on a running track
  const Mat3 R = (Eigen::AngleAxisd(1e-4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.02, Vec3::UnitY())).toRotationMatrix();
  const detail::PlacedShape pw{&wheel, Vec3(0.01, 0.058, 0.015 + 0.305 - 0.017), along_y, g_wheel.get()};
  const detail::PlacedShape pb{&plate, Vec3::Zero(), R, g_plate.get()};
  std::vector<detail::RawContact> out;
  out.reserve(16);
  for (auto _ : state) {
    out.clear();
    if (sat) detail::cylinder_box_min_translation(pw, pb, out);
    else detail::fcl_collide(pw, pb, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["depth_mm"] = out.empty() ? 0.0 : 1e3 * out[0].depth;
}
BENCHMARK(BM_CylinderBoxDeep)->Arg(0)->Arg(1)->ArgName("sat");

}  // namespace

BENCHMARK_MAIN();
