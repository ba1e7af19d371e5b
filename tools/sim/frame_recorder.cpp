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

render::Scene staticScene(const ScenarioSpec& spec) {
  render::Scene scene;
  scene.title = spec.name;
  for (const Obstacle& o : spec.obstacles) {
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
  for (const Vec2& w : spec.leader.waypoints) scene.leader_path.push_back(pt(w));
  scene.has_leader = true;
  return scene;
}

FrameRecorder::FrameRecorder(const ScenarioSpec& spec, const os::Dir& out)
    : spec_(spec), renderer_([&] {
        leaveCoresToTheEncoders();
        render::RenderOptions o;
        o.width = spec.output.width;
        o.height = spec.output.height;
        o.show_rays = spec.output.rays;
        // The loader accepts only the names parseGlBackend knows.
        o.gl = render::parseGlBackend(spec.output.gl).value_or(render::GlBackend::OSMesa);
        return o;
      }()) {
  if (spec.output.video) {
    video_ = std::make_unique<VideoEncoder>(out, "video.mp4", spec.output.width, spec.output.height, spec.output.fps);
  }
  if (spec.output.frames) {
    // A link named frames is replaced by a real folder (its target is not touched).
    frames_dir_ = out.subdir("frames", /*create=*/true);
    // Old frames from an earlier run in the same folder would be mixed with these; unlinkat
    // removes a planted link itself, never what it points to.
    frames_dir_.removeMatching([](const std::string& name) {
      return name.size() > 10 && name.rfind("frame_", 0) == 0 && name.compare(name.size() - 4, 4, ".png") == 0;
    });
    frames_ = std::make_unique<render::FrameSink>(frames_dir_.fd(), frames_dir_.path(), 8, kEncoderThreads);
  }
  frame_interval_ = spec.output.speedup / spec.output.fps;
  total_frames_ = frameCount(spec.sim.duration, spec.output.fps, spec.output.speedup);
  // At most one trail sample per frame: a trail longer than the run is the whole run.
  trail_samples_ = static_cast<std::size_t>(
      std::min(std::ceil(spec.output.trail_seconds / frame_interval_), static_cast<double>(total_frames_)));
  trails_.resize(static_cast<std::size_t>(spec.count));

  scene_ = staticScene(spec);
  static_polygons_ = scene_.polygons.size();
  static_circles_ = scene_.circles.size();

  // The default camera fits the whole scenario: obstacles, the leader's path with the
  // formation around it, and the starting positions, with a margin (render::fitCamera).
  render::Scene extent = scene_;
  double reach = 0;
  for (const Vec2& o : spec.formation.formation.offsets) reach = std::max(reach, o.norm());
  reach += spec.robot.params.radius;
  for (const Vec2& w : spec.leader.waypoints) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      extent.formation_places.push_back({w.x() + reach * std::cos(a), w.y() + reach * std::sin(a)});
    }
  }
  for (const UnicycleState& s : spec.start.states) {
    extent.robots.push_back({pt(s.p_WA), s.theta, spec.robot.params.radius, pt(s.p_WA), 0, false});
  }
  fixed_camera_ = render::fitCamera(extent, spec.output.width, spec.output.height);
  // Following the leader: a view about three formation diameters wide.
  const double span = std::max(4.0 * reach, 10.0);
  follow_meters_per_pixel_ = span / std::min(spec.output.width, spec.output.height);
}

FrameRecorder::~FrameRecorder() = default;

render::CameraView FrameRecorder::camera(const Simulation& sim) const {
  if (!spec_.output.follow) return fixed_camera_;
  return {pt(sim.leader().p_WVL), follow_meters_per_pixel_};
}

void FrameRecorder::buildScene(const Simulation& sim) {
  const auto snap = sim.snapshot();
  const double t = sim.time();
  scene_.time = t;
  scene_.leader = pt(sim.leader().p_WVL);
  scene_.robots.clear();
  scene_.formation_places.clear();
  scene_.rays.clear();
  scene_.sensed_points.clear();
  scene_.collision_marks.clear();

  while (!marks_.empty() && marks_.front().time < t - kMarkSeconds) marks_.pop_front();

  for (std::size_t i = 0; i < snap.size(); ++i) {
    const RobotSnapshot& r = snap[i];
    // One colour per robot in a single formation (as the thesis draws its vehicles, and as the
    // plots colour them); one per formation when there are several.
    const int colour = sim.hasGroups() ? sim.groupOf(static_cast<int>(i)) : static_cast<int>(i);
    render::SceneRobot robot{pt(r.state.p_WA), r.state.theta, spec_.robot.params.radius, pt(r.handle.p_WH), colour, false};
    for (const Mark& m : marks_) {
      if (m.time >= t - 1.0 && (m.a == static_cast<int>(i) || (m.robot_pair && m.b == static_cast<int>(i)))) {
        robot.colliding = true;
      }
    }
    scene_.robots.push_back(robot);
    if (spec_.controller.formation == FormationKind::Places) scene_.formation_places.push_back(pt(r.place_W));
    for (const SensedObstacle& s : sim.sensedBy(static_cast<int>(i))) scene_.sensed_points.push_back(pt(s.p_W));
  }
  if (spec_.output.rays) {
    std::vector<Vec2> ends;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      sim.world().senseRays(static_cast<int>(i), ends);
      for (const Vec2& e : ends) scene_.rays.push_back({pt(snap[i].state.p_WA), pt(e)});
    }
  }
  for (const Mark& m : marks_) scene_.collision_marks.push_back(m.p);

  scene_.links.clear();
  const auto& neighbors = spec_.formation.formation.neighbors;
  if (spec_.controller.formation == FormationKind::Places) {
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      for (int j : neighbors[i]) scene_.links.push_back({static_cast<int>(i), j});
    }
  } else {
    for (const Edge& e : spec_.formation.edges) scene_.links.push_back({e.i, e.j});
  }

  scene_.trails.resize(trails_.size());
  for (std::size_t i = 0; i < trails_.size(); ++i) {
    scene_.trails[i].assign(trails_[i].begin(), trails_[i].end());
    scene_.trails[i].push_back(pt(snap[i].state.p_WA));
  }
}

void FrameRecorder::onStep(const Simulation& sim) {
  // Remember where the contacts of the last step happened (for the red marks).
  const auto snap = sim.snapshot();
  for (const ContactEvent& e : sim.newContacts()) {
    const Vec2& a = snap[static_cast<std::size_t>(e.a)].state.p_WA;
    Vec2 p = a;
    if (e.kind == ContactKind::RobotRobot) {
      p = 0.5 * (a + snap[static_cast<std::size_t>(e.b)].state.p_WA);
    } else {
      const Vec2 q = closestPoint(spec_.obstacles[static_cast<std::size_t>(e.b)], a);
      if ((q - a).norm() > 1e-9) p = a + (q - a).normalized() * spec_.robot.params.radius;
    }
    marks_.push_back({e.time, pt(p), e.a, e.b, e.kind == ContactKind::RobotRobot});
  }

  const double t = sim.time();
  const double half_step = 0.5 * spec_.sim.dt;
  while (next_frame_ < total_frames_ && static_cast<double>(next_frame_) * frame_interval_ <= t + half_step) {
    if (os::stopSignal() != 0) return;
    const auto start = std::chrono::steady_clock::now();
    buildScene(sim);
    const render::Image& image = renderer_.render(scene_, camera(sim));
    if (video_) video_->push(image);
    if (frames_) frames_->push(image);
    render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++next_frame_;
    for (std::size_t i = 0; i < trails_.size(); ++i) {
      trails_[i].push_back(pt(snap[i].state.p_WA));
      if (trails_[i].size() > trail_samples_) trails_[i].pop_front();
    }
  }
}

void FrameRecorder::finish() {
  if (frames_) frames_->finish();
  if (video_) video_->finish();
}

}  // namespace formsim
