// `susano ball`: kicks a free ball on an empty field and prints its flight and roll as JSON
// Lines, so that teams can compare the ball model with their own field recordings.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/command.h"
#include "cli/parse_util.h"
#include "common/ball_model.h"
#include "sim/simulator.h"

namespace susano::cli {

namespace {

// One output line per this much simulated time [s].
constexpr double kOutputInterval = 0.01;
// The longest roll anyone needs: a 6.5 m/s kick stops after about 13 s with the default model.
constexpr double kDefaultDuration = 30.0;
// Speeds above this [m/s] are far beyond any SSL kicker: the simulator's teleport limit.
constexpr double kMaxSpeed = sim::Simulator::kMaxTeleportSpeed;

struct BallOptions {
  double speed = 0.0;                  // [m/s] 3D kick speed
  double angle = 0.0;                  // [degree] above the ground
  double direction = 0.0;              // [degree] in the field frame
  std::string from = "0,0";            // [m]
  double duration = kDefaultDuration;  // [s]
  std::string division = "A";
  std::string model = "erforce_field";
};

void print_model(const BallModelParams& m) {
  // Accelerations are negative, as SSL_BallModelStraightTwoPhase publishes them.
  std::printf(
      "{\"model\": {\"name\": \"%s\", \"acc_slide\": %.6g, \"acc_roll\": %.6g, \"k_switch\": %.6g, "
      "\"damping_xy_first_hop\": %.6g, \"damping_xy_other_hops\": %.6g, \"damping_z\": %.6g}}\n",
      m.name.c_str(), -m.straight.acc_slide, -m.straight.acc_roll, m.straight.k_switch,
      m.chip.damping_xy_first_hop, m.chip.damping_xy_other_hops, m.chip.damping_z);
}

void print_state(double t, const sim::BallState& b) {
  std::printf(
      "{\"t\": %.3f, \"x\": %.5f, \"y\": %.5f, \"z\": %.5f, \"vx\": %.5f, \"vy\": %.5f, "
      "\"vz\": %.5f, \"phase\": \"%s\"}\n",
      t, b.position.x(), b.position.y(), b.z, b.velocity.x(), b.velocity.y(), b.vz,
      std::string(to_string(b.phase)).c_str());
}

int run_ball(const BallOptions& options) {
  const Division division = *division_from_string(options.division);
  sim::SimConfig config = sim::SimConfig::for_division(division);
  config.ball_model = *ball_model_preset(options.model);
  const Vec2 from = parse_point(options.from, "--from");
  if (!config.geometry.playing_area().contains(from)) {
    throw CLI::ValidationError("--from", "the point " + options.from + " is outside the Division " +
                                             options.division + " field walls");
  }

  sim::Simulator simulator(config);
  const double angle = to_radians(options.angle);
  const double direction = to_radians(options.direction);
  const double v_xy = options.speed * std::cos(angle);
  sim::BallTeleport kick;
  kick.x = from.x();
  kick.y = from.y();
  kick.z = 0.0;
  kick.vx = v_xy * std::cos(direction);
  kick.vy = v_xy * std::sin(direction);
  kick.vz = options.speed * std::sin(angle);
  if (auto error = simulator.teleport_ball(kick)) {
    std::fprintf(stderr, "susano ball: %s\n", error->message.c_str());
    return kExitFailure;
  }

  print_model(config.ball_model);
  const int steps_per_line = static_cast<int>(std::lround(kOutputInterval / config.dt));
  const auto total_steps = static_cast<long>(std::lround(options.duration / config.dt));
  print_state(0.0, simulator.ball());
  for (long step = 1; step <= total_steps; ++step) {
    simulator.step();
    const sim::BallState ball = simulator.ball();
    const bool stopped = ball.phase == BallPhase::kStopped;
    if (step % steps_per_line == 0 || stopped) print_state(simulator.time(), ball);
    if (stopped) break;
  }
  return 0;
}

}  // namespace

void add_ball_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BallOptions>();
  CLI::App* sub = app.add_subcommand(
      "ball", "Kick a free ball on an empty field; print its states as JSON Lines every 10 ms");
  sub->add_option("--speed", options->speed, "Kick speed [m/s] (3D)")
      ->required()
      ->check(finite_number())
      ->check(CLI::Range(0.0, kMaxSpeed));
  sub->add_option("--angle", options->angle,
                  "Kick angle above the ground [degree]: 0 straight, 45 chip")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 89.0))
      ->capture_default_str();
  sub->add_option("--direction", options->direction, "Kick direction in the field frame [degree]")
      ->check(finite_number())
      ->check(CLI::Range(-360.0, 360.0))
      ->capture_default_str();
  sub->add_option("--from", options->from, "Kick point X,Y [m]")->capture_default_str();
  sub->add_option("--duration", options->duration, "Longest simulated time to print [s]")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  sub->add_option("--division", options->division, "Field: A or B")
      ->check(CLI::IsMember({"A", "B"}))
      ->capture_default_str();
  std::vector<std::string> presets;
  for (std::string_view name : ball_model_preset_names()) presets.emplace_back(name);
  sub->add_option("--model", options->model, "Ball model preset")
      ->check(CLI::IsMember(presets))
      ->capture_default_str();
  sub->callback([options, &exit_code] { exit_code = run_ball(*options); });
}

}  // namespace susano::cli
