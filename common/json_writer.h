// A small streaming JSON writer that appends to a caller's string: no document tree, no
// allocation once the string has grown, numbers in their shortest exact form. For trace lines,
// which are written every tick of every recorded match.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace susano {

class JsonWriter {
 public:
  /// Appends to `out`, which must outlive the writer.
  explicit JsonWriter(std::string& out) : out_(out) {}

  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  /// The key of the next member of the current object.
  void key(std::string_view name);

  /// A finite number in the shortest form that reads back to the same double; integral values
  /// keep a ".0" so that the reader sees a floating-point number. The caller checks finiteness.
  void value(double number);
  void value(std::uint64_t number);
  void value(std::int64_t number);
  void value(std::uint32_t number) { value(std::uint64_t{number}); }
  void value(int number) { value(std::int64_t{number}); }
  void value(bool flag);
  /// A string, escaped as JSON requires.
  void value(std::string_view text);
  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }

  /// key() then value().
  template <typename T>
  void member(std::string_view name, const T& v) {
    key(name);
    value(v);
  }

 private:
  void separate();
  void open(char bracket);

  // Nesting of at most 64 levels: bit `depth_` says whether the current container has a member.
  static constexpr int kMaxDepth = 64;
  std::string& out_;
  std::uint64_t has_member_ = 0;
  int depth_ = 0;
  bool after_key_ = false;
};

}  // namespace susano
