// Internal to src/io: a cursor over a whole file in memory, shared by every reader of ours. ASCII tokens and binary
// values are read from the same place; every failure throws Error(unreadable_input) as "path: not a valid FORMAT
// file (what, at line N)". Counts read from a header are checked against the bytes left before anything is
// allocated for them, so that no header can make a reader allocate or loop beyond what the file holds.
#pragma once
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include "hexdom/error.hpp"

namespace hexdom::detail {

// The whole file, or Error(unreadable_input) naming it.
std::string read_whole_file(const std::string& path);

class Scanner {
 public:
  Scanner(std::string path, std::string data, std::string format)
      : path_(std::move(path)), format_(std::move(format)), data_(std::move(data)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ExitCode::unreadable_input,
                path_ + ": not a valid " + format_ + " file (" + what + ", " + where() + ")");
  }
  const std::string& path() const { return path_; }
  const std::string& data() const { return data_; }
  // Binary data from here on: failures are placed by byte, not by line.
  void set_binary() { binary_ = true; }
  // A character that starts a comment running to the end of its line ('\0': none).
  void set_comment(char c) { comment_ = c; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool at_end() {
    skip_space();
    return pos_ >= data_.size();
  }
  // Skips blanks on the current line; true when something other than the line's end follows.
  bool line_has_more() {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r')) ++pos_;
    return pos_ < data_.size() && data_[pos_] != '\n';
  }
  char peek() {
    skip_space();
    return pos_ < data_.size() ? data_[pos_] : '\0';
  }
  std::string word() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (start == pos_) fail("unexpected end of file");
    return data_.substr(start, pos_ - start);
  }
  // A word, or a double-quoted string on one line (its quotes removed), as .msh physical names are written.
  std::string quoted() {
    if (peek() != '"') return word();
    const std::size_t start = ++pos_;
    while (pos_ < data_.size() && data_[pos_] != '"' && data_[pos_] != '\n') ++pos_;
    if (pos_ >= data_.size() || data_[pos_] != '"') fail("a quoted name without its closing quote");
    return data_.substr(start, pos_++ - start);
  }
  long long integer() {
    skip_space();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(data_.c_str() + pos_, &end, 10);
    if (end == data_.c_str() + pos_) fail("expected an integer");
    if (errno == ERANGE) fail("an integer out of range");
    pos_ = static_cast<std::size_t>(end - data_.c_str());
    return v;
  }
  // A finite number; "nan", "inf" and numbers beyond the range of a double are refused.
  double real() {
    skip_space();
    char* end = nullptr;
    const double v = std::strtod(data_.c_str() + pos_, &end);
    if (end == data_.c_str() + pos_) fail("expected a number");
    pos_ = static_cast<std::size_t>(end - data_.c_str());
    if (!std::isfinite(v)) fail("a non-finite number");
    return v;
  }
  // A count from a header: refused when negative or when `n` items of at least `bytes_each` bytes do not fit in
  // what is left of the file.
  std::size_t count(long long n, std::size_t bytes_each, const std::string& what) const {
    if (n < 0) fail(what + " count " + std::to_string(n) + " is negative");
    const auto un = static_cast<unsigned long long>(n);
    if (bytes_each > 0 && un > remaining() / bytes_each)
      fail(what + " count " + std::to_string(n) + " does not fit in the " + std::to_string(remaining()) +
           " bytes left");
    return static_cast<std::size_t>(un);
  }
  // Binary data starts right after the newline that ends the preceding ASCII line.
  void end_line() {
    while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    if (pos_ < data_.size()) ++pos_;
  }
  // A binary value in the machine's byte order, or the other one when `swap`.
  template <class T>
  T binary(bool swap = false) {
    if (sizeof(T) > remaining()) fail("binary data truncated");
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, data_.data() + pos_, sizeof(T));
    if (swap)
      for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(bytes[k], bytes[sizeof(T) - 1 - k]);
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void skip_bytes(std::size_t n) {
    if (n > remaining()) fail("binary data truncated");
    pos_ += n;
  }
  void skip_to(const std::string& marker) {
    const std::size_t at = data_.find(marker, pos_);
    if (at == std::string::npos) fail("missing " + marker);
    pos_ = at + marker.size();
  }
  void expect(const std::string& marker) {
    const std::string w = word();
    if (w != marker) fail("expected " + marker + ", found '" + printable(w) + "'");
  }
  // At most `length` characters of `text`, with anything unprintable shown as '?'.
  static std::string printable(const std::string& text, std::size_t length = 40) {
    std::string out = text.substr(0, length);
    for (char& c : out)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    return out;
  }

 private:
  void skip_space() {
    while (pos_ < data_.size()) {
      if (std::isspace(static_cast<unsigned char>(data_[pos_]))) {
        ++pos_;
      } else if (comment_ && data_[pos_] == comment_) {
        end_line();
      } else {
        break;
      }
    }
  }
  std::string where() const {
    if (binary_) return "at byte " + std::to_string(pos_);
    std::size_t line = 1;
    for (std::size_t k = 0; k < pos_ && k < data_.size(); ++k) line += data_[k] == '\n';
    return "at line " + std::to_string(line) + ", byte " + std::to_string(pos_);
  }

  std::string path_, format_, data_;
  std::size_t pos_ = 0;
  char comment_ = '\0';
  bool binary_ = false;
};

}  // namespace hexdom::detail
