// JsonWriter: separators, nesting, escapes, and numbers that read back exactly.
#include "common/json_writer.h"

#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace susano {
namespace {

TEST(JsonWriter, SeparatesMembersAndElements) {
  std::string out;
  JsonWriter w(out);
  w.begin_object();
  w.member("a", 1);
  w.key("b");
  w.begin_array();
  w.value(true);
  w.begin_object();
  w.end_object();
  w.begin_array();
  w.end_array();
  w.value("x");
  w.end_array();
  w.member("c", std::uint64_t{7});
  w.end_object();
  EXPECT_EQ(out, R"({"a":1,"b":[true,{},[],"x"],"c":7})");
}

TEST(JsonWriter, IntegralDoublesKeepTheirFraction) {
  std::string out;
  JsonWriter w(out);
  w.begin_array();
  w.value(1.0);
  w.value(-0.0);
  w.value(1e300);
  w.value(0.5);
  w.end_array();
  EXPECT_EQ(out, "[1.0,-0.0,1e+300,0.5]");
}

TEST(JsonWriter, DoublesReadBackBitForBit) {
  const double values[] = {0.1 + 0.2,
                           12.345678901234567,
                           -4.9406564584124654e-324,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),
                           1.0 / 3.0};
  for (const double v : values) {
    std::string out;
    JsonWriter w(out);
    w.value(v);
    EXPECT_EQ(nlohmann::json::parse(out).get<double>(), v) << out;
  }
}

TEST(JsonWriter, EscapesWhatJsonRequires) {
  std::string out;
  JsonWriter w(out);
  const std::string text = std::string("q\"b\\n\nr\rt\t") + '\x01' + "\xc3\xa9";
  w.value(text);
  EXPECT_EQ(out, "\"q\\\"b\\\\n\\nr\\rt\\t\\u0001\xc3\xa9\"");
  EXPECT_EQ(nlohmann::json::parse(out).get<std::string>(), text);
}

TEST(JsonWriter, AppendsToWhatIsThere) {
  std::string out = "prefix ";
  JsonWriter w(out);
  w.begin_object();
  w.member("k", "v");
  w.end_object();
  EXPECT_EQ(out, R"(prefix {"k":"v"})");
}

}  // namespace
}  // namespace susano
