// Files of text lines, plain or gzip-compressed: written compressed when the name ends in ".gz",
// read either way (compression is recognised by content, not by name).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace susano {

/// True when `path` ends in ".gz".
bool is_gzip_name(std::string_view path);

/// The first `bytes` bytes of `path` after decompression (fewer when the file is shorter), or
/// nullopt when it cannot be opened or its compressed data is corrupt.
std::optional<std::string> read_file_head(const std::string& path, std::size_t bytes);

/// Writes a file line by line; gzip-compressed when the name ends in ".gz".
class LineFileWriter {
 public:
  /// Creates (or truncates) `path`; throws std::runtime_error naming the file when it cannot.
  explicit LineFileWriter(const std::string& path);
  ~LineFileWriter();
  LineFileWriter(const LineFileWriter&) = delete;
  LineFileWriter& operator=(const LineFileWriter&) = delete;

  /// Appends `text` as it is (the caller adds the newline). Throws std::runtime_error on failure.
  void write(std::string_view text);
  /// Pushes buffered data to the file (for gzip, a sync point: call rarely).
  void flush();
  /// Flushes and closes; throws std::runtime_error when the last write fails. Idempotent.
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* file_ = nullptr;  // gzFile (zlib writes plain files in its transparent mode)
};

/// Reads a plain or gzip-compressed file line by line, never trusting a line's length.
class LineFileReader {
 public:
  /// Opens `path`; throws std::runtime_error when it cannot (the message names the file).
  explicit LineFileReader(const std::string& path);
  ~LineFileReader();
  LineFileReader(const LineFileReader&) = delete;
  LineFileReader& operator=(const LineFileReader&) = delete;

  /// The next line without its "\n" (and "\r") into `line`; false at the end of the file. A line
  /// longer than `max_bytes` is cut there and `too_long` set (the rest is skipped). Throws
  /// std::runtime_error on a read error or corrupt compressed data.
  bool read_line(std::string& line, std::size_t max_bytes, bool& too_long);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* file_ = nullptr;  // gzFile
};

}  // namespace susano
