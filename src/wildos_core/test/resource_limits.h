// Process limits for fault-injection tests, restored when the scope ends.
//   FileSizeLimit: writes past N bytes fail with EFBIG, as writes do on a full disk.
//   AddressSpaceLimit: a runaway allocation throws std::bad_alloc instead of
//   waking the OOM killer on a shared machine.
#pragma once

#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

namespace wildos {
namespace test {

class ScopedLimit {
 public:
  ScopedLimit(int resource, rlim_t soft) : resource_(resource) {
    getrlimit(resource_, &old_);
    rlimit lowered = old_;
    lowered.rlim_cur = soft;
    ok_ = setrlimit(resource_, &lowered) == 0;
  }
  ~ScopedLimit() { setrlimit(resource_, &old_); }
  ScopedLimit(const ScopedLimit&) = delete;
  ScopedLimit& operator=(const ScopedLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  int resource_;
  rlimit old_{};
  bool ok_ = false;
};

class FileSizeLimit : public ScopedLimit {
 public:
  // SIGXFSZ would kill the process; ignored, the write returns EFBIG instead.
  explicit FileSizeLimit(rlim_t bytes)
      : ScopedLimit(RLIMIT_FSIZE, bytes), old_handler_(std::signal(SIGXFSZ, SIG_IGN)) {}
  ~FileSizeLimit() { std::signal(SIGXFSZ, old_handler_); }

 private:
  void (*old_handler_)(int);
};

// The process's current virtual size plus `headroom` bytes.
inline rlim_t addressSpaceNow(rlim_t headroom) {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  statm >> pages;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + headroom;
}

class AddressSpaceLimit : public ScopedLimit {
 public:
  explicit AddressSpaceLimit(rlim_t headroom) : ScopedLimit(RLIMIT_AS, addressSpaceNow(headroom)) {}
};

}  // namespace test
}  // namespace wildos
