#include "contained.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>

#include "hexdom/error.hpp"

// clang says whether AddressSanitizer is on with __has_feature, gcc with __SANITIZE_ADDRESS__.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXDOM_HAS_ASAN 1
#endif
#endif
#ifndef HEXDOM_HAS_ASAN
#define HEXDOM_HAS_ASAN 0
#endif

namespace hexdom::detail {

namespace {

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k, n -= static_cast<std::size_t>(k);
  }
  return true;
}

// What the child sends: a status byte (0 the result, 1 an Error), the Error's code, then the bytes.
void send(int fd, char status, int code, const std::string& bytes) {
  const std::uint64_t n = bytes.size();
  const bool ok = write_all(fd, &status, 1) && write_all(fd, reinterpret_cast<const char*>(&code), sizeof code) &&
                  write_all(fd, reinterpret_cast<const char*>(&n), sizeof n) && write_all(fd, bytes.data(), n);
  ::_exit(ok ? 0 : 1);
}

}  // namespace

std::string run_contained(const std::string& path, const std::string& what, std::size_t memory_limit,
                          const std::function<std::string()>& work) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return work();  // no pipe: read here, uncontained
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fd[0]), ::close(pipe_fd[1]);
    return work();
  }
  if (pid == 0) {
    ::close(pipe_fd[0]);
    // A crash ends the child by its signal, whatever handlers the parent had (a fuzzer's, a sanitizer's).
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(s, SIG_DFL);
#if !defined(__SANITIZE_ADDRESS__) && !HEXDOM_HAS_ASAN
    if (memory_limit > 0) {
      const rlimit limit{memory_limit, memory_limit};
      ::setrlimit(RLIMIT_AS, &limit);
    }
#endif
    try {
      send(pipe_fd[1], 0, 0, work());
    } catch (const Error& e) {
      send(pipe_fd[1], 1, static_cast<int>(e.code()), e.what());
    } catch (const std::exception& e) {
      send(pipe_fd[1], 1, static_cast<int>(ExitCode::unreadable_input), path + ": " + what + " failed: " + e.what());
    }
    ::_exit(1);
  }
  ::close(pipe_fd[1]);
  std::string received;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t k = ::read(pipe_fd[0], buffer, sizeof buffer);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    received.append(buffer, static_cast<std::size_t>(k));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  constexpr std::size_t head = 1 + sizeof(int) + sizeof(std::uint64_t);
  std::uint64_t n = 0;
  if (received.size() >= head) std::memcpy(&n, received.data() + 1 + sizeof(int), sizeof n);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.size() < head || received.size() - head != n) {
    const std::string how = WIFSIGNALED(status) ? "crashed on it (signal " + std::to_string(WTERMSIG(status)) + ")"
                                                : "ended without a result";
    throw Error(ExitCode::unreadable_input, path + ": not a valid file (" + what + " " + how + ")");
  }
  int code = 0;
  std::memcpy(&code, received.data() + 1, sizeof code);
  std::string bytes = received.substr(head);
  if (received[0] == 1) throw Error(static_cast<ExitCode>(code), bytes);
  return bytes;
}

}  // namespace hexdom::detail
