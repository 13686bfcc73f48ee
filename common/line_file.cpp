#include "common/line_file.h"

#include <algorithm>
#include <stdexcept>

#include <zlib.h>

namespace susano {

namespace {

// Level 1 compresses a trace about 5:1 at a fraction of the cost of the default level 6.
constexpr char kGzipWriteMode[] = "wb1";
// zlib's transparent mode: gzwrite without compression, so both kinds share one code path.
constexpr char kPlainWriteMode[] = "wbT";
constexpr unsigned kBufferBytes = 1u << 18;

gzFile as_gz(void* file) {
  return static_cast<gzFile>(file);
}

std::string zlib_error(void* file) {
  int code = Z_OK;
  const char* message = gzerror(as_gz(file), &code);
  if (code == Z_ERRNO) return "write error";
  return message != nullptr && *message != '\0' ? message : "error";
}

}  // namespace

bool is_gzip_name(std::string_view path) {
  constexpr std::string_view kSuffix = ".gz";
  return path.size() >= kSuffix.size() && path.substr(path.size() - kSuffix.size()) == kSuffix;
}

std::optional<std::string> read_file_head(const std::string& path, std::size_t bytes) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return std::nullopt;
  std::string head(bytes, '\0');
  const int n = gzread(file, head.data(), static_cast<unsigned>(bytes));
  gzclose(file);
  if (n < 0) return std::nullopt;
  head.resize(static_cast<std::size_t>(n));
  return head;
}

LineFileWriter::LineFileWriter(const std::string& path) : path_(path) {
  file_ = gzopen(path.c_str(), is_gzip_name(path) ? kGzipWriteMode : kPlainWriteMode);
  if (file_ == nullptr) throw std::runtime_error("cannot create file '" + path + "'");
  gzbuffer(as_gz(file_), kBufferBytes);
}

LineFileWriter::~LineFileWriter() {
  if (file_ != nullptr) gzclose(as_gz(file_));
}

void LineFileWriter::write(std::string_view text) {
  if (file_ == nullptr) throw std::runtime_error("cannot write to '" + path_ + "': closed");
  while (!text.empty()) {
    // gzwrite takes an unsigned length: write very long texts in pieces.
    const auto piece = static_cast<unsigned>(std::min<std::size_t>(text.size(), 1u << 30));
    const int written = gzwrite(as_gz(file_), text.data(), piece);
    if (written <= 0) {
      throw std::runtime_error("cannot write to '" + path_ + "': " + zlib_error(file_));
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
}

void LineFileWriter::flush() {
  if (file_ == nullptr) return;
  if (gzflush(as_gz(file_), Z_SYNC_FLUSH) != Z_OK) {
    throw std::runtime_error("cannot write to '" + path_ + "': " + zlib_error(file_));
  }
}

void LineFileWriter::close() {
  if (file_ == nullptr) return;
  void* file = file_;
  file_ = nullptr;
  if (gzclose(as_gz(file)) != Z_OK) throw std::runtime_error("cannot write to '" + path_ + "'");
}

LineFileReader::LineFileReader(const std::string& path) : path_(path) {
  file_ = gzopen(path.c_str(), "rb");
  if (file_ == nullptr) throw std::runtime_error("cannot open the file '" + path + "'");
  gzbuffer(as_gz(file_), kBufferBytes);
}

LineFileReader::~LineFileReader() {
  if (file_ != nullptr) gzclose(as_gz(file_));
}

bool LineFileReader::read_line(std::string& line, std::size_t max_bytes, bool& too_long) {
  line.clear();
  too_long = false;
  bool any = false;
  for (;;) {
    const int c = gzgetc(as_gz(file_));
    if (c == -1) {
      int code = Z_OK;
      const char* message = gzerror(as_gz(file_), &code);
      if (code != Z_OK && code != Z_BUF_ERROR) {
        throw std::runtime_error("'" + path_ +
                                 "': " + (code == Z_ERRNO ? std::string("read error") : message));
      }
      // Z_BUF_ERROR at the end: the compressed stream was cut off.
      if (code == Z_BUF_ERROR) {
        throw std::runtime_error("'" + path_ + "': compressed data is truncated");
      }
      break;
    }
    any = true;
    if (c == '\n') break;
    if (line.size() < max_bytes) {
      line.push_back(static_cast<char>(c));
    } else {
      too_long = true;
    }
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return any;
}

}  // namespace susano
