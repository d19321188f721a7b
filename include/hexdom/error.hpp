// One exception type for every failure a user can cause, carrying the process exit code the CLI returns.
// The codes are documented in docs/cli.md; keep the two in step.
#pragma once
#include <stdexcept>
#include <string>

namespace hexdom {

enum class ExitCode : int {
  ok = 0,
  internal = 1,          // a bug: an unexpected exception
  usage = 2,             // bad command line
  unreadable_input = 3,  // missing file, unknown format, malformed content
  invalid_geometry = 4,  // read fine, but not a valid closed solid (or not a valid mesh for the command)
  meshing_failed = 5,    // a meshing stage could not finish
  write_failed = 6,      // the output could not be written
  not_implemented = 64,  // a subcommand or option that is registered but not built yet
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// `e` with "name: " before its message, unless the message starts with the name already.
inline Error named(const std::string& name, const Error& e) {
  const std::string message = e.what();
  if (name.empty() || message.rfind(name + ":", 0) == 0) return e;
  return Error(e.code(), name + ": " + message);
}

}  // namespace hexdom
