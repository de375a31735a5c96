// configured_read_limits: the ReadLimits that git config asks for (meshlog.maxSize).
#pragma once

#include "cli/read_config.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// meshlog.maxSize (a size in git's spelling: 512m, 2g) from `config` (read_config). A bad value
// is fatal, as for every meshlog.* key: "fatal: bad config value 'x' for 'meshlog.maxSize':
// expected a size such as 1g".
ReadLimits configured_read_limits(const Config& config);

}  // namespace meshlog
