// Options of the analysis. Every length tolerance is relative to the model's size (the diagonal
// of its bounding box), so models in millimetres and in metres behave alike.
#pragma once

namespace meshlog {

struct AnalysisOptions {
  double alpha = 0.3;       // weight of the shape error E_S against the location error (eq. 4)
  double sigma = 1e-4;      // repeated-copy tolerance (§5.2), relative to the model size
  double epsilon = 1e-5;    // below this relative difference, positions and sizes are equal
  double size_tolerance = 1e-3;  // relative change of box size below which size is unchanged
  // Surfaces closer than this (relative to the model size, with a noise floor: shape_tolerance)
  // are the same shape; also the least move and turn that is reported. meshlog.tolerance,
  // --tolerance.
  double tolerance = 1e-4;
};

}  // namespace meshlog
