#include "cli/read_config.hpp"

#include <catch2/catch.hpp>

namespace meshlog {

TEST_CASE("open_config: the config keeps libgit2 initialised while it is read", "[cli]") {
  // Found by LeakSanitizer in the sanitizer build (`git meshlog summary model.dae` outside a
  // repository): open_config's own session ended when it returned, so the lookups after it ran
  // past git_libgit2_shutdown and leaked libgit2's per-thread error state. No other session is
  // alive here, so the count git_libgit2_init returns says whether the config holds one.
  OpenConfig config = open_config(nullptr);
  const int sessions = git_libgit2_init();  // the count of live sessions, this one included
  git_libgit2_shutdown();
  CHECK(sessions >= 2);
  CHECK_FALSE(config_string(config.get(), "meshlog.noSuchKey"));
}

}  // namespace meshlog
