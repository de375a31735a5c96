// render_step_image and encode_png: the step of a table to the same table with a lamp added
// (tests/support/table_model: the lamp is a sphere of radius 0.2 at (0, 0, 1.6)), drawn and read
// back from its PNG bytes with libpng.
#include <fmt/format.h>
#include <png.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "render/render_png.hpp"
#include "render/style.hpp"
#include "render/write_png.hpp"
#include "support/mesh_builders.hpp"
#include "support/report_of.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

namespace {

// The PNG back as an image (depth left unset).
Image decode(const std::string& bytes) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()));
  png.format = PNG_FORMAT_RGB;
  Image image(int(png.width), int(png.height), 0);
  REQUIRE(png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr));
  return image;
}

// Whether `pixel` is `colour` under flat shading: the colour times a light in [0.45, 1].
bool shade_of(uint32_t pixel, uint32_t colour) {
  double p[3] = {double(pixel >> 16), double((pixel >> 8) & 255), double(pixel & 255)};
  double c[3] = {double(colour >> 16), double((colour >> 8) & 255), double(colour & 255)};
  double s = (p[0] * c[0] + p[1] * c[1] + p[2] * c[2]) / (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  double off = 0;
  for (int i = 0; i < 3; ++i) off += (p[i] - s * c[i]) * (p[i] - s * c[i]);
  return s > 0.4 && s < 1.02 && off < 36;
}

struct Count {
  int model = 0, added = 0, grey = 0;
  int x_lo = 1 << 20, x_hi = -1, y_lo = 1 << 20, y_hi = -1;  // of the non-background pixels
};

Count count(const Image& image, int left, int right) {
  Count c;
  for (int y = 0; y < image.height; ++y)
    for (int x = left; x < right; ++x) {
      uint32_t p = image.pixel(x, y);
      if (p == kPictureBackground) continue;
      ++c.model;
      c.added += shade_of(p, op_rgb(Op::added));
      c.grey += shade_of(p, kUnchangedPart);
      c.x_lo = std::min(c.x_lo, x);
      c.x_hi = std::max(c.x_hi, x);
      c.y_lo = std::min(c.y_lo, y);
      c.y_hi = std::max(c.y_hi, y);
    }
  return c;
}

}  // namespace

TEST_CASE("render_step_image: before | after, the added lamp green where the camera puts it",
          "[render]") {
  Report report =
      test::report_of({{"a.obj", test::table_obj()}, {"b.obj", test::table_obj({.lamp = true})}});
  REQUIRE(report.keyframes.size() == 2);
  StepImageOptions options;
  options.z_up = report.z_up();
  std::vector<StepPicture> pictures = render_step_pictures(report, options);
  REQUIRE(pictures.size() == 1);  // the first version has no step
  CHECK(pictures[0].name == "002.png");
  Image image = decode(pictures[0].png);
  REQUIRE(image.width == 2 * options.panel_width);
  REQUIRE(image.height == options.height);

  // The lamp's centre in the new panel is drawn in the colour of an addition; in the old panel
  // the same place is background.
  Eigen::Vector2d lamp = step_view(report, options).project(Vec3(0, 0, 1.6));
  int x = int(lamp.x()), y = int(lamp.y());
  REQUIRE(x > 0);
  REQUIRE(x < options.panel_width);
  CHECK(shade_of(image.pixel(x + options.panel_width, y), op_rgb(Op::added)));
  CHECK(image.pixel(x, y) == kPictureBackground);

  // Only the new panel has green; the table, unchanged, is grey in both.
  Count before = count(image, 0, options.panel_width);
  Count after = count(image, options.panel_width + 1, image.width);
  CHECK(before.added == 0);
  CHECK(after.added > 200);
  CHECK(before.grey > 2000);
  CHECK(after.grey > 2000);
  CHECK(before.grey + 40 > before.model);  // nothing else but edge pixels

  // The camera frames the whole history: the model inside the margins, over half the room.
  for (const Count* c : {&before, &after}) {
    int left = c == &before ? 0 : options.panel_width;
    CHECK(c->x_lo >= left + options.margin - 1);
    CHECK(c->x_hi <= left + options.panel_width - options.margin);
    CHECK(c->y_lo >= options.margin - 1);
    CHECK(c->y_hi <= options.height - options.margin);
  }
  CHECK((after.x_hi - after.x_lo > (options.panel_width - 2 * options.margin) / 2 ||
         after.y_hi - after.y_lo > (options.height - 2 * options.margin) / 2));
}

TEST_CASE("frame_box: a box's corners land inside the rectangle, touching its margin", "[render]") {
  for (bool z_up : {false, true}) {
    OrthoView v = frame_box(Vec3(-1, -2, -3), Vec3(4, 2, 1), z_up, 100, 50, 300, 200, 10);
    double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
    for (int corner = 0; corner < 8; ++corner) {
      Vec3 p(corner & 1 ? 4 : -1, corner & 2 ? 2 : -2, corner & 4 ? 1 : -3);
      Eigen::Vector2d q = v.project(p);
      x_lo = std::min(x_lo, q.x());
      x_hi = std::max(x_hi, q.x());
      y_lo = std::min(y_lo, q.y());
      y_hi = std::max(y_hi, q.y());
    }
    CHECK(x_lo >= 110 - 1e-9);
    CHECK(x_hi <= 390 + 1e-9);
    CHECK(y_lo >= 60 - 1e-9);
    CHECK(y_hi <= 240 + 1e-9);
    // Tight on one axis, centred on both.
    CHECK((std::abs(x_lo - 110) < 1e-6 || std::abs(y_lo - 60) < 1e-6));
    CHECK((x_lo + x_hi) / 2 == Approx(250));
    CHECK((y_lo + y_hi) / 2 == Approx(150));
    // The up axis points up the picture.
    Vec3 up = z_up ? Vec3::UnitZ() : Vec3::UnitY();
    CHECK(v.project(up).y() < v.project(Vec3::Zero()).y());
  }
}

TEST_CASE("encode_png: the PNG reads back pixel for pixel", "[render]") {
  Image image(7, 3, 0x102030);
  image.rgb[3 * 8 + 1] = 0xee;  // one channel of pixel (1, 1)
  Image back = decode(encode_png(image));
  CHECK(back.width == 7);
  CHECK(back.height == 3);
  CHECK(back.rgb == image.rgb);
}

TEST_CASE("Report::z_up: the plane the model stands on, else the format's habit", "[render]") {
  // The table's legs stand on z = 0 and its box is centred in y.
  CHECK(test::report_of({{"a.obj", test::table_obj()}}).z_up());
  // Turned to stand on y = 0 (z -> y, y -> -z).
  Eigen::Matrix3d turn;
  turn << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  Mesh standing = test::transform(test::table_model(), turn);
  std::string obj;
  for (const Vec3& p : standing.positions) obj += fmt::format("v {} {} {}\n", p.x(), p.y(), p.z());
  for (const auto& t : standing.triangles)
    obj += fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  CHECK_FALSE(test::report_of({{"a.obj", obj}}).z_up());
}
