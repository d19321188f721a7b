// `hexdom batch`: many parts meshed into one folder by child processes of this program, and `hexdom summary`.
#pragma once
#include <string>
#include <vector>

#include "cli/command_line.hpp"

// Meshes every part (in parallel up to --jobs, each child's threads bounded so that together they use the cores),
// skipping those whose mesh and report are up to date with the input and the options; writes summary.csv,
// summary.md and summary.json in the folder. `args` is the command line after the program's name. Returns 0 when
// every part has its mesh, ExitCode::meshing_failed when some failed.
int run_batch(const hexdom::cli::Global& g, hexdom::cli::Commands& c, const std::vector<std::string>& args);

// The summary table of mesh reports, on standard output or into a .csv, .md or .json file.
int run_summary(const hexdom::cli::SummaryArgs& a);
