// The tests' main: every file a test writes goes under one scratch directory of this process, removed when the
// tests end. The tests and the hexdom processes they start find it as the system's temporary directory (TMPDIR,
// which std::filesystem::temp_directory_path reads; TEST_TMPDIR, which ::testing::TempDir reads).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::string pattern = (fs::temp_directory_path() / "hexdom_tests_XXXXXX").string();
  const char* scratch = ::mkdtemp(pattern.data());
  if (scratch) {
    ::setenv("TMPDIR", scratch, 1);
    ::setenv("TEST_TMPDIR", (std::string(scratch) + "/").c_str(), 1);
  }
  ::testing::InitGoogleTest(&argc, argv);
  const int code = RUN_ALL_TESTS();
  std::error_code ignored;
  if (scratch) fs::remove_all(scratch, ignored);
  return code;
}
