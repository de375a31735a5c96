// FatalError: the exception for fatal user or environment errors (not a repository, bad revision,
// missing path, bad usage). It is thrown anywhere and caught only in main, which prints what()
// as-is on stderr and exits with exit_code, like git: 128 for fatal errors, 129 for usage errors.
#pragma once

#include <stdexcept>
#include <string>

namespace meshlog {

inline constexpr int kExitFatal = 128;
inline constexpr int kExitUsage = 129;

struct FatalError : std::runtime_error {
  // message: the complete text to print, already prefixed ("fatal: …", "error: …", "usage: …").
  FatalError(const std::string& message, int exit_code)
      : std::runtime_error(message), exit_code(exit_code) {}
  int exit_code;
};

// fatal("bad revision 'x'") -> FatalError "fatal: bad revision 'x'", exit code 128.
inline FatalError fatal(const std::string& message) {
  return FatalError("fatal: " + message, kExitFatal);
}

// usage_error("unknown option 'x'") -> FatalError "error: unknown option 'x'", exit code 129.
inline FatalError usage_error(const std::string& message) {
  return FatalError("error: " + message, kExitUsage);
}

}  // namespace meshlog
