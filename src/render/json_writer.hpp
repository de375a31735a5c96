// JsonWriter: a minimal streaming JSON writer (objects, arrays, strings, numbers, null) into a
// string. Commas and escaping are its business; structure is the caller's.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshlog {

class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  JsonWriter& key(std::string_view k);  // inside an object, before each value
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  void value(double d);  // non-finite numbers are written as null
  // d · 2^exponent, also past the range of a double (17 significant digits, correctly rounded,
  // there: JSON numbers have no range). Non-finite d is written as null.
  void value(double d, int exponent);
  void value(int64_t i);
  void value(uint64_t u);
  void value(int i) { value(int64_t(i)); }
  void value(uint32_t u) { value(uint64_t(u)); }
  void value(bool b);
  void null();
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace meshlog
