#include "util/bytes.hpp"

#include <catch2/catch.hpp>
#include <memory>

namespace meshlog {
namespace {

TEST_CASE("Bytes: a string's bytes move in and out without a copy", "[util]") {
  std::string text(1000, 'x');
  const char* where = text.data();
  Bytes bytes(std::move(text));
  CHECK(bytes.view().data() == where);
  Bytes moved = std::move(bytes);  // also for short strings, whose bytes move with them
  CHECK(moved.size() == 1000);
  const std::string back = std::move(moved).take();
  CHECK(back.data() == where);
  Bytes small(std::string("ab"));
  Bytes small_moved = std::move(small);
  CHECK(small_moved == "ab");
}

TEST_CASE("Bytes: a buffer another owner keeps alive is used where it lies", "[util]") {
  auto owner = std::make_shared<std::string>("model bytes");
  std::weak_ptr<std::string> watch = owner;
  Bytes bytes(owner, std::string_view(*owner).substr(6));
  owner.reset();
  CHECK(bytes == "bytes");     // still alive: the Bytes holds it
  CHECK(std::string(Bytes(bytes)).size() == 5);
  CHECK(std::move(bytes).take() == "bytes");  // copied out, as it is not the Bytes' own
  bytes = Bytes();
  CHECK(watch.expired());
}

}  // namespace
}  // namespace meshlog
