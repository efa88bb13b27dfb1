#include "wildos_core/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fd_output_buffer.h"

namespace wildos {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
  throw std::runtime_error("cannot save " + path + ": " + step + ": " + std::strerror(err));
}

bool isRegularFile(const std::string& path, struct stat* st = nullptr) {
  struct stat s {};
  if (::lstat(path.c_str(), &s) != 0) return false;
  if (st) *st = s;
  return S_ISREG(s.st_mode);
}

// The folder's entry for the renamed file reaches the disk only with the folder's fsync.
void syncFolder(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(path, "replaced, but cannot open its folder " + dir + " to sync it", errno);
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: the filesystem cannot
  const int err = errno;
  ::close(fd);
  if (!synced) fail(path, "replaced, but syncing its folder " + dir + " failed", err);
}

// <path>.bak becomes the file about to be replaced. A hard link costs no copy
// and no space; where links are not supported the file is copied (atomically).
void keepBackup(const std::string& path) {
  if (!isRegularFile(path)) return;  // nothing to keep (first save)
  const std::string bak = backupPath(path), bak_tmp = atomicTempPath(bak);
  ::unlink(bak_tmp.c_str());
  if (::link(path.c_str(), bak_tmp.c_str()) == 0) {
    if (::rename(bak_tmp.c_str(), bak.c_str()) != 0) {
      const int err = errno;
      ::unlink(bak_tmp.c_str());
      fail(path, "cannot keep the previous file as " + bak, err);
    }
    return;
  }
  if (errno != EPERM && errno != EXDEV && errno != EMLINK && errno != ENOTSUP &&
      errno != EOPNOTSUPP && errno != ENOSYS)
    fail(path, "cannot keep the previous file as " + bak, errno);
  std::ifstream old(path, std::ios::binary);
  if (!old) fail(path, "cannot read the previous file to keep it as " + bak, errno);
  writeFileAtomically(bak, [&](std::ostream& out) {
    char chunk[1 << 16];
    while (old.read(chunk, sizeof chunk) || old.gcount() > 0) out.write(chunk, old.gcount());
    if (old.bad()) fail(path, "cannot read the previous file to keep it as " + bak, EIO);
  });
}

}  // namespace

std::string atomicTempPath(const std::string& path) { return path + ".tmp"; }
std::string backupPath(const std::string& path) { return path + ".bak"; }

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write,
                         const AtomicWriteOptions& options) {
  const std::string tmp = atomicTempPath(path);
  struct stat st {};
  // Removed on failure below: never a device or a folder that happens to have the name.
  if (::lstat(tmp.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error("cannot save " + path + ": " + tmp + " exists and is not a file");
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) fail(path, "cannot create " + tmp, errno);
  try {
    struct stat old {};
    if (isRegularFile(path, &old)) ::fchmod(fd, old.st_mode & 07777);  // keep its permissions
    {
      detail::FdOutputBuffer buffer(fd);
      std::ostream out(&buffer);
      write(out);
      out.flush();
      if (buffer.error()) fail(path, "writing " + tmp + " failed", buffer.error());
      if (!out) throw std::runtime_error("cannot save " + path + ": writing " + tmp + " failed");
    }
    if (::fsync(fd) != 0) fail(path, "fsync of " + tmp + " failed", errno);
    const int closed = ::close(fd);
    fd = -1;  // closed, even when close reports an error
    if (closed != 0) fail(path, "closing " + tmp + " failed", errno);
    if (options.keep_backup) keepBackup(path);
    if (::rename(tmp.c_str(), path.c_str()) != 0)
      fail(path, "cannot rename " + tmp + " to it", errno);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  syncFolder(path);
}

}  // namespace wildos
