#pragma once
// Runs lwr-cosim as a child process with TMPDIR pointed at a directory of the test's choice,
// capturing its exit code, stdout and stderr, so that tests see exactly what a user sees.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lwr::master::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Starts the program; its stdout and stderr go to files in `capture_dir`.
inline pid_t start_program(const std::string& program, const std::vector<std::string>& args,
                           const std::filesystem::path& tmpdir,
                           const std::filesystem::path& capture_dir,
                           const std::filesystem::path& working_dir) {
  const auto out_file = capture_dir / "stdout.txt";
  const auto err_file = capture_dir / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(out, 1);
    dup2(err, 2);
    if (chdir(working_dir.c_str()) != 0) _exit(126);
    setenv("TMPDIR", tmpdir.c_str(), 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits for a started program and collects what it wrote.
inline ProcessResult wait_program(pid_t pid, const std::filesystem::path& capture_dir) {
  ProcessResult result;
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(capture_dir / "stdout.txt");
  result.err = slurp(capture_dir / "stderr.txt");
  return result;
}

inline ProcessResult run_program(const std::string& program, const std::vector<std::string>& args,
                                 const std::filesystem::path& tmpdir,
                                 const std::filesystem::path& capture_dir,
                                 const std::filesystem::path& working_dir) {
  return wait_program(start_program(program, args, tmpdir, capture_dir, working_dir), capture_dir);
}

}  // namespace lwr::master::testing
