#include "batch.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "cli/checks.hpp"
#include "hexdom/atomic_file.hpp"
#include "hexdom/error.hpp"
#include "hexdom/io.hpp"
#include "manifest.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using hexdom::BatchRow;
using hexdom::Error;
using hexdom::ExitCode;

struct Job {
  hexdom::batch::PartSpec spec;
  std::string output, report, log;
  std::vector<std::string> arguments;  // what the child is given after its global options, and records
  BatchRow row;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// One option as given: the option it is and its tokens ("--size", "2%"; or "--size=2%"; or a flag alone).
struct GivenOption {
  const CLI::Option* option;
  std::vector<std::string> tokens;
};

// The mesh options among `tokens`, as given; the batch's own options and the parts (positionals) left out.
std::vector<GivenOption> mesh_options_in(const CLI::App* batch, const std::vector<std::string>& tokens) {
  const std::set<const CLI::Option*> own{batch->get_option("--manifest"), batch->get_option("--output-dir"),
                                         batch->get_option("--format"), batch->get_option("--jobs")};
  std::vector<GivenOption> given;
  for (std::size_t k = 0; k < tokens.size() && tokens[k] != "--"; ++k) {
    const std::string& t = tokens[k];
    if (t.size() < 2 || t[0] != '-') continue;  // a part
    const std::size_t eq = t.find('=');
    const CLI::Option* opt = batch->get_option_no_throw(t.substr(0, eq));
    if (!opt) continue;  // CLI11 refused it already, or the part's options are checked when it is planned
    GivenOption g{opt, {t}};
    if (opt->get_type_size_max() > 0 && eq == std::string::npos && k + 1 < tokens.size())
      g.tokens.push_back(tokens[++k]);
    if (!own.count(opt)) given.push_back(g);
  }
  return given;
}

// A part's arguments after "mesh INPUT -o OUTPUT --report REPORT": the batch's mesh options, those the part gives
// itself replaced by the part's (--group, repeatable, adds), then the part's.
std::vector<std::string> part_options(const CLI::App* batch, const std::vector<GivenOption>& common,
                                      const std::vector<std::string>& own_tokens) {
  const std::vector<GivenOption> own = mesh_options_in(batch, own_tokens);
  std::vector<std::string> tokens;
  for (const GivenOption& g : common) {
    const bool replaced = std::any_of(own.begin(), own.end(), [&](const GivenOption& o) {
      return o.option == g.option && g.option != batch->get_option("--group");
    });
    if (!replaced) tokens.insert(tokens.end(), g.tokens.begin(), g.tokens.end());
  }
  tokens.insert(tokens.end(), own_tokens.begin(), own_tokens.end());
  return tokens;
}

// The parts, each with its output and report in `dir` and the arguments its child is given; refuses (usage) two
// parts with the same name and options a mesh run would refuse.
std::vector<Job> plan_jobs(const CLI::App* batch, const hexdom::cli::BatchArgs& b,
                           const std::vector<GivenOption>& common) {
  if (b.parts.empty() == b.manifest.empty())
    throw Error(ExitCode::usage, "batch: give the parts or --manifest, not both and not neither");
  std::vector<hexdom::batch::PartSpec> specs;
  if (!b.manifest.empty())
    specs = hexdom::batch::read_manifest(b.manifest);
  else
    for (const std::string& p : b.parts) specs.push_back({p, "", {}, ""});
  std::vector<Job> jobs;
  std::set<std::string> names;
  for (const auto& spec : specs) {
    const std::string name = fs::path(spec.input).stem().string();
    const std::string where = spec.where.empty() ? spec.input : spec.where;
    if (!names.insert(name).second)
      throw Error(ExitCode::usage, where + ": a second part named '" + name + "' (outputs are named by part)");
    Job job;
    job.spec = spec;
    job.output = (fs::path(b.output_dir) / (name + "." + (spec.format.empty() ? b.format : spec.format))).string();
    job.report = (fs::path(b.output_dir) / (name + ".json")).string();
    job.log = (fs::path(b.output_dir) / ("." + name + ".log")).string();
    job.arguments = {"mesh", spec.input, "-o", job.output, "--report", job.report};
    const std::vector<std::string> options = part_options(batch, common, spec.options);
    job.arguments.insert(job.arguments.end(), options.begin(), options.end());
    try {  // the part's own options checked now, not after the other parts
      hexdom::cli::Commands check;
      hexdom::cli::parse_command_options(check, "mesh", {job.arguments.begin() + 2, job.arguments.end()});
      check.mesh_args.prepare();
    } catch (const Error& e) {
      throw Error(e.code(), where + ": " + e.what());
    }
    job.row.part = name;
    jobs.push_back(job);
  }
  return jobs;
}

// Up to date: the mesh and its report are there, the report was made with these arguments from this input.
bool up_to_date(Job& job) {
  if (!fs::exists(job.output) || !fs::exists(job.report)) return false;
  const std::string report = read_text(job.report);
  const nlohmann::json j = nlohmann::json::parse(report, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("arguments", nlohmann::json()) != nlohmann::json(job.arguments))
    return false;
  try {
    if (j.value("input_sha256", nlohmann::json()) != hexdom::file_sha256(job.spec.input)) return false;
    job.row = hexdom::batch_row(job.report, report, "up to date");
    return true;
  } catch (const Error&) {
    return false;  // a missing input fails when it is meshed, with the mesh run's message
  }
}

struct Running {
  std::size_t job;
  pid_t pid;
  std::chrono::steady_clock::time_point start;
};

pid_t spawn(const std::string& self, const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> cargs;
  for (const std::string& a : argv) cargs.push_back(const_cast<char*>(a.c_str()));
  cargs.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, self.c_str(), &actions, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw Error(ExitCode::internal, "batch: cannot start " + self + ": " + std::strerror(err));
  return pid;
}

// The row of a finished child: from its report, or its last line of error output.
void finish(Job& job, int status, const rusage& ru, double seconds) {
  const std::string log = read_text(job.log);
  fs::remove(job.log);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      job.row = hexdom::batch_row(job.report, read_text(job.report));
      return;
    } catch (const Error& e) {  // a run that says it succeeded but left no report fails like any other
      job.row.error = e.what();
    }
  }
  job.row.status = "failed";
  job.row.seconds = seconds;
  job.row.peak_memory = static_cast<std::size_t>(ru.ru_maxrss) * 1024;
  job.row.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::string last;
  std::istringstream lines(log);
  for (std::string l; std::getline(lines, l);)
    if (!l.empty()) last = l;
  if (last.rfind("hexdom: ", 0) == 0) last = last.substr(8);
  if (WIFSIGNALED(status))
    job.row.error = "killed by signal " + std::to_string(WTERMSIG(status));
  else if (job.row.error.empty())
    job.row.error = last;
}

void run_jobs(const hexdom::cli::Global& g, std::vector<Job>& jobs, const std::vector<std::size_t>& pending,
              int parallel) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const unsigned cores = g.threads > 0 ? g.threads : std::max(1u, std::thread::hardware_concurrency());
  const int width = std::min<int>(parallel, static_cast<int>(pending.size()));
  const std::string threads = std::to_string(std::max(1u, cores / std::max(1, width)));
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < parallel) {
      Job& job = jobs[pending[next]];
      std::vector<std::string> argv{self, "-q", "--threads", threads};
      argv.insert(argv.end(), job.arguments.begin(), job.arguments.end());
      running.push_back({pending[next++], spawn(self, argv, job.log), std::chrono::steady_clock::now()});
    }
    int status = 0;
    rusage ru{};
    const pid_t pid = wait4(-1, &status, 0, &ru);
    if (pid < 0) throw Error(ExitCode::internal, std::string("batch: wait: ") + std::strerror(errno));
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    Job& job = jobs[it->job];
    running.erase(it);
    finish(job, status, ru, seconds);
    if (!g.quiet)
      std::cerr << "hexdom: [" << ++done << "/" << pending.size() << "] " << job.row.part << ": " << job.row.status
                << (job.row.error.empty() ? "" : ": " + job.row.error) << "\n";
  }
}

void write_summaries(const std::string& dir, const std::vector<BatchRow>& rows) {
  hexdom::OutputBatch batch;
  for (const auto& [name, format] :
       {std::pair{"summary.csv", hexdom::TableFormat::csv}, std::pair{"summary.md", hexdom::TableFormat::markdown},
        std::pair{"summary.json", hexdom::TableFormat::json}}) {
    const std::string text = hexdom::batch_summary(rows, format);
    hexdom::write_atomically((fs::path(dir) / name).string(),
                             [&](const std::string& tmp) { return hexdom::write_bytes(tmp, text); });
  }
  batch.commit();
}

}  // namespace

int run_batch(const hexdom::cli::Global& g, hexdom::cli::Commands& c, const std::vector<std::string>& args) {
  const hexdom::cli::BatchArgs& b = c.batch_args;
  const std::vector<std::string> given = hexdom::cli::command_arguments(args);
  const auto batch_word = std::find(given.begin(), given.end(), "batch");
  std::vector<Job> jobs = plan_jobs(c.batch, b, mesh_options_in(c.batch, {batch_word + 1, given.end()}));
  std::error_code ec;
  fs::create_directories(b.output_dir, ec);
  if (ec) throw Error(ExitCode::write_failed, b.output_dir + ": cannot make the folder: " + ec.message());
  hexdom::require_writable((fs::path(b.output_dir) / "summary.csv").string());
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (!up_to_date(jobs[k])) pending.push_back(k);
  if (!g.quiet)
    std::cerr << "hexdom: batch: " << jobs.size() << " parts, " << jobs.size() - pending.size() << " up to date, "
              << pending.size() << " to mesh, " << std::min<std::size_t>(b.jobs, pending.size()) << " at a time\n";
  run_jobs(g, jobs, pending, b.jobs);
  std::vector<BatchRow> rows;
  std::size_t failed = 0;
  for (const Job& job : jobs) {
    rows.push_back(job.row);
    failed += job.row.status == "failed";
  }
  write_summaries(b.output_dir, rows);
  if (!g.quiet) std::cout << hexdom::batch_summary(rows, hexdom::TableFormat::text);
  if (failed == 0) return 0;
  std::cerr << "hexdom: batch: " << failed << " of " << jobs.size() << " parts failed (" << b.output_dir
            << "/summary.csv says why)\n";
  return static_cast<int>(ExitCode::meshing_failed);
}

int run_summary(const hexdom::cli::SummaryArgs& a) {
  hexdom::TableFormat format = hexdom::TableFormat::text;
  if (!a.output.empty()) {
    require_extension(a.output, {".csv", ".md", ".json"});
    const std::string ext = fs::path(a.output).extension().string();
    format = ext == ".csv"  ? hexdom::TableFormat::csv
             : ext == ".md" ? hexdom::TableFormat::markdown
                            : hexdom::TableFormat::json;
    hexdom::require_writable(a.output);
  }
  std::vector<BatchRow> rows;
  for (const std::string& path : a.reports) {
    if (!fs::is_regular_file(path)) throw Error(ExitCode::unreadable_input, path + ": cannot be read");
    rows.push_back(hexdom::batch_row(path, read_text(path)));
  }
  const std::string text = hexdom::batch_summary(rows, format);
  if (a.output.empty()) {
    std::cout << text;
    return 0;
  }
  hexdom::write_atomically(a.output, [&](const std::string& tmp) { return hexdom::write_bytes(tmp, text); });
  return 0;
}
