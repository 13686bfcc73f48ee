// The controller registry: names, parameters with kinds and ranges, the command line's NAME=VALUE
// settings, and a library adding its own controller.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/controller_registry.h"
#include "scenarios/scripted/chaser_controller.h"

namespace susano::scenarios {
namespace {

TEST(ControllerRegistry, TheDefaultRegistryHasEveryScriptedOpponent) {
  const ControllerRegistry& r = default_controllers();
  EXPECT_EQ(r.names(), "ai, chaser, idle, marker, passer, runner, shooter, wall");
  for (const ControllerInfo& info : r.controllers()) {
    EXPECT_FALSE(info.summary.empty()) << info.name;
    auto c = r.make(info.name, TeamColor::kYellow);
    ASSERT_NE(c, nullptr) << info.name;
    EXPECT_EQ(c->name(), info.name);
  }
  EXPECT_EQ(r.make("nobody", TeamColor::kBlue), nullptr);
}

TEST(ControllerRegistry, ALibraryAddsANamedFactoryWithParameters) {
  ControllerRegistry r;
  ControllerInfo info;
  info.name = "my_team";
  info.summary = "a test team";
  info.params = {ParamSpec{"speed", "top speed [m/s]", 2.0, 0.1, 5.0},
                 ParamSpec{"aggressive", "attack always", false},
                 ParamSpec{"strategy", "forced strategy", std::string("auto")}};
  double seen_speed = 0.0;
  info.make = [&](TeamColor team, const ControllerParams& p) {
    seen_speed = p.number("speed");
    EXPECT_TRUE(p.flag("aggressive"));
    EXPECT_EQ(p.text("strategy"), "auto");
    return std::make_unique<ChaserController>(team);
  };
  r.add(info);
  EXPECT_THROW(r.add(info), std::invalid_argument) << "names are unique";
  const std::vector<ParamSetting> settings = {{"speed", 3.5}, {"aggressive", true}};
  ASSERT_NE(r.make("my_team", TeamColor::kBlue, settings), nullptr);
  EXPECT_DOUBLE_EQ(seen_speed, 3.5);

  ControllerInfo bad = info;
  bad.name = "bad name";
  EXPECT_THROW(r.add(bad), std::invalid_argument);
  bad.name = "bad_default";
  bad.params = {ParamSpec{"speed", "", 9.0, 0.0, 1.0}};
  EXPECT_THROW(r.add(bad), std::invalid_argument);
}

TEST(ControllerRegistry, SettingsAreCheckedByKindAndRange) {
  const ControllerRegistry& r = default_controllers();
  const ControllerInfo& wall = *r.find("wall");
  std::string error;
  auto s = r.parse_setting(wall, "distance=2.5", error);
  ASSERT_TRUE(s) << error;
  EXPECT_DOUBLE_EQ(std::get<double>(s->value), 2.5);
  EXPECT_FALSE(r.parse_setting(wall, "distance", error));
  EXPECT_NE(error.find("expected NAME=VALUE"), std::string::npos);
  EXPECT_FALSE(r.parse_setting(wall, "distance=far", error));
  EXPECT_NE(error.find("wall.distance must be a number, got 'far'"), std::string::npos);
  EXPECT_FALSE(r.parse_setting(wall, "speed=1", error));
  EXPECT_NE(error.find("unknown parameter 'speed'"), std::string::npos);
  const std::vector<ParamSetting> out_of_range = {{"distance", 100.0}};
  EXPECT_THROW(r.make("wall", TeamColor::kBlue, out_of_range), std::invalid_argument);
  const std::vector<ParamSetting> nan = {{"distance", std::nan("")}};
  EXPECT_THROW(r.make("wall", TeamColor::kBlue, nan), std::invalid_argument);
}

}  // namespace
}  // namespace susano::scenarios
