#include "cli/write_pictures.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "render/render_html.hpp"
#include "render/render_png.hpp"
#include "util/errors.hpp"

namespace meshlog {

static void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), std::streamsize(bytes.size()));
  f.close();
  if (!f) throw fatal(fmt::format("cannot write '{}'", path.string()));
}

bool write_pictures(const Report& report, const PictureRequest& request, std::string& out) {
  if (!request.html && request.png_dir.empty()) return false;
  if (request.html) {
    if (request.html->empty() && isatty(STDOUT_FILENO))
      throw fatal(
          "refusing to write the HTML page to a terminal\nhint: use --html=<file>, or "
          "redirect stdout to a file");
    HtmlOptions h;
    h.title = request.title;
    h.diff = request.diff;
    h.compress = request.compress;
    h.z_up = request.z_up.value_or(report.z_up());
    std::string page = render_html(report, h);
    if (request.html->empty()) {
      out += page;
    } else {
      write_file(*request.html, page);
      out += *request.html + "\n";
    }
  }
  if (!request.png_dir.empty()) {
    std::filesystem::path dir(request.png_dir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
      throw fatal(fmt::format("cannot make the folder '{}'", request.png_dir));
    StepImageOptions options;
    options.z_up = request.z_up.value_or(report.z_up());
    for (const StepPicture& p : render_step_pictures(report, options)) {
      write_file(dir / p.name, p.png);
      out += (dir / p.name).string() + "\n";
    }
  }
  return true;
}

}  // namespace meshlog
