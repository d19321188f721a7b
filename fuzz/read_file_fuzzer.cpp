// libFuzzer target for one reader: the input is written to a file with the reader's extension (HEXDOM_FUZZ_EXT) and
// read as hexdom reads it (read_surface then check_surface for surfaces; read_mesh then compute_stats for volume
// meshes). A refusal (hexdom::Error) is the right answer to a bad file; anything else, a crash, a sanitizer report,
// another exception or a hang, is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "hexdom/stats.hpp"
#include "hexdom/validate.hpp"

namespace {

const std::string& scratch() {
  static const std::string path = "/tmp/hexdom_fuzz_" + std::to_string(::getpid()) + "." HEXDOM_FUZZ_EXT;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(scratch().c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const std::string ext = HEXDOM_FUZZ_EXT;
    if (ext == "vtu" || ext == "msh") {
      const hexdom::MixedMesh m = hexdom::read_mesh(scratch());
      (void)hexdom::compute_stats(m);
    } else {
      hexdom::Surface s = hexdom::read_surface(scratch());
      (void)hexdom::check_surface(s);
    }
  } catch (const hexdom::Error&) {
    // a refusal: what a bad file must get
  }
  return 0;
}
