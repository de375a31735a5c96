// read_args: the one argument reader of every subcommand, driven by that subcommand's option
// table (the same table the completion test compares with the shell completions).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meshlog {

// One option of a subcommand.
struct Option {
  enum class Value { none, required, optional };
  std::string_view name;  // long form without "--" ("max-count"); empty for a short-only one
  char short_name = 0;    // 'n' for -n, or 0
  Value value = Value::none;
  bool negatable = false;  // --no-<name> too
  bool digits = false;     // git's -<n>: "-5" is this option with the value 5
};

// Table entries: `--name` (and `--no-name` when negatable, `-x` with a short name); `--name
// <value>`; `--name[=<value>]`; `-x` alone.
constexpr Option flag_option(std::string_view name, bool negatable = false, char short_name = 0) {
  return Option{name, short_name, Option::Value::none, negatable, false};
}
constexpr Option value_option(std::string_view name, char short_name = 0, bool digits = false) {
  return Option{name, short_name, Option::Value::required, false, digits};
}
constexpr Option optional_value_option(std::string_view name, bool negatable) {
  return Option{name, 0, Option::Value::optional, negatable, false};
}
constexpr Option short_option(char short_name, Option::Value value = Option::Value::none) {
  return Option{{}, short_name, value, false, false};
}

// One word of the command line, as the reader understood it.
struct Arg {
  const Option* option = nullptr;         // null for an operand
  bool negated = false;                   // given as --no-<name>
  std::string spelling;                   // the option as typed, for messages: "--max-count", "-n"
  std::optional<std::string_view> value;  // the option's value, when it has one
  std::string_view operand;               // the word itself, for an operand
  bool after_dashdash = false;            // an operand after `--`

  // Whether this is the option of that long name ("max-count"), or of that short name when it
  // has no long one ("h" for -h).
  bool is(std::string_view name) const;
  // The value as a number in [lo, hi] / as a non-negative integer. Throws a usage error naming
  // the option otherwise: "option '--alpha' expects a number in [0, 1], got 'x'".
  double number(double lo, double hi) const;
  uint64_t count() const;
  // The value, which must not be empty: "option '--part' needs a value".
  std::string_view text() const;
};

// Accepted spellings, for every subcommand alike (git's parse-options):
//   --name, and --no-name for a negatable option;
//   --name=value and --name value for an option with a required value, -xvalue and -x value for
//   its short form; --name=value only for an optional value (--color[=<when>]);
//   -<digits> for the option marked `digits` (-5 for -n 5);
//   `--` ends the options: every word after it is an operand; "-" and "" are operands.
// An unknown option or a missing value throws FatalError 129 ("error: unknown option '--x'").
class ArgReader {
 public:
  ArgReader(const std::vector<std::string>& args, std::span<const Option> options)
      : args_(args), options_(options) {}
  // The next word, nullopt after the last.
  std::optional<Arg> next();
  // Whether `--` came among the words read so far.
  bool saw_dashdash() const { return dashdash_; }

 private:
  const std::vector<std::string>& args_;
  std::span<const Option> options_;
  size_t at_ = 0;
  bool dashdash_ = false;
};

// `text` as a finite number, or nullopt (std::from_chars: no sign '+', no spaces).
std::optional<double> parse_number(std::string_view text);

// The words a shell completes for the options of a table, as the bash completion lists them:
// "--name" (or "--name=" when it takes a value) and "--no-name" for each negatable one.
std::vector<std::string> completion_words(std::span<const Option> options);

}  // namespace meshlog
