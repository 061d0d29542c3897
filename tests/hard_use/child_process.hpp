// Runs a program as a child process in a scratch folder of its own: its working directory,
// TMPDIR, captured stdout and stderr, and optionally a file-size limit (RLIMIT_FSIZE) or a
// signal sent once a file it writes has grown to some number of lines.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace lwr::hard_use {

namespace fs = std::filesystem;

/// Whether `path` holds at least `lines` lines, reading no further than that: a file that grows
/// faster than it can be read whole (a result written at hundreds of MB/s) is never read to its end.
inline bool has_lines(const fs::path& path, std::size_t lines) {
  std::ifstream in(path, std::ios::binary);
  std::size_t seen = 0;
  char buffer[1 << 14];
  while (seen < lines && in.read(buffer, sizeof buffer).gcount() > 0) {
    seen += static_cast<std::size_t>(std::count(buffer, buffer + in.gcount(), '\n'));
  }
  return seen >= lines;
}

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A scratch folder with work/ (the child's working directory), tmp/ (its TMPDIR) and
/// capture/ (its stdout and stderr); removed at the end.
class Scratch {
 public:
  Scratch() {
    char pattern[] = "/tmp/lwr-hard-use-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) std::abort();
    root_ = pattern;
    for (const char* d : {"work", "tmp", "capture"}) fs::create_directory(root_ / d);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  fs::path work() const { return root_ / "work"; }
  fs::path tmp() const { return root_ / "tmp"; }
  fs::path capture() const { return root_ / "capture"; }

  /// The names of what is in `dir`, sorted.
  static std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path root_;
};

struct ChildResult {
  int exit_code = -1;  ///< 128 + signal when killed by one
  std::string out, err;
};

struct ChildOptions {
  /// RLIMIT_FSIZE of the child [bytes]; 0: unlimited.
  rlim_t file_size_limit = 0;
  /// Send `signal` once `watched` (relative to work/) holds at least `lines` lines.
  int signal = 0;
  std::string watched;
  std::size_t lines = 0;
  /// Variables set in the child's environment.
  std::vector<std::pair<std::string, std::string>> environment;
};

inline ChildResult run_child(const Scratch& scratch, const std::string& program, const std::vector<std::string>& args,
                             const ChildOptions& options = {}) {
  const fs::path out_file = scratch.capture() / "stdout.txt";
  const fs::path err_file = scratch.capture() / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (::chdir(scratch.work().c_str()) != 0) ::_exit(126);
    ::setenv("TMPDIR", scratch.tmp().c_str(), 1);
    for (const auto& [name, value] : options.environment) ::setenv(name.c_str(), value.c_str(), 1);
    if (options.file_size_limit > 0) {
      const struct rlimit limit = {options.file_size_limit, options.file_size_limit};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(125);
    }
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  if (options.signal != 0) {
    const fs::path watched = scratch.work() / options.watched;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    for (;;) {
      if (has_lines(watched, options.lines)) break;
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid || std::chrono::steady_clock::now() > deadline) {
        // It ended (or hung) before the signal could be sent: report what it did.
        ChildResult r;
        r.exit_code = -2;
        r.err = read_file(err_file);
        if (std::chrono::steady_clock::now() > deadline) ::kill(pid, SIGKILL);
        return r;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, options.signal);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ChildResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_file);
  r.err = read_file(err_file);
  return r;
}

}  // namespace lwr::hard_use
