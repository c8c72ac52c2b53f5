// The engine's image type: what copies share, what clone() owns, and that a frame buffer is
// allocated once.
#include "engine/image/image.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace avt {
namespace {

TEST(Image, CreateZeroFillsAndPacksRows) {
  const Image8u3 image(5, 3);
  EXPECT_EQ(image.width_px(), 5);
  EXPECT_EQ(image.height_px(), 3);
  EXPECT_EQ(image.row_stride_bytes(), 15u);
  EXPECT_TRUE(image.is_packed());
  EXPECT_EQ(image.value_count(), 45u);
  for (std::size_t i = 0; i < image.value_count(); ++i) ASSERT_EQ(image.data()[i], 0);
  // Row y, column x, channel c sits at y * stride + x * channels + c.
  image.at(2, 4, 1) = 7;
  EXPECT_EQ(image.data()[2 * 15 + 4 * 3 + 1], 7);
}

TEST(Image, CopiesShareAndCloneOwns) {
  Image32f1 frame(4, 2);
  const Image32f1 view = frame;
  Image32f1 owned = frame.clone();
  frame.at(1, 3) = 2.5f;
  EXPECT_EQ(view.at(1, 3), 2.5f);  // a view sees the next frame
  EXPECT_EQ(owned.at(1, 3), 0.0f); // a clone does not
  owned.at(0, 0) = 1.0f;
  EXPECT_EQ(frame.at(0, 0), 0.0f);
}

TEST(Image, CreateOfTheSameSizeKeepsTheBufferAndANewSizeLeavesOldViewsValid) {
  Image8u1 frame(8, 8);
  const std::uint8_t* before = frame.data();
  frame.create(8, 8);
  EXPECT_EQ(frame.data(), before);
  frame.at(0, 0) = 9;
  const Image8u1 old_view = frame;
  frame.create(4, 4);  // a new buffer; the old one lives on in the view
  EXPECT_NE(frame.data(), old_view.data());
  EXPECT_EQ(old_view.at(0, 0), 9);
  EXPECT_EQ(frame.at(0, 0), 0);
  EXPECT_THROW(frame.create(-1, 4), std::invalid_argument);
}

TEST(Image, WrapsForeignRowsAndCopiesThemOutPacked) {
  // A 3 x 2 single-channel view into a buffer whose rows are 5 values apart.
  auto buffer = std::make_shared<std::vector<float>>(10);
  std::iota(buffer->begin(), buffer->end(), 0.0f);
  const Image32f1 view = Image32f1::wrap(buffer, buffer->data(), 3, 2, 5 * sizeof(float));
  EXPECT_FALSE(view.is_packed());
  EXPECT_EQ(view.at(1, 2), 7.0f);
  std::vector<float> packed(view.value_count());
  copy_packed(view, packed.data());
  EXPECT_EQ(packed, (std::vector<float>{0, 1, 2, 5, 6, 7}));
  const Image32f1 clone = view.clone();
  EXPECT_TRUE(clone.is_packed());
  EXPECT_EQ(clone.at(1, 0), 5.0f);
  buffer.reset();                    // the view keeps the buffer alive
  EXPECT_EQ(view.at(1, 1), 6.0f);
}

TEST(PixelRect, EmptyAndArea) {
  EXPECT_TRUE(PixelRect{}.empty());
  EXPECT_EQ((PixelRect{2, 3, 4, 5}.area()), 20);
  EXPECT_EQ((PixelRect{2, 3, -4, 5}.area()), 0);
}

}  // namespace
}  // namespace avt
