// Internal to src/io: a library reader run in a child process, so that a crash inside it on a malformed file is a
// refusal of that file, not the end of hexdom (as TetGen runs apart, src/tetgen/tetrahedralize.cpp). Fuzzing found
// VTK's .vtu reader dereferencing null on a corrupt compressed block, past every check of ours on the header.
#pragma once
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace hexdom::detail {

// Runs `work` in a forked child and returns the bytes it returned. An Error it throws is thrown again here, with its
// code and message; when the child dies (a signal, or any other exit) throws Error(unreadable_input) saying that
// `what` crashed on `path`. The child's address space is limited to `memory_limit` bytes (0: no limit; none in a
// sanitizer build, whose shadow memory needs the room), so that a header cannot make it allocate beyond that.
std::string run_contained(const std::string& path, const std::string& what, std::size_t memory_limit,
                          const std::function<std::string()>& work);

// Plain values and vectors of them to bytes and back, for what a contained reader hands back.
class Bytes {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    data.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::size_t>(v.size());
    if (!v.empty()) data.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(&v, data.data() + at, sizeof v);
    at += sizeof v;
  }
  template <class T>
  void get(std::vector<T>& v) {
    std::size_t n = 0;
    get(n);
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), data.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  std::string data;
  std::size_t at = 0;
};

}  // namespace hexdom::detail
