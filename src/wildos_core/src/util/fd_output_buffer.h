// A stream buffer that writes to a POSIX file descriptor and remembers the first
// write error (errno), so that a full disk is seen at the write that hit it and
// the caller can fsync the very descriptor it wrote (std::ofstream offers neither).
#pragma once

#include <unistd.h>

#include <cerrno>
#include <streambuf>
#include <vector>

namespace wildos {
namespace detail {

class FdOutputBuffer : public std::streambuf {
 public:
  explicit FdOutputBuffer(int fd, size_t size = 1 << 16) : fd_(fd), buffer_(size) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }  // 0, or the errno of the first failed write

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  // Writes the buffered bytes; write(2) may write fewer than asked.
  bool drain() {
    if (error_) return false;
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, static_cast<size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      if (n == 0) {  // no progress and no reason: do not spin
        error_ = EIO;
        return false;
      }
      p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }

  int fd_;
  int error_ = 0;
  std::vector<char> buffer_;
};

}  // namespace detail
}  // namespace wildos
