// A match trace: the value types of one line (one vision tick of ground truth) and JSON Lines
// reading and writing. The format is documented in renderings/README.md ("Trace format").
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/annotations.h"
#include "common/field_geometry.h"
#include "common/geometry.h"
#include "common/ids.h"
#include "common/line_file.h"

namespace susano {

/// The ball's ground truth [m, m/s] in the field frame.
struct TraceBall {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;  // height above the carpet
  double vx = 0.0;
  double vy = 0.0;
  double vz = 0.0;
};

/// One robot's ground truth in the field frame.
struct TraceRobot {
  TeamColor team = TeamColor::kBlue;
  std::uint32_t id = 0;       // pattern id, 0..kMaxRobotId
  double x = 0.0;             // [m]
  double y = 0.0;             // [m]
  double theta = 0.0;         // [rad] heading, counter-clockwise from +x
  double vx = 0.0;            // [m/s]
  double vy = 0.0;            // [m/s]
  double omega = 0.0;         // [rad/s]
  bool ball_contact = false;  // the ball touches the dribbler
};

/// The referee state of this tick. Stage and command are the protobuf enum names of
/// Referee.Stage and Referee.Command ("NORMAL_FIRST_HALF", "STOP"); empty when not known.
struct TraceReferee {
  std::string stage = "NORMAL_FIRST_HALF_PRE";
  std::string command = "HALT";
  std::uint32_t blue_score = 0;
  std::uint32_t yellow_score = 0;
  std::optional<Vec2> designated_position;  // [m] ball placement target
  std::optional<double> stage_time_left;    // [s]
};

/// Something that happened since the previous line.
struct TraceEvent {
  std::string type;                 // "touch", "kick", "goal", "foul", "out", "command", ...
  double t = 0.0;                   // [s] when it happened
  std::optional<TeamColor> team;    // the team it concerns
  std::optional<std::uint32_t> id;  // the robot it concerns
  std::optional<double> speed;      // [m/s] ball speed of a kick
  std::string detail;               // e.g. a game event type name; empty when absent
};

/// One line of a trace: everything at one vision tick.
struct TraceFrame {
  double t = 0.0;  // [s] simulated time
  /// Absent only when no ball was seen (frames converted from an SSL log); a simulator always has
  /// one.
  std::optional<TraceBall> ball;
  std::vector<TraceRobot> robots;
  TraceReferee referee;
  std::vector<TraceEvent> events;
  Annotations blue_annotations;
  Annotations yellow_annotations;

  const Annotations& annotations(TeamColor team) const {
    return team == TeamColor::kBlue ? blue_annotations : yellow_annotations;
  }
  Annotations& annotations(TeamColor team) {
    return team == TeamColor::kBlue ? blue_annotations : yellow_annotations;
  }
};

/// A line that could not be read: `file` and `line` (1-based, 0 when not known) say where,
/// `field` is the JSON path of the wrong or missing member ("robots[2].theta"), empty when the
/// whole line is wrong. what() holds all of it in one message.
class TraceError : public std::runtime_error {
 public:
  TraceError(std::string file, std::size_t line, std::string field, const std::string& reason);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string field_;
  std::string reason_;
};

/// One JSON object (no newline) for `frame`; with `field_on_first_line` it also carries `field`.
/// Throws std::invalid_argument naming the member when a number is not finite.
std::string to_json_line(const TraceFrame& frame, const FieldGeometry* field_on_first_line);

/// Parses one line. When the line carries `field`, it is stored in `*field` (if not null).
/// Throws TraceError (with line 0 and no file) naming the member that is wrong or missing.
TraceFrame parse_json_line(std::string_view line, std::optional<FieldGeometry>* field = nullptr);

/// Appends the JSON object of `frame` (no newline) to `out`, as to_json_line, without building a
/// new string.
void append_json_line(const TraceFrame& frame, const FieldGeometry* field_on_first_line,
                      std::string& out);

/// Writes a trace line by line; the first line carries the field geometry.
class TraceWriter {
 public:
  /// Writes to `out`, which must outlive the writer.
  TraceWriter(std::ostream& out, std::optional<FieldGeometry> field);
  /// Creates (or truncates) `path`, gzip-compressed when the name ends in ".gz"; throws
  /// std::runtime_error naming the file if it cannot.
  TraceWriter(const std::string& path, std::optional<FieldGeometry> field);
  ~TraceWriter();

  /// Appends one line. Throws std::runtime_error when the stream fails.
  void write(const TraceFrame& frame);
  /// Writes what is buffered to the stream or file (a compressed file is completed by close()).
  void flush();
  /// Flushes and, when the writer owns the file, closes it; throws when the last write fails.
  void close();
  std::size_t lines_written() const { return lines_; }

 private:
  void write_buffer();

  std::unique_ptr<LineFileWriter> file_;  // set when the writer owns the file
  std::ostream* out_ = nullptr;           // set otherwise
  std::string buffer_;                    // lines not yet handed to the file, reused
  std::string name_;                      // for error messages
  std::optional<FieldGeometry> field_;
  std::size_t lines_ = 0;
};

/// Reads a trace file (plain or gzip-compressed) line by line. Blank lines are skipped. Every error
/// is a TraceError that names the file, the line and the member; the reader never trusts a number
/// it did not check.
class TraceReader {
 public:
  /// Opens `path`; throws TraceError if it cannot be opened.
  explicit TraceReader(const std::string& path);

  /// Reads the next frame into `frame`; false at the end of the file.
  bool next(TraceFrame& frame);
  /// The field geometry of the first line (or the latest line that carried one).
  const std::optional<FieldGeometry>& field() const { return field_; }
  /// The line number of the frame just read (1-based).
  std::size_t line_number() const { return line_number_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<LineFileReader> in_;
  std::string line_;
  std::size_t line_number_ = 0;
  std::optional<FieldGeometry> field_;
};

/// A whole trace in memory.
struct Trace {
  std::optional<FieldGeometry> field;
  std::vector<TraceFrame> frames;
};

/// Reads every line of `path`; throws TraceError on the first bad line.
Trace read_trace(const std::string& path);

/// The longest line a reader accepts [bytes]; longer lines are an error rather than a memory hog.
inline constexpr std::size_t kMaxTraceLineBytes = 16u << 20;

}  // namespace susano
