#include "sim/frame_recorder.hpp"

#include "os/signals.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "core/geometry.hpp"

namespace formsim {
namespace {

render::Point pt(const Vec2& v) { return {v.x(), v.y()}; }

/// How long a collision stays marked in the frames [s of sim time].
constexpr double kMarkSeconds = 3.0;

/// PNG encoder threads of the frame sink.
constexpr int kEncoderThreads = 2;

/// llvmpipe starts one rasterizer thread per core (LP_NUM_THREADS), and they compete with
/// the PNG encoder threads for the cores. On the 2-core bench machine, rasterizing on the
/// recording thread itself (LP_NUM_THREADS=0) gave 15 % more frames/s with 11 % less CPU
/// time (1,000 robots at 1280×720, 600 frames, medians of 4). So llvmpipe gets the cores
/// the encoders leave: cores − 2, at least 0. llvmpipe reads the variable once, when the
/// process makes its first GL context (OSMesa or EGL), so this runs before the first Renderer; a value
/// the user set is kept.
void leaveCoresToTheEncoders() {
  static std::once_flag once;
  std::call_once(once, [] {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    const int raster = std::max(0, (cores > 0 ? cores : 2) - kEncoderThreads);
    ::setenv("LP_NUM_THREADS", std::to_string(raster).c_str(), /*overwrite=*/0);
  });
}

}  // namespace

std::int64_t frameCount(double duration, double fps, double speedup) {
  return static_cast<std::int64_t>(std::floor(duration * fps / speedup + 1e-9)) + 1;
}

FrameSetup frameSetup(const ScenarioSpec& spec) {
  FrameSetup s;
  s.title = spec.name;
  s.count = spec.count;
  s.robot_radius = spec.robot.params.radius;
  s.dt = spec.sim.dt;
  s.duration = spec.sim.duration;
  s.obstacles = spec.obstacles;
  s.leader_path = spec.leader.waypoints;
  s.places = spec.controller.formation == FormationKind::Places;
  const auto& neighbors = spec.formation.formation.neighbors;
  if (s.places) {
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      for (int j : neighbors[i]) s.links.push_back({static_cast<int>(i), j});
    }
  } else {
    for (const Edge& e : spec.formation.edges) s.links.push_back({e.i, e.j});
  }
  s.offsets = spec.formation.formation.offsets;
  for (const UnicycleState& st : spec.start.states) s.starts.push_back(st.p_WA);
  // One colour per robot in a single formation (as the thesis draws its vehicles, and as the
  // plots colour them); one per formation when there are several.
  if (!spec.robot_group.empty()) s.colours = spec.robot_group;
  s.output = spec.output;
  return s;
}

render::Scene staticScene(const FrameSetup& setup) {
  render::Scene scene;
  scene.title = setup.title;
  for (const Obstacle& o : setup.obstacles) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, BoxObstacle>) {
            render::SceneObstacle poly;
            for (const Vec2& v : boxVertices(s)) poly.outline.push_back(pt(v));
            scene.polygons.push_back(std::move(poly));
          } else if constexpr (std::is_same_v<T, CircleObstacle>) {
            scene.circles.push_back({pt(s.center), s.radius});
          } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
            render::SceneObstacle poly;
            for (const Vec2& v : s.vertices) poly.outline.push_back(pt(v));
            scene.polygons.push_back(std::move(poly));
          } else {
            render::SceneObstacle wall;
            wall.closed_solid = false;
            for (const Vec2& v : s.points) wall.outline.push_back(pt(v));
            if (s.closed && !s.points.empty()) wall.outline.push_back(pt(s.points.front()));
            scene.polygons.push_back(std::move(wall));
          }
        },
        o.shape);
  }
  for (const Vec2& w : setup.leader_path) scene.leader_path.push_back(pt(w));
  scene.has_leader = true;
  return scene;
}

FrameRecorder::FrameRecorder(FrameSetup setup, const os::Dir& out)
    : setup_(std::move(setup)), renderer_([&] {
        leaveCoresToTheEncoders();
        render::RenderOptions o;
        o.width = setup_.output.width;
        o.height = setup_.output.height;
        o.show_rays = setup_.output.rays;
        // The loader accepts only the names parseGlBackend knows.
        o.gl = render::parseGlBackend(setup_.output.gl).value_or(render::GlBackend::OSMesa);
        return o;
      }()) {
  const OutputSpec& output = setup_.output;
  if (output.video) {
    video_ = std::make_unique<VideoEncoder>(out, "video.mp4", output.width, output.height, output.fps);
  }
  if (output.frames) {
    // A link named frames is replaced by a real folder (its target is not touched).
    frames_dir_ = out.subdir("frames", /*create=*/true);
    // Old frames from an earlier run in the same folder would be mixed with these; unlinkat
    // removes a planted link itself, never what it points to.
    frames_dir_.removeMatching([](const std::string& name) {
      return name.size() > 10 && name.rfind("frame_", 0) == 0 && name.compare(name.size() - 4, 4, ".png") == 0;
    });
    frames_ = std::make_unique<render::FrameSink>(frames_dir_.fd(), frames_dir_.path(), 8, kEncoderThreads);
  }
  frame_interval_ = output.speedup / output.fps;
  total_frames_ = frameCount(setup_.duration, output.fps, output.speedup);
  // At most one trail sample per frame: a trail longer than the run is the whole run.
  trail_samples_ = static_cast<std::size_t>(
      std::min(std::ceil(output.trail_seconds / frame_interval_), static_cast<double>(total_frames_)));
  trails_.resize(static_cast<std::size_t>(setup_.count));

  scene_ = staticScene(setup_);

  // The default camera fits the whole scenario: obstacles, the leader's path with the
  // formation around it, and the starting positions, with a margin (render::fitCamera).
  render::Scene extent = scene_;
  double reach = 0;
  for (const Vec2& o : setup_.offsets) reach = std::max(reach, o.norm());
  reach += setup_.robot_radius;
  for (const Vec2& w : setup_.leader_path) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      extent.formation_places.push_back({w.x() + reach * std::cos(a), w.y() + reach * std::sin(a)});
    }
  }
  for (const Vec2& p : setup_.starts) extent.robots.push_back({pt(p), 0, setup_.robot_radius, pt(p), 0, false});
  fixed_camera_ = render::fitCamera(extent, output.width, output.height);
  // Following the leader: a view about three formation diameters wide.
  const double span = std::max(4.0 * reach, 10.0);
  follow_meters_per_pixel_ = span / std::min(output.width, output.height);
}

FrameRecorder::~FrameRecorder() = default;

render::CameraView FrameRecorder::camera(const FrameState& state) const {
  if (!setup_.output.follow) return fixed_camera_;
  return {pt(state.leader), follow_meters_per_pixel_};
}

void FrameRecorder::buildScene(const FrameState& state) {
  const double t = state.t;
  scene_.time = t;
  scene_.leader = pt(state.leader);
  scene_.robots.clear();
  scene_.formation_places.clear();
  scene_.rays.clear();
  scene_.sensed_points.clear();
  scene_.collision_marks.clear();

  while (!marks_.empty() && marks_.front().time < t - kMarkSeconds) marks_.pop_front();

  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    const FrameState::Robot& r = state.robots[i];
    const int colour = i < setup_.colours.size() ? setup_.colours[i] : static_cast<int>(i);
    render::SceneRobot robot{pt(r.p_WA), r.theta, setup_.robot_radius, pt(r.p_WH), colour, false};
    for (const Mark& m : marks_) {
      if (m.time >= t - 1.0 && (m.a == static_cast<int>(i) || (m.robot_pair && m.b == static_cast<int>(i)))) {
        robot.colliding = true;
      }
    }
    scene_.robots.push_back(robot);
    if (setup_.places) scene_.formation_places.push_back(pt(r.place_W));
  }
  for (const Vec2& p : state.sensed) scene_.sensed_points.push_back(pt(p));
  if (setup_.output.rays) {
    for (const auto& [from, to] : state.rays) scene_.rays.push_back({pt(from), pt(to)});
  }
  for (const Mark& m : marks_) scene_.collision_marks.push_back(m.p);

  scene_.links = setup_.links;
  if (!state.place_of.empty()) {
    holder_.resize(state.place_of.size());
    for (std::size_t i = 0; i < state.place_of.size(); ++i) holder_[static_cast<std::size_t>(state.place_of[i])] = static_cast<int>(i);
    for (auto& [a, b] : scene_.links) {
      a = holder_[static_cast<std::size_t>(a)];
      b = holder_[static_cast<std::size_t>(b)];
    }
  }

  scene_.trails.resize(trails_.size());
  for (std::size_t i = 0; i < trails_.size(); ++i) {
    scene_.trails[i].assign(trails_[i].begin(), trails_[i].end());
    if (i < state.robots.size()) scene_.trails[i].push_back(pt(state.robots[i].p_WA));
  }
}

bool FrameRecorder::frameDue(double t) const {
  return next_frame_ < total_frames_ && static_cast<double>(next_frame_) * frame_interval_ <= t + 0.5 * setup_.dt;
}

void FrameRecorder::onStep(const FrameState& state) {
  // Remember where the contacts of the last step happened (for the red marks).
  const auto n = state.robots.size();
  for (const ContactEvent& e : state.contacts) {
    if (e.a < 0 || static_cast<std::size_t>(e.a) >= n) continue;
    const Vec2& a = state.robots[static_cast<std::size_t>(e.a)].p_WA;
    Vec2 p = a;
    if (e.kind == ContactKind::RobotRobot) {
      if (e.b < 0 || static_cast<std::size_t>(e.b) >= n) continue;
      p = 0.5 * (a + state.robots[static_cast<std::size_t>(e.b)].p_WA);
    } else {
      if (e.b < 0 || static_cast<std::size_t>(e.b) >= setup_.obstacles.size()) continue;
      const Vec2 q = closestPoint(setup_.obstacles[static_cast<std::size_t>(e.b)], a);
      if ((q - a).norm() > 1e-9) p = a + (q - a).normalized() * setup_.robot_radius;
    }
    // The mark's time is the step's, k·dt: the time metrics.json gives the contact.
    marks_.push_back({state.t, pt(p), e.a, e.b, e.kind == ContactKind::RobotRobot});
  }

  while (frameDue(state.t)) {
    if (os::stopSignal() != 0) return;
    const double frame_time = static_cast<double>(next_frame_) * frame_interval_;
    if (frame_time >= setup_.from && frame_time <= setup_.to) {
      const auto start = std::chrono::steady_clock::now();
      buildScene(state);
      const render::Image& image = renderer_.render(scene_, camera(state));
      if (video_) video_->push(image);
      if (frames_) frames_->push(image);
      render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++rendered_;
    }
    ++next_frame_;
    for (std::size_t i = 0; i < trails_.size() && i < n; ++i) {
      trails_[i].push_back(pt(state.robots[i].p_WA));
      if (trails_[i].size() > trail_samples_) trails_[i].pop_front();
    }
  }
}

void FrameRecorder::finish() {
  if (frames_) frames_->finish();
  if (video_) video_->finish();
}

}  // namespace formsim
