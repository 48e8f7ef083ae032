// What the segmented track assemblies (TrackAssemblySinglePin, DoublePin,
// BandBushing) share: their file's keys, creating the children through the
// config tree's factory, building them at their locations, wrapping the
// shoes (track_wrap.h), joining and engaging them, and the per-side report.
//
// The file (Chrono::Vehicle TrackAssemblySinglePin/DoublePin/BandBushing
// JSON readers and ChTrackAssembly::Initialize, release 9/10, for the keys
// and the build order):
//   "Sprocket": {"Input File", "Location"}, "Brake": {"Input File"},
//   "Idler": {"Input File", "Location"},
//   "Suspension Subsystems": [{"Input File", "Has Shock", "Location"}],
//   "Rollers": [{"Input File", "Location"}] (optional),
//   "Track Shoes": {"Input File", "Number Shoes", "Bushing Data" (optional),
//                   "RSDA Data" (optional)}.
// Locations are in the assembly's frame R (x forward, z up, y = y_V); the
// vehicle puts R at its "Offset" along y_V.
#pragma once

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace motive::plugins::tracks {

extern const std::span<const motive_param> kTrackAssemblyParams;

class SegmentedTrackAssembly : public TrackAssemblySubsystem, public VisualShapesPort {
 public:
  // `context`: " [TrackAssembly TrackAssemblySinglePin]", for messages.
  SegmentedTrackAssembly(const ConfigValue& config, const CreateContext& context, std::string message_context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double step) noexcept override;
  BuildSummary built() const noexcept override;
  int num_states() const noexcept override;
  void save_state(double* out) const noexcept override;
  void restore_state(const double* in) noexcept override;

  int num_shoes() const noexcept override { return static_cast<int>(shoes_.size()); }
  ShaftId sprocket_axle() const noexcept override;
  BodyId shoe_body(int index) const noexcept override;
  Report report() const noexcept override;

  // The children in build order (sprocket, brake, suspensions, idler,
  // rollers, shoes), for a vehicle's child list.
  const std::vector<Subsystem*>& parts() const noexcept { return order_; }
  // Pins of the wrapped chain in R, (x, z), m, as placed at assembly.
  const std::vector<Eigen::Vector2d>& wrapped_pins() const noexcept { return pins_; }
  double hull_perimeter() const noexcept { return hull_perimeter_; }

  // For the replay (visual_ports.h): the parts (sprocket, suspensions, idler,
  // rollers, shoes, and the road and idler wheels the suspensions and the
  // idler own), each drawing its own shapes, and what the shoes offer the
  // sprocket (TrackShoeSubsystem::engagement), which is no contact shape:
  // pins, cylinders along their body's y of their radius and length; a
  // band's teeth, their outline (track_tooth.h) extruded over their width.
  std::vector<VisualMesh> visual_meshes() const override;
  std::vector<VisualCylinder> visual_cylinders() const override;
  std::vector<const Subsystem*> visual_parts() const override;

 private:
  struct Station {
    std::shared_ptr<TrackSuspensionSubsystem> suspension;
    Vec3 location_R = Vec3::Zero();
  };
  struct Roller {
    std::shared_ptr<TrackWheelSubsystem> wheel;
    Vec3 location_R = Vec3::Zero();
  };
  void build(const BuildContext& ctx);
  void wrap_and_connect(const BuildContext& ctx);

  std::string context_;  // for messages
  std::shared_ptr<SprocketSubsystem> sprocket_;
  Vec3 sprocket_R_ = Vec3::Zero();
  std::shared_ptr<TrackBrakeSubsystem> brake_;
  std::shared_ptr<IdlerSubsystem> idler_;
  Vec3 idler_R_ = Vec3::Zero();
  std::vector<Station> stations_;
  std::vector<Roller> rollers_;
  std::vector<std::shared_ptr<TrackShoeSubsystem>> shoes_;
  TrackShoeConnection connection_;
  SourceLocation number_shoes_at_;
  std::vector<Subsystem*> order_;

  System* system_ = nullptr;
  BodyId chassis_{-1};
  std::vector<Eigen::Vector2d> pins_;
  double hull_perimeter_ = 0;
  std::vector<int> ground_shape_shoe_;  // per kernel contact shape: the shoe it is a ground pad of, else -1
};

}  // namespace motive::plugins::tracks
