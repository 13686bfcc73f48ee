// SSL log files: big-endian framing over stdio, with every length checked before use.
#include "common/ssl_log.h"

#include <google/protobuf/message_lite.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

namespace susano {
namespace {

constexpr std::size_t kInt32Size = 4;
constexpr std::size_t kInt64Size = 8;
constexpr int kBitsPerByte = 8;
constexpr unsigned kByteMask = 0xFF;
// Bodies are read in chunks of this size, so memory grows only with bytes that really exist.
constexpr std::size_t kReadChunkSize = 1 << 20;
// First bytes of a gzip stream: ssl-go-tools also writes .log.gz files.
constexpr std::array<unsigned char, 2> kGzipMagic = {0x1F, 0x8B};

std::string describe_errno(int error) {
  return std::strerror(error);
}

template <std::size_t N>
void put_big_endian(std::uint64_t value, std::array<unsigned char, N>& out, std::size_t at,
                    std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    out[at + i] =
        static_cast<unsigned char>((value >> (kBitsPerByte * (size - 1 - i))) & kByteMask);
  }
}

std::uint64_t get_big_endian(const unsigned char* in, std::size_t size) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i) value = (value << kBitsPerByte) | in[i];
  return value;
}

// Two's complement reinterpretation, well defined since C++20.
std::int32_t get_int32(const unsigned char* in) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(get_big_endian(in, kInt32Size)));
}

std::int64_t get_int64(const unsigned char* in) {
  return static_cast<std::int64_t>(get_big_endian(in, kInt64Size));
}

// The value with its four bytes in the opposite order (what a little-endian writer produces).
std::int32_t byte_swapped(std::int32_t value) {
  std::array<unsigned char, kInt32Size> bytes{};
  put_big_endian(static_cast<std::uint32_t>(value), bytes, 0, kInt32Size);
  std::reverse(bytes.begin(), bytes.end());
  return get_int32(bytes.data());
}

// The bytes as text a human can read: printable ASCII as is, everything else as \xNN.
std::string printable(std::string_view bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  constexpr unsigned char kFirstPrintable = 0x20;
  constexpr unsigned char kLastPrintable = 0x7E;
  std::string out;
  for (const char c : bytes) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= kFirstPrintable && byte <= kLastPrintable && byte != '\\') {
      out += c;
    } else {
      out += "\\x";
      out += kDigits[byte >> 4];
      out += kDigits[byte & 0xF];
    }
  }
  return out;
}

std::string format_error(const std::filesystem::path& path, std::optional<std::uint64_t> offset,
                         const std::string& problem) {
  std::string text = path.string() + ": ";
  if (offset) text += "at byte " + std::to_string(*offset) + ": ";
  return text + problem;
}

}  // namespace

bool is_known(SslLogMessageType type) {
  switch (type) {
    case SslLogMessageType::kBlank:
    case SslLogMessageType::kUnknown:
    case SslLogMessageType::kVision2010:
    case SslLogMessageType::kReferee2013:
    case SslLogMessageType::kVision2014:
    case SslLogMessageType::kTracker2020:
    case SslLogMessageType::kIndex2021:
      return true;
  }
  return false;
}

std::string to_string(SslLogMessageType type) {
  const auto number = std::to_string(static_cast<std::int32_t>(type));
  switch (type) {
    case SslLogMessageType::kBlank:
      return "blank (" + number + ")";
    case SslLogMessageType::kUnknown:
      return "unknown (" + number + ")";
    case SslLogMessageType::kVision2010:
      return "vision 2010 (" + number + ")";
    case SslLogMessageType::kReferee2013:
      return "referee 2013 (" + number + ")";
    case SslLogMessageType::kVision2014:
      return "vision 2014 (" + number + ")";
    case SslLogMessageType::kTracker2020:
      return "tracker 2020 (" + number + ")";
    case SslLogMessageType::kIndex2021:
      return "index 2021 (" + number + ")";
  }
  return "unknown type " + number;
}

SslLogError::SslLogError(const std::filesystem::path& path, std::optional<std::uint64_t> offset,
                         const std::string& problem)
    : std::runtime_error(format_error(path, offset, problem)), path_(path), offset_(offset) {}

void SslLogFileCloser::operator()(std::FILE* file) const {
  std::fclose(file);
}

// ---- Writer ----

SslLogWriter::SslLogWriter(const std::filesystem::path& path) {
  open(path);
}

SslLogWriter::~SslLogWriter() = default;  // the SslLogFileCloser closes; errors cannot be reported

void SslLogWriter::open(const std::filesystem::path& path) {
  file_.reset();
  path_ = path;
  offset_ = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw SslLogError(path_, std::nullopt, "cannot create the file: " + describe_errno(errno));
  }
  file_.reset(file);
  std::array<unsigned char, kSslLogHeader.size() + kInt32Size> header{};
  std::copy(kSslLogHeader.begin(), kSslLogHeader.end(), header.begin());
  put_big_endian(kSslLogVersion, header, kSslLogHeader.size(), kInt32Size);
  write_bytes(header.data(), header.size());
}

void SslLogWriter::require_open() const {
  if (!is_open()) throw SslLogError(path_, std::nullopt, "the log writer is not open");
}

void SslLogWriter::write(std::int64_t timestamp_ns, SslLogMessageType type, std::string_view data) {
  require_open();
  if (data.size() > static_cast<std::size_t>(kSslLogMaxMessageSize)) {
    throw SslLogError(path_, offset_,
                      "message of " + std::to_string(data.size()) + " bytes exceeds the limit of " +
                          std::to_string(kSslLogMaxMessageSize) + " bytes");
  }
  std::array<unsigned char, kSslLogMessageHeaderSize> header{};
  put_big_endian(static_cast<std::uint64_t>(timestamp_ns), header, 0, kInt64Size);
  put_big_endian(static_cast<std::uint32_t>(type), header, kInt64Size, kInt32Size);
  put_big_endian(static_cast<std::uint32_t>(data.size()), header, kInt64Size + kInt32Size,
                 kInt32Size);
  write_bytes(header.data(), header.size());
  write_bytes(data.data(), data.size());
}

void SslLogWriter::write(std::int64_t timestamp_ns, SslLogMessageType type,
                         const google::protobuf::MessageLite& message) {
  require_open();
  if (!message.IsInitialized()) {
    throw SslLogError(path_, offset_,
                      "cannot write " + message.GetTypeName() +
                          ", required fields are missing: " + message.InitializationErrorString());
  }
  std::string data;
  if (!message.SerializeToString(&data)) {
    throw SslLogError(path_, offset_, "cannot serialize " + message.GetTypeName());
  }
  write(timestamp_ns, type, data);
}

void SslLogWriter::write_bytes(const void* data, std::size_t size) {
  if (size == 0) return;
  if (std::fwrite(data, 1, size, file_.get()) != size) {
    throw SslLogError(path_, offset_, "write failed: " + describe_errno(errno));
  }
  offset_ += size;
}

void SslLogWriter::flush() {
  require_open();
  if (std::fflush(file_.get()) != 0) {
    throw SslLogError(path_, std::nullopt, "flush failed: " + describe_errno(errno));
  }
}

void SslLogWriter::close() {
  if (!is_open()) return;
  // Release first: the file is closed whatever happens below.
  std::FILE* file = file_.release();
  const bool had_error = std::ferror(file) != 0;
  const int flush_result = std::fflush(file);
  const int flush_errno = errno;
  const int close_result = std::fclose(file);
  const int close_errno = errno;
  if (flush_result != 0) {
    throw SslLogError(path_, std::nullopt, "flush failed: " + describe_errno(flush_errno));
  }
  if (close_result != 0) {
    throw SslLogError(path_, std::nullopt, "close failed: " + describe_errno(close_errno));
  }
  if (had_error) throw SslLogError(path_, std::nullopt, "an earlier write failed");
}

// ---- Reader ----

SslLogReader::SslLogReader(const std::filesystem::path& path) {
  open(path);
}

void SslLogReader::open(const std::filesystem::path& path) {
  file_.reset();
  path_ = path;
  offset_ = 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw SslLogError(path_, std::nullopt, "cannot open the file: " + describe_errno(errno));
  }
  file_.reset(file);

  std::array<char, kSslLogHeader.size()> header{};
  const std::size_t header_read = read_bytes(header.data(), header.size());
  const std::string_view found(header.data(), header_read);
  if (found.size() >= kGzipMagic.size() &&
      std::equal(
          kGzipMagic.begin(), kGzipMagic.end(), found.begin(),
          [](unsigned char magic, char c) { return magic == static_cast<unsigned char>(c); })) {
    fail(0, "the file is gzip-compressed; decompress it first (gunzip)");
  }
  if (found.empty()) {
    fail(0, "the file is empty: expected the header \"" + std::string(kSslLogHeader) + "\"");
  }
  if (found != kSslLogHeader) {
    if (kSslLogHeader.starts_with(found)) {
      fail(0, "truncated file header: expected the " + std::to_string(kSslLogHeader.size()) +
                  " bytes \"" + std::string(kSslLogHeader) + "\", found only " +
                  std::to_string(found.size()));
    }
    fail(0, "not an SSL log file: it starts with \"" + printable(found) + "\" instead of \"" +
                std::string(kSslLogHeader) + "\"");
  }

  std::array<unsigned char, kInt32Size> version_bytes{};
  const std::size_t version_read = read_bytes(version_bytes.data(), version_bytes.size());
  if (version_read != version_bytes.size()) {
    fail(kSslLogHeader.size(), "truncated file header: the int32 format version is missing (" +
                                   std::to_string(version_read) + " of " +
                                   std::to_string(kInt32Size) + " bytes)");
  }
  const std::int32_t version = get_int32(version_bytes.data());
  if (version != kSslLogVersion) {
    std::string problem = "unsupported format version " + std::to_string(version) +
                          " (supported: " + std::to_string(kSslLogVersion) + ")";
    if (byte_swapped(version) == kSslLogVersion) {
      problem += "; the bytes look little-endian, the format is big-endian";
    }
    fail(kSslLogHeader.size(), problem);
  }
  offset_ = kSslLogHeader.size() + kInt32Size;
}

std::size_t SslLogReader::read_bytes(void* data, std::size_t size) {
  const std::size_t read = std::fread(data, 1, size, file_.get());
  if (read != size && std::ferror(file_.get()) != 0) {
    fail(offset_ + read, "read error: " + describe_errno(errno));
  }
  return read;
}

void SslLogReader::fail(std::uint64_t offset, const std::string& problem) {
  file_.reset();
  throw SslLogError(path_, offset, problem);
}

std::optional<SslLogMessage> SslLogReader::next() {
  if (!is_open()) throw SslLogError(path_, std::nullopt, "the log reader is not open");
  const std::uint64_t start = offset_;
  std::array<unsigned char, kSslLogMessageHeaderSize> header{};
  const std::size_t header_read = read_bytes(header.data(), header.size());
  if (header_read == 0) return std::nullopt;  // the end, between two messages
  if (header_read != header.size()) {
    fail(start, "truncated message header: expected " + std::to_string(header.size()) +
                    " bytes, found " + std::to_string(header_read));
  }
  SslLogMessage message;
  message.offset = start;
  message.timestamp_ns = get_int64(header.data());
  message.type = static_cast<SslLogMessageType>(get_int32(header.data() + kInt64Size));
  const std::int32_t size = get_int32(header.data() + kInt64Size + kInt32Size);
  const std::uint64_t size_offset = start + kInt64Size + kInt32Size;
  if (size < 0) {
    fail(size_offset, "negative message size " + std::to_string(size) + " (message type " +
                          to_string(message.type) + ")");
  }
  if (size > kSslLogMaxMessageSize) {
    fail(size_offset, "message size " + std::to_string(size) + " exceeds the limit of " +
                          std::to_string(kSslLogMaxMessageSize) + " bytes (message type " +
                          to_string(message.type) + "; corrupt file?)");
  }
  offset_ = start + header.size();

  // Grow the buffer chunk by chunk: a size field that lies costs only the bytes that exist.
  const auto wanted = static_cast<std::size_t>(size);
  while (message.data.size() < wanted) {
    const std::size_t have = message.data.size();
    const std::size_t chunk = std::min(kReadChunkSize, wanted - have);
    message.data.resize(have + chunk);
    const std::size_t read = read_bytes(message.data.data() + have, chunk);
    offset_ += read;
    if (read != chunk) {
      fail(start + header.size(), "truncated message body: the header says " +
                                      std::to_string(size) + " bytes, the file has only " +
                                      std::to_string(have + read) + " (message type " +
                                      to_string(message.type) + ")");
    }
  }
  return message;
}

std::vector<SslLogMessage> SslLogReader::read_all() {
  std::vector<SslLogMessage> messages;
  while (auto message = next()) messages.push_back(std::move(*message));
  return messages;
}

void SslLogReader::close() {
  file_.reset();
}

std::vector<SslLogMessage> read_ssl_log(const std::filesystem::path& path) {
  SslLogReader reader(path);
  return reader.read_all();
}

}  // namespace susano
