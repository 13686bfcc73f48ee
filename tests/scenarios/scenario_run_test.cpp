// Running scenarios: the four expectation forms judged as specified (with the failing time and
// values), early stops, expected failures, parallel runs identical to serial ones, JUnit XML.
#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>

#include "scenarios/controller_registry.h"
#include "scenarios/file/scenario_file.h"
#include "scenarios/runner/batch_run.h"
#include "scenarios/runner/junit_report.h"
#include "scenarios/runner/scenario_run.h"

namespace susano::scenarios {
namespace {

/// A rolling ball on an empty field, no referee: it starts at (-2, 0) at 2 m/s along +x.
std::string rolling_ball(const std::string& expectations, double time_limit = 3.0) {
  return "name: \"rolling\"\ntime_limit: " + std::to_string(time_limit) +
         "\nreferee { autoref: false }\nball { position { x: -2 y: 0 } velocity { x: 2 y: 0 } "
         "rolling: true }\n" +
         expectations;
}

RunResult run(const std::string& text, std::uint64_t seed = 1) {
  const Scenario s = parse_scenario(text, "mem.scenario", default_controllers());
  RunOptions o;
  o.seed = seed;
  return run_scenario(s, default_controllers(), o);
}

TEST(ScenarioRun, EventuallyPassesAtTheFirstTickItHoldsAndTheRunStopsThere) {
  const RunResult r =
      run(rolling_ball("expect { eventually { ball_in { region { rectangle { min { x: -1 y: -1 } "
                       "max { x: 0 y: 1 } } } } } }\n"));
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.reason();
  // 1 m at 2 m/s (rolling at 0.33 m/s^2): a little over 0.5 s; the run ends as it is decided.
  EXPECT_GT(r.sim_time, 0.5);
  EXPECT_LT(r.sim_time, 0.6);
}

TEST(ScenarioRun, EventuallyFailsAtTheEndOfItsWindowWithTheValues) {
  const RunResult r = run(rolling_ball(
      "expect { name: \"too far\" eventually { ball_in { region { circle { center { x: 3 y: 0 } "
      "radius: 0.1 } } } } until: 1.5 }\n"));
  ASSERT_EQ(r.verdict, Verdict::kFail);
  ASSERT_EQ(r.failures.size(), 1u);
  const ExpectationFailure& f = r.failures[0];
  EXPECT_EQ(f.name, "too far");
  EXPECT_EQ(f.line, 5);
  EXPECT_NEAR(f.time, 1.5, 0.02);
  EXPECT_NE(f.message.find("never true between"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("ball at ("), std::string::npos) << f.message;
  EXPECT_NE(r.reason().find("expectation 1 \"too far\" (line 5)"), std::string::npos) << r.reason();
}

TEST(ScenarioRun, AlwaysAndNeverBreakAtTheFirstWrongTick) {
  const RunResult always = run(rolling_ball(
      "expect { always { ball_in { region { rectangle { min { x: -3 y: -1 } max { x: -1 y: 1 } } "
      "} } } }\n"));
  ASSERT_EQ(always.verdict, Verdict::kFail);
  // The ball leaves x < -1 after about 0.5 s.
  EXPECT_NEAR(always.failures[0].time, 0.51, 0.03);
  EXPECT_NE(always.failures[0].message.find("false at"), std::string::npos);

  const RunResult never = run(rolling_ball("expect { never { ball_speed { max: 1.9 } } }\n"));
  ASSERT_EQ(never.verdict, Verdict::kFail);
  EXPECT_NE(never.failures[0].message.find("true at"), std::string::npos);
  EXPECT_NE(never.failures[0].message.find("ball speed"), std::string::npos);

  const RunResult fine = run(rolling_ball(
      "expect { always { ball_in { region { area: FIELD } } } }\nexpect { never { goal {} } }\n"));
  EXPECT_EQ(fine.verdict, Verdict::kPass) << fine.reason();
  EXPECT_GT(fine.sim_time, 2.99) << "always and never are open to the end";
}

TEST(ScenarioRun, WithinADeadlineAfterATrigger) {
  // The ball passes x = -1.5 at about 0.25 s and x = -1 at about 0.5 s.
  const std::string trigger =
      "after { ball_in { region { rectangle { min { x: -1.5 y: -1 } max { x: 4 y: 1 } } } } }\n";
  const std::string target =
      "holds { ball_in { region { rectangle { min { x: -1 y: -1 } max { x: 4 y: 1 } } } } }";
  EXPECT_EQ(run(rolling_ball("expect { " + trigger + " within { seconds: 0.5 " + target + " } }\n"))
                .verdict,
            Verdict::kPass);
  const RunResult late =
      run(rolling_ball("expect { " + trigger + " within { seconds: 0.1 " + target + " } }\n"));
  ASSERT_EQ(late.verdict, Verdict::kFail);
  EXPECT_NE(late.failures[0].message.find("the trigger held at"), std::string::npos)
      << late.failures[0].message;
  // Without a trigger the deadline counts from the start of the window.
  EXPECT_EQ(run(rolling_ball("expect { within { seconds: 0.3 " + target + " } }\n")).verdict,
            Verdict::kFail);
}

TEST(ScenarioRun, LogicAndEver) {
  EXPECT_EQ(run(rolling_ball("expect { eventually { all { of { ever { ball_speed { max: 1.95 } } "
                             "} of { ball_in { region { area: BLUE_HALF } } } } } }\n"))
                .verdict,
            Verdict::kPass);
  EXPECT_EQ(run(rolling_ball("expect { always { any { of { ball_speed { min: 5 } } of { not { "
                             "goal {} } } } } }\n"))
                .verdict,
            Verdict::kPass);
}

TEST(ScenarioRun, AnExpectedToFailScenarioWithAMissingControllerFailsWithoutRunning) {
  const RunResult r = run(
      "name: \"x\"\ntime_limit: 5\nexpected_to_fail: \"needs the AI\"\nblue { controller { name: "
      "\"ai2\" } }\nexpect { eventually { goal {} } }\n");
  EXPECT_EQ(r.verdict, Verdict::kFail);
  EXPECT_TRUE(r.expected_to_fail);
  EXPECT_NE(r.reason().find("controller 'ai2' is not available"), std::string::npos);
  EXPECT_EQ(r.sim_time, 0.0);
}

TEST(ScenarioRun, ScriptsKickAndReceiveAndTheAnalysisSeesThePass) {
  const RunResult r = run(R"(name: "pass"
time_limit: 5
referee { autoref: false }
ball { position { x: -1 y: 0 } }
blue {
  robot { id: 1 position { x: -1.0965 y: 0 } action { kick { target { x: 1.4 y: 0 } arrival_speed: 0.8 } } }
  robot { id: 2 position { x: 1.5 y: 0 } orientation_deg: 180 action { receive {} } }
}
expect { eventually { pass_completed { from { team: BLUE id: 1 } to { team: BLUE id: 2 } } } }
)");
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.reason();
  EXPECT_EQ(r.play.team(TeamColor::kBlue).passes_completed, 1);
}

TEST(ScenarioRun, TheSeedChangesTheNoiseNotTheVerdictOfARobustScenario) {
  const std::string text = rolling_ball(
      "realism { preset: \"realistic\" }\nexpect { always { ball_in { region { area: FIELD } } } "
      "}\n");
  const RunResult a = run(text, 1), b = run(text, 2), c = run(text, 1);
  EXPECT_EQ(a.verdict, Verdict::kPass);
  EXPECT_EQ(a.trace_hash, c.trace_hash) << "same seed, same run";
  EXPECT_EQ(a.seed, 1u);
  EXPECT_EQ(b.seed, 2u);
}

TEST(ScenarioRun, APinnedRealismIsNotReplacedByTheRunnersPreset) {
  const auto run_with = [](const std::string& realism, std::optional<std::string> preset) {
    // A kick: the realistic kicker's noise changes where the ball goes.
    const Scenario s = parse_scenario(
        "name: \"kick\"\ntime_limit: 1\nreferee { autoref: false }\nball { position { x: -1 y: "
        "0 } }\nblue { robot { id: 1 position { x: -1.0965 y: 0 } action { kick { target { x: 1 "
        "y: 0 } speed: 2 } } } }\n" +
            realism + "expect { always { ball_in { region { area: FIELD } } } }\n",
        "mem.scenario", default_controllers());
    RunOptions o;
    o.realism_preset = std::move(preset);
    return run_scenario(s, default_controllers(), o).trace_hash;
  };
  const std::string pinned = "realism { preset: \"none\" pinned: true }\n";
  const std::string loose = "realism { preset: \"none\" }\n";
  EXPECT_EQ(run_with(pinned, "realistic"), run_with(pinned, std::nullopt));
  EXPECT_NE(run_with(loose, "realistic"), run_with(loose, std::nullopt)) << "not pinned: replaced";
}

TEST(BatchRun, ParallelRunsGiveTheSameResultsInTheSameOrder) {
  std::vector<Scenario> scenarios;
  for (const char* file : {"physics/straight_kick_stops.scenario", "set_plays/stop.scenario",
                           "passing/slow_pass_trapped.scenario"}) {
    scenarios.push_back(load_scenario(std::string(SUSANO_SOURCE_DIR) + "/scenarios/" + file,
                                      default_controllers()));
  }
  BatchOptions serial;
  serial.seeds = 2;
  serial.jobs = 1;
  BatchOptions parallel = serial;
  parallel.jobs = 3;
  std::vector<std::string> order;
  const auto a = run_batch(scenarios, default_controllers(), serial);
  const auto b = run_batch(scenarios, default_controllers(), parallel, [&](const RunResult& r) {
    order.push_back(r.path + "#" + std::to_string(r.seed));
  });
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  ASSERT_EQ(order.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].path, b[i].path);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].verdict, b[i].verdict);
    EXPECT_EQ(a[i].trace_hash, b[i].trace_hash) << a[i].path << " seed " << a[i].seed;
    EXPECT_EQ(a[i].reason(), b[i].reason());
    EXPECT_EQ(order[i], b[i].path + "#" + std::to_string(b[i].seed)) << "handed out in order";
  }
  const auto tallies = tally(a);
  ASSERT_EQ(tallies.size(), 3u);
  EXPECT_EQ(tallies[0].runs, 2);
}

TEST(JunitReport, CountsFailuresAndSkipsExpectedFailures) {
  RunResult pass;
  pass.name = "a <b>";
  pass.path = "scenarios/x/a.scenario";
  pass.seed = 1;
  pass.verdict = Verdict::kPass;
  RunResult fail = pass;
  fail.seed = 2;
  fail.verdict = Verdict::kFail;
  fail.failures.push_back({0, "e & f", 3, 1.5, "false at 1.500 s: \"x\" < y"});
  RunResult xfail = pass;
  xfail.path = "scenarios/x/b.scenario";
  xfail.name = "b";
  xfail.expected_to_fail = true;
  xfail.verdict = Verdict::kFail;
  xfail.failures.push_back({0, "g", 1, 0.0, "not yet"});
  std::ostringstream out;
  write_junit(out, {pass, fail, xfail});
  const std::string xml = out.str();
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  EXPECT_NE(xml.find("<testsuites name=\"susano scenarios\" tests=\"3\" failures=\"1\" "
                     "errors=\"0\" skipped=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testsuite name=\"a &lt;b&gt;\" tests=\"2\" failures=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("classname=\"scenarios.x.a\" name=\"seed 2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("&quot;x&quot; &lt; y"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"expected to fail: "), std::string::npos) << xml;
  EXPECT_EQ(xml.find("\"x\" <"), std::string::npos) << "nothing unescaped";
  EXPECT_EQ(xml_escape(std::string("a\x01"
                                   "b")),
            "ab");
}

}  // namespace
}  // namespace susano::scenarios
