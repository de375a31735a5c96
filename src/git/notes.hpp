// notes: reading and writing one notes ref (refs/notes/meshlog) as a whole, for sharing the
// keyframe cache through git (`git meshlog cache --export / --import`).
#pragma once

#include <map>
#include <string>

#include "git/repository.hpp"

namespace meshlog {

// Annotated object id (40 hex) -> note text, of every note under `ref`; empty when the ref does
// not exist.
std::map<std::string, std::string> read_notes(const Repository& repo, const std::string& ref);

// Makes one commit on `ref` whose notes are `notes` (the whole set: notes left out are
// removed), its parent the ref's commit when there is one, and moves the ref only if nobody
// moved it meanwhile. The only writing function in git/: objects (note blobs, one tree, one
// commit) and the one ref. The author is the user's git identity, or "git meshlog" when none is
// configured. Throws FatalError when git refuses.
void write_notes(const Repository& repo, const std::string& ref,
                 const std::map<std::string, std::string>& notes, const std::string& message);

}  // namespace meshlog
