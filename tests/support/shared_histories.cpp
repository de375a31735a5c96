#include "support/shared_histories.hpp"

#include <unistd.h>

#include <cctype>
#include <sstream>

#include "support/git_repo.hpp"

namespace meshlog::test {

std::filesystem::path shared_histories() { return MESHLOG_SHARED_DIR "/data/histories"; }

std::optional<BundleVersions> read_bundle(const std::filesystem::path& bundle,
                                          const std::string& path) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("meshlog-bundle-" + bundle.stem().string() + "-" + std::to_string(long(getpid())));
  std::filesystem::remove_all(dir);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() { std::filesystem::remove_all(dir); }
  } cleanup{dir};
  if (run_command("git clone -q " + shell_quote(bundle.string()) + " " +
                  shell_quote(dir.string()) + " 2>&1")
          .status != 0)
    return std::nullopt;
  const std::string git = "git -C " + shell_quote(dir.string()) + " ";
  BundleVersions out;
  out.path = path;
  if (out.path.empty()) {
    const CommandResult files = run_command(git + "ls-files");
    if (files.status != 0) return std::nullopt;
    std::istringstream lines(files.output);
    for (std::string line; std::getline(lines, line);) {
      std::string ext = std::filesystem::path(line).extension().string();
      for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off") out.path = line;
    }
    if (out.path.empty()) return std::nullopt;
  }
  // Deletions left out: a commit that removed the file has no version of it.
  const CommandResult log =
      run_command(git + "log --format=%H --diff-filter=ACMR -- " + shell_quote(out.path));
  if (log.status != 0) return std::nullopt;
  std::istringstream hashes(log.output);
  for (std::string line; std::getline(hashes, line);)
    if (!line.empty()) out.commits.insert(out.commits.begin(), line);
  for (const std::string& commit : out.commits) {
    const CommandResult bytes = run_command(git + "show " + commit + ":" + shell_quote(out.path));
    if (bytes.status != 0) return std::nullopt;
    out.bytes.push_back(bytes.output);
  }
  return out;
}

}  // namespace meshlog::test
