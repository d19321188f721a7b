// Writing files so that a failure never leaves a half-written one, nor a temporary: each output is written to a
// temporary name in the same folder, checked, then renamed over the target. While an OutputBatch lives, the renames
// wait for its commit(), so that a command writes all of its outputs or none. SIGINT, SIGTERM and SIGHUP remove the
// temporaries before the process ends; a file-size limit (SIGXFSZ) is a write error.
#pragma once
#include <functional>
#include <string>

namespace hexdom {

// Calls write(temporary_path), then renames it to `path` (or leaves the rename to the live OutputBatch); on any
// failure removes it and throws Error(write_failed) naming `path`. `write` reports failure by returning false or
// throwing.
void write_atomically(const std::string& path, const std::function<bool(const std::string&)>& write);

// Writes `bytes` to `path` with every error checked (short writes, a full disk, the flush to disk); false on any.
bool write_bytes(const std::string& path, const std::string& bytes);

// Throws Error(write_failed) naming `path` when its folder does not exist or cannot be written: for a command to
// check all of its outputs before it starts working.
void require_writable(const std::string& path);

// All writes made while it lives are renamed into place together by commit(); without a commit, the destructor
// removes them. One at a time.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void commit();
};

}  // namespace hexdom
