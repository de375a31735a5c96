// Based on: the paper's §3.2 "a collection of consecutive models is loaded" and §4 (parts are what
// the artist modelled: scene nodes name them, and instanced nodes are separate copies where they
// are drawn); Assimp's documented scene structure (aiScene, aiNode, aiMesh) and IOSystem hook.
#include "io/read_assimp.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace meshlog {
namespace {

// Past this many output triangles (or vertices) a scene is refused: heavy instancing of a big mesh
// could otherwise turn a small file into tens of gigabytes. 2^26 triangles is far above any
// model the analysis handles, and about 2.4 GB of Mesh.
constexpr uint64_t kMaxElements = uint64_t{1} << 26;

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

// A read-only stream over bytes shared with the IO system's cache.
class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::shared_ptr<const std::string> bytes) : bytes_(std::move(bytes)) {}

  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    size_t n = std::min(count, (bytes_->size() - pos_) / size);
    std::memcpy(buffer, bytes_->data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_->size();
    if (offset > bytes_->size() - base) return aiReturn_FAILURE;
    pos_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_->size(); }
  void Flush() override {}

 private:
  std::shared_ptr<const std::string> bytes_;
  size_t pos_ = 0;
};

// Serves the files a model refers to through `read_sibling`. The model itself is served from
// memory by Importer::ReadFileFromMemory, which wraps this system and answers for its own magic
// file name; everything else reaches Exists/Open here. Nothing touches the file system.
class SiblingIOSystem : public Assimp::IOSystem {
 public:
  explicit SiblingIOSystem(const SiblingReader& read_sibling) : read_sibling_(read_sibling) {}

  bool Exists(const char* path) const override { return fetch(path) != nullptr; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (mode && (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+'))) {
      return nullptr;
    }
    auto bytes = fetch(path);
    return bytes ? new BytesStream(std::move(bytes)) : nullptr;
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  // Exists then Open is Assimp's habit: the cache keeps read_sibling to one call per path.
  std::shared_ptr<const std::string> fetch(const char* path) const {
    if (!path || !read_sibling_) return nullptr;
    auto relative = safe_relative(path);
    if (!relative) return nullptr;
    auto it = cache_.find(*relative);
    if (it == cache_.end()) {
      std::shared_ptr<const std::string> bytes;
      if (auto got = read_sibling_(*relative)) {
        bytes = std::make_shared<const std::string>(std::move(*got));
      }
      it = cache_.emplace(*relative, std::move(bytes)).first;
    }
    return it->second;
  }

  const SiblingReader& read_sibling_;
  mutable std::map<std::string, std::shared_ptr<const std::string>> cache_;
};

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  // ReadFileFromMemory names the buffer "$$$___magic___$$$.<ext>": say "this file" instead,
  // since the frame already carries the user's name ('of file "$$$…"' -> 'of this file').
  const std::string_view magic = "$$$___magic___$$$";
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
  try {
    // No DefaultLogger is ever created, so Assimp logs to its NullLogger and stays silent.
    Assimp::Importer importer;
    importer.SetIOHandler(new SiblingIOSystem(read_sibling));  // the importer owns it
    const aiScene* scene =
        importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_Triangulate, ext.c_str());
    if (!scene || !scene->mRootNode) {
      std::string why = one_line(importer.GetErrorString());
      result.error = fmt::format("{}: {}", label, why.empty() ? "Assimp could not read it" : why);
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
  Assimp::Importer importer;
  std::string dotted = lowercase(extension);
  dotted.insert(dotted.begin(), '.');
  return importer.IsExtensionSupported(dotted);
}

}  // namespace meshlog
