#include "recorder.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <initializer_list>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <GLFW/glfw3.h>

namespace naokick::sim {
namespace internal {

// last GLFW error text, for the DisplayError message
std::string& GlfwErrorText() {
  static std::string text;
  return text;
}

void OnGlfwError(int /*code*/, const char* description) {
  GlfwErrorText() = description != nullptr ? description : "unknown GLFW error";
}

// Starts argv[0] (looked up on PATH) with a pipe on its stdin; its stdout and stderr go to
// /dev/null so that kick_sim's own stdout (which may carry the JSON) stays clean. Returns the
// write end as a FILE* (nullptr on failure) and the child's pid.
std::FILE* SpawnWithStdin(const std::vector<std::string>& args, pid_t* pid) {
  int fds[2];
  if (::pipe(fds) != 0) return nullptr;
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return nullptr;
  }
  if (child == 0) {
    ::dup2(fds[0], STDIN_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fds[0]);
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);  // later children must not hold this pipe open
  *pid = child;
  std::FILE* f = ::fdopen(fds[1], "w");
  if (f == nullptr) ::close(fds[1]);
  return f;
}

// Closes the pipe and waits; true if the child exited with status 0.
bool CloseAndWait(std::FILE* f, pid_t pid) {
  bool ok = std::fclose(f) == 0;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// True if an executable of this name is on PATH (or the name is a path to one).
bool FindExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs(path);
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) return false;
    start = end + 1;
  }
}

std::vector<std::string> RawInputArgs(const RecorderConfig& c) {
  return {c.ffmpeg, "-loglevel", "error", "-nostdin", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
          "-s", std::to_string(c.width_px) + "x" + std::to_string(c.height_px)};
}

}  // namespace internal

void RecorderConfig::Validate() const {
  auto bad = [](const std::string& field, const std::string& value, const std::string& range) {
    throw std::invalid_argument("RecorderConfig." + field + " = " + value + " is out of range; accepted: " + range);
  };
  if (video_path.empty() && snapshot_dir.empty()) bad("video_path/snapshot_dir", "''", "at least one non-empty");
  if (width_px < 16 || width_px > 4096 || width_px % 2 != 0) bad("width_px", std::to_string(width_px), "even in [16, 4096]");
  if (height_px < 16 || height_px > 4096 || height_px % 2 != 0) {
    bad("height_px", std::to_string(height_px), "even in [16, 4096]");
  }
  if (!(fps > 0.0 && fps <= 100.0)) bad("fps", std::to_string(fps), "(0, 100]");
  if (camera.empty()) bad("camera", "''", "a named camera of the scene");
  if (ffmpeg.empty()) bad("ffmpeg", "''", "an ffmpeg executable");
  if (!snapshot_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(snapshot_dir, ec)) bad("snapshot_dir", "'" + snapshot_dir + "'", "an existing directory");
  }
}

Recorder::Recorder(const mjModel* model, const RecorderConfig& config) : config_(config) {
  config_.Validate();
  const int cam = mj_name2id(model, mjOBJ_CAMERA, config_.camera.c_str());
  if (cam < 0) {
    throw std::invalid_argument("RecorderConfig.camera = '" + config_.camera + "' is not a camera of the scene");
  }
  if (config_.width_px > model->vis.global.offwidth || config_.height_px > model->vis.global.offheight) {
    throw std::invalid_argument("RecorderConfig.width_px x height_px = " + std::to_string(config_.width_px) + "x" +
                                std::to_string(config_.height_px) + " is larger than the scene's offscreen buffer " +
                                std::to_string(model->vis.global.offwidth) + "x" +
                                std::to_string(model->vis.global.offheight));
  }
  if (!internal::FindExecutable(config_.ffmpeg)) {
    throw std::runtime_error("'" + config_.ffmpeg + "' not found on PATH (install Debian's ffmpeg)");
  }

  glfwSetErrorCallback(internal::OnGlfwError);
  internal::GlfwErrorText().clear();
  if (glfwInit() != GLFW_TRUE) {
    throw DisplayError("cannot open a display for rendering (GLFW: " + internal::GlfwErrorText() + ")");
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  window_ = glfwCreateWindow(config_.width_px, config_.height_px, "naokick recorder", nullptr, nullptr);
  if (window_ == nullptr) {
    throw DisplayError("cannot create an OpenGL context for rendering (GLFW: " + internal::GlfwErrorText() + ")");
  }
  glfwMakeContextCurrent(window_);

  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = cam;
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, 2000);
  scene_made_ = true;
  mjr_defaultContext(&context_);
  mjr_makeContext(model, &context_, mjFONTSCALE_150);
  context_made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    throw DisplayError("the OpenGL context has no offscreen framebuffer for MuJoCo");
  }

  const std::size_t bytes = static_cast<std::size_t>(config_.width_px) * static_cast<std::size_t>(config_.height_px) * 3;
  raw_.resize(bytes);
  rgb_.resize(bytes);

  if (!config_.video_path.empty()) {
    // a dead ffmpeg must surface as a failed write, not kill the simulation with SIGPIPE
    std::signal(SIGPIPE, SIG_IGN);
    std::vector<std::string> args = internal::RawInputArgs(config_);
    char rate[32];
    std::snprintf(rate, sizeof(rate), "%g", config_.fps);
    for (const char* a : std::initializer_list<const char*>{"-r", rate, "-i", "-", "-c:v", "libx264", "-preset", "veryfast", "-crf", "23",
                          "-pix_fmt", "yuv420p", "-movflags", "+faststart"}) {
      args.emplace_back(a);
    }
    args.push_back(config_.video_path);
    video_ = internal::SpawnWithStdin(args, &video_pid_);
    if (video_ == nullptr) throw std::runtime_error("cannot start " + config_.ffmpeg + " for " + config_.video_path);
  }
}

Recorder::~Recorder() {
  if (!finished_) Discard();
  if (window_ != nullptr) glfwMakeContextCurrent(window_);
  if (context_made_) mjr_freeContext(&context_);
  if (scene_made_) mjv_freeScene(&scene_);
  if (window_ != nullptr) glfwDestroyWindow(window_);
}

void Recorder::Discard() {
  if (video_ != nullptr) {
    internal::CloseAndWait(video_, video_pid_);
    video_ = nullptr;
  }
  std::error_code ec;
  if (!config_.video_path.empty() && video_pid_ > 0) std::filesystem::remove(config_.video_path, ec);
  for (const std::string& path : snapshots_) std::filesystem::remove(path, ec);
  snapshots_.clear();
}

void Recorder::Fail(const std::string& message) {
  if (error_.empty()) error_ = message;
}

void Recorder::Render(const mjModel* model, mjData* data, std::string_view label) {
  glfwMakeContextCurrent(window_);
  const mjrRect viewport{0, 0, config_.width_px, config_.height_px};
  mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  if (!label.empty()) {
    const std::string text(label);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &context_);
  }
  mjr_readPixels(raw_.data(), nullptr, viewport, &context_);
  // OpenGL's first row is the bottom one
  const std::size_t row = static_cast<std::size_t>(config_.width_px) * 3;
  const std::size_t rows = static_cast<std::size_t>(config_.height_px);
  for (std::size_t r = 0; r < rows; ++r) {
    std::memcpy(rgb_.data() + r * row, raw_.data() + (rows - 1 - r) * row, row);
  }
}

bool Recorder::WriteSnapshot(const std::string& phase) {
  char name[96];
  std::snprintf(name, sizeof(name), "%02zu_%s.png", snapshots_.size() + 1, phase.c_str());
  const std::string path = (std::filesystem::path(config_.snapshot_dir) / name).string();
  std::vector<std::string> args = internal::RawInputArgs(config_);
  for (const char* a : {"-i", "-", "-frames:v", "1", "-update", "1"}) args.emplace_back(a);
  args.push_back(path);
  pid_t pid = -1;
  std::FILE* f = internal::SpawnWithStdin(args, &pid);
  if (f == nullptr) {
    Fail("cannot start " + config_.ffmpeg + " for " + path);
    return false;
  }
  const bool written = std::fwrite(rgb_.data(), 1, rgb_.size(), f) == rgb_.size();
  if (!internal::CloseAndWait(f, pid) || !written) {
    Fail(config_.ffmpeg + " could not write " + path);
    return false;
  }
  snapshots_.push_back(path);
  return true;
}

bool Recorder::OnTick(const mjModel* model, mjData* data, double t_s, std::string_view phase) {
  if (finished_) return false;
  time_s_ = t_s;
  bool ok = true;
  char label[96];
  const bool phase_ended = have_phase_ && phase != phase_;
  if (!config_.snapshot_dir.empty() && phase_ended) {
    // this tick's state is where the previous phase's commands took the robot
    std::snprintf(label, sizeof(label), "t = %.2f s   end of %s", t_s, phase_.c_str());
    Render(model, data, label);
    ok = WriteSnapshot(phase_) && ok;
  }
  phase_.assign(phase);
  have_phase_ = true;

  if (video_ != nullptr && t_s + 1e-9 >= next_frame_s_) {
    std::snprintf(label, sizeof(label), "t = %.2f s   %s", t_s, phase_.c_str());
    Render(model, data, label);
    if (std::fwrite(rgb_.data(), 1, rgb_.size(), video_) != rgb_.size()) {
      Fail(config_.ffmpeg + " stopped accepting frames for " + config_.video_path);
      ok = false;
    } else {
      ++frames_;
    }
    next_frame_s_ = static_cast<double>(frames_) / config_.fps;
  }
  return ok && error_.empty();
}

bool Recorder::Finish(const mjModel* model, mjData* data) {
  if (finished_) return error_.empty();
  finished_ = true;
  if (!config_.snapshot_dir.empty() && have_phase_) {
    char label[96];
    std::snprintf(label, sizeof(label), "t = %.2f s   end of %s", time_s_, phase_.c_str());
    Render(model, data, label);
    WriteSnapshot(phase_);
  }
  if (video_ != nullptr) {
    const bool ok = internal::CloseAndWait(video_, video_pid_);
    video_ = nullptr;
    if (!ok) Fail(config_.ffmpeg + " failed to encode " + config_.video_path);
    if (frames_ == 0) Fail("no video frames were rendered for " + config_.video_path);
  }
  if (!error_.empty()) Discard();
  return error_.empty();
}

}  // namespace naokick::sim
