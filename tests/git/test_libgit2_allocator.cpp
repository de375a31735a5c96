#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "git/libgit2_allocator.hpp"

namespace meshlog {
namespace {

TEST_CASE("libgit2_allocator: strings are copied as libgit2 asks", "[git]") {
  git_allocator& a = *libgit2_allocator();
  char* all = a.gstrdup("model.obj", __FILE__, __LINE__);
  char* at_most = a.gstrndup("model.obj", 5, __FILE__, __LINE__);
  char* shorter = a.gstrndup("obj", 5, __FILE__, __LINE__);  // stops at the NUL
  char* exactly = a.gsubstrdup("model.obj", 5, __FILE__, __LINE__);
  CHECK(std::string(all) == "model.obj");
  CHECK(std::string(at_most) == "model");
  CHECK(std::string(shorter) == "obj");
  CHECK(std::string(exactly) == "model");
  for (char* s : {all, at_most, shorter, exactly}) a.gfree(s);
}

TEST_CASE("libgit2_allocator: sizes that overflow are refused, not wrapped", "[git]") {
  git_allocator& a = *libgit2_allocator();
  CHECK(a.gmallocarray(SIZE_MAX / 2, 3, __FILE__, __LINE__) == nullptr);
  CHECK(a.greallocarray(nullptr, SIZE_MAX / 2, 3, __FILE__, __LINE__) == nullptr);
  CHECK(a.gcalloc(SIZE_MAX / 2, 3, __FILE__, __LINE__) == nullptr);
  CHECK(a.gsubstrdup("x", SIZE_MAX, __FILE__, __LINE__) == nullptr);
}

TEST_CASE("libgit2_allocator: blocks grow with their bytes, calloc's are zero", "[git]") {
  git_allocator& a = *libgit2_allocator();
  constexpr size_t kBig = size_t{8} << 20;
  char* p = static_cast<char*>(a.gmalloc(6, __FILE__, __LINE__));
  REQUIRE(p != nullptr);
  std::memcpy(p, "blob!", 6);
  p = static_cast<char*>(a.grealloc(p, kBig, __FILE__, __LINE__));
  REQUIRE(p != nullptr);
  CHECK(std::string(p) == "blob!");
  a.gfree(p);
  auto* zero = static_cast<unsigned char*>(a.gcalloc(kBig / 8, 8, __FILE__, __LINE__));
  REQUIRE(zero != nullptr);
  CHECK(zero[0] == 0);
  CHECK(zero[kBig - 1] == 0);
  std::free(zero);  // free() takes what it allocates
}

}  // namespace
}  // namespace meshlog
