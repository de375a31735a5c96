// Based on: git's config.c (git_config_from_parameters, git_config_parse_parameter) and quote.c
// (sq_quote / sq_dequote), which write and read GIT_CONFIG_PARAMETERS.
#include "git/command_line_config.hpp"

#include <charconv>
#include <cstdlib>
#include <string>

namespace meshlog {
namespace {

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

// One single-quoted word at `at`: 'abc', with '\'' for a quote inside. Advances `at`.
std::optional<std::string> quoted(std::string_view text, size_t& at) {
  if (at >= text.size() || text[at] != '\'') return std::nullopt;
  std::string out;
  ++at;
  while (true) {
    size_t close = text.find('\'', at);
    if (close == std::string_view::npos) return std::nullopt;
    out.append(text.substr(at, close - at));
    at = close + 1;
    if (text.substr(at, 3) != "\\''") return out;
    out += '\'';
    at += 3;
  }
}

}  // namespace

std::optional<std::vector<std::pair<std::string, std::string>>> parse_config_parameters(
    std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t at = 0;
  while (true) {
    while (at < text.size() && text[at] == ' ') ++at;
    if (at == text.size()) return out;
    std::optional<std::string> word = quoted(text, at);
    if (!word) return std::nullopt;
    if (at < text.size() && text[at] == '=') {  // 'key'='value'
      ++at;
      std::optional<std::string> value = quoted(text, at);
      if (!value) return std::nullopt;
      out.emplace_back(lowercase(*word), *value);
    } else if (size_t eq = word->find('='); eq != std::string::npos) {  // 'key=value'
      out.emplace_back(lowercase(word->substr(0, eq)), word->substr(eq + 1));
    } else {
      out.emplace_back(lowercase(*word), "true");
    }
  }
}

std::optional<std::string> command_line_config(std::string_view key) {
  std::string want = lowercase(key);
  std::optional<std::string> found;
  if (const char* params = std::getenv("GIT_CONFIG_PARAMETERS")) {
    if (auto entries = parse_config_parameters(params))
      for (const auto& [k, v] : *entries)
        if (k == want) found = v;
  }
  if (const char* count_text = std::getenv("GIT_CONFIG_COUNT")) {
    std::string_view c(count_text);
    unsigned count = 0;
    auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), count);
    if (ec == std::errc() && end == c.data() + c.size()) {
      for (unsigned i = 0; i < count && i < 100000; ++i) {
        const char* k = std::getenv(("GIT_CONFIG_KEY_" + std::to_string(i)).c_str());
        const char* v = std::getenv(("GIT_CONFIG_VALUE_" + std::to_string(i)).c_str());
        if (k && v && lowercase(k) == want) found = v;
      }
    }
  }
  return found;
}

}  // namespace meshlog
