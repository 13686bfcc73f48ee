// SSL log files, the league's recording format (ssl-logtools, ssl-go-tools): a reader and a writer.
// The format is described in common/SSL_LOG_FORMAT.md.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace google::protobuf {
class MessageLite;
}  // namespace google::protobuf

namespace susano {

/// The message type field of a log message. A file may hold any other int32 value; readers keep
/// it as it is (an enum with a fixed underlying type holds every int32), see is_known().
enum class SslLogMessageType : std::int32_t {
  kBlank = 0,        ///< to be ignored
  kUnknown = 1,      ///< not recorded: guess by parsing
  kVision2010 = 2,   ///< SSL-Vision wrapper of the 2010 protocol
  kReferee2013 = 3,  ///< `Referee` (2013 protocol, the game controller's message)
  kVision2014 = 4,   ///< `SSL_WrapperPacket` (2014 protocol, current)
  kTracker2020 = 5,  ///< `TrackerWrapperPacket`
  kIndex2021 = 6,    ///< index of message offsets, last message of an indexed file
};

/// True for the types listed in SslLogMessageType.
bool is_known(SslLogMessageType type);

/// "vision 2014 (4)" for a known type, "unknown type 42" otherwise.
std::string to_string(SslLogMessageType type);

/// The 12 ASCII bytes a log file starts with.
inline constexpr std::string_view kSslLogHeader = "SSL_LOG_FILE";
/// The only format version there is; written as a big-endian int32 after the header.
inline constexpr std::int32_t kSslLogVersion = 1;
/// Bytes of a message header: int64 timestamp, int32 type, int32 size.
inline constexpr std::size_t kSslLogMessageHeaderSize = 16;
/// Largest message body read or written [bytes]. Real packets are below 64 KiB (UDP); the cap
/// stops a corrupt size field from allocating gigabytes.
inline constexpr std::int32_t kSslLogMaxMessageSize = 64 * 1024 * 1024;

/// One message of a log file.
struct SslLogMessage {
  std::int64_t timestamp_ns = 0;  ///< receiver timestamp [ns]
  SslLogMessageType type = SslLogMessageType::kBlank;
  std::string data;          ///< the serialized message, as recorded
  std::uint64_t offset = 0;  ///< byte offset of the message header in the file
};

/// A log file could not be read or written. what() names the file, the byte offset (when there is
/// one) and what was wrong.
class SslLogError : public std::runtime_error {
 public:
  SslLogError(const std::filesystem::path& path, std::optional<std::uint64_t> offset,
              const std::string& problem);

  const std::filesystem::path& path() const { return path_; }
  /// Byte offset in the file where the problem is, if it is about the file's content.
  std::optional<std::uint64_t> offset() const { return offset_; }

 private:
  std::filesystem::path path_;
  std::optional<std::uint64_t> offset_;
};

/// Closes a log file's stream (the writer's and the reader's std::unique_ptr deleter).
struct SslLogFileCloser {
  void operator()(std::FILE* file) const;
};

/// Writes a log file: the header on open, then one message per write(). Errors throw SslLogError.
class SslLogWriter {
 public:
  SslLogWriter() = default;
  /// Same as open(path).
  explicit SslLogWriter(const std::filesystem::path& path);
  /// Closes the file if still open; an error there is lost, so call close() to see it.
  ~SslLogWriter();
  SslLogWriter(SslLogWriter&&) noexcept = default;
  SslLogWriter& operator=(SslLogWriter&&) noexcept = default;
  SslLogWriter(const SslLogWriter&) = delete;
  SslLogWriter& operator=(const SslLogWriter&) = delete;

  /// Creates (or truncates) the file and writes the header and version. Closes a file already open.
  void open(const std::filesystem::path& path);
  bool is_open() const { return file_ != nullptr; }

  /// Appends one message; `data` is the serialized message, at most kSslLogMaxMessageSize bytes.
  void write(std::int64_t timestamp_ns, SslLogMessageType type, std::string_view data);
  /// Serializes `message` (all required fields must be set) and appends it.
  void write(std::int64_t timestamp_ns, SslLogMessageType type,
             const google::protobuf::MessageLite& message);

  /// Pushes buffered bytes to the operating system.
  void flush();
  /// Flushes and closes; throws if any byte could not be written. Does nothing if not open.
  void close();

  const std::filesystem::path& path() const { return path_; }
  /// Bytes written so far, header included.
  std::uint64_t offset() const { return offset_; }

 private:
  void write_bytes(const void* data, std::size_t size);
  void require_open() const;

  std::unique_ptr<std::FILE, SslLogFileCloser> file_;
  std::filesystem::path path_;
  std::uint64_t offset_ = 0;
};

/// Reads a log file message by message. Every length is checked before it is used; any problem
/// throws SslLogError and closes the reader.
class SslLogReader {
 public:
  SslLogReader() = default;
  /// Same as open(path).
  explicit SslLogReader(const std::filesystem::path& path);

  /// Opens the file and checks the header and the format version.
  void open(const std::filesystem::path& path);
  bool is_open() const { return file_ != nullptr; }

  /// The next message, or nullopt at the end of the file (a file may end only between messages).
  std::optional<SslLogMessage> next();
  /// All messages from the current position to the end.
  std::vector<SslLogMessage> read_all();

  void close();

  const std::filesystem::path& path() const { return path_; }
  /// Byte offset of the next message.
  std::uint64_t offset() const { return offset_; }

 private:
  // Reads up to `size` bytes; fewer only at the end of the file. Throws on a read error.
  std::size_t read_bytes(void* data, std::size_t size);
  // Closes the reader and throws an error about the byte at `offset`.
  [[noreturn]] void fail(std::uint64_t offset, const std::string& problem);

  std::unique_ptr<std::FILE, SslLogFileCloser> file_;
  std::filesystem::path path_;
  std::uint64_t offset_ = 0;
};

/// Reads a whole log file.
std::vector<SslLogMessage> read_ssl_log(const std::filesystem::path& path);

}  // namespace susano
