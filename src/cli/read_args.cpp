#include "cli/read_args.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

#include "util/errors.hpp"

namespace meshlog {

bool Arg::is(std::string_view name) const {
  if (!option) return false;
  if (!option->name.empty()) return option->name == name;
  return name.size() == 1 && name[0] == option->short_name;
}

std::optional<double> parse_number(std::string_view text) {
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

double Arg::number(double lo, double hi) const {
  std::string_view v = value.value_or("");
  std::optional<double> n = parse_number(v);
  if (n && *n >= lo && *n <= hi) return *n;
  if (std::isinf(hi))
    throw usage_error(fmt::format("option '{}' expects a number >= {}, got '{}'", spelling, lo, v));
  throw usage_error(
      fmt::format("option '{}' expects a number in [{}, {}], got '{}'", spelling, lo, hi, v));
}

uint64_t Arg::count() const {
  std::string_view v = value.value_or("");
  uint64_t n = 0;
  auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc() || end != v.data() + v.size() || v.empty())
    throw usage_error(
        fmt::format("option '{}' expects a non-negative integer, got '{}'", spelling, v));
  return n;
}

std::string_view Arg::text() const {
  if (!value || value->empty())
    throw usage_error(fmt::format("option '{}' needs a value", spelling));
  return *value;
}

std::optional<Arg> ArgReader::next() {
  if (at_ == args_.size()) return std::nullopt;
  std::string_view a = args_[at_++];
  Arg arg;
  if (!dashdash_ && a == "--") {
    dashdash_ = true;
    if (at_ == args_.size()) return std::nullopt;
    a = args_[at_++];
  }
  if (dashdash_ || a.size() < 2 || a[0] != '-') {
    arg.operand = a;
    arg.after_dashdash = dashdash_;
    return arg;
  }
  auto needs_value = [&](const Option& o) {
    if (at_ == args_.size())
      throw usage_error(fmt::format("option '{}' needs a value", arg.spelling));
    arg.option = &o;
    arg.value = std::string_view(args_[at_++]);
    return arg;
  };
  if (a.starts_with("--")) {
    std::string_view body = a.substr(2);
    size_t eq = body.find('=');
    std::string_view name = body.substr(0, eq);
    std::optional<std::string_view> value;
    if (eq != std::string_view::npos) value = body.substr(eq + 1);
    arg.spelling = fmt::format("--{}", name);
    for (const Option& o : options_) {
      if (o.name.empty()) continue;
      bool negated = o.negatable && name.starts_with("no-") && name.substr(3) == o.name;
      if (name != o.name && !negated) continue;
      if (negated || o.value == Option::Value::none) {
        if (value) throw usage_error(fmt::format("option '{}' takes no value", arg.spelling));
        arg.option = &o;
        arg.negated = negated;
        return arg;
      }
      if (!value && o.value == Option::Value::required) return needs_value(o);
      arg.option = &o;
      arg.value = value;
      return arg;
    }
    throw usage_error(fmt::format("unknown option '{}'", a));
  }
  arg.spelling = std::string(a.substr(0, 2));
  for (const Option& o : options_) {
    if (o.digits && std::isdigit(static_cast<unsigned char>(a[1]))) {
      arg.option = &o;
      arg.spelling = "-<n>";
      arg.value = a.substr(1);
      return arg;
    }
    if (o.short_name == 0 || o.short_name != a[1]) continue;
    if (o.value == Option::Value::none) {
      if (a.size() > 2) break;  // -qv: not bundled, as before
      arg.option = &o;
      return arg;
    }
    if (a.size() == 2) return needs_value(o);
    arg.option = &o;
    arg.value = a.substr(2);
    return arg;
  }
  throw usage_error(fmt::format("unknown option '{}'", a));
}

std::vector<std::string> completion_words(std::span<const Option> options) {
  std::vector<std::string> words;
  for (const Option& o : options) {
    if (o.name.empty()) continue;
    std::string name = fmt::format("--{}", o.name);
    if (o.value != Option::Value::required) words.push_back(name);
    if (o.value != Option::Value::none) words.push_back(name + "=");
    if (o.negatable) words.push_back(fmt::format("--no-{}", o.name));
  }
  return words;
}

}  // namespace meshlog
