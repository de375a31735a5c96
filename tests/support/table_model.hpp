// table_model: a small named model (a top on four identical legs, optional lamp) for end-to-end
// tests, as OBJ text. The legs are mirror-symmetric twins on purpose: they share a self-similarity
// group, so only their position tells them apart.
#pragma once

#include <string>

#include "io/mesh.hpp"

namespace meshlog::test {

struct TableEdits {
  bool drop_leg = false;   // leave out the leg at (+0.9, +0.4)
  bool lamp = false;       // add a sphere above the top
  double top_lift = 0;     // move the top up by this much
  bool refine_top = false; // the top as a grid-tessellated box (more polygons, same box)
};

// Top centred at (0, 0, 1 + top_lift), 2 x 1 x 0.1; legs 0.1 x 0.12 x 1 centred at
// (±0.9, ±0.4, 0.5); lamp radius 0.2 at (0, 0, 1.6).
Mesh table_model(const TableEdits& edits = {});

// table_model as OBJ text with an `o` line per part ("top", "leg", "lamp").
std::string table_obj(const TableEdits& edits = {});

class GitRepo;

// Three commits of model.obj in `repo`: "A table", "Remove a leg", then the lamp added under
// `lamp_subject`.
void table_history(GitRepo& repo, const std::string& lamp_subject = "Add a lamp");

}  // namespace meshlog::test
