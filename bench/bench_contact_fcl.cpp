// Cost of one narrow-phase pair query (contact_geometry.h collide()) for the
// pairs that go through FCL (contact_fcl.h) next to the fast paths: hull vs
// hull (face on face: vertices inside; crossed edges: EPA), the 1586-vertex
// HMMWV mesh tire (configs/vehicles/hmmwv/HMMWV_RigidMeshTire.obj) against
// a ground mesh and a mesh box (FCL) and against a plane and a box (fast
// paths), a wheel cylinder on a ground mesh (FCL) and on a plane (fast
// path), a sphere on an icosphere, and the one-off build of the tire's BVH.
// Figures go to notes, never into tests.
#include "contact_fcl.h"
#include "contact_geometry.h"
#include "support/test_meshes.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace motive;
using test::icosphere;
using test::ground_grid;
ContactShape box_mesh(const Vec3& h) { return test::mesh_box(h); }
ContactShape box_hull(const Vec3& h) { return ContactShape::convex_hull(test::mesh_box(h).vertices_S); }

struct Placed {
  ContactShape shape;
  std::shared_ptr<const detail::FclGeometry> fcl;
  Vec3 p;
  Mat3 R;
  Placed(ContactShape s, const Vec3& p_WS, const Mat3& R_WS = Mat3::Identity(), bool with_fcl = true)
      : shape(std::move(s)), fcl(with_fcl ? detail::make_fcl_geometry(shape, "bench") : nullptr), p(p_WS), R(R_WS) {}
  detail::PlacedShape placed() const { return {&shape, p, R, fcl.get()}; }
};

void query(benchmark::State& state, const Placed& a, const Placed& c) {
  std::vector<detail::RawContact> out;
  out.reserve(256);
  const detail::PlacedShape pa = a.placed(), pc = c.placed();
  for (auto _ : state) {
    out.clear();
    detail::collide(pa, pc, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["points"] = static_cast<double>(out.size());
}

const ContactShape& tire_mesh() {
  static const ContactShape tire = read_obj_mesh(MOTIVE_SOURCE_DIR "/configs/vehicles/hmmwv/HMMWV_RigidMeshTire.obj");
  return tire;
}
constexpr double kTireRadius = 0.4699;

// hull cube on a hull slab, face on face (arg 0) or crossed edges (arg 1)
void BM_HullHull(benchmark::State& state) {
  if (state.range(0) == 0) {
    query(state, Placed(box_hull(Vec3::Constant(0.1)), Vec3(0.02, 0.01, 0.099)),
          Placed(box_hull(Vec3(1, 1, 0.1)), Vec3(0, 0, -0.1)));
  } else {
    const double reach = 0.1 * std::sqrt(2.0);
    query(state,
          Placed(box_hull(Vec3::Constant(0.1)), Vec3(0, 0, reach - 0.002),
                 Mat3(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()))),
          Placed(box_hull(Vec3::Constant(0.1)), Vec3(0, 0, -reach),
                 Mat3(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY()))));
  }
}
BENCHMARK(BM_HullHull)->Arg(0)->Arg(1)->ArgName("crossed_edges");

// the mesh tire 1 cm into a ground mesh: 2 triangles (arg 2) or an n x n grid
// of 2 n^2 triangles over 10 m x 10 m
void BM_TireMeshOnGroundMesh(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  query(state, Placed(tire_mesh(), Vec3(0.013, 0.021, kTireRadius - 0.01)), Placed(ground_grid(n, 5), Vec3::Zero()));
}
BENCHMARK(BM_TireMeshOnGroundMesh)->Arg(1)->Arg(20)->Arg(100)->ArgName("grid")->Unit(benchmark::kMicrosecond);

// the mesh tire 1 cm onto a block: a box (0: fast path), a mesh box (1: FCL
// mesh-mesh), a hull box (2: mesh vs convex)
void BM_TireMeshOnBlock(benchmark::State& state) {
  const Vec3 h(1, 1, 0.1);
  const int kind = static_cast<int>(state.range(0));
  const ContactShape block = kind == 0 ? ContactShape::box(h) : kind == 1 ? box_mesh(h) : box_hull(h);
  query(state, Placed(tire_mesh(), Vec3(0.013, 0.021, kTireRadius - 0.01)), Placed(block, Vec3(0, 0, -0.1)));
}
BENCHMARK(BM_TireMeshOnBlock)->Arg(0)->Arg(1)->Arg(2)->ArgName("block")->Unit(benchmark::kMicrosecond);

// the mesh tire 1 cm into a plane (fast path)
void BM_TireMeshOnPlane(benchmark::State& state) {
  query(state, Placed(tire_mesh(), Vec3(0.013, 0.021, kTireRadius - 0.01), Mat3::Identity(), false),
        Placed(ContactShape::plane(), Vec3::Zero(), Mat3::Identity(), false));
}
BENCHMARK(BM_TireMeshOnPlane)->Unit(benchmark::kMicrosecond);

// a wheel cylinder (axis y) 1 cm into a ground mesh grid (FCL + rim points)
// or into a plane (fast path, grid 0)
void BM_CylinderOnGround(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ContactShape cyl = ContactShape::cylinder(kTireRadius, 0.127);
  const Mat3 R(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const Vec3 p(0.013, 0.021, kTireRadius - 0.01);
  if (n == 0) query(state, Placed(cyl, p, R, false), Placed(ContactShape::plane(), Vec3::Zero(), Mat3::Identity(), false));
  else query(state, Placed(cyl, p, R), Placed(ground_grid(n, 5), Vec3::Zero()));
}
BENCHMARK(BM_CylinderOnGround)->Arg(0)->Arg(1)->Arg(20)->Arg(100)->ArgName("grid");

// a sphere 1 cm into an icosphere of 5120 triangles (FCL + closest points)
void BM_SphereOnIcosphere(benchmark::State& state) {
  query(state, Placed(ContactShape::sphere(0.2), Vec3(0, 0, 0.69)), Placed(icosphere(0.5, 4), Vec3::Zero()));
}
BENCHMARK(BM_SphereOnIcosphere);

// the one-off cost at finalize: the tire mesh's BVH
void BM_BuildTireBvh(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(detail::make_fcl_geometry(tire_mesh(), "bench").get());
}
BENCHMARK(BM_BuildTireBvh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
