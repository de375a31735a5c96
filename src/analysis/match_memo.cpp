#include "analysis/match_memo.hpp"

#include "analysis/keyframe_wire.hpp"
#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

// Inside MatchWire, `put` is its own: byte_wire's is meshlog::put.
void MatchWire::put(std::string& out, const FrameMatch& m) {
  meshlog::put<uint64_t>(out, m.prev_of.size());
  for (int32_t p : m.prev_of) meshlog::put<int32_t>(out, p);
  meshlog::put<uint8_t>(out, m.model.has_value());
  if (m.model) {
    put_doubles(out, m.model->rotation);
    meshlog::put<double>(out, m.model->scale);
    put_doubles(out, m.model->translation);
  }
}

FrameMatch MatchWire::get(NumberReader& r) {
  FrameMatch m;
  m.prev_of.resize(r.count(4));
  for (int32_t& p : m.prev_of) p = r.get<int32_t>();
  if (r.get<uint8_t>() != 0) {
    Similarity s;
    s.rotation = r.doubles<Eigen::Matrix3d>();
    s.scale = r.number();
    s.translation = r.doubles<Vec3>();
    m.model = s;
  }
  return m;
}

uint64_t match_digest(const Keyframe& frame) {
  thread_local std::string in;  // one buffer a thread, not an allocation a call
  in.clear();
  put_descriptors(in, frame);
  put<uint64_t>(in, frame.surfaces.size());
  for (const auto& surface : frame.surfaces) {
    if (surface->content == 0) return 0;
    put<uint64_t>(in, surface->content);
  }
  const uint64_t digest = hash_bytes(in.data(), in.size());
  return digest != 0 ? digest : 1;
}

std::optional<MemoKey> match_key(uint64_t cur, uint64_t prev, const AnalysisOptions& options) {
  if (cur == 0 || prev == 0) return std::nullopt;
  std::string in;
  put<uint64_t>(in, cur);
  put<uint64_t>(in, prev);
  for (double v :
       {options.alpha, options.sigma, options.epsilon, options.size_tolerance, options.tolerance})
    put<double>(in, v);
  return memo_key_of(in);
}

}  // namespace meshlog
