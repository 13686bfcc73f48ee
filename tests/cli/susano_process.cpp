#include "tests/cli/susano_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace susano::cli_test {

namespace {

// Shells report a process ended by signal N as exit code 128 + N; so do we.
constexpr int kSignalExitBase = 128;
// How much of stderr a failure message quotes.
constexpr std::size_t kDescribeErrChars = 400;

void check_posix(int rc, const char* what) {
  if (rc != 0) throw std::system_error(rc, std::generic_category(), what);
}

// posix_spawn_file_actions_t with its cleanup tied to a scope.
class FileActions {
 public:
  FileActions() { check_posix(posix_spawn_file_actions_init(&actions_), "file actions"); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;

  void open(int fd, const std::string& file, int flags) {
    check_posix(posix_spawn_file_actions_addopen(&actions_, fd, file.c_str(), flags, 0600),
                "redirect");
  }
  const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

std::string ProcessResult::describe() const {
  std::string text = "exit code " + std::to_string(exit_code);
  if (signaled) text += " (killed by signal " + std::to_string(exit_code - kSignalExitBase) + ")";
  text += ", stderr: '" + err.substr(0, kDescribeErrChars) + "'";
  return text;
}

ProcessResult run_susano(const std::vector<std::string>& args) {
  const TempDir capture;
  const std::string out_file = (capture.path() / "stdout").string();
  const std::string err_file = (capture.path() / "stderr").string();

  FileActions actions;
  constexpr int kWriteFlags = O_WRONLY | O_CREAT | O_TRUNC;
  actions.open(STDIN_FILENO, "/dev/null", O_RDONLY);
  actions.open(STDOUT_FILENO, out_file, kWriteFlags);
  actions.open(STDERR_FILENO, err_file, kWriteFlags);

  std::vector<std::string> argv_text = {SUSANO_EXECUTABLE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  check_posix(posix_spawn(&pid, SUSANO_EXECUTABLE, actions.get(), nullptr, argv.data(), environ),
              "spawn " SUSANO_EXECUTABLE);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
  }

  ProcessResult result;
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signaled = true;
    result.exit_code = kSignalExitBase + WTERMSIG(status);
  }
  result.out = read_text_file(out_file);
  result.err = read_text_file(err_file);
  return result;
}

TempDir::TempDir() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "susano_cli_test_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::system_error(errno, std::generic_category(), "mkdtemp " + pattern);
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;  // a destructor must not throw; a leftover temp dir is harmless
  std::filesystem::remove_all(path_, ignored);
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<nlohmann::json> parse_json_lines(const std::string& text) {
  std::vector<nlohmann::json> values;
  for (const std::string& line : split_lines(text)) {
    values.push_back(nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false));
  }
  return values;
}

}  // namespace susano::cli_test
