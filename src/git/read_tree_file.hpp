// Reading a file next to the model in the same commit (an OBJ's .mtl, a texture), without ever
// leaving the commit's tree.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "git/repository.hpp"

namespace meshlog {

// Lexically normalises a path inside a tree: '/' and '\\' both separate components (models
// written on Windows reference "tex\\wood.png"), "." and empty components are dropped and ".."
// removes the previous component. nullopt when the path is absolute ("/x", "\\x", "C:x") or
// ".." climbs above the root. "" is the root.
std::optional<std::string> normalize_tree_path(std::string_view path);

// Bytes of the regular file at path (relative to the root of the tree, e.g. the model's directory
// joined with the name the model references) in the commit with hex id commit_id.
// nullopt when the path escapes the tree (see normalize_tree_path), does not exist, or is not a
// plain file (directory, symlink, submodule): a symlink could point outside the tree.
// Throws FatalError when commit_id is not a commit in the repository.
std::optional<std::string> read_tree_file(const Repository& repo, const std::string& commit_id,
                                          std::string_view path);

}  // namespace meshlog
