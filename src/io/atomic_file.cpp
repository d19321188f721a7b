#include "hexdom/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "hexdom/error.hpp"

namespace hexdom {

void write_atomically(const std::string& path, const std::function<bool(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // The temporary keeps the target's extension: some writers (VTK) look at it.
  const fs::path tmp = target.parent_path() /
                       (".~" + target.stem().string() + "." + std::to_string(::getpid()) + target.extension().string());
  bool ok = false;
  std::string why = "write failed";
  try {
    ok = write(tmp.string());
  } catch (const Error&) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (ok && std::rename(tmp.c_str(), target.c_str()) != 0) {
    ok = false;
    why = std::strerror(errno);
  }
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    if (!fs::is_directory(target.parent_path().empty() ? fs::path(".") : target.parent_path(), ec))
      why = "folder does not exist";
    throw Error(ExitCode::write_failed, path + ": cannot write (" + why + ")");
  }
}

}  // namespace hexdom
