#include "support/meshlog_runner.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace meshlog::test {

std::vector<std::string> git_env(const std::string& home) {
  std::string bin_dir = std::filesystem::path(MESHLOG_BINARY).parent_path();
  const char* path = std::getenv("PATH");
  return {"PATH=" + bin_dir + ":" + (path ? path : "/usr/bin:/bin"), "GIT_CONFIG_NOSYSTEM=1",
          "GIT_CONFIG_GLOBAL=/dev/null", "HOME=" + home, "GIT_PAGER=cat", "PAGER=cat"};
}

ProcessResult git_meshlog(const std::string& cwd, std::vector<std::string> args,
                          const std::vector<std::string>& extra_env) {
  args.insert(args.begin(), "meshlog");
  return git_unchanged(cwd, std::move(args), extra_env);
}

ProcessResult git_unchanged(const std::string& cwd, std::vector<std::string> args,
                            const std::vector<std::string>& extra_env) {
  args.insert(args.begin(), "git");
  std::vector<std::string> env = git_env(cwd);
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  auto before = hash_tree(cwd);
  ProcessResult r = run_process(args, cwd, env);
  CHECK(hash_tree(cwd) == before);
  return r;
}

std::string write_file(const TempDir& dir, const std::string& name, const std::string& bytes) {
  std::string path = dir.dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace meshlog::test
