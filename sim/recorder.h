#pragma once
/// @file recorder.h
/// Recorder: renders the MuJoCo scene of a kick_sim run offscreen and writes a video (ffmpeg,
/// H.264 mp4) and/or one PNG per kick phase (a filmstrip).
///
/// Rendering uses MuJoCo 2.2's OpenGL renderer (mjv_updateScene → mjr_render into the offscreen
/// framebuffer → mjr_readPixels, rows flipped to top-to-bottom) in an invisible GLFW window, so
/// it needs an X display; headless machines run it under Xvfb (`xvfb-run -a kick_sim ...`).
/// Frames go to ffmpeg as raw rgb24 on its stdin (`-f rawvideo -pix_fmt rgb24`).
///
/// The recorder only reads the plant's mjModel/mjData between ticks: it is not part of the
/// real-time engine path (KickEngine::Tick never sees it), and it allocates and may fail, which
/// OnTick() reports as a status instead of throwing.

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <vector>

#include <mujoco/mujoco.h>

struct GLFWwindow;

namespace naokick::sim {

struct RecorderConfig {
  std::string video_path;       ///< .mp4 to write; empty → no video
  std::string snapshot_dir;     ///< existing directory for NN_<phase>.png; empty → no snapshots
  std::string camera = "side";  ///< a named camera of the scene (kick_scene.xml: side, top)
  int width_px = 960;           ///< frame width, even, [16, 4096] and ≤ the model's offwidth
  int height_px = 540;          ///< frame height, even, [16, 4096] and ≤ the model's offheight
  double fps = 25.0;            ///< video frames per second of simulated time, (0, 100]
  std::string ffmpeg = "ffmpeg";  ///< ffmpeg executable (looked up on PATH)
  /// Throws std::invalid_argument naming the field, its value and the accepted range.
  void Validate() const;
};

/// No X display / OpenGL context could be opened (e.g. a headless machine without Xvfb).
class DisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Recorder {
 public:
  /// Opens an invisible GLFW window with an OpenGL context, makes MuJoCo's render context for
  /// `model` (offscreen buffer of the model's offwidth × offheight), finds the camera, and starts
  /// ffmpeg if a video was asked for. Throws DisplayError (no display or GL context),
  /// std::invalid_argument (config, unknown camera, frame larger than the offscreen buffer) or
  /// std::runtime_error (ffmpeg cannot be started).
  Recorder(const mjModel* model, const RecorderConfig& config);
  /// Without a successful Finish() (a run that threw, or a failed encode) the video and the
  /// snapshots are removed: no partial result is left behind.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Called once per engine tick with the plant state at simulated time t_s [s] and the phase
  /// the engine reports for this tick. Writes a video frame whenever t_s reaches the next frame
  /// time (k / fps), and, when the phase differs from the previous tick's, a snapshot of the
  /// state that ended the previous phase (NN_<previous phase>.png). Returns false (and keeps
  /// the message in error()) if a frame or snapshot could not be written.
  bool OnTick(const mjModel* model, mjData* data, double t_s, std::string_view phase);

  /// Snapshot of the last phase, then closes ffmpeg's input and waits for it. Returns false if
  /// any frame, snapshot or the encode failed (message in error()); the files are then removed.
  /// Idempotent.
  bool Finish(const mjModel* model, mjData* data);

  /// Renders the current state into rgb() (width × height × 3 bytes, first row at the top) with
  /// the overlay label in the top left corner.
  void Render(const mjModel* model, mjData* data, std::string_view label);
  const std::vector<unsigned char>& rgb() const noexcept { return rgb_; }

  int frames_written() const noexcept { return frames_; }
  const std::vector<std::string>& snapshots() const noexcept { return snapshots_; }
  const std::string& error() const noexcept { return error_; }
  int width_px() const noexcept { return config_.width_px; }
  int height_px() const noexcept { return config_.height_px; }

 private:
  bool WriteSnapshot(const std::string& phase);
  void Discard();  // stop ffmpeg, remove the video and the snapshots
  void Fail(const std::string& message);

  RecorderConfig config_;
  GLFWwindow* window_ = nullptr;
  mjvCamera camera_{};
  mjvOption option_{};
  mjvScene scene_{};
  mjrContext context_{};
  bool scene_made_ = false;
  bool context_made_ = false;

  std::vector<unsigned char> raw_;  // bottom-to-top rows from mjr_readPixels
  std::vector<unsigned char> rgb_;  // top-to-bottom rows

  std::FILE* video_ = nullptr;  // ffmpeg's stdin
  pid_t video_pid_ = -1;
  double next_frame_s_ = 0.0;
  int frames_ = 0;
  double time_s_ = 0.0;

  std::string phase_;  // phase of the previous tick
  bool have_phase_ = false;
  std::vector<std::string> snapshots_;
  bool finished_ = false;
  std::string error_;
};

}  // namespace naokick::sim
