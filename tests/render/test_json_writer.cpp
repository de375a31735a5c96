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
