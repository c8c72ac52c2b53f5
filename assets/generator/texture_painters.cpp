#include "texture_painters.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace avt::assets {

namespace {

int px(double fraction, int size) { return static_cast<int>(std::lround(fraction * size)); }

}  // namespace

cv::Scalar bgr(const Rgb& rgb, double gain) {
  auto channel = [gain](double c) { return std::clamp(c * gain, 0.0, 1.0) * 255.0; };
  return cv::Scalar(channel(rgb.z()), channel(rgb.y()), channel(rgb.x()));
}

void paintFlat(cv::Mat roi, const Rgb& colour) { roi.setTo(bgr(colour)); }

void paintMottle(cv::Mat roi, Rng& rng, double amount) {
  // A coarse random grid, upsampled smoothly, modulates brightness; smooth fields keep the
  // PNG small, unlike per-texel noise.
  cv::Mat coarse(6, 6, CV_32F);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x)
      coarse.at<float>(y, x) = static_cast<float>(1.0 + rng.uniform(-amount, amount));
  cv::Mat gain;
  cv::resize(coarse, gain, roi.size(), 0, 0, cv::INTER_CUBIC);
  cv::Mat gain3;
  cv::merge(std::vector<cv::Mat>{gain, gain, gain}, gain3);
  cv::Mat asFloat;
  roi.convertTo(asFloat, CV_32FC3);
  cv::multiply(asFloat, gain3, asFloat);
  asFloat.convertTo(roi, CV_8UC3);
}

void paintFoil(cv::Mat roi, const Rgb& colour, Rng& rng) {
  roi.setTo(bgr(colour));
  const int w = roi.cols, h = roi.rows;
  // Facets: overlapping random quadrilaterals, each catching the light differently.
  const int facets = std::max(8, w * h / 300);
  for (int i = 0; i < facets; ++i) {
    const int cx = rng.integer(0, w - 1);
    const int cy = rng.integer(0, h - 1);
    const cv::Point c(cx, cy);
    const int size = std::max(3, std::min(w, h) / 4);
    std::vector<cv::Point> quad;
    for (int k = 0; k < 4; ++k) {
      const double a = (k + rng.uniform(-0.3, 0.3)) * M_PI / 2.0;
      const double r = size * rng.uniform(0.4, 1.0);
      quad.emplace_back(c.x + static_cast<int>(r * std::cos(a)),
                        c.y + static_cast<int>(r * std::sin(a)));
    }
    cv::fillConvexPoly(roi, quad, bgr(colour, rng.uniform(0.72, 1.18)), cv::LINE_AA);
  }
  // Creases: short dark and bright strokes.
  const int creases = std::max(6, (w + h) / 8);
  for (int i = 0; i < creases; ++i) {
    const int ax = rng.integer(0, w - 1);
    const int ay = rng.integer(0, h - 1);
    const int dx = rng.integer(-w / 4, w / 4);
    const int dy = rng.integer(-h / 4, h / 4);
    const cv::Point a(ax, ay), b(ax + dx, ay + dy);
    cv::line(roi, a, b, bgr(colour, rng.chance(0.6) ? 0.55 : 1.35), 1, cv::LINE_AA);
  }
  cv::GaussianBlur(roi, roi, cv::Size(3, 3), 0.0);
  // Tape seams along the blanket edges.
  cv::rectangle(roi, cv::Rect(0, 0, w, h), bgr(colour, 0.6), 1);
}

void paintSolarCells(cv::Mat roi, int cols, int rows, const Rgb& cell, Rng& rng) {
  const int w = roi.cols, h = roi.rows;
  roi.setTo(bgr(Rgb(0.6, 0.6, 0.63)));  // substrate showing between the cells
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      // Each cell slightly different, as real strings are.
      const int x0 = px(static_cast<double>(c) / cols, w),
                x1 = px(static_cast<double>(c + 1) / cols, w);
      const int y0 = px(static_cast<double>(r) / rows, h),
                y1 = px(static_cast<double>(r + 1) / rows, h);
      const cv::Rect rect(x0 + 1, y0 + 1, std::max(1, x1 - x0 - 1), std::max(1, y1 - y0 - 1));
      roi(rect).setTo(bgr(cell, rng.uniform(0.88, 1.12)));
      // Two thin busbars across the cell.
      if (rect.width >= 6) {
        for (int k = 1; k <= 2; ++k) {
          const int x = rect.x + rect.width * k / 3;
          cv::line(roi, {x, rect.y}, {x, rect.y + rect.height - 1}, bgr(cell, 1.3), 1);
        }
      }
    }
  }
  cv::rectangle(roi, cv::Rect(0, 0, w, h), bgr(Rgb(0.55, 0.55, 0.58)), 2);
}

void paintRadiator(cv::Mat roi, const Rgb& colour, int tubes) {
  const int w = roi.cols, h = roi.rows;
  roi.setTo(bgr(colour));
  for (int i = 1; i <= tubes; ++i) {
    const int x = px(static_cast<double>(i) / (tubes + 1), w);
    cv::line(roi, {x, 0}, {x, h - 1}, bgr(colour, 0.78), 1);
  }
  cv::rectangle(roi, cv::Rect(0, 0, w, h), bgr(colour, 0.6), 2);
}

void paintPanelGrid(cv::Mat roi, const Rgb& base, const Rgb& line, int cols, int rows) {
  const int w = roi.cols, h = roi.rows;
  const cv::Scalar ink = bgr(line);
  const cv::Vec3b rivet(static_cast<uchar>(ink[0]), static_cast<uchar>(ink[1]),
                        static_cast<uchar>(ink[2]));
  roi.setTo(bgr(base));
  for (int c = 0; c <= cols; ++c) {
    const int x = std::min(w - 1, px(static_cast<double>(c) / cols, w));
    cv::line(roi, {x, 0}, {x, h - 1}, ink, 1);
  }
  for (int r = 0; r <= rows; ++r) {
    const int y = std::min(h - 1, px(static_cast<double>(r) / rows, h));
    cv::line(roi, {0, y}, {w - 1, y}, ink, 1);
    // Rivets beside each horizontal seam.
    for (int x = 2; x < w; x += 6) {
      if (y + 2 < h) roi.at<cv::Vec3b>(y + 2, x) = rivet;
    }
  }
}

void paintBand(cv::Mat roi, double t0, double t1, const Rgb& colour) {
  const int y0 = px(t0, roi.rows), y1 = std::max(y0 + 1, px(t1, roi.rows));
  cv::rectangle(roi, cv::Rect(0, y0, roi.cols, y1 - y0), bgr(colour), cv::FILLED);
}

void paintCheckerBand(cv::Mat roi, double t0, double t1, int count, const Rgb& a, const Rgb& b) {
  const int y0 = px(t0, roi.rows), y1 = std::max(y0 + 1, px(t1, roi.rows));
  for (int i = 0; i < count; ++i) {
    const int x0 = px(static_cast<double>(i) / count, roi.cols);
    const int x1 = px(static_cast<double>(i + 1) / count, roi.cols);
    cv::rectangle(roi, cv::Rect(x0, y0, x1 - x0, y1 - y0), bgr(i % 2 == 0 ? a : b), cv::FILLED);
  }
}

void paintLattice(cv::Mat roi, int bays, const Rgb& member, const Rgb& background) {
  const int w = roi.cols, h = roi.rows;
  roi.setTo(bgr(background));
  const int thickness = std::max(2, h / 10);
  // Longerons along the top and bottom, a frame between bays, one diagonal per bay.
  cv::line(roi, {0, thickness / 2}, {w - 1, thickness / 2}, bgr(member), thickness);
  cv::line(roi, {0, h - 1 - thickness / 2}, {w - 1, h - 1 - thickness / 2}, bgr(member), thickness);
  for (int i = 0; i <= bays; ++i) {
    const int x =
        std::clamp(px(static_cast<double>(i) / bays, w), thickness / 2, w - 1 - thickness / 2);
    cv::line(roi, {x, 0}, {x, h - 1}, bgr(member), thickness);
    if (i < bays) {
      const int x1 = px(static_cast<double>(i + 1) / bays, w);
      const bool rising = i % 2 == 0;
      cv::line(roi, {x, rising ? h - 1 : 0}, {x1, rising ? 0 : h - 1}, bgr(member, 0.85),
               std::max(1, thickness - 1), cv::LINE_AA);
    }
  }
}

void paintHeatShield(cv::Mat roi, const Rgb& colour, int cols, int rows, Rng& rng) {
  const int w = roi.cols, h = roi.rows;
  roi.setTo(bgr(colour));
  // Tiles, each charred to a slightly different shade, separated by darker joints.
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int x0 = px(static_cast<double>(c) / cols, w),
                x1 = px(static_cast<double>(c + 1) / cols, w);
      const int y0 = px(static_cast<double>(r) / rows, h),
                y1 = px(static_cast<double>(r + 1) / rows, h);
      roi(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(bgr(colour, rng.uniform(0.8, 1.15)));
      cv::rectangle(roi, cv::Rect(x0, y0, x1 - x0, y1 - y0), bgr(colour, 0.6), 1);
    }
  }
  // Soot blotches.
  for (int i = 0; i < (w * h) / 400; ++i) {
    const int x = rng.integer(0, w - 1);
    const int y = rng.integer(0, h - 1);
    const int radius = rng.integer(1, 4);
    const double gain = rng.uniform(0.45, 0.75);
    cv::circle(roi, {x, y}, radius, bgr(colour, gain), cv::FILLED, cv::LINE_AA);
  }
  paintMottle(roi, rng, 0.12);
}

void paintConcentric(cv::Mat roi, const Rgb& outer, const Rgb& inner, int rings) {
  roi.setTo(bgr(outer));
  const cv::Point centre(roi.cols / 2, roi.rows / 2);
  const double radius = 0.5 * std::min(roi.cols, roi.rows);
  for (int k = 0; k <= rings; ++k) {
    const double f = static_cast<double>(k) / rings;  // 0 at the rim, 1 at the centre
    const Rgb c = (1.0 - f) * outer + f * inner;
    cv::circle(roi, centre, std::max(1, static_cast<int>(radius * (1.0 - 0.85 * f))), bgr(c),
               cv::FILLED, cv::LINE_AA);
  }
}

void paintWindows(cv::Mat roi, double t, int count, double radius, const Rgb& glass,
                  double stretch) {
  const int r = std::max(1, px(radius, roi.rows));
  const int rs = std::max(1, static_cast<int>(std::lround(r / stretch)));
  for (int i = 0; i < count; ++i) {
    const cv::Point c(px((i + 0.5) / count, roi.cols), px(t, roi.rows));
    cv::ellipse(roi, c, {rs + 1, r + 1}, 0, 0, 360, bgr(Rgb(0.8, 0.8, 0.8)), cv::FILLED,
                cv::LINE_AA);
    cv::ellipse(roi, c, {rs, r}, 0, 0, 360, bgr(glass), cv::FILLED, cv::LINE_AA);
  }
}

}  // namespace avt::assets
