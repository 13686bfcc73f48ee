// Runs the built `susano` executable as a child process and captures what it printed, so that
// the command line is tested as users meet it: arguments, output streams and exit code.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace susano::cli_test {

/// What one run of `susano` did.
struct ProcessResult {
  int exit_code = -1;     // the process's exit status; 128 + signal number when a signal ended it
  bool signaled = false;  // true when a signal (a crash, a sanitizer abort) ended the process
  std::string out;        // everything written to stdout
  std::string err;        // everything written to stderr

  /// One line for assertion messages: the exit code and the start of stderr.
  std::string describe() const;
};

/// Runs `susano ARGS...` (no shell: arguments reach the program unchanged) with stdin from
/// /dev/null and waits for it. Throws std::runtime_error when the process cannot be started.
ProcessResult run_susano(const std::vector<std::string>& args);

/// A fresh directory under the system's temporary directory, removed with everything in it
/// when this object goes out of scope.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The whole file as text; throws std::runtime_error naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

/// The lines of `text` without their line ends (a last line without '\n' counts too).
std::vector<std::string> split_lines(const std::string& text);

/// Each line of `text` parsed as JSON; a line that is not JSON becomes a discarded value
/// (`is_discarded()`), so that a test can report which line was bad.
std::vector<nlohmann::json> parse_json_lines(const std::string& text);

}  // namespace susano::cli_test
