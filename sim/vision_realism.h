// How far simulated vision departs from the truth: noise, missed, hidden and false detections,
// calibration errors and delay (ER-Force's realism model; docs/realism.md). Presets and setting
// fields by name: sim/realism.h.
#pragma once

namespace susano::sim {

/// Realism of the vision. The defaults are the `none` preset: exact detections, no misses, no
/// hidden ball, and the delays of ER-Force's "None" preset (a real pipeline is never
/// instantaneous). Protocol names of RealismConfigErForce in brackets.
struct VisionRealism {
  double ball_noise = 0.0;   // [m] stddev of each coordinate of a ball detection (stddev_ball_p)
  double robot_noise = 0.0;  // [m] stddev of each coordinate of a robot detection (stddev_robot_p)
  double robot_angle_noise =
      0.0;  // [rad] stddev of a robot's reported orientation (stddev_robot_phi)
  double ball_area_noise = 0.0;  // [pixel] stddev of a ball's reported area (stddev_ball_area)
  /// A ball hidden behind robots, as seen from the camera, is not reported; a partly hidden one is
  /// reported at the centre of its visible part (enable_invisible_ball).
  bool invisible_ball = false;
  /// [0-1] the smallest visible fraction of the ball that a camera still reports
  /// (ball_visibility_threshold).
  double ball_visibility_threshold = 0.4;
  /// [m] how far past the border between two cameras' shares of the field each camera still
  /// reports objects (camera_overlap); used by whoever lays out the cameras (the match).
  double camera_overlap = 0.15;
  /// [1/s] rate of false ball detections at a dribbler corner, per robot and camera that sees it
  /// (red light barriers look orange to SSL-Vision; dribbler_ball_detections).
  double dribbler_ball_detections = 0.0;
  /// [m] error of each camera's position as the geometry packet reports it, in a random
  /// direction per camera (camera_position_error).
  double camera_position_error = 0.0;
  double missing_ball = 0.0;  // [0-1] probability per camera frame that the ball is not reported
                              // (missing_ball_detections)
  double vision_delay =
      0.035;  // [s] from capture (t_capture) to arrival at the receiver (vision_delay)
  double processing_time =
      0.005;  // [s] from capture to t_sent; at most vision_delay (vision_processing_time)
  /// [m] every object a camera reports is shifted by this much away from the field's centre
  /// towards the camera: cameras calibrated slightly apart (object_position_offset).
  double object_position_offset = 0.0;
  double missing_robot = 0.0;  // [0-1] probability per camera frame that a robot is not reported
                               // (missing_robot_detections)
};

}  // namespace susano::sim
