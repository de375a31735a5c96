// Builders for the model files the io tests read: every fixture is written by code from a shape
// whose truth is known, so a test can compare what a reader returns with what was written.
#pragma once

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog::test {

// An axis-aligned box from (0,0,0) to (1,2,3): distinct extents so swapped axes would show.
// Quads are wound outwards; corner i has x = i&1, y = 2*(i>>1&1), z = 3*(i>>2).
struct Cube {
  std::vector<Vec3> corners;
  std::vector<std::array<uint32_t, 4>> quads;
};

inline Cube box_cube() {
  Cube c;
  for (uint32_t i = 0; i < 8; ++i)
    c.corners.emplace_back(i & 1, 2.0 * (i >> 1 & 1), 3.0 * (i >> 2));
  c.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return c;
}

// The triangles a reader must make of the cube's quads by fanning from each quad's first corner.
inline std::vector<std::array<uint32_t, 3>> fan_triangles(const Cube& c) {
  std::vector<std::array<uint32_t, 3>> t;
  for (const auto& q : c.quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

inline std::vector<std::array<Vec3, 3>> cube_facets(const Cube& c) {
  std::vector<std::array<Vec3, 3>> facets;
  for (const auto& t : fan_triangles(c)) {
    facets.push_back({c.corners[t[0]], c.corners[t[1]], c.corners[t[2]]});
  }
  return facets;
}

// Appends `v` in little- or big-endian byte order.
template <typename T>
void put(std::string& out, T v, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  if (big_endian == (std::endian::native == std::endian::little)) {
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(bytes, sizeof(T));
}

// A binary STL: `header` is padded to 80 bytes; the facet count written is `count_override`
// when given (to fake a mismatch), else the true count.
inline std::string binary_stl(const std::vector<std::array<Vec3, 3>>& facets,
                              std::string header = "binary stl from meshlog tests",
                              int64_t count_override = -1) {
  header.resize(80, ' ');
  std::string out = header;
  put<uint32_t>(out, count_override >= 0 ? static_cast<uint32_t>(count_override)
                                         : static_cast<uint32_t>(facets.size()));
  for (const auto& f : facets) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.0f);  // normal
    for (const Vec3& v : f) {
      for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(v[k]));
    }
    put<uint16_t>(out, 0);
  }
  return out;
}

inline std::string ascii_stl_solid(const std::string& name,
                                   const std::vector<std::array<Vec3, 3>>& facets) {
  std::string out = "solid " + name + "\n";
  for (const auto& f : facets) {
    out += "  facet normal 0 0 1\n    outer loop\n";
    for (const Vec3& v : f) out += fmt::format("      vertex {} {} {}\n", v.x(), v.y(), v.z());
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid " + name + "\n";
  return out;
}

inline std::string cube_obj(const Cube& c) {
  std::string out = "# box cube\n";
  for (const Vec3& v : c.corners) out += fmt::format("v {} {} {}\n", v.x(), v.y(), v.z());
  for (const auto& q : c.quads) {
    out += fmt::format("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  }
  return out;
}

inline std::string cube_off(const Cube& c) {
  std::string out = fmt::format("OFF\n# box cube\n{} {} 0\n", c.corners.size(), c.quads.size());
  for (const Vec3& v : c.corners) out += fmt::format("{} {} {}\n", v.x(), v.y(), v.z());
  for (const auto& q : c.quads) out += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  return out;
}

// Writes values either as ascii words or as binary in one byte order, so one description of a
// file produces all three encodings.
struct PlyWriter {
  std::string encoding;  // "ascii", "binary_little_endian", "binary_big_endian"
  std::string out;

  template <typename T>
  void value(T v) {
    if (encoding == "ascii") {
      out += fmt::format("{} ", +v);  // + prints uchar as a number
    } else {
      put<T>(out, v, encoding == "binary_big_endian");
    }
  }
  void end_record() {
    if (encoding == "ascii") out += "\n";
  }
};

// The box cube with everything a reader must skip around the geometry: an element before the
// vertices holding a list (one record with an empty list), x/y/z of three different types
// interleaved with other properties, a float list before the face indices and a scalar after,
// and a trailing element.
inline std::string cube_ply(const std::string& encoding) {
  Cube cube = box_cube();
  PlyWriter w{encoding, {}};
  w.out = fmt::format(
      "ply\nformat {} 1.0\ncomment made by meshlog tests\n"
      "element info 2\nproperty list uchar int tags\n"
      "element vertex 8\nproperty double x\nproperty float nx\nproperty float32 y\n"
      "property short z\nproperty uchar red\n"
      "element face 6\nproperty list uchar float texcoord\n"
      "property list uint int vertex_indices\nproperty uint8 flags\n"
      "element edge 1\nproperty int vertex1\nproperty int32 vertex2\nend_header\n",
      encoding);
  w.value<uint8_t>(3);
  for (int32_t t : {7, 8, 9}) w.value(t);
  w.end_record();
  w.value<uint8_t>(0);
  w.end_record();
  for (const Vec3& v : cube.corners) {
    w.value<double>(v.x());
    w.value<float>(0.5f);
    w.value<float>(static_cast<float>(v.y()));
    w.value<int16_t>(static_cast<int16_t>(v.z()));
    w.value<uint8_t>(200);
    w.end_record();
  }
  for (const auto& q : cube.quads) {
    w.value<uint8_t>(8);
    for (int k = 0; k < 8; ++k) w.value<float>(0.25f * k);
    w.value<uint32_t>(4);
    for (uint32_t i : q) w.value<int32_t>(static_cast<int32_t>(i));
    w.value<uint8_t>(7);
    w.end_record();
  }
  w.value<int32_t>(0);
  w.value<int32_t>(1);
  w.end_record();
  return w.out;
}

inline std::string base64(std::string_view bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t n = uint8_t(bytes[i]) << 16 | uint8_t(bytes[i + 1]) << 8 | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += alphabet[n >> s & 63];
  }
  if (i + 1 == bytes.size()) {
    uint32_t n = uint8_t(bytes[i]) << 16;
    out += alphabet[n >> 18 & 63];
    out += alphabet[n >> 12 & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    uint32_t n = uint8_t(bytes[i]) << 16 | uint8_t(bytes[i + 1]) << 8;
    out += alphabet[n >> 18 & 63];
    out += alphabet[n >> 12 & 63];
    out += alphabet[n >> 6 & 63];
    out += '=';
  }
  return out;
}

// One triangle (0,0,0) (1,0,0) (0,1,0) as float positions, then uint16 indices 0 1 2.
inline std::string triangle_buffer() {
  std::string bin;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put<float>(bin, v);
  for (uint16_t i : {0, 1, 2}) put<uint16_t>(bin, i);
  return bin;  // 42 bytes
}

// A glTF 2.0 scene: node "root" (scale 2, then translate z by 100) has children "left" and
// "right" that both draw mesh 0, at x -10 and +10. The instanced mesh must appear twice, each
// copy under root * child.
inline std::string instanced_gltf(const std::string& buffer_uri) {
  return fmt::format(R"({{
  "asset": {{"version": "2.0"}},
  "scene": 0,
  "scenes": [{{"nodes": [0]}}],
  "nodes": [
    {{"name": "root", "translation": [0, 0, 100], "scale": [2, 2, 2], "children": [1, 2]}},
    {{"name": "left", "mesh": 0, "translation": [-10, 0, 0]}},
    {{"name": "right", "mesh": 0, "translation": [10, 0, 0]}}
  ],
  "meshes": [{{"name": "tri", "primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
  "buffers": [{{"byteLength": 42, "uri": "{}"}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": 36}},
    {{"buffer": 0, "byteOffset": 36, "byteLength": 6}}
  ],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
      "min": [0, 0, 0], "max": [1, 1, 0]}},
    {{"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}}
  ]
}})",
                     buffer_uri);
}

}  // namespace meshlog::test

namespace meshlog::test {

// A COLLADA 1.4.1 document with one node "tri" drawing one triangle (0,0,0) (1,0,0) (0,1,0).
// `count` is the float_array's count attribute and `p` the index list, so the hostile variants
// of issue 11 are one argument away from a valid file.
inline std::string triangle_collada(const std::string& count = "9",
                                    const std::string& p = "0 1 2") {
  return fmt::format(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="mesh0" name="mesh0">
      <mesh>
        <source id="mesh0-pos">
          <float_array id="mesh0-pos-array" count="{}">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#mesh0-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="mesh0-vtx"><input semantic="POSITION" source="#mesh0-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#mesh0-vtx" offset="0"/><p>{}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="tri" name="tri"><instance_geometry url="#mesh0"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)",
                     count, p);
}

// A GLB container (glTF 2.0 binary): the 12-byte header, then a JSON chunk whose length field is
// `json_length` (the true length when 0) and the JSON itself, padded to 4 bytes.
inline std::string glb(std::string json, uint32_t json_length = 0) {
  while (json.size() % 4) json += ' ';
  std::string out = "glTF";
  put<uint32_t>(out, 2);
  put<uint32_t>(out, uint32_t(12 + 8 + json.size()));
  put<uint32_t>(out, json_length ? json_length : uint32_t(json.size()));
  put<uint32_t>(out, 0x4E4F534A);  // "JSON"
  return out + json;
}

}  // namespace meshlog::test
