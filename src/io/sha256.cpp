// A file's SHA-256 through nettle (Debian's nettle-dev), read in blocks so that a large input costs no memory.
#include <nettle/sha2.h>

#include <array>
#include <fstream>

#include "hexdom/error.hpp"
#include "hexdom/io.hpp"

namespace hexdom {

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ExitCode::unreadable_input, path + ": cannot be read");
  sha256_ctx ctx;
  sha256_init(&ctx);
  std::array<char, 1 << 16> block;
  while (in.read(block.data(), block.size()) || in.gcount() > 0) {
    sha256_update(&ctx, static_cast<std::size_t>(in.gcount()), reinterpret_cast<const std::uint8_t*>(block.data()));
    if (in.eof()) break;
  }
  if (in.bad()) throw Error(ExitCode::unreadable_input, path + ": cannot be read");
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest;
  sha256_digest(&ctx, digest.size(), digest.data());
  static const char hex[] = "0123456789abcdef";
  std::string text;
  for (std::uint8_t b : digest) text += hex[b >> 4], text += hex[b & 15];
  return text;
}

}  // namespace hexdom
