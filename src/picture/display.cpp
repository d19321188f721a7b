#include "display.hpp"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "hexdom/error.hpp"

namespace hexdom::detail {

namespace {

bool display_answers(const char* name) {
  if (!name || !*name) return false;
  Display* d = XOpenDisplay(name);
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

}  // namespace

RenderDisplay::RenderDisplay(const std::string& what) {
  const char* current = std::getenv("DISPLAY");
  had_display_ = current != nullptr;
  if (current) saved_display_ = current;
  if (display_answers(current)) return;

  const std::string xvfb = find_on_path("Xvfb");
  if (xvfb.empty())
    throw Error(ExitCode::write_failed, what + ": cannot render: no X display" +
                                            (current ? " answers at DISPLAY=" + saved_display_ : std::string()) +
                                            " and Xvfb is not installed (apt-get install xvfb)");
  int fds[2];
  if (pipe(fds) != 0) throw Error(ExitCode::write_failed, what + ": cannot render: pipe() failed");
  xvfb_ = fork();
  if (xvfb_ < 0) {
    close(fds[0]);
    close(fds[1]);
    throw Error(ExitCode::write_failed, what + ": cannot render: fork() failed");
  }
  if (xvfb_ == 0) {
    // Child: Xvfb picks a free display number and writes it to our pipe (-displayfd).
    close(fds[0]);
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0) {
      dup2(null, 0);
      dup2(null, 1);
      dup2(null, 2);
    }
    const std::string fd = std::to_string(fds[1]);
    execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "2560x1600x24", "-nolisten", "tcp",
          "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  // Xvfb writes "N\n" once it accepts connections; give it 20 s on a loaded machine.
  while (poll(&p, 1, 20000) > 0) {
    char c;
    if (read(fds[0], &c, 1) != 1 || c == '\n') break;
    number += c;
  }
  close(fds[0]);
  const std::string name = ":" + number;
  if (number.empty() || !display_answers(name.c_str())) {
    kill(xvfb_, SIGTERM);
    waitpid(xvfb_, nullptr, 0);
    xvfb_ = -1;
    throw Error(ExitCode::write_failed, what + ": cannot render: Xvfb (" + xvfb + ") did not start a display");
  }
  setenv("DISPLAY", name.c_str(), 1);
}

RenderDisplay::~RenderDisplay() {
  if (xvfb_ <= 0) return;
  kill(xvfb_, SIGTERM);
  waitpid(xvfb_, nullptr, 0);
  if (had_display_)
    setenv("DISPLAY", saved_display_.c_str(), 1);
  else
    unsetenv("DISPLAY");
}

}  // namespace hexdom::detail
