// Writing a file so that a failure never leaves a half-written one: write to a temporary name in the same
// folder, then rename over the target.
#pragma once
#include <functional>
#include <string>

namespace hexdom {

// Calls write(temporary_path); on success renames it to `path`, on any failure removes it and throws
// Error(write_failed) naming `path`. `write` reports failure by returning false or throwing.
void write_atomically(const std::string& path, const std::function<bool(const std::string&)>& write);

}  // namespace hexdom
