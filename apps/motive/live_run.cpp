// The run loop's side of the live view (live_run.h).
#include "live_run.h"

#include "live_page.h"
#include "replay_assets.h"
#include "replay_html.h"
#include "scene_recorder.h"
#include "motive/plugin_api/driver_command.h"
#include "motive/plugin_api/terrain_ports.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

namespace motive::cli {

namespace {
constexpr double kFramePeriod = 1.0 / 60;  // s of simulated time between frames
constexpr double kMaxLag = 0.25;           // s behind the wall clock before pacing starts afresh
// s of wall time an operator's command holds: the page sends 30 a second, so
// a page that stops (closed, frozen, cut off) leaves the vehicle braking
constexpr double kCommandLifetime = 0.5;
// frames between two samplings of the soil (20 Hz): some 2500 height()
// look-ups each in the replay's radius at the scene's 0.25 m grid
constexpr long kSoilEvery = 3;
}  // namespace

LiveRun::LiveRun(int port, std::string address)
    : port_(port), address_(std::move(address)), command_(driver_command::no_operator()) {}

bool LiveRun::open(const RunAssembly& a, std::vector<Subsystem*> stateful, const std::vector<Vec3>& path_W,
                   const std::vector<std::string>& channels, const std::string& title, double duration,
                   std::string& error) {
  if (!active()) return true;
  if (replay_assets().three_js.empty()) {
    error = "this motive was built without the page's scripts (npm was missing at build time)";
    return false;
  }
  scene_ = extract_scene(a, path_W);
  for (const std::string& w : scene_.warnings) std::cerr << "warning: " << w << "\n";
  stateful_ = std::move(stateful);
  start_kernel_ = a.system.save_state();
  for (const Subsystem* s : stateful_) {
    std::vector<double> v(static_cast<std::size_t>(s->num_states()));
    s->save_state(v.data());
    start_subsystems_.push_back(std::move(v));
  }
  {
    live::LiveExchange& x = server_.exchange();
    std::lock_guard lock(x.mutex);
    x.token = live::random_token();
    x.page = live_page_html(title);
    x.scene = live_scene_message(scene_, channels, title, duration);
    soil_live_ = scene_.terrain.nx > 0 && dynamic_cast<const SoilNodesPort*>(a.terrain.get()) != nullptr;
    if (soil_live_) x.soil_start = x.soil = soil_ = scene_.terrain.heights;
  }
  if (!server_.start(address_, port_, error)) return false;
  const std::string host = address_.find(':') != std::string::npos ? "[" + address_ + "]" : address_;
  std::fprintf(stderr, "live view: http://%s:%d/?token=%s\n", host.c_str(), server_.port(),
               server_.exchange().token.c_str());
  std::fflush(stderr);
  anchor(a.system.time());
  computing_since_ = Clock::now();
  return true;
}

void LiveRun::anchor(double t) {
  anchor_wall_ = Clock::now();
  anchor_t_ = t;
}

// The soil near the chassis sampled as the replay's recorder samples it
// (resample_terrain_near), any change kept; published when one changed.
void LiveRun::sample_soil(const RunAssembly& a) {
  if (!soil_live_) return;
  const bool changed = resample_terrain_near(a, scene_.terrain, RecorderOptions{}.terrain_radius, 0, soil_);
  if (!changed) return;
  live::LiveExchange& x = server_.exchange();
  std::lock_guard lock(x.mutex);
  x.soil = soil_;
  ++x.soil_version;
}

void LiveRun::note(const std::string& message) {
  std::ostringstream o;
  o << "{\"type\":\"status\",\"message\":";
  json_string(o, message);
  o << '}';
  live::LiveExchange& x = server_.exchange();
  std::lock_guard lock(x.mutex);
  x.status = o.str();
  ++x.status_version;
}

void LiveRun::apply_messages(Action& action) {
  std::deque<live::ClientMessage> inbox;
  {
    live::LiveExchange& x = server_.exchange();
    std::lock_guard lock(x.mutex);
    inbox.swap(x.inbox);
    operators_ = x.operators;
  }
  for (const live::ClientMessage& m : inbox) {
    switch (m.kind) {
      case live::MessageKind::Input:
        command_ = m.command;
        last_command_ = Clock::now();
        has_command_ = true;
        break;
      case live::MessageKind::Pause: paused_ = true; break;
      case live::MessageKind::Resume: paused_ = false; break;
      case live::MessageKind::Reset: if (action != Action::Stop) action = Action::Reset; break;
      case live::MessageKind::Stop: action = Action::Stop; break;
    }
  }
  // nobody at the wheel: stand still
  if (has_command_ && (operators_ == 0 ||
                       std::chrono::duration<double>(Clock::now() - last_command_).count() > kCommandLifetime)) {
    command_ = driver_command::no_operator();
    has_command_ = false;
  }
}

void LiveRun::publish(const RunAssembly& a, const std::vector<double>& channel_row) {
  const std::size_t nb = scene_.bodies.size();
  frame_.assign(live::kFrameHeader + 7 * nb + channel_row.size(), 0.0f);
  const Clock::time_point now = Clock::now();
  const double t = a.system.time();
  const double wall_s = std::chrono::duration<double>(now.time_since_epoch()).count();
  recent_.push_back({wall_s, t, computing_total_});
  while (recent_.size() > 2 && recent_.front()[0] < wall_s - 1.0) recent_.pop_front();
  const auto& first = recent_.front();
  const double sim = t - first[1];
  frame_[0] = static_cast<float>(t);
  frame_[1] = sim > 0 ? static_cast<float>((wall_s - first[0]) / sim) : 0.0f;
  frame_[2] = paused_ ? 1.0f : 0.0f;
  frame_[3] = static_cast<float>(operators_);
  frame_[4] = sim > 0 ? static_cast<float>((computing_total_ - first[2]) / sim) : 0.0f;
  float* p = frame_.data() + live::kFrameHeader;
  for (const SceneBody& b : scene_.bodies) {
    const BodyKinematics& k = a.system.body(b.body);
    const double v[7] = {k.p_W.x(), k.p_W.y(), k.p_W.z(), k.q_WB.x(), k.q_WB.y(), k.q_WB.z(), k.q_WB.w()};
    for (double x : v) *p++ = static_cast<float>(x);
  }
  for (double c : channel_row) *p++ = static_cast<float>(c);
  live::LiveExchange& x = server_.exchange();
  std::lock_guard lock(x.mutex);
  x.frame = frame_;
  ++x.frame_version;
}

LiveRun::Action LiveRun::frame(const RunAssembly& a, const std::vector<double>& channel_row) {
  const double t = a.system.time();
  const Clock::time_point work = Clock::now();
  computing_total_ += std::chrono::duration<double>(work - computing_since_).count();
  next_frame_ = t + kFramePeriod;
  Action action = Action::Continue;
  apply_messages(action);
  publish(a, channel_row);
  if (frames_ % kSoilEvery == 0) sample_soil(a);
  ++frames_;
  // the frame's own work counts as computing; the pause and the sleep below do not
  computing_total_ += std::chrono::duration<double>(Clock::now() - work).count();
  // paused: the loop waits here, the page still served and heard
  bool was_paused = false;
  while (paused_ && action == Action::Continue) {
    if (!was_paused) note("paused at t = " + std::to_string(t) + " s");
    was_paused = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    apply_messages(action);
    publish(a, channel_row);
  }
  if (was_paused) {
    if (action == Action::Continue) note("resumed");
    anchor(t);
  }
  if (action == Action::Continue) {
    // real time: sleep until this frame's simulated time is due on the wall
    const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(t - anchor_t_));
    const Clock::time_point now = Clock::now();
    if (now < due) std::this_thread::sleep_until(due);
    else if (std::chrono::duration<double>(now - due).count() > kMaxLag) anchor(t);  // slower than real time
  }
  if (action == Action::Reset) note("reset to the start");
  if (action == Action::Stop) note("stopped from the page at t = " + std::to_string(t) + " s");
  computing_since_ = Clock::now();
  return action;
}

void LiveRun::reset(RunAssembly& a) {
  a.system.restore_state(start_kernel_);
  for (std::size_t i = 0; i < stateful_.size(); ++i) stateful_[i]->restore_state(start_subsystems_[i].data());
  next_frame_ = 0;
  recent_.clear();
  anchor(a.system.time());
  ++segment_;
  if (soil_live_) {
    // the soil as it was at the start: the scene's heights
    soil_ = scene_.terrain.heights;
    live::LiveExchange& x = server_.exchange();
    std::lock_guard lock(x.mutex);
    x.soil = soil_;
    ++x.soil_version;
  }
}

void LiveRun::finish(const RunAssembly& a, const std::string& outcome, double t) {
  if (!active()) return;
  sample_soil(a);
  // a failure's message says when already
  note("the run " + outcome + (outcome == "completed" ? " at t = " + std::to_string(t) + " s" : ""));
  // what the run's own work cost, the pacing's sleeps and pauses left out
  // (bench/live_overhead.sh compares it with the same run without --live)
  std::fprintf(stderr, "live view: %ld frames; computing %.3f s for %.3f s simulated (real-time factor %.4f without "
               "the pacing's sleeps)\n", frames_, computing_total_, t, t > 0 ? computing_total_ / t : 0.0);
  // time for the note to go out before the connections close
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  server_.stop();
}

}  // namespace motive::cli
