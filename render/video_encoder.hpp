#pragma once
// H.264 MP4 videos of rendered frames, by piping raw RGBA frames into the ffmpeg program.

#include <string>
#include <thread>

#include "render/image.hpp"

namespace formsim::render {

/// True when an executable named "ffmpeg" is found on PATH.
bool ffmpegAvailable();

/// Runs `ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s WxH -r FPS -i - -c:v libx264
/// -pix_fmt yuv420p -preset veryfast -crf 20 -movflags +faststart <mp4_path>` and writes
/// each pushed frame to its standard input. The MP4 plays in browsers and presentation
/// software (H.264, yuv420p, index at the front).
class VideoEncoder {
 public:
  /// width, height: frame size [pixels], even (yuv420p halves the chroma planes), > 0.
  /// fps: frames per second of the video, in (0, 1000].
  /// Throws std::invalid_argument on bad sizes, and std::runtime_error — here, before any
  /// simulation work — when ffmpeg is not on PATH, when the output folder does not exist,
  /// or when ffmpeg cannot be started.
  VideoEncoder(std::string mp4_path, int width, int height, double fps);
  /// Closes the pipe and waits for ffmpeg if finish() was not called; never throws.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Sends one frame (must be width × height). Throws std::invalid_argument on a size
  /// mismatch, std::runtime_error with ffmpeg's error output if ffmpeg has exited (a
  /// broken pipe is reported, not a SIGPIPE crash), std::logic_error after finish().
  void push(const Image& frame);

  /// Closes the pipe and waits for ffmpeg; throws std::runtime_error with the exit status
  /// and the tail of ffmpeg's error output if it failed. Calling it again does nothing.
  void finish();

  /// Frames sent so far.
  long frames() const { return frames_; }

 private:
  // Closes stdin, waits for the child, joins the stderr reader; returns the failure
  // description, empty when ffmpeg exited with status 0.
  std::string stop();

  std::string path_;
  int width_, height_;
  int stdin_fd_ = -1;
  int pid_ = -1;
  std::thread stderr_reader_;
  std::string stderr_text_;  // the last few kB of ffmpeg's stderr (owned by the reader until joined)
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace formsim::render
