// unit_exponent: the power of two a model's lengths are stored in, so that every test of the
// analysis (degenerate triangles, areas, the PCA second moments, squared distances, search radii)
// runs on numbers near 1 whatever the file's scale: a model 1e-160 across has areas of 1e-320 and
// second moments of 1e-640 in its own units, and one 1e308 across overflows them, so both would
// read as "no parts". Scaling by an exact power of two changes no bit of a mantissa, so every
// relative test gives the same answer at 2^-530 as at 1.
//
// Choices: models whose size lies within 2^±64 (and no coordinate past 2^480) keep exponent 0,
// so ordinary files are analysed bit for bit as before. Outside that band the exponent makes the
// largest side of the bounding box lie in [1, 2), raised where needed so that no coordinate
// exceeds 2^480 (a small part far from the origin). All frames of one analysis are brought to
// one exponent (the largest) before they are compared; printed and JSON numbers are always in
// the file's units (render/format_number).
#pragma once

#include <span>
#include <vector>

#include "analysis/keyframe.hpp"
#include "io/mesh.hpp"

namespace meshlog {

// The exponent e for these positions: they are analysed as p · 2^-e. Non-finite coordinates
// are ignored; 0 when no two finite positions differ.
int unit_exponent(std::span<const Vec3> positions);

// Re-expresses every stored length of `frame` in units of 2^exponent (areas and volumes with
// the square and the cube). Exact unless a value leaves the range of a double.
void express_in_unit(Keyframe& frame, int exponent);

// Brings all `frames` to the largest unit exponent among them.
void express_in_common_unit(std::vector<Keyframe>& frames);

}  // namespace meshlog
