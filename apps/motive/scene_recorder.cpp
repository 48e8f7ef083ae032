// SceneRecorder (scene_recorder.h).
#include "scene_recorder.h"

#include <algorithm>
#include <cmath>

namespace motive::cli {

SceneRecorder::SceneRecorder(const Scene& scene, const RecorderOptions& options)
    : scene_(scene), options_(options), current_(scene.terrain.heights) {}

void SceneRecorder::add_frame(const RunAssembly& a) {
  const System& sys = a.system;
  rec_.times.push_back(static_cast<float>(sys.time()));
  for (const SceneBody& b : scene_.bodies) {
    const BodyKinematics& k = sys.body(b.body);
    const float pose[7] = {static_cast<float>(k.p_W.x()), static_cast<float>(k.p_W.y()),
                           static_cast<float>(k.p_W.z()), static_cast<float>(k.q_WB.x()),
                           static_cast<float>(k.q_WB.y()), static_cast<float>(k.q_WB.z()),
                           static_cast<float>(k.q_WB.w())};
    rec_.poses.insert(rec_.poses.end(), pose, pose + 7);
  }
  rec_.num_tires = static_cast<int>(a.tires.size());
  for (const SubsystemPtr& t : a.tires) {
    const TireSubsystem::Report r = static_cast<const TireSubsystem*>(t.get())->report();
    const Vec3 f = r.in_contact ? Vec3(r.R_WK * r.force_K) : Vec3::Zero();
    const float v[6] = {static_cast<float>(r.point_W.x()), static_cast<float>(r.point_W.y()),
                        static_cast<float>(r.point_W.z()), static_cast<float>(f.x()),
                        static_cast<float>(f.y()), static_cast<float>(f.z())};
    rec_.forces.insert(rec_.forces.end(), v, v + 6);
  }
  // the soil near the vehicle, where it can have changed
  const HeightGrid& g = scene_.terrain;
  if (a.terrain && g.nx > 0 && frame_ % options_.terrain_every == 0 && frame_ > 0) {
    TerrainChange change;
    change.frame = frame_;
    resample_terrain_near(a, g, options_.terrain_radius, options_.terrain_threshold, current_, &change.nodes);
    for (const std::uint32_t n : change.nodes) change.heights.push_back(current_[n]);
    if (!change.nodes.empty()) rec_.terrain.push_back(std::move(change));
  }
  ++frame_;
}

bool resample_terrain_near(const RunAssembly& a, const HeightGrid& g, double r, double threshold,
                           std::vector<float>& heights, std::vector<std::uint32_t>* changed) {
  const auto& terrain = *static_cast<const TerrainSubsystem*>(a.terrain.get());
  const Vec3 c = a.system.body(a.chassis).p_W;
  if (!c.allFinite()) return false;
  const int ix0 = std::max(0, static_cast<int>(std::floor((c.x() - r - g.x0) / g.dx)));
  const int ix1 = std::min(g.nx - 1, static_cast<int>(std::ceil((c.x() + r - g.x0) / g.dx)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((c.y() - r - g.y0) / g.dy)));
  const int iy1 = std::min(g.ny - 1, static_cast<int>(std::ceil((c.y() + r - g.y0) / g.dy)));
  bool any = false;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t n = static_cast<std::size_t>(iy) * g.nx + ix;
      const float h = static_cast<float>(terrain.height(g.x0 + ix * g.dx, g.y0 + iy * g.dy));
      if (!std::isfinite(h) || std::abs(h - heights[n]) <= threshold) continue;
      heights[n] = h;
      any = true;
      if (changed) changed->push_back(static_cast<std::uint32_t>(n));
    }
  return any;
}

}  // namespace motive::cli
