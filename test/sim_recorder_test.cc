// Recorder: config refusal, the rendered image against an independent pinhole projection of the
// scene camera (catches a missing row flip or a wrong camera), the video frame count against
// ffprobe, and one snapshot PNG per phase. The rendering tests need an X display: ctest runs
// this binary under `xvfb-run -a` (test/render_recorder.cmake) and skips them without one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mujoco_util.h"
#include "recorder.h"

namespace naokick::sim {
namespace {

namespace fs = std::filesystem;

bool HaveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && d[0] != '\0';
}

fs::path ScratchDir(const std::string& name) {
  const fs::path dir = fs::path(NAOKICK_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// PNG signature and IHDR width/height (big-endian at bytes 16..23)
bool ReadPngSize(const fs::path& path, int* w, int* h) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> b{};
  if (!in.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()))) return false;
  const std::array<unsigned char, 8> sig{{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}};
  for (std::size_t i = 0; i < sig.size(); ++i) {
    if (b[i] != sig[i]) return false;
  }
  auto be32 = [&](std::size_t o) {
    return static_cast<int>((static_cast<unsigned>(b[o]) << 24) | (static_cast<unsigned>(b[o + 1]) << 16) |
                            (static_cast<unsigned>(b[o + 2]) << 8) | static_cast<unsigned>(b[o + 3]));
  };
  *w = be32(16);
  *h = be32(20);
  return true;
}

class RecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModel(ModelPath("kick_scene.xml"));
    data_ = MakeData(model_.get());
    mj_forward(model_.get(), data_.get());
  }

  // move the ball (free joint) to (x, y) resting on the floor
  void PlaceBall(double x, double y) {
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, "ball_root");
    ASSERT_GE(joint, 0);
    double* q = data_->qpos + model_->jnt_qposadr[joint];
    q[0] = x;
    q[1] = y;
    q[2] = 0.05;
    mj_forward(model_.get(), data_.get());
  }

  // pinhole projection of a world point into the named camera: MuJoCo cameras look along their
  // −z axis with y up; fovy is the vertical field of view. Returns (column, row from the top).
  std::array<double, 2> Project(const std::string& camera, const std::array<double, 3>& p, int w, int h) const {
    const int c = mj_name2id(model_.get(), mjOBJ_CAMERA, camera.c_str());
    const double* pos = data_->cam_xpos + 3 * c;
    const double* r = data_->cam_xmat + 9 * c;  // row-major; columns are the camera axes
    std::array<double, 3> d{};
    for (int i = 0; i < 3; ++i) {
      d[static_cast<std::size_t>(i)] =
          r[0 + i] * (p[0] - pos[0]) + r[3 + i] * (p[1] - pos[1]) + r[6 + i] * (p[2] - pos[2]);
    }
    const double t = std::tan(0.5 * model_->cam_fovy[c] * M_PI / 180.0);
    const double aspect = static_cast<double>(w) / static_cast<double>(h);
    const double xn = d[0] / (-d[2]) / (t * aspect);
    const double yn = d[1] / (-d[2]) / t;
    return {0.5 * (xn + 1.0) * w, 0.5 * (1.0 - yn) * h};
  }

  ModelPtr model_;
  DataPtr data_;
};

TEST_F(RecorderTest, ConfigRefusesBadFields) {
  RecorderConfig ok;
  ok.video_path = "x.mp4";
  EXPECT_NO_THROW(ok.Validate());
  RecorderConfig c = ok;
  c.width_px = 641;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = ok;
  c.height_px = 8;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = ok;
  c.fps = 0.0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = ok;
  c.fps = std::nan("");
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = ok;
  c.video_path.clear();
  EXPECT_THROW(c.Validate(), std::invalid_argument);  // nothing to write
  c.snapshot_dir = (fs::path(NAOKICK_BINARY_DIR) / "no_such_dir_for_recorder").string();
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  try {
    c = ok;
    c.width_px = 3;
    c.Validate();
    FAIL() << "width 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("width_px = 3"), std::string::npos) << e.what();
  }
}

TEST_F(RecorderTest, RefusesUnknownCameraAndOversizedFrames) {
  RecorderConfig c;
  c.video_path = (ScratchDir("recorder_refuse") / "x.mp4").string();
  c.camera = "no_such_camera";
  EXPECT_THROW(Recorder(model_.get(), c), std::invalid_argument);
  c.camera = "side";
  c.width_px = model_->vis.global.offwidth + 2;
  EXPECT_THROW(Recorder(model_.get(), c), std::invalid_argument);
  EXPECT_FALSE(fs::exists(c.video_path));
}

TEST_F(RecorderTest, BallAppearsWhereTheCameraProjectsIt) {
  if (!HaveDisplay()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run)";
  RecorderConfig c;
  c.snapshot_dir = ScratchDir("recorder_projection").string();
  c.camera = "top";
  Recorder rec(model_.get(), c);
  const int w = rec.width_px(), h = rec.height_px();
  // two ball positions, asymmetric in both image axes so a flip or transpose shows
  const std::array<double, 3> p1{1.2, 0.4, 0.05}, p2{0.5, -0.45, 0.05};
  PlaceBall(p1[0], p1[1]);
  rec.Render(model_.get(), data_.get(), "");
  const std::vector<unsigned char> a = rec.rgb();
  PlaceBall(p2[0], p2[1]);
  rec.Render(model_.get(), data_.get(), "");
  const std::vector<unsigned char>& b = rec.rgb();
  ASSERT_EQ(a.size(), static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);

  const std::array<double, 2> c1 = Project("top", p1, w, h), c2 = Project("top", p2, w, h);
  // apparent ball radius [px]: r / depth / tan(fovy/2) · h/2 (depth ≈ camera height − 0.05)
  const int cam = mj_name2id(model_.get(), mjOBJ_CAMERA, "top");
  const double depth = data_->cam_xpos[3 * cam + 2] - 0.05;
  const double r_px = 0.05 / depth / std::tan(0.5 * model_->cam_fovy[cam] * M_PI / 180.0) * 0.5 * h;

  std::array<double, 2> sum1{0, 0}, sum2{0, 0};
  int n1 = 0, n2 = 0, far = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x));
      const int diff = std::abs(a[i] - b[i]) + std::abs(a[i + 1] - b[i + 1]) + std::abs(a[i + 2] - b[i + 2]);
      if (diff < 60) continue;
      const double d1 = std::hypot(x + 0.5 - c1[0], y + 0.5 - c1[1]);
      const double d2 = std::hypot(x + 0.5 - c2[0], y + 0.5 - c2[1]);
      if (std::min(d1, d2) > 3.0 * r_px) {
        ++far;
      } else if (d1 < d2) {
        sum1[0] += x + 0.5, sum1[1] += y + 0.5, ++n1;
      } else {
        sum2[0] += x + 0.5, sum2[1] += y + 0.5, ++n2;
      }
    }
  }
  const double disk = M_PI * r_px * r_px;
  ASSERT_GT(n1, 0.4 * disk) << "ball at p1 not rendered near its projection (" << c1[0] << ", " << c1[1] << ")";
  ASSERT_GT(n2, 0.4 * disk) << "ball at p2 not rendered near its projection (" << c2[0] << ", " << c2[1] << ")";
  EXPECT_LT(n1, 2.5 * disk);
  EXPECT_LT(n2, 2.5 * disk);
  EXPECT_NEAR(sum1[0] / n1, c1[0], 0.4 * r_px);
  EXPECT_NEAR(sum1[1] / n1, c1[1], 0.4 * r_px);
  EXPECT_NEAR(sum2[0] / n2, c2[0], 0.4 * r_px);
  EXPECT_NEAR(sum2[1] / n2, c2[1], 0.4 * r_px);
  EXPECT_LT(far, 0.05 * disk) << "pixels changed away from both balls";
}

TEST_F(RecorderTest, VideoHasOneFramePerFramePeriodAndSnapshotsOnePerPhase) {
  if (!HaveDisplay()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run)";
  const fs::path dir = ScratchDir("recorder_video");
  RecorderConfig c;
  c.video_path = (dir / "run.mp4").string();
  c.snapshot_dir = dir.string();
  c.width_px = 320;
  c.height_px = 180;
  c.fps = 25.0;
  const std::array<const char*, 3> phases{{"lean", "lift", "kick"}};
  {
    Recorder rec(model_.get(), c);
    // 0.5 s of 10 ms ticks: phases change at 0.2 s and 0.35 s
    for (int k = 0; k < 50; ++k) {
      const double t = 0.01 * k;
      const char* phase = t < 0.195 ? phases[0] : (t < 0.345 ? phases[1] : phases[2]);
      ASSERT_TRUE(rec.OnTick(model_.get(), data_.get(), t, phase)) << rec.error();
      mj_step(model_.get(), data_.get());
    }
    ASSERT_TRUE(rec.Finish(model_.get(), data_.get())) << rec.error();
    // frames at t = 0, 0.04, …, 0.48: ceil(0.5 · 25) = 13
    EXPECT_EQ(rec.frames_written(), 13);
    ASSERT_EQ(rec.snapshots().size(), phases.size());
    for (std::size_t i = 0; i < phases.size(); ++i) {
      const std::string expected = "0" + std::to_string(i + 1) + "_" + phases[i] + ".png";
      EXPECT_EQ(fs::path(rec.snapshots()[i]).filename().string(), expected);
      int w = 0, h = 0;
      ASSERT_TRUE(ReadPngSize(rec.snapshots()[i], &w, &h)) << rec.snapshots()[i] << " is not a PNG";
      EXPECT_EQ(w, 320);
      EXPECT_EQ(h, 180);
    }
  }
  // the container's own count, from ffprobe (an independent decoder)
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height "
                          "-of csv=p=0 '" + c.video_path + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char line[128] = {0};
  ASSERT_NE(std::fgets(line, sizeof(line), p), nullptr);
  pclose(p);
  int w = 0, h = 0, n = 0;
  ASSERT_EQ(std::sscanf(line, "%d,%d,%d", &w, &h, &n), 3) << line;
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  EXPECT_EQ(n, 13);
}

}  // namespace
}  // namespace naokick::sim
