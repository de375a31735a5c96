#include "support/run_process.hpp"

#include <stdexcept>

#include "util/run_child.hpp"

namespace meshlog::test {

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd,
                          const std::vector<std::string>& env, const std::string& input) {
  ChildOptions o;
  o.argv = argv;
  o.cwd = cwd;
  o.env = env;
  o.input = input;
  o.out = o.err = ChildOutput::capture;
  ChildResult child = run_child(o);
  // As a shell reports it: 127 for a program that could not be started.
  if (!child.started) return {127, "", argv.empty() ? "" : argv[0] + ": cannot run\n"};
  ProcessResult r;
  r.exit_code = child.signal ? 128 + child.signal : child.exit_code;
  r.out = std::move(child.out);
  r.err = std::move(child.err);
  return r;
}

}  // namespace meshlog::test
