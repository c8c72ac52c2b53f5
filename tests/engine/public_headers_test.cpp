// Every public engine header (all of engine/ but the GL internals listed in
// tests/CMakeLists.txt) is included by the generated public_headers.h; none may pull in GL,
// Bullet, OpenCV or LibTorch, so the layers above compile without them (issue: engine core v2).
// Images cross the boundary as engine/image/image.h; engine/image/cv_image.h views them in OpenCV.
#include "public_headers.h"

#include <gtest/gtest.h>

namespace {

#if defined(__gl_h_) || defined(GL_VERSION_1_1) || defined(__glext_h_) || defined(__gl_glext_h_)
constexpr bool kGlIncluded = true;
#else
constexpr bool kGlIncluded = false;
#endif
#if defined(BT_BULLET_VERSION) || defined(BT_SCALAR_H)
constexpr bool kBulletIncluded = true;
#else
constexpr bool kBulletIncluded = false;
#endif
#if defined(CV_VERSION) || defined(OPENCV_CORE_HPP) || defined(OPENCV_CORE_MAT_HPP)
constexpr bool kOpenCvIncluded = true;
#else
constexpr bool kOpenCvIncluded = false;
#endif
#if defined(TORCH_API) || defined(C10_API)
constexpr bool kTorchIncluded = true;
#else
constexpr bool kTorchIncluded = false;
#endif

TEST(PublicEngineHeaders, PullInNoGl) { EXPECT_FALSE(kGlIncluded) << AVT_PUBLIC_ENGINE_HEADERS; }
TEST(PublicEngineHeaders, PullInNoBullet) { EXPECT_FALSE(kBulletIncluded) << AVT_PUBLIC_ENGINE_HEADERS; }
TEST(PublicEngineHeaders, PullInNoOpenCv) { EXPECT_FALSE(kOpenCvIncluded) << AVT_PUBLIC_ENGINE_HEADERS; }
TEST(PublicEngineHeaders, PullInNoLibTorch) { EXPECT_FALSE(kTorchIncluded) << AVT_PUBLIC_ENGINE_HEADERS; }

}  // namespace
