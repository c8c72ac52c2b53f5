// The two headless GL backends (engine/render/gl_backend.h): $AVT_GL is checked, and EGL and
// OSMesa render the same scene to the same images (within one level per channel and 1 mm of
// depth), each one deterministically. The backend is fixed per process, so each render runs
// in a child process: this test binary again, filtered to GlBackendChild and told the backend
// and an output file through the environment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/io/input_error.h"
#include "engine/render/gl_backend.h"
#include "engine/scene/scene_json.h"

namespace avt {
namespace {

constexpr int kSteps = 5;                   // frames rendered per child: a reset and its steps
constexpr double kDepthToleranceM = 1e-3;  // m
constexpr int kColourTolerance = 1;        // levels of 255

// Sets an environment variable for one scope, then puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    had_ = std::getenv(name) != nullptr;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(GlBackend, UnknownValueIsAnInputErrorNamingTheVariableAndItsChoices) {
  ScopedEnv env("AVT_GL", "vulkan");
  try {
    requested_gl_backend();
    FAIL() << "AVT_GL=vulkan was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "AVT_GL");
    const std::string message = e.what();
    EXPECT_NE(message.find("egl"), std::string::npos) << message;
    EXPECT_NE(message.find("osmesa"), std::string::npos) << message;
    EXPECT_NE(message.find("vulkan"), std::string::npos) << message;
  }
}

TEST(GlBackend, DefaultIsEglAndBothNamesParse) {
  {
    ScopedEnv env("AVT_GL", "");
    EXPECT_EQ(requested_gl_backend(), GlBackend::Egl);
  }
  {
    ScopedEnv env("AVT_GL", "osmesa");
    EXPECT_EQ(requested_gl_backend(), GlBackend::OsMesa);
  }
  {
    ScopedEnv env("AVT_GL", "egl");
    EXPECT_EQ(requested_gl_backend(), GlBackend::Egl);
  }
}

// $AVT_EGL_DEVICE: unset or empty is "no choice" (-1), an index parses, anything else is an
// InputError naming the variable.
TEST(GlBackend, EglDeviceIsAnIndexOrUnset) {
  {
    ScopedEnv env("AVT_EGL_DEVICE", "");
    EXPECT_EQ(requested_egl_device(), -1);
  }
  {
    ScopedEnv env("AVT_EGL_DEVICE", "3");
    EXPECT_EQ(requested_egl_device(), 3);
  }
  for (const char* bad : {"gpu0", "-1", "1.5", "2x"}) {
    ScopedEnv env("AVT_EGL_DEVICE", bad);
    try {
      requested_egl_device();
      FAIL() << "AVT_EGL_DEVICE=" << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "AVT_EGL_DEVICE");
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

// The child: renders the textured default scene through $AVT_GL and writes every frame's RGB
// then depth (raw bytes) to $AVT_GL_TEST_OUT. Skipped when run as an ordinary test.
TEST(GlBackendChild, RenderFramesToFile) {
  const char* out_path = std::getenv("AVT_GL_TEST_OUT");
  if (!out_path) GTEST_SKIP() << "run by GlBackend.BackendsAgreeAndEachIsDeterministic";
  Environment env(load_scene(std::string(AVT_SOURCE_DIR) + "/scenes/examples/default.json"));
  // The backend asked for must be the one used: a silent fallback would compare OSMesa with itself.
  ASSERT_EQ(active_gl_backend(), requested_gl_backend());
  std::ofstream out(out_path, std::ios::binary);
  const auto write = [&](const StepResult& r) {
    const Observation& o = r.observation;
    for (int v = 0; v < o.rgb.height_px(); ++v)
      for (int u = 0; u < o.rgb.width_px(); ++u)
        for (int c = 0; c < 3; ++c) out.put(static_cast<char>(o.rgb.at(v, u, c)));
    for (int v = 0; v < o.depth_m.height_px(); ++v)
      for (int u = 0; u < o.depth_m.width_px(); ++u) {
        const float z = o.depth_m.at(v, u);
        out.write(reinterpret_cast<const char*>(&z), sizeof z);
      }
  };
  write(env.reset(7));
  const ChaserSpec& chaser = env.world()->scene().chaser;
  for (int k = 1; k < kSteps; ++k) write(env.step(command_from_action(k % kActionCount, chaser)));
  ASSERT_TRUE(out.good());
}

std::vector<char> render_in_child(const std::string& backend, int run) {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("avt_gl_backend_" + backend + "_" + std::to_string(run) + "_" +
                                                std::to_string(::getpid()) + ".bin");
  const std::string command = "AVT_GL=" + backend + " AVT_GL_TEST_OUT=" + out.string() + " '" + exe.string() +
                              "' --gtest_filter=GlBackendChild.RenderFramesToFile > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(out, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  return bytes;
}

TEST(GlBackend, BackendsAgreeAndEachIsDeterministic) {
  const std::vector<char> egl = render_in_child("egl", 0), egl_again = render_in_child("egl", 1);
  const std::vector<char> osmesa = render_in_child("osmesa", 0), osmesa_again = render_in_child("osmesa", 1);
  ASSERT_FALSE(egl.empty());
  ASSERT_EQ(egl.size(), osmesa.size());
  EXPECT_TRUE(egl == egl_again) << "EGL renders differ between two runs";
  EXPECT_TRUE(osmesa == osmesa_again) << "OSMesa renders differ between two runs";
  // The file is kSteps frames, each W x H x 3 bytes of colour then W x H floats of depth.
  const std::size_t frame_bytes = egl.size() / kSteps, pixels = frame_bytes / (3 + sizeof(float));
  ASSERT_EQ(frame_bytes * kSteps, egl.size());
  int worst_colour = 0;
  double worst_depth_m = 0;
  std::size_t differing = 0;
  for (int k = 0; k < kSteps; ++k) {
    const char* a = egl.data() + k * frame_bytes;
    const char* b = osmesa.data() + k * frame_bytes;
    for (std::size_t i = 0; i < 3 * pixels; ++i) {
      const int d = std::abs(int(static_cast<std::uint8_t>(a[i])) - int(static_cast<std::uint8_t>(b[i])));
      worst_colour = std::max(worst_colour, d);
      differing += d != 0;
    }
    for (std::size_t i = 0; i < pixels; ++i) {
      float za = 0, zb = 0;
      std::memcpy(&za, a + 3 * pixels + i * sizeof(float), sizeof za);
      std::memcpy(&zb, b + 3 * pixels + i * sizeof(float), sizeof zb);
      worst_depth_m = std::max(worst_depth_m, double(std::abs(za - zb)));
    }
  }
  EXPECT_LE(worst_colour, kColourTolerance);
  EXPECT_LE(worst_depth_m, kDepthToleranceM);
  std::printf("EGL vs OSMesa over %d frames: worst colour difference %d levels (%zu channel values differ), "
              "worst depth difference %.3g m\n",
              kSteps, worst_colour, differing, worst_depth_m);
}

}  // namespace
}  // namespace avt
