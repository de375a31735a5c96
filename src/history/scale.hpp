// Scale: a model's size and the unit its numbers are stored in, as a Report gives it
// (Report::scale) and the renderers round to it.
#pragma once

namespace meshlog {

// The model's size as the renderers round to it, with the unit its numbers are stored in: a stored
// length x is x · 2^exponent in the file's units (Keyframe::unit_exponent; areas 2^(2·exponent)).
// A plain double converts to a size in the file's units.
struct Scale {
  double size = 0;
  int exponent = 0;
  Scale(double size = 0, int exponent = 0) : size(size), exponent(exponent) {}  // NOLINT
};

}  // namespace meshlog
