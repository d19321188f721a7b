#include "scanner.hpp"

#include <fstream>
#include <iterator>

namespace hexdom::detail {

std::string read_whole_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(ExitCode::unreadable_input, path + ": cannot open");
  std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw Error(ExitCode::unreadable_input, path + ": cannot read");
  return data;
}

}  // namespace hexdom::detail
