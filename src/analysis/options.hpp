// Options of the analysis. Every length tolerance is relative to the model's size (the diagonal
// of its bounding box), so models in millimetres and in metres behave alike.
#pragma once

namespace meshlog {

struct AnalysisOptions {
  double alpha = 0.3;       // weight of the shape error E_S against the location error (eq. 4)
  double sigma = 1e-4;      // repeated-copy tolerance (§5.2), relative to the model size
  double epsilon = 1e-5;    // below this relative difference, positions and sizes are equal
  double size_tolerance = 1e-3;  // relative change of box size below which size is unchanged
};

}  // namespace meshlog
