// read_obj: Wavefront OBJ text -> Mesh, polygons fan-triangulated, parts named by `o`/`g`.
#pragma once

#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Reads a Wavefront OBJ file held in memory.
//   bytes: the whole file, any line ending. Understood: `v x y z [w | r g b]`, `f` with corners
//          written v, v/vt, v//vn or v/vt/vn (only v is used), positive or negative (relative)
//          indices, `o name` and `g name` (the latest one names the following faces), `#`
//          comments and `\` line continuation inside v and f statements. Everything else (vt, vn,
//          vp, l, p, usemtl, mtllib, s, unknown statements) is skipped.
// Returns #V = number of `v` statements; each n-gon face becomes n-2 triangles (0, i, i+1).
// triangle_names is filled when the file has any `o`/`g` (faces before the first get "default");
// names are deduplicated. The result may hold zero triangles; load_mesh rejects that.
// Errors name the line: "obj: line 17: face index 9 out of range (8 vertices)".
// Files of a megabyte and more are cut at line ends into pieces read on every core
// (util/parallel.hpp); the result is the same whatever the thread count.
LoadResult read_obj(std::string_view bytes);

// read_obj with the text cut into about `pieces` pieces (at least 1) at line ends that no `\`
// continues, each counted and parsed on its own thread. The result is the same for every number
// of pieces: a face's indices are resolved against the vertices of all pieces before it, the first
// error in file order is reported, names are numbered in the order the file first uses them, and
// where a piece's statements cannot be counted ahead (a continued line the counts misjudge) the
// whole text is read again in one piece.
LoadResult read_obj(std::string_view bytes, size_t pieces);

}  // namespace meshlog
