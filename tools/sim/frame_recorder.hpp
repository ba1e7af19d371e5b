#pragma once
// Turns a running Simulation into frames: fills a plain render::Scene from the snapshot
// (render/ never sees Box2D), renders it off-screen and hands the image to the PNG sink
// (DIR/frames/frame_NNNNNN.png, encoded on background threads) and/or the ffmpeg pipe
// (DIR/video.mp4).
//
// Frame j shows the sim at time t_j = j · speedup / fps: the first step whose time is at
// or past t_j − dt/2 (the nearest step). A run of duration D therefore has
// floor(D · fps / speedup) + 1 frames.

#include <atomic>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "render/frame_sink.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "os/dir.hpp"
#include "sim/simulation.hpp"
#include "sim/video_encoder.hpp"

namespace formsim {

/// Number of frames a run of `duration` seconds produces (see the file comment).
std::int64_t frameCount(double duration, double fps, double speedup);

/// The static part of every frame: obstacles and the leader's path.
render::Scene staticScene(const ScenarioSpec& spec);

class FrameRecorder {
 public:
  /// Opens the sinks the spec's output section asks for, in the output folder `out` (opened
  /// once; frames/ and video.mp4 are made relative to it, see os/dir.hpp). Throws
  /// std::runtime_error before anything runs if ffmpeg is missing (video) or the frames
  /// folder cannot be made.
  FrameRecorder(const ScenarioSpec& spec, const os::Dir& out);
  ~FrameRecorder();

  /// Call once per step, after senseAndControl (and after the contacts of the previous
  /// advance were collected): renders every frame due at this step.
  /// Stops rendering this step's frames as soon as a stop was requested (os::stopSignal(): a
  /// SIGINT or SIGTERM arrived): a step may owe many frames when speedup is small.
  void onStep(const Simulation& sim);
  /// Waits for the encoders; throws if one failed.
  void finish();
  std::int64_t framesRendered() const { return next_frame_; }
  double renderSeconds() const { return render_seconds_; }

 private:
  void buildScene(const Simulation& sim);
  render::CameraView camera(const Simulation& sim) const;

  const ScenarioSpec& spec_;
  render::Renderer renderer_;
  std::unique_ptr<render::FrameSink> frames_;
  std::unique_ptr<VideoEncoder> video_;
  os::Dir frames_dir_;
  render::Scene scene_;
  std::size_t static_polygons_ = 0, static_circles_ = 0;
  render::CameraView fixed_camera_;
  double follow_meters_per_pixel_ = 0.05;
  std::int64_t next_frame_ = 0, total_frames_ = 0;
  double frame_interval_ = 0;
  std::size_t trail_samples_ = 0;
  std::vector<std::deque<render::Point>> trails_;
  struct Mark { double time; render::Point p; int a, b; bool robot_pair; };
  std::deque<Mark> marks_;
  double render_seconds_ = 0;
};

}  // namespace formsim
