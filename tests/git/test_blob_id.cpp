#include "git/blob_id.hpp"

#include <catch2/catch.hpp>

namespace meshlog {

TEST_CASE("blob_id: git hash-object's id of the bytes", "[git]") {
  // printf 'hello\n' | git hash-object --stdin; and the empty blob.
  CHECK(blob_id("hello\n") == "ce013625030ba8dba906f756967f9e9ca394464a");
  CHECK(blob_id("") == "e69de29bb2d1d6434b8b29ae775ad8c2e48c5391");
  CHECK(blob_id(std::string_view("a\0b", 3)) != blob_id("a"));
}

}  // namespace meshlog
