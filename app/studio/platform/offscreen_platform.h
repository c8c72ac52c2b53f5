#pragma once
// The studio with no display: the UI is drawn into an OSMesa GL 3.3 core context of its own
// (created and used on the UI thread; the simulation thread has its own), GL entry points
// through OSMesaGetProcAddress. Time advances a fixed step per frame, and input comes only
// from a UI script (app/studio/script), so runs are repeatable.
#include <memory>
#include <vector>

#include "app/studio/platform/platform.h"

namespace avt {

class OffscreenPlatform : public Platform {
 public:
  // frame_period_s: ImGui's time step per frame (s).
  OffscreenPlatform(cv::Size size_px, double frame_period_s);
  ~OffscreenPlatform() override;

  const UiGl& gl() const override { return gl_; }
  bool begin_frame(FrameInput& input) override;
  void present() override;
  cv::Size framebuffer_size() const override { return size_; }
  bool offscreen() const override { return true; }

 private:
  struct Context;  // the OSMesa context (RAII)

  cv::Size size_;              // px
  double frame_period_s_;      // s
  std::vector<unsigned char> color_;  // RGBA8 buffer OSMesa draws the UI into
  std::unique_ptr<Context> context_;
  UiGl gl_;
};

}  // namespace avt
