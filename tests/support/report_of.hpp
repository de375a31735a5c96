// report_of: model versions given as file bytes, loaded and analysed in-process as the log does
// (load_frames, analyze_report), for tests of the renderers on real analysis results.
#pragma once

#include <string>
#include <vector>

#include "history/report.hpp"

namespace meshlog::test {

// versions: (file name, bytes), oldest first; the name's extension picks the reader.
Report report_of(const std::vector<std::pair<std::string, std::string>>& versions);

}  // namespace meshlog::test
