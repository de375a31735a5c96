#include <catch2/catch.hpp>
#include <limits>

#include "render/json_writer.hpp"

using namespace meshlog;

TEST_CASE("JsonWriter: nested containers get commas in the right places", "[render]") {
  JsonWriter w;
  w.begin_object();
  w.key("a").value(1);
  w.key("b").begin_array();
  w.value("x");
  w.null();
  w.begin_array();
  w.end_array();
  w.end_array();
  w.key("c").value(true);
  w.end_object();
  CHECK(w.str() == R"({"a": 1, "b": ["x", null, []], "c": true})");
}

TEST_CASE("JsonWriter: strings are escaped and invalid UTF-8 replaced", "[render]") {
  JsonWriter w;
  w.value(std::string_view("q\"b\\n\nt\t\x01 \xc3\xa9 \xff"));
  // A Latin-1 byte in a part name must not make the whole document invalid JSON.
  CHECK(w.str() == "\"q\\\"b\\\\n\\nt\\t\\u0001 \xc3\xa9 \\ufffd\"");
}

TEST_CASE("JsonWriter: non-finite numbers become null, doubles round-trip", "[render]") {
  JsonWriter w;
  w.begin_array();
  w.value(std::numeric_limits<double>::quiet_NaN());
  w.value(0.1);
  w.value(uint64_t(12345678901234));
  w.end_array();
  CHECK(w.str() == "[null, 0.1, 12345678901234]");
}

TEST_CASE("JsonWriter: a number stored in a unit of 2^exponent is written in the file's units",
          "[render]") {
  JsonWriter w;
  w.begin_array();
  w.value(1.5, 10);     // 1536, in range: the shortest form of the double
  w.value(1.5, 2000);   // past the range of a double: JSON numbers have none
  w.value(1.0, -1100);  // under the smallest subnormal
  w.value(0.0, 5000);
  w.end_array();
  CHECK(w.str() == "[1536, 1.7221960429113818e+602, 7.3621518290228627e-332, 0]");
}
