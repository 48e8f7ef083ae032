// `motive run SCENARIO --live [PORT]`: the run loop's side of the live view
// (docs/cli.md, "Live view").  Before the loop, open() starts the server
// (live_server.h) on 127.0.0.1 (or --listen ADDR), prints the page's URL
// with its token, and saves the state at the start.  In the loop:
//   - command() is the operator's command for the driver's command port
//     (driver_command.h): the latest one the page sent, for 0.5 s of wall
//     time (the page sends 30 a second) and while a client is connected,
//     else no operator's (zero throttle, full brake);
//   - when due(t), frame() publishes the bodies' poses and the channels
//     (60 frames a simulated second), applies the page's messages, sleeps
//     to the wall clock (the run paces itself to real time; a run slower
//     than that just goes as fast as it can, and the page shows the
//     real-time factor), holds while paused, and says whether to go on,
//     start again from the saved state (reset()) or stop;
//   - on a deformable soil (a terrain with SoilNodesPort), every third
//     frame re-samples the scene's terrain grid near the chassis, as the
//     replay's recorder does, for the pages (live_protocol.h's soil messages).
// Each reset starts a new segment of the run: the outputs' "segment" column
// (docs/cli.md), 0 until the first reset.
// The server never blocks the loop: it takes the latest frame and leaves
// checked messages in an inbox (live_server.h).
#pragma once

#include "live_server.h"
#include "run_assembly.h"
#include "scene.h"

#include <array>
#include <chrono>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace motive::cli {

class LiveRun {
 public:
  enum class Action { Continue, Reset, Stop };

  // port < 0: no live view (every call below is then a no-op).
  LiveRun(int port, std::string address);
  bool active() const { return port_ >= 0; }

  // The subsystems whose state a reset restores: the loop's, the vehicle's
  // children and the driver (with the kernel's).
  bool open(const RunAssembly& a, std::vector<Subsystem*> stateful, const std::vector<Vec3>& path_W,
            const std::vector<std::string>& channels, const std::string& title, double duration, std::string& error);

  const DriverInputs& command() const { return command_; }
  bool due(double t) const { return active() && t >= next_frame_ - 1e-9; }
  Action frame(const RunAssembly& a, const std::vector<double>& channel_row);
  // Restores the state saved by open(), the kernel's and each subsystem's.
  void reset(RunAssembly& a);
  // Tells the page how the run ended and stops the server.
  // The soil at the end goes out first.
  void finish(const RunAssembly& a, const std::string& outcome, double t);
  // The run's segment: 0 from the start, one more at each reset.
  int segment() const { return segment_; }

 private:
  using Clock = std::chrono::steady_clock;
  void apply_messages(Action& action);
  void publish(const RunAssembly& a, const std::vector<double>& channel_row);
  void note(const std::string& message);
  void anchor(double t);
  void sample_soil(const RunAssembly& a);

  int port_;
  std::string address_;
  live::LiveServer server_;
  Scene scene_;
  std::vector<Subsystem*> stateful_;
  std::vector<double> start_kernel_;
  std::vector<std::vector<double>> start_subsystems_;
  DriverInputs command_;
  Clock::time_point last_command_;  // when the page's last command came
  bool has_command_ = false;
  bool paused_ = false;
  int operators_ = 0;
  double next_frame_ = 0;
  // pacing: the wall time that simulated time `anchor_t_` was due at
  Clock::time_point anchor_wall_;
  double anchor_t_ = 0;
  // computing time (the sleeps left out) since the last frame, and the
  // last second's frames (wall s, simulated s, computing s) for the
  // real-time factors
  Clock::time_point computing_since_;
  std::deque<std::array<double, 3>> recent_;
  double computing_total_ = 0;
  std::vector<float> frame_;
  long frames_ = 0;
  int segment_ = 0;
  bool soil_live_ = false;          // the terrain is a deformable soil
  std::vector<float> soil_;         // its heights as last sampled, on scene_.terrain's grid
};

}  // namespace motive::cli
