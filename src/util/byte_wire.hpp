// byte_wire: the little pieces of a length-prefixed binary record, written in native byte order
// and read back with every count checked against the bytes that are left (mesh_wire,
// keyframe_wire, comparison_memo).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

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

// The doubles of an Eigen vector or matrix, in storage (column-major) order.
template <typename Derived>
void put_doubles(std::string& out, const Eigen::PlainObjectBase<Derived>& m) {
  static_assert(std::is_same_v<typename Derived::Scalar, double>);
  out.append(reinterpret_cast<const char*>(m.data()), size_t(m.size()) * sizeof(double));
}

// A run of trivially copyable elements, count first.
template <typename T>
void put_array(std::string& out, const std::vector<T>& v) {
  put<uint64_t>(out, v.size());
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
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
  // The bytes of a put_array run of elements of `element_bytes` each, not copied.
  std::string_view array_bytes(size_t element_bytes) {
    const uint64_t n = count(element_bytes);
    const std::string_view bytes = in.substr(0, n * element_bytes);
    in.remove_prefix(n * element_bytes);
    return bytes;
  }
  // The counterpart of put_array.
  template <typename T>
  std::vector<T> array() {
    const uint64_t n = count(sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), in.data(), n * sizeof(T));
    in.remove_prefix(n * sizeof(T));
    return v;
  }
};

// A ByteReader of numbers that notes any it refuses: NaN always, infinity unless allowed.
struct NumberReader : ByteReader {
  bool allow_infinity = false;
  bool numbers_ok = true;  // no number refused so far

  double number() {
    const double v = get<double>();
    numbers_ok = numbers_ok && !std::isnan(v) && (allow_infinity || std::isfinite(v));
    return v;
  }
  // The counterpart of put_doubles.
  template <typename Matrix>
  Matrix doubles() {
    Matrix m;
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = number();
    return m;
  }
};

}  // namespace meshlog
