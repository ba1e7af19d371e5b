#pragma once
// H.264 MP4 videos of rendered frames, by piping raw RGBA frames into the ffmpeg program.
// The one place formsim calls ffmpeg (docs/security.md): no user text reaches its command
// line. The output is a file formsim creates itself in the output folder (os::Dir, no link
// followed), handed to ffmpeg as descriptor 3 and named `file:/dev/fd/3`; only the file and
// pipe protocols are allowed, so no path can be read as an option or a URL.

#include <string>
#include <thread>

#include "os/dir.hpp"
#include "os/process.hpp"
#include "render/image.hpp"

namespace formsim {

/// True when an executable named "ffmpeg" is found on PATH (os::findProgram).
bool ffmpegAvailable();

/// Runs `ffmpeg -nostdin -hide_banner -loglevel error -protocol_whitelist file,pipe -f rawvideo
/// -pix_fmt rgba -s WxH -r FPS -i pipe:0 -c:v libx264 -pix_fmt yuv420p -preset veryfast -crf 20
/// -movflags +faststart -f mp4 -y file:/dev/fd/3` in a process group of its own (a Ctrl-C to
/// the terminal reaches formsim, which then ends the video cleanly) and writes each pushed
/// frame to its standard input. The MP4 plays in browsers and presentation software (H.264,
/// yuv420p, index at the front). ffmpeg 5 exits 0 after "Error writing trailer ...: File too
/// large" (a full disk, ulimit -f), so an exit status of 0 is checked against the file: its
/// index must follow the first box, as +faststart writes it.
class VideoEncoder {
 public:
  /// folder/name: the MP4 to write (created fresh: an old file or link there is replaced).
  /// width, height: frame size [pixels], even (yuv420p halves the chroma planes), > 0.
  /// fps: frames per second of the video, in (0, 1000].
  /// Throws std::invalid_argument on bad sizes, and std::runtime_error — here, before any
  /// simulation work — when ffmpeg is not on PATH or cannot be started, or the file cannot
  /// be created.
  VideoEncoder(const os::Dir& folder, const std::string& name, int width, int height, double fps);
  /// Closes the pipe and waits for ffmpeg if finish() was not called; never throws.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Sends one frame (must be width × height). The write never blocks past a stop request
  /// (os::stopSignal: SIGINT/SIGTERM): the frame is then dropped and push returns; the caller
  /// sees the request and calls finish(). Throws std::invalid_argument on a size mismatch,
  /// std::runtime_error with ffmpeg's error output if ffmpeg has exited (EPIPE, not a
  /// SIGPIPE crash), std::logic_error after finish().
  void push(const render::Image& frame);

  /// Closes the pipe and waits for ffmpeg to write the file; throws std::runtime_error with
  /// the exit status and the tail of ffmpeg's error output if it failed (the unplayable MP4
  /// is then removed, as after a failed push). After a stop
  /// request ffmpeg gets kStopGraceSeconds to finish, then it is killed (and that is an
  /// error). Calling it again does nothing.
  void finish();

  /// Frames sent so far.
  long frames() const { return frames_; }

  /// How long ffmpeg may take to finish the file once formsim was asked to stop [s]. It
  /// needs about 0.2 s at 1280x720 (x264 flushes its lookahead); 1 s keeps the whole stop
  /// within issue 26's 2 s even for an ffmpeg that stopped reading.
  static constexpr double kStopGraceSeconds = 1.0;

 private:
  // Closes stdin, waits for the child, joins the stderr reader; returns the failure
  // description, empty when ffmpeg exited with status 0.
  std::string stop();

  /// Removes the MP4 after ffmpeg failed (a full disk, the file size limit): a cut MP4 has
  /// no index (+faststart writes it last) and must not stay under its final name.
  void removeUnplayable();
  /// Whether the MP4 holds its index ("moov" right after "ftyp"): ffmpeg finished it.
  bool hasIndex() const;

  std::string path_;  // for messages
  std::string name_;  // in the folder of dir_fd_
  int dir_fd_ = -1;   // the output folder (a duplicate), for removeUnplayable
  int width_, height_;
  os::Child child_;
  std::thread stderr_reader_;
  std::string stderr_text_;  // the tail of ffmpeg's stderr (owned by the reader until joined)
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace formsim
