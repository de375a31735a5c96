// rasterize: a small software renderer for pictures without a GPU — triangles filled into an
// RGB image with a z-buffer, flat-shaded by their face normal, under an orthographic camera.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // 3 bytes per pixel, rows from the top
  std::vector<float> depth;  // per pixel, larger is nearer; -inf where nothing was drawn
  Image(int width, int height, uint32_t background);
  uint32_t pixel(int x, int y) const;  // 0xRRGGBB
};

// An orthographic camera: a point p lands at pixel (x0 + s·(R p)_x, y0 − s·(R p)_y) with depth
// (R p)_z, R turning world axes into view axes (x right, y up, z towards the viewer).
struct OrthoView {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double scale = 1;
  double x0 = 0, y0 = 0;
  Eigen::Vector2d project(const Vec3& p) const;
};

// The view that shows the box lo..hi whole inside the rectangle (left, top, width, height) of
// an image, less `margin` pixels on each side, from the direction the HTML page starts with:
// from the front right and above, z up or y up.
OrthoView frame_box(const Vec3& lo, const Vec3& hi, bool z_up, int left, int top, int width,
                    int height, int margin);

// Fills the triangles (indices into positions) in `colour` (0xRRGGBB), darker as they turn away
// from the light, where they are nearer than what is drawn; pixels outside the rectangle
// (clip_left, 0)..(clip_right, height) are left alone.
void draw_triangles(Image& image, const OrthoView& view, std::span<const Vec3> positions,
                    std::span<const std::array<uint32_t, 3>> triangles, uint32_t colour,
                    int clip_left, int clip_right);

}  // namespace meshlog
