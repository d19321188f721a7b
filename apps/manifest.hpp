// A batch manifest: the parts to mesh and each one's own options, from a .csv or .json file.
#pragma once
#include <string>
#include <vector>

namespace hexdom::batch {

struct PartSpec {
  std::string input;                 // as given, or resolved against the manifest's folder
  std::string format;                // vtu | msh | inp; empty: the batch's
  std::vector<std::string> options;  // mesh options for this part alone, as command-line tokens
  std::string where;                 // "M.csv:3", for messages; empty for a part named on the command line
};

// .csv: a header line naming the columns part (required), size, format, groups (NAME=ID,ID entries separated by
// ';') and options (command-line tokens separated by spaces), then one line per part; RFC 4180 quoting.
// .json: a list of objects (or {"parts": [...]}) with the keys part, size (a number or "2%"), format, groups (a
// list of NAME=ID,ID) and options (a list of tokens). Throws Error(unreadable_input) naming the file and line.
std::vector<PartSpec> read_manifest(const std::string& path);

}  // namespace hexdom::batch
