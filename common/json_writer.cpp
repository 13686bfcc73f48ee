#include "common/json_writer.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace susano {

namespace {
// Long enough for any double in shortest form ("-2.2250738585072014e-308") and any uint64.
constexpr std::size_t kNumberBufferBytes = 32;
}  // namespace

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  const std::uint64_t bit = std::uint64_t{1} << depth_;
  if (has_member_ & bit) out_.push_back(',');
  has_member_ |= bit;
}

void JsonWriter::open(char bracket) {
  separate();
  if (depth_ + 1 >= kMaxDepth) throw std::logic_error("JsonWriter: nesting too deep");
  out_.push_back(bracket);
  ++depth_;
  has_member_ &= ~(std::uint64_t{1} << depth_);
}

void JsonWriter::begin_object() {
  open('{');
}

void JsonWriter::begin_array() {
  open('[');
}

void JsonWriter::end_object() {
  --depth_;
  out_.push_back('}');
}

void JsonWriter::end_array() {
  --depth_;
  out_.push_back(']');
}

void JsonWriter::key(std::string_view name) {
  value(name);
  out_.push_back(':');
  after_key_ = true;
}

void JsonWriter::value(double number) {
  separate();
  char buffer[kNumberBufferBytes];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, number);
  if (error != std::errc()) throw std::logic_error("JsonWriter: number does not fit");
  const std::string_view text(buffer, static_cast<std::size_t>(end - buffer));
  out_.append(text);
  if (text.find_first_of(".e") == std::string_view::npos) out_.append(".0");
}

void JsonWriter::value(std::uint64_t number) {
  separate();
  char buffer[kNumberBufferBytes];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, number);
  if (error != std::errc()) throw std::logic_error("JsonWriter: number does not fit");
  out_.append(buffer, static_cast<std::size_t>(end - buffer));
}

void JsonWriter::value(std::int64_t number) {
  separate();
  char buffer[kNumberBufferBytes];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, number);
  if (error != std::errc()) throw std::logic_error("JsonWriter: number does not fit");
  out_.append(buffer, static_cast<std::size_t>(end - buffer));
}

void JsonWriter::value(bool flag) {
  separate();
  out_.append(flag ? "true" : "false");
}

void JsonWriter::value(std::string_view text) {
  separate();
  static constexpr char kHex[] = "0123456789abcdef";
  constexpr unsigned char kFirstPrintable = 0x20;
  out_.push_back('"');
  for (const char c : text) {
    switch (c) {
      case '"':
        out_.append("\\\"");
        break;
      case '\\':
        out_.append("\\\\");
        break;
      case '\n':
        out_.append("\\n");
        break;
      case '\r':
        out_.append("\\r");
        break;
      case '\t':
        out_.append("\\t");
        break;
      default:
        if (static_cast<unsigned char>(c) < kFirstPrintable) {
          const auto u = static_cast<unsigned char>(c);
          out_.append("\\u00");
          out_.push_back(kHex[u >> 4]);
          out_.push_back(kHex[u & 0xf]);
        } else {
          out_.push_back(c);
        }
    }
  }
  out_.push_back('"');
}

}  // namespace susano
