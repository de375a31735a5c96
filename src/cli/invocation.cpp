#include "cli/invocation.hpp"

#include <unistd.h>

#include <cassert>

#include "util/errors.hpp"

namespace meshlog {

Invocation::Invocation(std::vector<std::string> args)
    : args_(std::move(args)), env_(git_environment_from_process()) {}

const std::string& Invocation::dir() {
  if (!start_dir_.empty()) return start_dir_;
  if (cwd_.empty()) {
    char cwd[4096];
    if (!getcwd(cwd, sizeof cwd)) throw fatal("cannot read the current directory");
    cwd_ = cwd;
  }
  return cwd_;
}

void Invocation::change_dir(const std::string& dir) {
  assert(!repo_ && !config_);
  start_dir_ = dir;
}

Repository& Invocation::repo() {
  if (!repo_) repo_.emplace(open_repository(start_dir_, env_));
  return *repo_;
}

const Config& Invocation::config() {
  if (!config_) config_ = repo_ ? read_config(&*repo_) : read_config(nullptr, dir());
  return *config_;
}

bool Invocation::color(ColorWhen given, bool given_set, ColorKey key) {
  return use_color(configured_color(config(), key == ColorKey::diff, given, given_set));
}

std::unique_ptr<Pager> Invocation::page(std::optional<bool> flag) {
  return std::make_unique<Pager>(configured_pager(config(), flag));
}

}  // namespace meshlog
