// byte_wire: the little pieces of a length-prefixed binary record, written in native byte order
// and read back with every count checked against the bytes that are left (mesh_wire,
// keyframe_wire).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace meshlog {

template <typename T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

inline void put_string(std::string& out, std::string_view s) {
  put<uint32_t>(out, uint32_t(s.size()));
  out += s;
}

// Reads from the front of `in`; every read fails (and stays failed) past the end.
struct ByteReader {
  std::string_view in;
  bool ok = true;

  template <typename T>
  T get() {
    T v{};
    if (!ok || in.size() < sizeof(T)) {
      ok = false;
      return v;
    }
    std::memcpy(&v, in.data(), sizeof(T));
    in.remove_prefix(sizeof(T));
    return v;
  }
  // A count of elements of `element_bytes` each that must fit in what is left.
  uint64_t count(size_t element_bytes) {
    uint64_t n = get<uint64_t>();
    if (!ok || n > in.size() / element_bytes) ok = false;
    return ok ? n : 0;
  }
  std::string string() {
    uint32_t n = get<uint32_t>();
    if (!ok || n > in.size()) {
      ok = false;
      return {};
    }
    std::string s(in.substr(0, n));
    in.remove_prefix(n);
    return s;
  }
};

}  // namespace meshlog
