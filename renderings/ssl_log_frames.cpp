// Merging per-camera detections into cycles: a cycle ends when a camera already in it reports
// again (cameras need not be synchronised) or when it has lasted too long.
#include "renderings/ssl_log_frames.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/field_geometry_proto.h"
#include "common/line_file.h"
#include "common/geometry.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano::render {
namespace {

constexpr double kMillimetre = 0.001;   // [m]
constexpr double kMicrosecond = 1e-6;   // [s]
constexpr double kMaxCycleSpan = 0.03;  // [s] longer than any camera period (>= 40 Hz)
constexpr unsigned char kGzipMagic[] = {0x1f, 0x8b};

bool finite(float v) {
  return std::isfinite(v);
}

}  // namespace

InputKind detect_input_kind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, static_cast<std::streamsize>(kSslLogHeader.size()));
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n == kSslLogHeader.size() && std::string_view(head, n) == kSslLogHeader) {
    return InputKind::kSslLog;
  }
  if (n >= 2 && static_cast<unsigned char>(head[0]) == kGzipMagic[0] &&
      static_cast<unsigned char>(head[1]) == kGzipMagic[1]) {
    // Compressed: a trace (the trace reader decompresses it) unless it holds an SSL log.
    const auto inner = read_file_head(path, kSslLogHeader.size());
    if (!inner || *inner == kSslLogHeader) return InputKind::kGzip;
  }
  return InputKind::kTrace;
}

SslLogFrames::SslLogFrames(const std::string& path) : reader_(path) {
  // Until a referee message arrives, the referee state is not known (not HALT).
  referee_.stage.clear();
  referee_.command.clear();
}
SslLogFrames::~SslLogFrames() = default;

void SslLogFrames::add_geometry(const SSL_GeometryData& geometry) {
  try {
    field_ = from_geometry_data(geometry).field;
  } catch (const GeometryDataError&) {
    ++skipped_;  // keep the geometry we had
  }
}

void SslLogFrames::add_referee(const std::string& data) {
  Referee message;
  if (!message.ParseFromString(data)) {
    ++skipped_;
    return;
  }
  TraceReferee r;
  r.stage = Referee_Stage_Name(message.stage());
  r.command = Referee_Command_Name(message.command());
  r.blue_score = message.blue().score();
  r.yellow_score = message.yellow().score();
  if (message.has_designated_position() && finite(message.designated_position().x()) &&
      finite(message.designated_position().y())) {
    r.designated_position = Vec2(message.designated_position().x() * kMillimetre,
                                 message.designated_position().y() * kMillimetre);
  }
  if (message.has_stage_time_left()) {
    r.stage_time_left = static_cast<double>(message.stage_time_left()) * kMicrosecond;
  }
  referee_ = std::move(r);
}

bool SslLogFrames::emit(TraceFrame& frame) {
  if (!cycle_time_) return false;
  frame = TraceFrame{};
  frame.t = *cycle_time_ - *first_capture_;
  frame.ball = ball_;
  frame.robots = robots_;
  frame.referee = cycle_referee_;
  cycle_time_.reset();
  cycle_cameras_.clear();
  robots_.clear();
  robot_confidence_.clear();
  ball_.reset();
  ball_confidence_ = 0.0f;
  return true;
}

void SslLogFrames::add_detection(const SSL_DetectionFrame& d) {
  if (!std::isfinite(d.t_capture())) {
    ++skipped_;
    return;
  }
  if (!first_capture_) first_capture_ = d.t_capture();
  if (!cycle_time_) {
    cycle_time_ = d.t_capture();
    cycle_referee_ = referee_;  // the referee state when the cycle's first capture arrived
  }
  cycle_time_ = std::min(*cycle_time_, d.t_capture());
  cycle_cameras_.push_back(d.camera_id());

  auto add_robots = [&](const auto& detections, TeamColor team) {
    for (const SSL_DetectionRobot& r : detections) {
      if (!r.has_robot_id() || r.robot_id() > kMaxRobotId || !finite(r.x()) || !finite(r.y()) ||
          !finite(r.confidence()) || (r.has_orientation() && !finite(r.orientation()))) {
        continue;
      }
      TraceRobot robot;
      robot.team = team;
      robot.id = r.robot_id();
      robot.x = r.x() * kMillimetre;
      robot.y = r.y() * kMillimetre;
      robot.theta = r.orientation();
      // Where cameras overlap, keep the more confident detection of a robot.
      std::size_t i = 0;
      while (i < robots_.size() && !(robots_[i].team == team && robots_[i].id == robot.id)) ++i;
      if (i == robots_.size()) {
        robots_.push_back(robot);
        robot_confidence_.push_back(r.confidence());
      } else if (r.confidence() > robot_confidence_[i]) {
        robots_[i] = robot;
        robot_confidence_[i] = r.confidence();
      }
    }
  };
  add_robots(d.robots_blue(), TeamColor::kBlue);
  add_robots(d.robots_yellow(), TeamColor::kYellow);
  for (const SSL_DetectionBall& b : d.balls()) {
    if (!finite(b.x()) || !finite(b.y()) || !finite(b.confidence()) ||
        (b.has_z() && !finite(b.z()))) {
      continue;
    }
    if (ball_ && b.confidence() <= ball_confidence_) continue;
    ball_ = TraceBall{b.x() * kMillimetre, b.y() * kMillimetre, b.z() * kMillimetre, 0, 0, 0};
    ball_confidence_ = b.confidence();
  }
}

bool SslLogFrames::next(TraceFrame& frame) {
  for (;;) {
    if (pending_) {
      add_detection(*pending_);
      pending_.reset();
    }
    const std::optional<SslLogMessage> message = reader_.next();
    if (!message) return emit(frame);
    if (message->type == SslLogMessageType::kReferee2013) {
      add_referee(message->data);
      continue;
    }
    if (message->type != SslLogMessageType::kVision2014) continue;
    SSL_WrapperPacket packet;
    if (!packet.ParseFromString(message->data)) {
      ++skipped_;
      continue;
    }
    if (packet.has_geometry()) add_geometry(packet.geometry());
    if (!packet.has_detection()) continue;
    const SSL_DetectionFrame& d = packet.detection();
    // A camera reporting again, or a capture long after the cycle began, starts the next cycle.
    const bool repeated = std::find(cycle_cameras_.begin(), cycle_cameras_.end(), d.camera_id()) !=
                          cycle_cameras_.end();
    const bool late = cycle_time_ && std::isfinite(d.t_capture()) &&
                      std::abs(d.t_capture() - *cycle_time_) > kMaxCycleSpan;
    if (cycle_time_ && (repeated || late)) {
      pending_ = std::make_unique<SSL_DetectionFrame>(d);
      return emit(frame);
    }
    add_detection(d);
  }
}

}  // namespace susano::render
