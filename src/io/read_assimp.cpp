// Based on: the paper's §3.2 "a collection of consecutive models is loaded" and §4 (parts are what
// the artist modelled: scene nodes name them, and instanced nodes are separate copies where they
// are drawn); Assimp's documented scene structure (aiScene, aiNode, aiMesh) and its C interface for
// custom files (aiFileIO), through assimp_library.
#include "io/read_assimp.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/assimp_library.hpp"

namespace meshlog {
namespace {

// Past this many output triangles (or vertices) a scene is refused: heavy instancing of a big mesh
// could otherwise turn a small file into tens of gigabytes. 2^26 triangles is far above any
// model the analysis handles, and about 2.4 GB of Mesh.
constexpr uint64_t kMaxElements = uint64_t{1} << 26;

// The model's own name in the import, as Importer::ReadFileFromMemory names a buffer.
constexpr std::string_view kModelName = "$$$___magic___$$$";

// Turns what the model asked for into a path inside its own directory, or nothing: absolute
// paths, drive letters, URLs ("file:", "http:") and any ".." segment are refused so a model
// cannot read outside the tree it came from.
std::optional<std::string> safe_relative(std::string_view path) {
  std::string p(path);
  std::replace(p.begin(), p.end(), '\\', '/');
  if (p.empty() || p.front() == '/' || p.find(':') != std::string::npos) return std::nullopt;
  std::string out;
  size_t start = 0;
  while (start <= p.size()) {
    size_t slash = p.find('/', start);
    if (slash == std::string::npos) slash = p.size();
    std::string_view segment(p.data() + start, slash - start);
    if (segment == "..") return std::nullopt;
    if (!segment.empty() && segment != ".") {
      if (!out.empty()) out += '/';
      out += segment;
    }
    start = slash + 1;
  }
  if (out.empty()) return std::nullopt;
  return out;
}

// The files of one import, served to Assimp through its C file callbacks (aiFileIO): the model
// itself from memory under `model_name`, and the files it refers to through `read_sibling`.
// Nothing touches the file system. Assimp hands back the C structs it was given, whose UserData
// points at ours.
struct ImportFiles {
  aiFileIO io{};
  std::string model_name;
  std::string_view model;
  const SiblingReader* read_sibling = nullptr;
  // Exists then Open is Assimp's habit: the cache keeps read_sibling to one call per path.
  std::map<std::string, std::shared_ptr<const std::string>> cache;
};

struct OpenFile {
  aiFile file{};
  std::shared_ptr<const std::string> owner;  // a sibling's bytes; empty for the model
  std::string_view bytes;
  size_t pos = 0;
};

OpenFile& open_file(aiFile* file) {
  return *reinterpret_cast<OpenFile*>(file->UserData);
}

size_t file_read(aiFile* file, char* buffer, size_t size, size_t count) {
  OpenFile& f = open_file(file);
  if (size == 0) return 0;
  const size_t n = std::min(count, (f.bytes.size() - f.pos) / size);
  std::memcpy(buffer, f.bytes.data() + f.pos, n * size);
  f.pos += n * size;
  return n;
}
size_t file_write(aiFile*, const char*, size_t, size_t) {
  return 0;
}
size_t file_tell(aiFile* file) {
  return open_file(file).pos;
}
size_t file_size(aiFile* file) {
  return open_file(file).bytes.size();
}
void file_flush(aiFile*) {}
aiReturn file_seek(aiFile* file, size_t offset, aiOrigin origin) {
  OpenFile& f = open_file(file);
  const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? f.pos : f.bytes.size();
  if (offset > f.bytes.size() - base) return aiReturn_FAILURE;
  f.pos = base + offset;
  return aiReturn_SUCCESS;
}

std::shared_ptr<const std::string> fetch_sibling(ImportFiles& files, const char* path) {
  if (!path || !files.read_sibling || !*files.read_sibling) return nullptr;
  auto relative = safe_relative(path);
  if (!relative) return nullptr;
  auto it = files.cache.find(*relative);
  if (it == files.cache.end()) {
    std::shared_ptr<const std::string> bytes;
    if (auto got = (*files.read_sibling)(*relative)) {
      bytes = std::make_shared<const std::string>(std::move(*got));
    }
    it = files.cache.emplace(*relative, std::move(bytes)).first;
  }
  return it->second;
}

aiFile* files_open(aiFileIO* io, const char* path, const char* mode) {
  ImportFiles& files = *reinterpret_cast<ImportFiles*>(io->UserData);
  if (mode && (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+'))) {
    return nullptr;
  }
  auto file = std::make_unique<OpenFile>();
  if (path && files.model_name == path) {
    file->bytes = files.model;
  } else {
    file->owner = fetch_sibling(files, path);
    if (!file->owner) return nullptr;
    file->bytes = *file->owner;
  }
  file->file = aiFile{file_read,
                      file_write,
                      file_tell,
                      file_size,
                      file_seek,
                      file_flush,
                      reinterpret_cast<aiUserData>(file.get())};
  return &file.release()->file;
}

void files_close(aiFileIO*, aiFile* file) {
  if (file) delete &open_file(file);
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  // The model is served as "$$$___magic___$$$.<ext>" (kModelName): say "this file" instead,
  // since the frame already carries the user's name ('of file "$$$…"' -> 'of this file').
  const std::string_view magic = kModelName;
  for (size_t at; (at = s.find(magic)) != std::string::npos;) {
    size_t from = at, to = at + magic.size();
    while (to < s.size() && s[to] != '"' && s[to] != ' ') ++to;  // the extension
    if (from > 0 && s[from - 1] == '"' && to < s.size() && s[to] == '"') --from, ++to;
    if (from >= 5 && s.compare(from - 5, 5, "file ") == 0) from -= 5;
    s.replace(from, to - from, "this file");
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// Appends every mesh drawn by the node tree, each under its node's accumulated transform.
std::string flatten_scene(const aiScene& scene, const std::string& label, Mesh& mesh) {
  struct Visit {
    const aiNode* node;
    Eigen::Matrix4d parent;
    size_t depth;
  };
  std::unordered_map<std::string, uint32_t> name_index;
  auto intern = [&](std::string name) {
    auto [it, inserted] =
        name_index.emplace(std::move(name), static_cast<uint32_t>(mesh.names.size()));
    if (inserted) mesh.names.push_back(it->first);
    return it->second;
  };
  std::vector<Visit> stack{{scene.mRootNode, Eigen::Matrix4d::Identity(), 0}};
  uint64_t visits = 0;
  while (!stack.empty()) {
    Visit visit = stack.back();
    stack.pop_back();
    // Assimp builds trees, but a broken importer must not make this loop forever.
    if (!visit.node || visit.depth > 1024 || ++visits > kMaxElements) {
      return fmt::format("{}: scene graph is malformed or too deep", label);
    }
    const aiNode& node = *visit.node;
    Eigen::Matrix4d world = visit.parent * to_eigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes && node.mMeshes; ++i) {
      unsigned m = node.mMeshes[i];
      if (m >= scene.mNumMeshes || !scene.mMeshes[m] || !scene.mMeshes[m]->mVertices) continue;
      const aiMesh& part = *scene.mMeshes[m];
      if (mesh.positions.size() + part.mNumVertices > kMaxElements ||
          mesh.triangles.size() + part.mNumFaces > kMaxElements) {
        return fmt::format("{}: scene expands to more than {} vertices or triangles", label,
                           kMaxElements);
      }
      std::string name = node.mName.length   ? node.mName.C_Str()
                         : part.mName.length ? part.mName.C_Str()
                                             : fmt::format("mesh {}", m);
      uint32_t name_id = intern(std::move(name));
      uint32_t base = static_cast<uint32_t>(mesh.positions.size());
      for (unsigned v = 0; v < part.mNumVertices; ++v) {
        const aiVector3D& p = part.mVertices[v];
        Eigen::Vector4d q = world * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
        // A projective last row (w != 1) is not a placement; divide it out like a renderer would.
        Vec3 point = q.head<3>() / (q.w() != 0 ? q.w() : 1.0);
        if (!point.allFinite()) {
          return fmt::format("{}: mesh '{}' vertex {} is not finite after its node transform",
                             label, part.mName.C_Str(), v);
        }
        mesh.positions.push_back(point);
      }
      for (unsigned f = 0; f < part.mNumFaces; ++f) {
        const aiFace& face = part.mFaces[f];
        if (face.mNumIndices != 3 || !face.mIndices) continue;  // points and lines
        const unsigned* idx = face.mIndices;
        if (idx[0] >= part.mNumVertices || idx[1] >= part.mNumVertices ||
            idx[2] >= part.mNumVertices) {
          return fmt::format("{}: mesh '{}' face {} indexes past its {} vertices", label,
                             part.mName.C_Str(), f, part.mNumVertices);
        }
        mesh.triangles.push_back({base + idx[0], base + idx[1], base + idx[2]});
        mesh.triangle_names.push_back(name_id);
      }
    }
    for (unsigned c = 0; c < node.mNumChildren && node.mChildren; ++c) {
      stack.push_back({node.mChildren[c], world, visit.depth + 1});
    }
  }
  return {};
}

}  // namespace

LoadResult read_assimp(std::string_view bytes, std::string_view hint,
                       const SiblingReader& read_sibling) {
  LoadResult result;
  std::string ext = lowercase(hint.substr(0, 32));
  std::string label = ext.empty() ? "assimp" : ext;
  result.mesh.format = label;
  if (bytes.empty()) {
    result.error = label + ": empty file";
    return result;
  }
  std::string why;
  const AssimpLibrary* assimp = assimp_library(&why);
  if (!assimp) {
    result.error = fmt::format("{}: {}", label, why);
    return result;
  }
  try {
    ImportFiles files;  // the extension of the model's name picks the importer
    files.model_name = std::string(kModelName) + "." + ext;
    files.model = bytes;
    files.read_sibling = &read_sibling;
    files.io = aiFileIO{files_open, files_close, reinterpret_cast<aiUserData>(&files)};
    // No log stream is ever attached, so Assimp logs to its NullLogger and stays silent.
    std::unique_ptr<const aiScene, decltype(assimp->release_import)> scene(
        assimp->import_file(files.model_name.c_str(), aiProcess_Triangulate, &files.io),
        assimp->release_import);
    if (!scene || !scene->mRootNode) {
      const char* error = scene ? nullptr : assimp->error_string();
      std::string message = one_line(error ? error : "");
      result.error =
          fmt::format("{}: {}", label, message.empty() ? "Assimp could not read it" : message);
      return result;
    }
    result.error = flatten_scene(*scene, label, result.mesh);
  } catch (const std::exception& e) {
    result.error = fmt::format("{}: {}", label, one_line(e.what()));
  } catch (...) {
    result.error = label + ": Assimp failed";
  }
  if (!result.ok()) {
    result.mesh = Mesh{};
    result.mesh.format = label;
  }
  if (!result.mesh.names.empty() && result.mesh.triangles.empty()) result.mesh.names = {};
  return result;
}

bool assimp_knows_extension(std::string_view extension) {
  if (extension.empty() || extension.size() > 32) return false;
  const AssimpLibrary* assimp = assimp_library();
  if (!assimp) return false;
  std::string dotted = lowercase(extension);
  dotted.insert(dotted.begin(), '.');
  return assimp->is_extension_supported(dotted.c_str()) == AI_TRUE;
}

}  // namespace meshlog
