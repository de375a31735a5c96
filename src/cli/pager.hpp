// Pager: send stdout through the user's pager the way git does, while the object lives.
#pragma once

#include <string>

namespace meshlog {

// The pager command git would choose: GIT_PAGER, then core.pager (passed in, empty when unset),
// then PAGER, then "less". "" or "cat" means no pager.
std::string choose_pager(const std::string& core_pager);

class Pager {
 public:
  // Starts `command` with `sh -c` and points stdout at it, only when stdout is a terminal and the
  // command is not empty or "cat". Sets LESS=FRX and LV=-c when unset, as git does.
  explicit Pager(const std::string& command);
  ~Pager();  // flushes stdout, closes the pipe and waits for the pager to quit
  Pager(const Pager&) = delete;
  Pager& operator=(const Pager&) = delete;
  bool active() const { return pid_ > 0; }

 private:
  int pid_ = -1;
  int saved_stdout_ = -1;
};

}  // namespace meshlog
