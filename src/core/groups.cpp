// --group: boundary groups merged into one named group.
#include "hexdom/groups.hpp"

#include <algorithm>
#include <set>

#include "hexdom/error.hpp"

namespace hexdom {

std::vector<int> merge_groups(std::vector<int> group_of, const std::vector<GroupMerge>& merges, GroupNames& names) {
  const std::set<int> present(group_of.begin(), group_of.end());
  std::set<int> listed;
  for (const GroupMerge& m : merges) {
    if (m.name.empty() || m.ids.empty())
      throw Error(ExitCode::usage, "--group needs NAME=ID,ID,... (a name and at least one boundary group id)");
    for (int id : m.ids) {
      if (!present.count(id)) {
        const std::string range = present.empty()
                                      ? std::string("none")
                                      : std::to_string(*present.begin()) + ".." + std::to_string(*present.rbegin());
        throw Error(ExitCode::usage, "--group " + m.name + ": the boundary has no group " + std::to_string(id) +
                                         " (its groups: " + std::to_string(present.size()) + ", ids " + range + ")");
      }
      if (!listed.insert(id).second)
        throw Error(ExitCode::usage, "--group " + m.name + ": group " + std::to_string(id) + " is listed twice");
    }
    const int into = m.ids.front();
    for (int& g : group_of)
      if (std::find(m.ids.begin(), m.ids.end(), g) != m.ids.end()) g = into;
    for (int id : m.ids) names.erase(id);
    names[into] = m.name;
  }
  return group_of;
}

}  // namespace hexdom
