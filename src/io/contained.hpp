// Internal to src/io: a library reader run in a child process, so that a crash inside it on a malformed file is a
// refusal of that file, not the end of hexdom (as TetGen runs apart, src/tetgen/tetrahedralize.cpp). Fuzzing found
// VTK's .vtu reader dereferencing null on a corrupt compressed block, past every check of ours on the header.
#pragma once
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "hexdom/groups.hpp"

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
  // Group names: their ids, then each name's length and its characters.
  void put(const GroupNames& names) {
    std::vector<int> ids;
    std::vector<std::size_t> lengths;
    std::vector<char> text;
    for (const auto& [id, name] : names) {
      ids.push_back(id), lengths.push_back(name.size());
      text.insert(text.end(), name.begin(), name.end());
    }
    put(ids), put(lengths), put(text);
  }
  void get(GroupNames& names) {
    std::vector<int> ids;
    std::vector<std::size_t> lengths;
    std::vector<char> text;
    get(ids), get(lengths), get(text);
    std::size_t from = 0;
    for (std::size_t k = 0; k < ids.size() && k < lengths.size() && from + lengths[k] <= text.size(); ++k) {
      names[ids[k]] = std::string(text.data() + from, lengths[k]);
      from += lengths[k];
    }
  }
  std::string data;
  std::size_t at = 0;
};

}  // namespace hexdom::detail
