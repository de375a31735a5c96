#include "render/rasterize.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace meshlog {

Image::Image(int w, int h, uint32_t background)
    : width(w),
      height(h),
      rgb(size_t(w) * size_t(h) * 3),
      depth(size_t(w) * size_t(h), -std::numeric_limits<float>::infinity()) {
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = uint8_t(background >> 16);
    rgb[i + 1] = uint8_t(background >> 8);
    rgb[i + 2] = uint8_t(background);
  }
}

uint32_t Image::pixel(int x, int y) const {
  size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
  return uint32_t(rgb[i]) << 16 | uint32_t(rgb[i + 1]) << 8 | rgb[i + 2];
}

Eigen::Vector2d OrthoView::project(const Vec3& p) const {
  Vec3 v = rotation * p;
  return {x0 + scale * v.x(), y0 - scale * v.y()};
}

OrthoView frame_box(const Vec3& lo, const Vec3& hi, bool z_up, int left, int top, int width,
                    int height, int margin) {
  // The page's default camera (viewer.js): turned 0.6 rad about the up axis, 0.45 rad above.
  const double yaw = -0.6, pitch = 0.45;
  Vec3 eye(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  Vec3 up = Vec3::UnitY();
  if (z_up) {
    eye = Vec3(eye.x(), -eye.z(), eye.y());
    up = Vec3::UnitZ();
  }
  Vec3 z = eye.normalized(), x = up.cross(z).normalized(), y = z.cross(x);
  OrthoView view;
  view.rotation.row(0) = x.transpose();
  view.rotation.row(1) = y.transpose();
  view.rotation.row(2) = z.transpose();
  Eigen::Vector2d a(INFINITY, INFINITY), b(-INFINITY, -INFINITY);
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
           (corner & 4) ? hi.z() : lo.z());
    Vec3 v = view.rotation * p;
    a = a.cwiseMin(v.head<2>());
    b = b.cwiseMax(v.head<2>());
  }
  double room_x = std::max(1, width - 2 * margin), room_y = std::max(1, height - 2 * margin);
  Eigen::Vector2d extent = b - a;
  view.scale = std::min(extent.x() > 0 ? room_x / extent.x() : INFINITY,
                        extent.y() > 0 ? room_y / extent.y() : INFINITY);
  if (!std::isfinite(view.scale)) view.scale = 1;
  Eigen::Vector2d mid = (a + b) / 2;
  view.x0 = left + width / 2.0 - view.scale * mid.x();
  view.y0 = top + height / 2.0 + view.scale * mid.y();
  return view;
}

void draw_triangles(Image& image, const OrthoView& view, std::span<const Vec3> positions,
                    std::span<const std::array<uint32_t, 3>> triangles, uint32_t colour,
                    int clip_left, int clip_right) {
  const Vec3 light = Vec3(0.35, 0.55, 1.0).normalized();
  clip_left = std::max(clip_left, 0);
  clip_right = std::min(clip_right, image.width);
  for (const auto& t : triangles) {
    std::array<Vec3, 3> v;  // pixel x, pixel y, depth
    for (int i = 0; i < 3; ++i) {
      Vec3 p = view.rotation * positions[t[i]];
      v[i] = Vec3(view.x0 + view.scale * p.x(), view.y0 - view.scale * p.y(), p.z());
    }
    Vec3 n = (view.rotation * (positions[t[1]] - positions[t[0]]))
                 .cross(view.rotation * (positions[t[2]] - positions[t[0]]));
    // A degenerate triangle has no face to draw; a point that is not finite has no pixel.
    if (!(n.norm() > 0) || !std::isfinite(n.norm()) || !v[0].allFinite() || !v[1].allFinite() ||
        !v[2].allFinite())
      continue;
    double shade = 0.45 + 0.55 * std::abs(n.normalized().dot(light));
    uint8_t rgb[3] = {uint8_t(((colour >> 16) & 255) * shade),
                      uint8_t(((colour >> 8) & 255) * shade), uint8_t((colour & 255) * shade)};
    double area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) -
                  (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
    if (area == 0) continue;
    int x_lo = std::max(clip_left, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
    int x_hi = std::min(clip_right - 1, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
    int y_lo = std::max(0, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
    int y_hi = std::min(image.height - 1, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
    for (int y = y_lo; y <= y_hi; ++y) {
      for (int x = x_lo; x <= x_hi; ++x) {
        // Barycentric weights of the pixel centre; a pixel on an edge goes to both sides.
        double px = x + 0.5, py = y + 0.5;
        double w0 = ((v[1].x() - px) * (v[2].y() - py) - (v[2].x() - px) * (v[1].y() - py)) / area;
        double w1 = ((v[2].x() - px) * (v[0].y() - py) - (v[0].x() - px) * (v[2].y() - py)) / area;
        double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        float z = float(w0 * v[0].z() + w1 * v[1].z() + w2 * v[2].z());
        size_t i = size_t(y) * size_t(image.width) + size_t(x);
        if (z <= image.depth[i]) continue;
        image.depth[i] = z;
        std::copy(rgb, rgb + 3, image.rgb.begin() + std::ptrdiff_t(i * 3));
      }
    }
  }
}

}  // namespace meshlog
