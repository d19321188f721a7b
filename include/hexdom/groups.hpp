// Names of boundary and volume groups, and how an output's groups are formed from the input's.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace hexdom {

// Names of boundary or volume groups by id: a .msh's $PhysicalNames, a CAD model's face names, --group. An id
// without a name is written as boundary_<id> or region_<id>.
using GroupNames = std::map<int, std::string>;

// The name of group `id`: its own, or `prefix`_<id>.
inline std::string group_name(const GroupNames& names, int id, const std::string& prefix) {
  const auto it = names.find(id);
  return it != names.end() && !it->second.empty() ? it->second : prefix + "_" + std::to_string(id);
}

// --group NAME=ID,ID,...: the boundary groups listed merged into one named group (the first id listed).
struct GroupMerge {
  std::string name;
  std::vector<int> ids;
};

// Per patch, its group once `merges` are applied to `group_of` (per patch, its group), the merged groups named in
// `names`. Throws Error(usage) for an id that no patch has, or one listed twice.
std::vector<int> merge_groups(std::vector<int> group_of, const std::vector<GroupMerge>& merges, GroupNames& names);

}  // namespace hexdom
