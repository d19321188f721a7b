// Runs the hexdom executable as a user would, capturing exit code, stdout and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

struct CommandResult {
  int code;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// `env` is put before the command (e.g. "env -u DISPLAY PATH=/nonexistent").
inline CommandResult run_hexdom(const std::string& args, const std::string& env = {}) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexdom_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(HEXDOM_EXE) + " " + args + " >" +
                          (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

// Runs a shell command: exit code and what it printed, stderr included.
inline CommandResult run_command(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "", "popen failed"};
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, ""};
}

// Runs Debian's Python (which sees meshio and gmsh) on a test script with its arguments.
inline CommandResult run_python(const std::string& args) { return run_command("/usr/bin/python3 " + args); }
