// bench-loaders: native readers against Assimp on the same bytes.
//
//   bench-loaders            generates a 1.5M-triangle height field and writes it in memory as
//                            OBJ, binary STL, ASCII STL and binary PLY
//   bench-loaders FILE...    loads the given files instead (the extension picks the reader)
//
// Prints per file: size, native load time (best of two), the native reader's peak memory beyond
// the bytes already held (peak RSS growth, measured with /proc/self/clear_refs + VmHWM after
// malloc_trim), the same for Assimp with the fallback's post-processing, and the speed ratio.
#include <fmt/format.h>
#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "io/load_mesh.hpp"
#include "io/read_assimp.hpp"

namespace {

using meshlog::LoadResult;

// Reads "Vm<field>:  N kB" from /proc/self/status, in bytes.
size_t status_bytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  size_t len = std::strlen(field);
  while (std::getline(in, line)) {
    if (line.compare(0, len, field) == 0) return std::stoull(line.substr(len + 1)) * 1024;
  }
  return 0;
}

struct Run {
  double ms = 0;          // wall
  double cpu_ms = 0;      // this thread's CPU time: the figure to compare on a shared, busy machine
  size_t peak_extra = 0;  // bytes
  size_t triangles = 0;
  std::string error;
};

// Times `load` and measures how far RSS rose above where it started while it ran.
Run measure(const std::function<LoadResult()>& load) {
  malloc_trim(0);  // hand freed pages back so the baseline is what is really in use
  { std::ofstream("/proc/self/clear_refs") << "5"; }  // reset VmHWM to the current RSS
  size_t before = status_bytes("VmRSS:");
  timespec cpu_start, cpu_stop;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu_start);
  auto start = std::chrono::steady_clock::now();
  LoadResult r = load();
  auto stop = std::chrono::steady_clock::now();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu_stop);
  Run run;
  run.ms = std::chrono::duration<double, std::milli>(stop - start).count();
  run.cpu_ms =
      (cpu_stop.tv_sec - cpu_start.tv_sec) * 1e3 + (cpu_stop.tv_nsec - cpu_start.tv_nsec) / 1e6;
  size_t peak = status_bytes("VmHWM:");
  run.peak_extra = peak > before ? peak - before : 0;
  run.triangles = r.mesh.triangles.size();
  run.error = r.error;
  return run;
}

struct Model {
  std::string name;
  std::string bytes;
};

// A height field of n x n vertices: 2 (n-1)^2 triangles, coordinates with full decimals so the
// number parsers do real work.
struct Grid {
  int n;
  double x(int i) const { return i * 0.013; }
  double y(int j) const { return j * 0.017; }
  double z(int i, int j) const { return 0.3 * std::sin(i * 0.05) * std::cos(j * 0.07); }
  template <typename F>
  void for_each_triangle(F f) const {
    for (int j = 0; j + 1 < n; ++j) {
      for (int i = 0; i + 1 < n; ++i) {
        int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
        f(a, b, d);
        f(a, d, c);
      }
    }
  }
  int vertex_i(int v) const { return v % n; }
  int vertex_j(int v) const { return v / n; }
};

std::string make_obj(const Grid& g) {
  std::string out = "# bench height field\no field\n";
  auto it = std::back_inserter(out);
  for (int j = 0; j < g.n; ++j) {
    for (int i = 0; i < g.n; ++i)
      fmt::format_to(it, "v {:.6f} {:.6f} {:.6f}\n", g.x(i), g.y(j), g.z(i, j));
  }
  g.for_each_triangle(
      [&](int a, int b, int c) { fmt::format_to(it, "f {} {} {}\n", a + 1, b + 1, c + 1); });
  return out;
}

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);  // the bench runs little-endian
}

std::string make_binary_stl(const Grid& g) {
  std::string out = "solid bench (a binary STL whose header starts with solid)";
  out.resize(80, ' ');
  put<uint32_t>(out, static_cast<uint32_t>(2 * (g.n - 1) * (g.n - 1)));
  g.for_each_triangle([&](int a, int b, int c) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.f);
    for (int v : {a, b, c}) {
      int i = g.vertex_i(v), j = g.vertex_j(v);
      put<float>(out, static_cast<float>(g.x(i)));
      put<float>(out, static_cast<float>(g.y(j)));
      put<float>(out, static_cast<float>(g.z(i, j)));
    }
    put<uint16_t>(out, 0);
  });
  return out;
}

std::string make_ascii_stl(const Grid& g) {
  std::string out = "solid field\n";
  auto it = std::back_inserter(out);
  g.for_each_triangle([&](int a, int b, int c) {
    out += "facet normal 0 0 1\n outer loop\n";
    for (int v : {a, b, c}) {
      int i = g.vertex_i(v), j = g.vertex_j(v);
      fmt::format_to(it, "  vertex {:.5f} {:.5f} {:.5f}\n", g.x(i), g.y(j), g.z(i, j));
    }
    out += " endloop\nendfacet\n";
  });
  out += "endsolid field\n";
  return out;
}

std::string make_binary_ply(const Grid& g) {
  size_t triangles = 2 * size_t(g.n - 1) * (g.n - 1);
  std::string out = fmt::format(
      "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\n"
      "property float y\nproperty float z\nelement face {}\n"
      "property list uchar int vertex_indices\nend_header\n",
      g.n * g.n, triangles);
  for (int j = 0; j < g.n; ++j) {
    for (int i = 0; i < g.n; ++i) {
      put<float>(out, static_cast<float>(g.x(i)));
      put<float>(out, static_cast<float>(g.y(j)));
      put<float>(out, static_cast<float>(g.z(i, j)));
    }
  }
  g.for_each_triangle([&](int a, int b, int c) {
    put<uint8_t>(out, 3);
    for (int v : {a, b, c}) put<int32_t>(out, v);
  });
  return out;
}

std::string extension_of(const std::string& name) {
  size_t dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

void bench(const Model& m) {
  const double mb = 1024.0 * 1024.0;
  std::string_view bytes = m.bytes;
  Run native = measure([&] { return meshlog::load_mesh(bytes, m.name); });
  Run again = measure([&] { return meshlog::load_mesh(bytes, m.name); });
  native.ms = std::min(native.ms, again.ms);
  native.cpu_ms = std::min(native.cpu_ms, again.cpu_ms);
  std::string ext = extension_of(m.name);
  Run assimp = measure([&] { return meshlog::read_assimp(bytes, ext); });
  if (!native.error.empty()) fmt::print("  {}: native error: {}\n", m.name, native.error);
  if (!assimp.error.empty()) fmt::print("  {}: assimp error: {}\n", m.name, assimp.error);
  fmt::print(
      "{:<16} {:>7.1f} {:>9} {:>6.0f} {:>7.0f} {:>8.0f} {:>6.2f}x {:>7.0f} {:>8.0f} {:>8.0f} "
      "{:>6.1f}x\n",
      m.name, bytes.size() / mb, native.triangles, native.cpu_ms, native.ms, native.peak_extra / mb,
      native.peak_extra / double(bytes.size()), assimp.cpu_ms, assimp.ms, assimp.peak_extra / mb,
      assimp.cpu_ms / native.cpu_ms);
  std::fflush(stdout);
}

void print_header() {
  fmt::print("{:<16} {:>7} {:>9} | {:^32} | {:^26} |\n", "", "", "", "native", "assimp");
  fmt::print("{:<16} {:>7} {:>9} {:>6} {:>7} {:>8} {:>7} {:>7} {:>8} {:>8} {:>7}\n", "file",
             "size MB", "triangles", "cpu ms", "wall ms", "peak MB", "peak/sz", "cpu ms", "wall ms",
             "peak MB", "speedup");
}

}  // namespace

int main(int argc, char** argv) {
  print_header();
  if (argc > 1) {
    for (int a = 1; a < argc; ++a) {
      std::ifstream in(argv[a], std::ios::binary);
      if (!in) {
        fmt::print(stderr, "error: cannot read {}\n", argv[a]);
        return 1;
      }
      std::ostringstream s;
      s << in.rdbuf();
      bench({argv[a], s.str()});
    }
    return 0;
  }
  Grid grid{867};  // 2 * 866^2 = 1,499,912 triangles
  // One model at a time, so only one copy of the bytes is held while measuring.
  bench({"field.obj", make_obj(grid)});
  bench({"field-bin.stl", make_binary_stl(grid)});
  bench({"field-ascii.stl", make_ascii_stl(grid)});
  bench({"field.ply", make_binary_ply(grid)});
  fmt::print(
      "peak = RSS growth during the load beyond the file bytes (the Mesh included); "
      "speedup = assimp cpu ms / native cpu ms (native: best of two runs)\n");
  return 0;
}
