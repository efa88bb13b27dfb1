// Replacing a file so that nothing is lost: a reader, a crash or a power cut sees
// the old file or the complete new one, never a part of it.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace wildos {

struct AtomicWriteOptions {
  bool keep_backup = false;  // keep the file being replaced as <path>.bak
};

// Writes what `write` puts into the stream to <path>.tmp, flushes, fsyncs and
// closes it (each step checked), keeps the old file as <path>.bak if asked,
// renames the temporary over `path` and fsyncs the folder. Throws
// std::runtime_error naming the file and the system's reason (ENOSPC, EIO, ...);
// the temporary is removed then and `path` is left as it was. An exception from
// `write` is passed on after the same cleanup.
void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write,
                         const AtomicWriteOptions& options = AtomicWriteOptions());

std::string atomicTempPath(const std::string& path);  // <path>.tmp
std::string backupPath(const std::string& path);      // <path>.bak

}  // namespace wildos
