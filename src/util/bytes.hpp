// Bytes: an immutable run of bytes and what keeps them alive, a std::string of its own or a buffer
// a library allocated (a libgit2 blob), so that bytes read by a library are used where they lie
// instead of being copied (a 76 MB blob held twice while it is copied).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

namespace meshlog {

class Bytes {
 public:
  Bytes() = default;
  Bytes(std::string bytes) : own_(std::move(bytes)) {}  // implicit: a string is the common case
  // `view` lies in memory that `owner` keeps alive.
  Bytes(std::shared_ptr<const void> owner, std::string_view view)
      : owner_(std::move(owner)), view_(view) {}
  // ... and `damaged`, which `owner` keeps alive too, says whether they were lost while they were
  // read (a mapped file that shrank: util/mapped_file).
  Bytes(std::shared_ptr<const void> owner, std::string_view view, const std::atomic<bool>* damaged)
      : owner_(owner), view_(view), damaged_(std::move(owner), damaged) {}

  std::string_view view() const { return owner_ ? view_ : std::string_view(own_); }
  // What keeps the bytes alive when they are not this object's own string (null when they are).
  const std::shared_ptr<const void>& owner() const { return owner_; }
  operator std::string_view() const { return view(); }
  size_t size() const { return view().size(); }
  bool empty() const { return view().empty(); }
  // The bytes as a string: moved out when they are this object's own, copied otherwise.
  std::string take() && { return owner_ ? std::string(view_) : std::move(own_); }
  // Whether some of the bytes were lost while they were read: those read as zeros.
  bool damaged() const { return damaged_ && damaged_->load(); }
  friend bool operator==(const Bytes& a, std::string_view b) { return a.view() == b; }

 private:
  std::string own_;
  std::shared_ptr<const void> owner_;
  std::string_view view_;
  std::shared_ptr<const std::atomic<bool>> damaged_;  // shares owner_'s count
};

}  // namespace meshlog
