// Lowers the process's file size limit for one scope: writes past it fail with
// EFBIG, exactly as they fail with ENOSPC on a full disk.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace wildos_octomap {
namespace test {

class FileSizeLimit {
 public:
  // SIGXFSZ would kill the process; ignored, the write returns EFBIG instead.
  explicit FileSizeLimit(rlim_t bytes) : old_handler_(std::signal(SIGXFSZ, SIG_IGN)) {
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit lowered = old_;
    lowered.rlim_cur = bytes;
    ok_ = setrlimit(RLIMIT_FSIZE, &lowered) == 0;
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  rlimit old_{};
  void (*old_handler_)(int);
  bool ok_ = false;
};

}  // namespace test
}  // namespace wildos_octomap
