// The stages of src/ and the one way their includes point (STYLE.md, "Shape of the tree"):
// io/ (bytes -> Mesh) -> analysis/; git/ and cache/ beside them; history/ (the pipeline) uses
// all of those; render/ formats its Report; cli/ parses and dispatches to both; util/ is below
// everything. Each folder may include only the folders listed for it here, and a new folder must
// be added to the table before any file of it passes.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"util", {"util", "io"}},  // util/triangle_tree works on io's Vec3
    {"io", {"io", "util"}},
    {"git", {"git", "util"}},
    {"analysis", {"analysis", "io", "util"}},
    {"cache", {"cache", "analysis", "io", "util"}},
    {"history", {"history", "analysis", "cache", "git", "io", "util"}},
    {"render", {"render", "history", "analysis", "cache", "git", "io", "util"}},
    {"cli", {"cli", "render", "history", "analysis", "cache", "git", "io", "util"}},
};

// Every include under `src` that its folder may not make, as "src/<file>:<line>: <include line>
// (<folder>/ may not include <folder>/)"; a file in a folder the table does not know is one
// entry too. Only C++ sources are read; an include is of a folder when its path starts with
// one of the table's folders, in quotes or angle brackets.
std::vector<std::string> layer_violations(const fs::path& src) {
  static const std::regex include(R"(^\s*#\s*include\s*["<]([^">]+)[">])");
  std::vector<std::string> out;
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(src)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".h"))
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const fs::path relative = fs::relative(file, src);
    const std::string name = "src/" + relative.generic_string();
    const std::string layer = relative.begin()->string();
    auto allowed = kMayInclude.find(layer);
    if (allowed == kMayInclude.end() || relative.begin() == std::prev(relative.end())) {
      out.push_back(name + ": not in a folder of the layer table (tests/test_layers.cpp)");
      continue;
    }
    std::ifstream in(file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const std::string path = m[1];
      const size_t slash = path.find('/');
      if (slash == std::string::npos) continue;  // a header beside the file, or a system one
      const std::string to = path.substr(0, slash);
      if (kMayInclude.count(to) && !allowed->second.count(to))
        out.push_back(name + ":" + std::to_string(number) + ": " + line + " (" + layer +
                      "/ may not include " + to + "/)");
    }
  }
  return out;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("layer_violations: every include of src/ points down the stages", "[layers]") {
  const fs::path src = fs::path(MESHLOG_SOURCE_DIR) / "src";
  REQUIRE(fs::is_directory(src / "history"));
  std::string report;
  for (const std::string& v : layer_violations(src)) report += v + "\n";
  INFO(report);
  CHECK(report.empty());
}

TEST_CASE("layer_violations: an include against the stages is named by file and line",
          "[layers]") {
  // A throwaway src/ with one allowed include and three that break the rule, one of them in a
  // folder the table does not know.
  const fs::path dir =
      fs::temp_directory_path() / ("meshlog-layers-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write(dir / "history/report.hpp", "#pragma once\n#include \"analysis/keyframe.hpp\"\n");
  write(dir / "history/bad.cpp",
        "#include \"history/report.hpp\"\n\n#include <vector>\n#include \"render/style.hpp\"\n");
  write(dir / "analysis/worse.hpp", "  #  include <cli/command.hpp>\n");
  write(dir / "stray/thing.cpp", "int x;\n");
  const std::vector<std::string> found = layer_violations(dir);
  fs::remove_all(dir);
  CHECK(found == std::vector<std::string>{
                     "src/analysis/worse.hpp:1:   #  include <cli/command.hpp> (analysis/ may not "
                     "include cli/)",
                     "src/history/bad.cpp:4: #include \"render/style.hpp\" (history/ may not "
                     "include render/)",
                     "src/stray/thing.cpp: not in a folder of the layer table "
                     "(tests/test_layers.cpp)",
                 });
}
