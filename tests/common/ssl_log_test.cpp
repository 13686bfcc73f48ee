// Tests of the SSL log file reader and writer: exact bytes, round trips, and every kind of broken
// file (missing, wrong header or version, truncated anywhere, lying size fields, random bytes).
#include "common/ssl_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "messages_robocup_ssl_wrapper.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano {
namespace {

namespace fs = std::filesystem;

std::string bytes(std::initializer_list<std::uint8_t> octets) {
  return std::string(octets.begin(), octets.end());
}

// "SSL_LOG_FILE" and version 1 as a big-endian int32.
const std::string kFileHeader = std::string(kSslLogHeader) + bytes({0x00, 0x00, 0x00, 0x01});

// A message as it is framed in a file: int64 timestamp, int32 type, int32 size, all big-endian.
std::string framed(std::uint64_t timestamp, std::uint32_t type, std::uint32_t size,
                   const std::string& body) {
  std::string out;
  for (int shift = 56; shift >= 0; shift -= 8) out += static_cast<char>(timestamp >> shift);
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>(type >> shift);
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>(size >> shift);
  return out + body;
}

SSL_WrapperPacket make_wrapper(std::uint32_t frame_number) {
  SSL_WrapperPacket packet;
  SSL_DetectionFrame* frame = packet.mutable_detection();
  frame->set_frame_number(frame_number);
  frame->set_t_capture(1.5);
  frame->set_t_sent(1.5125);
  frame->set_camera_id(0);
  SSL_DetectionBall* ball = frame->add_balls();
  ball->set_confidence(0.9F);
  ball->set_x(120.0F);
  ball->set_y(-45.0F);
  ball->set_pixel_x(300.0F);
  ball->set_pixel_y(200.0F);
  packet.set_source(SSL_SOURCE_OTHER);
  return packet;
}

Referee make_referee(std::uint32_t command_counter) {
  Referee referee;
  referee.set_packet_timestamp(1767225600000000U);
  referee.set_stage(Referee::NORMAL_FIRST_HALF);
  referee.set_command(Referee::STOP);
  referee.set_command_counter(command_counter);
  referee.set_command_timestamp(1767225600000000U);
  for (Referee::TeamInfo* team : {referee.mutable_yellow(), referee.mutable_blue()}) {
    team->set_name("team");
    team->set_score(0);
    team->set_red_cards(0);
    team->set_yellow_cards(0);
    team->set_timeouts(4);
    team->set_timeout_time(300000000);
    team->set_goalkeeper(0);
  }
  return referee;
}

class SslLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("susano_ssl_log_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path write_raw(const std::string& name, const std::string& content) const {
    const fs::path path = file(name);
    std::ofstream out(path, std::ios::binary);
    out << content;
    return path;
  }

  static std::string read_raw(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  // Reads the whole file and returns the error; fails the test if there is none.
  static SslLogError read_error(const fs::path& path) {
    try {
      read_ssl_log(path);
    } catch (const SslLogError& error) {
      return error;
    }
    ADD_FAILURE() << "no error reading " << path;
    return SslLogError(path, std::nullopt, "no error");
  }

  fs::path dir_;
};

TEST_F(SslLogTest, WritesExactBytes) {
  const fs::path path = file("exact.log");
  SslLogWriter writer(path);
  writer.write(0x0102030405060708, SslLogMessageType::kVision2014, "abc");
  writer.write(-1, SslLogMessageType::kReferee2013, "");
  writer.close();
  const std::string expected =
      "SSL_LOG_FILE" + bytes({0x00, 0x00, 0x00, 0x01}) +         // header, version 1
      bytes({0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08}) +  // timestamp, big-endian
      bytes({0x00, 0x00, 0x00, 0x04}) +                          // type: vision 2014
      bytes({0x00, 0x00, 0x00, 0x03}) + "abc" +                  // size 3, body
      bytes({0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}) +  // timestamp -1
      bytes({0x00, 0x00, 0x00, 0x03}) +                          // type: referee 2013
      bytes({0x00, 0x00, 0x00, 0x00});                           // size 0, no body
  EXPECT_EQ(read_raw(path), expected);
  EXPECT_EQ(writer.offset(), expected.size());
}

TEST_F(SslLogTest, RoundTripOfVisionAndRefereeMessages) {
  const fs::path path = file("round_trip.log");
  constexpr std::int64_t kStart = 1767225600000000000;  // [ns]
  constexpr std::int64_t kFramePeriod = 16666667;       // [ns], 60 Hz
  constexpr int kFrames = 5;
  {
    SslLogWriter writer(path);
    for (int i = 0; i < kFrames; ++i) {
      writer.write(kStart + i * kFramePeriod, SslLogMessageType::kVision2014,
                   make_wrapper(static_cast<std::uint32_t>(i)));
      if (i % 2 == 0) {
        writer.write(kStart + i * kFramePeriod + 1, SslLogMessageType::kReferee2013,
                     make_referee(static_cast<std::uint32_t>(i)));
      }
    }
    writer.write(kStart + kFrames * kFramePeriod, SslLogMessageType::kBlank, "ignored");
    writer.close();
  }

  SslLogReader reader(path);
  std::vector<SslLogMessage> messages = reader.read_all();
  EXPECT_FALSE(reader.next().has_value());     // stays at the end
  constexpr std::size_t kRefereeMessages = 3;  // frames 0, 2, 4
  ASSERT_EQ(messages.size(), kFrames + kRefereeMessages + 1);

  std::uint64_t expected_offset = kFileHeader.size();
  int frame = 0;
  for (std::size_t i = 0; i + 1 < messages.size(); ++i) {
    const SslLogMessage& message = messages[i];
    EXPECT_EQ(message.offset, expected_offset);
    expected_offset += kSslLogMessageHeaderSize + message.data.size();
    if (message.type == SslLogMessageType::kVision2014) {
      EXPECT_EQ(message.timestamp_ns, kStart + frame * kFramePeriod);
      SSL_WrapperPacket packet;
      ASSERT_TRUE(packet.ParseFromString(message.data));
      EXPECT_EQ(packet.SerializeAsString(),
                make_wrapper(static_cast<std::uint32_t>(frame)).SerializeAsString());
      ++frame;
    } else {
      ASSERT_EQ(message.type, SslLogMessageType::kReferee2013);
      EXPECT_EQ(message.timestamp_ns, kStart + (frame - 1) * kFramePeriod + 1);
      Referee referee;
      ASSERT_TRUE(referee.ParseFromString(message.data));
      EXPECT_EQ(referee.command_counter(), static_cast<std::uint32_t>(frame - 1));
    }
  }
  EXPECT_EQ(frame, kFrames);
  EXPECT_EQ(messages.back().type, SslLogMessageType::kBlank);
  EXPECT_EQ(messages.back().data, "ignored");
  EXPECT_EQ(reader.offset(), fs::file_size(path));
}

TEST_F(SslLogTest, HeaderOnlyFileHasNoMessages) {
  const fs::path path = write_raw("empty.log", kFileHeader);
  EXPECT_TRUE(read_ssl_log(path).empty());
}

TEST_F(SslLogTest, UnknownTypeIsKeptAndReportedByNumber) {
  constexpr std::uint32_t kOddType = 42;
  const fs::path path = write_raw(
      "odd.log", kFileHeader + framed(7, kOddType, 2, "hi") + framed(8, 0xFFFFFFFF, 0, ""));
  const std::vector<SslLogMessage> messages = read_ssl_log(path);
  ASSERT_EQ(messages.size(), 2U);
  EXPECT_EQ(static_cast<std::int32_t>(messages[0].type), 42);
  EXPECT_FALSE(is_known(messages[0].type));
  EXPECT_EQ(to_string(messages[0].type), "unknown type 42");
  EXPECT_EQ(messages[0].data, "hi");
  EXPECT_EQ(static_cast<std::int32_t>(messages[1].type), -1);
  EXPECT_EQ(to_string(messages[1].type), "unknown type -1");
  EXPECT_TRUE(is_known(SslLogMessageType::kIndex2021));
  EXPECT_EQ(to_string(SslLogMessageType::kVision2014), "vision 2014 (4)");
}

// ssl-go-tools' index: the last message has type 6 and its size covers the offsets, an int64
// back-offset and the marker "INDEXED", so the file still ends on a message boundary.
TEST_F(SslLogTest, IndexedFileReadsAsOrdinaryMessages) {
  const std::string first = framed(1, 4, 1, "x");
  const std::string offsets = bytes({0, 0, 0, 0, 0, 0, 0, 16});      // first message at byte 16
  const std::string back_offset = bytes({0, 0, 0, 0, 0, 0, 0, 39});  // 8 + 16 + 15 bytes
  const std::string index = framed(0, 6, 23, offsets + back_offset + "INDEXED");
  const fs::path path = write_raw("indexed.log", kFileHeader + first + index);
  const std::vector<SslLogMessage> messages = read_ssl_log(path);
  ASSERT_EQ(messages.size(), 2U);
  EXPECT_EQ(messages[1].type, SslLogMessageType::kIndex2021);
  EXPECT_TRUE(messages[1].data.ends_with("INDEXED"));
}

TEST_F(SslLogTest, MissingFile) {
  const fs::path path = file("does_not_exist.log");
  const SslLogError error = read_error(path);
  EXPECT_EQ(error.path(), path);
  EXPECT_FALSE(error.offset().has_value());
  EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("No such file"), std::string::npos) << error.what();
}

TEST_F(SslLogTest, DirectoryIsAReadError) {
  const SslLogError error = read_error(dir_);
  EXPECT_NE(std::string(error.what()).find("read error"), std::string::npos) << error.what();
}

TEST_F(SslLogTest, WrongHeader) {
  const SslLogError error =
      read_error(write_raw("wrong.log", "SSL_LOG_FILX" + bytes({0x00, 0x00, 0x00, 0x01})));
  EXPECT_EQ(error.offset(), 0U);
  EXPECT_NE(std::string(error.what()).find("not an SSL log file"), std::string::npos)
      << error.what();
  EXPECT_NE(std::string(error.what()).find("SSL_LOG_FILX"), std::string::npos) << error.what();

  const SslLogError binary = read_error(write_raw("binary.log", bytes({0x00, 0x01, 0xFF})));
  EXPECT_NE(std::string(binary.what()).find("\\x00\\x01\\xff"), std::string::npos) << binary.what();

  const SslLogError gzip = read_error(write_raw("log.gz", bytes({0x1F, 0x8B, 0x08, 0x00})));
  EXPECT_NE(std::string(gzip.what()).find("gzip"), std::string::npos) << gzip.what();

  const SslLogError empty = read_error(write_raw("empty_file.log", ""));
  EXPECT_NE(std::string(empty.what()).find("empty"), std::string::npos) << empty.what();
}

TEST_F(SslLogTest, WrongVersion) {
  const SslLogError error =
      read_error(write_raw("v2.log", std::string(kSslLogHeader) + bytes({0x00, 0x00, 0x00, 0x02})));
  EXPECT_EQ(error.offset(), kSslLogHeader.size());
  EXPECT_NE(std::string(error.what()).find("unsupported format version 2"), std::string::npos)
      << error.what();

  // Version 1 written little-endian reads as 16777216; the error says why.
  const SslLogError swapped =
      read_error(write_raw("le.log", std::string(kSslLogHeader) + bytes({0x01, 0x00, 0x00, 0x00})));
  EXPECT_NE(std::string(swapped.what()).find("16777216"), std::string::npos) << swapped.what();
  EXPECT_NE(std::string(swapped.what()).find("little-endian"), std::string::npos) << swapped.what();
}

TEST_F(SslLogTest, HugeOrNegativeSizeIsRejectedBeforeReading) {
  // Size 0x7FFFFFFF (2 GiB) with a 3-byte body: rejected by the cap, nothing allocated.
  const SslLogError huge =
      read_error(write_raw("huge.log", kFileHeader + framed(1, 4, 0x7FFFFFFF, "abc")));
  EXPECT_EQ(huge.offset(), kFileHeader.size() + 12);  // the size field of the first message
  EXPECT_NE(std::string(huge.what()).find("exceeds the limit"), std::string::npos) << huge.what();

  const SslLogError just_above = read_error(write_raw(
      "above.log",
      kFileHeader + framed(1, 4, static_cast<std::uint32_t>(kSslLogMaxMessageSize) + 1, "")));
  EXPECT_NE(std::string(just_above.what()).find("exceeds the limit"), std::string::npos);

  const SslLogError negative =
      read_error(write_raw("negative.log", kFileHeader + framed(1, 3, 0xFFFFFFFF, "")));
  EXPECT_NE(std::string(negative.what()).find("negative message size -1"), std::string::npos)
      << negative.what();
  EXPECT_NE(std::string(negative.what()).find("referee 2013"), std::string::npos)
      << negative.what();

  // Within the cap but longer than the file: a truncated body, read chunk by chunk.
  const SslLogError lying = read_error(write_raw(
      "lying.log",
      kFileHeader + framed(1, 4, static_cast<std::uint32_t>(kSslLogMaxMessageSize), "abc")));
  EXPECT_NE(std::string(lying.what()).find("truncated message body"), std::string::npos)
      << lying.what();
  EXPECT_NE(std::string(lying.what()).find("only 3"), std::string::npos) << lying.what();
}

// Cuts a valid two-message file after every byte and checks what the reader says.
TEST_F(SslLogTest, TruncatedFileAtEveryPoint) {
  const std::string first = framed(10, 4, 5, "hello");
  const std::string second = framed(20, 3, 3, "abc");
  const std::string full = kFileHeader + first + second;
  const std::size_t first_end = kFileHeader.size() + first.size();

  for (std::size_t cut = 0; cut <= full.size(); ++cut) {
    SCOPED_TRACE("cut after " + std::to_string(cut) + " bytes");
    const fs::path path = write_raw("cut_" + std::to_string(cut) + ".log", full.substr(0, cut));
    const bool at_boundary = cut == kFileHeader.size() || cut == first_end || cut == full.size();
    if (at_boundary) {
      const std::vector<SslLogMessage> messages = read_ssl_log(path);
      EXPECT_EQ(messages.size(), cut == kFileHeader.size() ? 0U : cut == first_end ? 1U : 2U);
      continue;
    }
    const SslLogError error = read_error(path);
    const std::string what = error.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    ASSERT_TRUE(error.offset().has_value()) << what;
    if (cut == 0) {
      EXPECT_NE(what.find("empty"), std::string::npos) << what;
    } else if (cut < kSslLogHeader.size()) {
      EXPECT_NE(what.find("truncated file header"), std::string::npos) << what;
    } else if (cut < kFileHeader.size()) {
      EXPECT_NE(what.find("format version is missing"), std::string::npos) << what;
    } else {
      const std::size_t message_start = cut < first_end ? kFileHeader.size() : first_end;
      if (cut < message_start + kSslLogMessageHeaderSize) {
        EXPECT_NE(what.find("truncated message header"), std::string::npos) << what;
        EXPECT_EQ(*error.offset(), message_start) << what;
      } else {
        EXPECT_NE(what.find("truncated message body"), std::string::npos) << what;
        EXPECT_EQ(*error.offset(), message_start + kSslLogMessageHeaderSize) << what;
      }
    }
  }
}

TEST_F(SslLogTest, ReaderStopsAfterAnErrorAndReportsIt) {
  const fs::path path = write_raw("bad.log", kFileHeader + framed(1, 4, 1, "x") + "trailing");
  SslLogReader reader(path);
  ASSERT_TRUE(reader.next().has_value());
  EXPECT_THROW(reader.next(), SslLogError);  // 8 bytes cannot be a message header
  EXPECT_FALSE(reader.is_open());
  EXPECT_THROW(reader.next(), SslLogError);  // not open any more, not a crash
}

// Random bytes after a valid header: the reader ends or throws SslLogError, never anything else,
// and it always terminates (every message consumes at least its 16-byte header).
TEST_F(SslLogTest, RandomBytesNeverCrashOrHang) {
  constexpr int kFiles = 200;
  constexpr std::size_t kMaxLength = 200;
  std::mt19937 random(12345);  // fixed seed: the same files every run
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, kMaxLength);
  int errors = 0;
  for (int i = 0; i < kFiles; ++i) {
    std::string content = kFileHeader;
    const std::size_t n = length(random);
    for (std::size_t k = 0; k < n; ++k) content += static_cast<char>(byte(random));
    const fs::path path = write_raw("random.log", content);
    try {
      read_ssl_log(path);
    } catch (const SslLogError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);
}

TEST_F(SslLogTest, WriterErrors) {
  EXPECT_THROW(SslLogWriter(dir_ / "no_such_dir" / "x.log"), SslLogError);

  SslLogWriter writer(file("w.log"));
  // A referee message without its required fields is refused, with the names of the fields.
  Referee incomplete;
  try {
    writer.write(0, SslLogMessageType::kReferee2013, incomplete);
    ADD_FAILURE() << "no error";
  } catch (const SslLogError& error) {
    EXPECT_NE(std::string(error.what()).find("packet_timestamp"), std::string::npos)
        << error.what();
  }
  writer.close();
  writer.close();  // closing twice is harmless
  EXPECT_THROW(writer.write(0, SslLogMessageType::kBlank, "x"), SslLogError);
  EXPECT_EQ(read_raw(file("w.log")), kFileHeader);  // nothing of the refused message
}

TEST_F(SslLogTest, WriterRefusesOversizedMessage) {
  SslLogWriter writer(file("big.log"));
  const std::string too_big(static_cast<std::size_t>(kSslLogMaxMessageSize) + 1, 'x');
  EXPECT_THROW(writer.write(0, SslLogMessageType::kUnknown, too_big), SslLogError);
  writer.close();
  EXPECT_EQ(fs::file_size(file("big.log")), kFileHeader.size());
}

// A full disk is reported by close() at the latest (stdio buffers the bytes).
TEST_F(SslLogTest, WriterReportsFullDisk) {
  const fs::path full_device = "/dev/full";
  if (!fs::exists(full_device)) GTEST_SKIP() << "no /dev/full here";
  SslLogWriter writer;
  bool reported = false;
  try {
    writer.open(full_device);
    writer.write(0, SslLogMessageType::kBlank, "x");
    writer.close();
  } catch (const SslLogError& error) {
    reported = true;
    EXPECT_NE(std::string(error.what()).find("/dev/full"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(reported);
}

}  // namespace
}  // namespace susano
