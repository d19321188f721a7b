#include "hexdom/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "hexdom/error.hpp"

namespace hexdom {

namespace {

namespace fs = std::filesystem;

// The temporaries that exist now, for the signal handler: fixed storage, since a handler may not allocate.
constexpr std::size_t max_temporaries = 64, max_path = 4096;
std::array<std::array<char, max_path>, max_temporaries> temporaries{};
volatile std::sig_atomic_t temporary_used[max_temporaries] = {};

extern "C" void remove_temporaries_and_end(int signal) {
  for (std::size_t i = 0; i < max_temporaries; ++i)
    if (temporary_used[i]) ::unlink(temporaries[i].data());
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_handlers() {
  static const bool installed = [] {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remove_temporaries_and_end);
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the size limit then fails with EFBIG, and is reported
    return true;
  }();
  (void)installed;
}

// Registers a temporary for the handler; returns its slot (max_temporaries when the table is full).
std::size_t remember(const std::string& path) {
  install_handlers();
  for (std::size_t i = 0; i < max_temporaries; ++i)
    if (!temporary_used[i] && path.size() < max_path) {
      std::memcpy(temporaries[i].data(), path.c_str(), path.size() + 1);
      temporary_used[i] = 1;
      return i;
    }
  return max_temporaries;
}

void forget(std::size_t slot) {
  if (slot < max_temporaries) temporary_used[slot] = 0;
}

struct Pending {
  std::string temporary, target;
  std::size_t slot;
};
bool batching = false;         // an OutputBatch lives
std::vector<Pending> pending;  // its writes, waiting for their rename

void remove_file(const std::string& path, std::size_t slot) {
  std::error_code ec;
  fs::remove(path, ec);
  forget(slot);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  std::string reason = why;
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) reason = "folder does not exist";
  throw Error(ExitCode::write_failed, path + ": cannot write (" + reason + ")");
}

}  // namespace

bool write_bytes(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      errno = saved;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file that cannot be synced (a pipe)
  const int saved = errno;
  const bool closed = ::close(fd) == 0;
  if (!synced) errno = saved;
  return synced && closed;
}

void require_writable(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) fail(path, "folder does not exist");
  if (::access(folder.c_str(), W_OK) != 0) fail(path, std::strerror(errno));
  if (fs::is_directory(path, ec)) fail(path, "a folder of that name exists");
}

void write_atomically(const std::string& path, const std::function<bool(const std::string&)>& write) {
  const fs::path target(path);
  // The temporary keeps the target's extension: some writers (VTK) look at it.
  const std::string tmp = (target.parent_path() / (".~" + target.stem().string() + "." + std::to_string(::getpid()) +
                                                   target.extension().string()))
                              .string();
  const std::size_t slot = remember(tmp);
  bool ok = false;
  std::string why = "write failed";
  try {
    errno = 0;
    ok = write(tmp);
    if (!ok && errno != 0) why = std::strerror(errno);
  } catch (const Error&) {
    remove_file(tmp, slot);
    throw;
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!ok) {
    remove_file(tmp, slot);
    fail(path, why);
  }
  if (batching) {
    pending.push_back({tmp, path, slot});
    return;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    why = std::strerror(errno);
    remove_file(tmp, slot);
    fail(path, why);
  }
  forget(slot);
}

OutputBatch::OutputBatch() {
  if (batching) throw Error(ExitCode::internal, "output batches do not nest");
  batching = true;
}

OutputBatch::~OutputBatch() {
  for (const Pending& p : pending) remove_file(p.temporary, p.slot);
  pending.clear();
  batching = false;
}

void OutputBatch::commit() {
  batching = false;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (std::rename(pending[i].temporary.c_str(), pending[i].target.c_str()) == 0) {
      forget(pending[i].slot);
      continue;
    }
    const std::string why = std::strerror(errno), target = pending[i].target;
    for (std::size_t j = i; j < pending.size(); ++j) remove_file(pending[j].temporary, pending[j].slot);
    pending.clear();
    fail(target, why);
  }
  pending.clear();
}

}  // namespace hexdom
