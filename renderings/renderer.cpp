// The renderer: builds the frame as one draw list (painter's order) and draws it in one call.
#include "renderings/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>
#include <vector>

#include "common/geometry.h"
#include "renderings/draw_list.h"
#include "renderings/gl_batches.h"
#include "renderings/layout.h"
#include "renderings/osmesa_context.h"
#include "renderings/style.h"
#include "renderings/text.h"

namespace susano::render {
namespace {

using std::numbers::pi;

constexpr float kMinIdText = 5.0f;            // [px] smaller robot ids are not drawn
constexpr float kMinHeaderText = 5.0f;        // [px] smaller header rows are not drawn
constexpr double kCullMargin = 1.0;           // [m] beyond the shown world nothing is drawn
constexpr float kDribblerSpan = 0.9f;         // of the flat front's width
constexpr float kMarkerLineFraction = 0.35f;  // of a marker's size: its stroke width
constexpr char kSeparator[] = "  \u00b7  ";   // between parts of a header row
// Smallest sizes [px] of markers, dashes and arrows on small images, so that they stay visible.
constexpr float kMinMarkerPx = 2.0f;
constexpr float kMinDashPx = 2.0f;
constexpr float kMinDashGapPx = 1.0f;
constexpr float kMinArrowPx = 3.0f;
constexpr float kMinLabelGapPx = 1.0f;
constexpr float kPlacementCross = 0.5f;  // half span of the placement cross, of the ring radius
constexpr float kMinBallCore = 0.5f;     // the orange part, at least this fraction of the radius
constexpr int kMinHullSteps = 3;         // segments of the hull's arc, however small the robot

Color team_color(TeamColor team) {
  return team == TeamColor::kBlue ? style::kBlue : style::kYellow;
}
Color team_light(TeamColor team) {
  return team == TeamColor::kBlue ? style::kBlueLight : style::kYellowLight;
}

// The colour of a referee command in the header: who it is for, or how the game stands.
Color command_color(std::string_view command) {
  if (command == "HALT") return style::kCommandHalt;
  if (command == "STOP") return style::kCommandStop;
  if (command == "NORMAL_START" || command == "FORCE_START") return style::kCommandRunning;
  if (command.ends_with("_BLUE")) return style::kBlueLight;
  if (command.ends_with("_YELLOW")) return style::kYellowLight;
  return style::kHeaderText;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// "PassShoot  ·  possession friend" for one team's header row.
std::string team_summary(const Annotations& a) {
  std::string s = a.strategy;
  if (!a.possession.empty()) {
    if (!s.empty()) s += kSeparator;
    s += "possession " + a.possession;
  }
  return s;
}

// Draws one frame into a draw list. Holds references only for the duration of one frame.
class Painter {
 public:
  Painter(DrawList& list, TextRenderer& text, const FrameLayout& layout, const FieldGeometry& field,
          const RenderOptions& options)
      : list_(list), text_(text), l_(layout), field_(field), options_(options) {
    line_width_ = std::max(l_.pixels(field.line_thickness),
                           l_.reference(style::kMinLineWidth, style::kMinFloor));
  }

  void paint(const TraceFrame& frame, std::span<const TrailPoint> trail) {
    background();
    field_markings();
    designated_position(frame.referee);
    if (options_.annotations) {
      for (TeamColor team : kTeamColors) annotations_under(frame, team);
    }
    ball_trail(frame, trail);
    ball_shadow(frame);
    for (const TraceRobot& r : frame.robots) robot(r);
    ball(frame);
    if (options_.annotations) {
      for (TeamColor team : kTeamColors) robot_labels(frame, team);
    }
    header(frame);
  }

 private:
  GlVec2 px(double x, double y) const { return l_.to_pixel(x, y); }
  GlVec2 px(const Vec2& p) const { return l_.to_pixel(p.x(), p.y()); }

  void text_with_shadow(std::string_view s, GlVec2 at, float size, Color color, FontFace face,
                        Align align, VAlign valign) {
    const float o = l_.reference(style::kTextShadowOffset, style::kMinFloor / 2.0f);
    text_.draw(list_, s, at + GlVec2{o, o}, size, style::kTextShadow, face, align, valign);
    text_.draw(list_, s, at, size, color, face, align, valign);
  }

  // Everything outside the carpet: the dark surround, then the wall band over its inner part
  // (overlapping, not tiling, so that no carpet shows between them). The carpet itself is the
  // clear colour: clearing is far cheaper than filling most of the image with a quad.
  void background() {
    const float w = static_cast<float>(l_.size.width);
    const float h = static_cast<float>(l_.size.height);
    const GlVec2 outer_min = px(-l_.view_half_length, l_.view_half_width);
    const GlVec2 outer_max = px(l_.view_half_length, -l_.view_half_width);
    const GlVec2 carpet_min = px(-field_.carpet_half_length(), field_.carpet_half_width());
    const GlVec2 carpet_max = px(field_.carpet_half_length(), -field_.carpet_half_width());
    auto frame = [&](GlVec2 inner_min, GlVec2 inner_max, GlVec2 outer_a, GlVec2 outer_b, Color c) {
      list_.pixel_rect(outer_a, {outer_b.x, inner_min.y}, c);
      list_.pixel_rect({outer_a.x, inner_max.y}, outer_b, c);
      list_.pixel_rect({outer_a.x, inner_min.y}, {inner_min.x, inner_max.y}, c);
      list_.pixel_rect({inner_max.x, inner_min.y}, {outer_b.x, inner_max.y}, c);
    };
    frame(carpet_min, carpet_max, {0, 0}, {w, h}, style::kBackground);
    frame(carpet_min, carpet_max, outer_min, outer_max, style::kFieldWall);
  }

  void field_markings() {
    const double hl = field_.half_length();
    const double hw = field_.half_width();
    const float lw = line_width_;
    // Inside of the goals, under the goal lines.
    for (int s : {-1, 1}) {
      const double gw = field_.goal_width / 2.0;
      list_.pixel_rect(px(s * hl, gw), px(s * (hl + field_.goal_depth), -gw), style::kGoalInside);
    }
    // Touch lines and goal lines.
    // Straight lines are snapped to whole pixels: crisp, and every line equally wide.
    list_.pixel_line(px(-hl, hw), px(hl, hw), lw, style::kLine, true);
    list_.pixel_line(px(-hl, -hw), px(hl, -hw), lw, style::kLine, true);
    list_.pixel_line(px(-hl, hw), px(-hl, -hw), lw, style::kLine, true);
    list_.pixel_line(px(hl, hw), px(hl, -hw), lw, style::kLine, true);
    // Halfway line, centre circle and centre mark.
    list_.pixel_line(px(0, hw), px(0, -hw), lw, style::kLine, false);
    list_.ring(px(0, 0), l_.pixels(field_.center_circle_radius), lw, style::kLine);
    const float mark = std::max(l_.pixels(style::kMarkRadius), lw);
    list_.disc(px(0, 0), mark, style::kLine);
    for (int s : {-1, 1}) {
      // Defense area: two sides from the goal line and the front line.
      const double x0 = s * hl;
      const double x1 = s * (hl - field_.defense_area_depth);
      const double dw = field_.defense_area_width / 2.0;
      list_.pixel_line(px(x0, dw), px(x1, dw), lw, style::kLine, true);
      list_.pixel_line(px(x1, dw), px(x1, -dw), lw, style::kLine, true);
      list_.pixel_line(px(x1, -dw), px(x0, -dw), lw, style::kLine, true);
      list_.disc(px(field_.penalty_mark(s)), mark, style::kLine);
      goal(s);
    }
  }

  // Side walls from the goal line to the back, and the back wall behind the goal's inside.
  void goal(int s) {
    const double hl = field_.half_length();
    const double gw = field_.goal_width / 2.0;
    const double min_t = l_.reference(style::kMinLineWidth, style::kMinFloor) / l_.scale;
    const double t = std::max(field_.goal_wall_thickness, min_t);
    const double back = hl + field_.goal_depth;
    // As lines snapped to whole pixels, so that every wall is equally thick.
    const float thickness = l_.pixels(t);
    list_.pixel_line(px(s * hl, gw + t / 2), px(s * (back + t), gw + t / 2), thickness,
                     style::kGoalWall, false);
    list_.pixel_line(px(s * hl, -gw - t / 2), px(s * (back + t), -gw - t / 2), thickness,
                     style::kGoalWall, false);
    list_.pixel_line(px(s * (back + t / 2), gw + t), px(s * (back + t / 2), -gw - t), thickness,
                     style::kGoalWall, false);
  }

  void designated_position(const TraceReferee& referee) {
    if (!referee.designated_position) return;
    const Vec2& p = *referee.designated_position;
    if (!l_.in_view(p.x(), p.y(), kCullMargin)) return;
    Color color = style::kPlacement;
    if (referee.command.ends_with("_BLUE")) color = style::kBlueLight;
    if (referee.command.ends_with("_YELLOW")) color = style::kYellowLight;
    const float r = std::max(l_.pixels(style::kPlacementRadius),
                             l_.reference(style::kMinMarkerSize, kMinMarkerPx));
    list_.ring(px(p), r, l_.reference(style::kAnnotationLineWidth, style::kMinFloor), color);
    cross(px(p), r * kPlacementCross, color);
  }

  void cross(GlVec2 at, float half, Color color) {
    const float w = std::max(style::kMinFloor, half * kMarkerLineFraction);
    list_.line(at + GlVec2{-half, -half}, at + GlVec2{half, half}, w, color);
    list_.line(at + GlVec2{-half, half}, at + GlVec2{half, -half}, w, color);
  }

  const TraceRobot* find_robot(const TraceFrame& frame, TeamColor team, std::uint32_t id) const {
    const auto it = std::find_if(frame.robots.begin(), frame.robots.end(),
                                 [&](const TraceRobot& r) { return r.team == team && r.id == id; });
    return it == frame.robots.end() ? nullptr : &*it;
  }

  // Targets, pass line and intercept point: drawn under the robots and the ball.
  void annotations_under(const TraceFrame& frame, TeamColor team) {
    const Annotations& a = frame.annotations(team);
    const Color light = team_light(team);
    const float thin = l_.reference(style::kAnnotationLineWidth, style::kMinFloor);
    const float marker = std::max(l_.pixels(style::kTargetCrossSize),
                                  l_.reference(style::kMinMarkerSize, kMinMarkerPx));
    for (const RobotAnnotation& ra : a.robots) {
      if (!ra.target || !l_.in_view(ra.target->x(), ra.target->y(), kCullMargin)) continue;
      const GlVec2 target = px(*ra.target);
      if (const TraceRobot* r = find_robot(frame, team, ra.id);
          r && l_.in_view(r->x, r->y, kCullMargin)) {
        list_.dashed_line(px(r->x, r->y), target, thin, l_.reference(style::kDash, kMinDashPx),
                          l_.reference(style::kDashGap, kMinDashGapPx),
                          light.with_alpha(style::kTargetLineAlpha));
      }
      cross(target, marker, light.with_alpha(style::kAnnotationAlpha));
    }
    if (a.pass_line) {
      const auto& [from, to] = *a.pass_line;
      if (l_.in_view(from.x(), from.y(), kCullMargin) && l_.in_view(to.x(), to.y(), kCullMargin)) {
        const GlVec2 p0 = px(from);
        const GlVec2 p1 = px(to);
        const float arrow = l_.reference(style::kArrowLength, kMinArrowPx);
        const GlVec2 d = normalized(p1 - p0);
        const Color c = light.with_alpha(style::kAnnotationAlpha);
        if (length(p1 - p0) > arrow) {
          list_.line(p0, p1 - d * arrow, l_.reference(style::kPassLineWidth, style::kMinFloor), c);
        }
        list_.arrow_head(p1, d, arrow, l_.reference(style::kArrowWidth, kMinArrowPx), c);
      }
    }
    if (a.intercept_point &&
        l_.in_view(a.intercept_point->x(), a.intercept_point->y(), kCullMargin)) {
      const GlVec2 p = px(*a.intercept_point);
      const float r = std::max(l_.pixels(style::kInterceptRadius),
                               l_.reference(style::kMinMarkerSize, kMinMarkerPx));
      const Color c = light.with_alpha(style::kAnnotationAlpha);
      list_.ring(p, r, thin, c);
      list_.disc(p, thin, c);
    }
  }

  float ball_radius(double z) const {
    const float r = std::max(l_.pixels(field_.ball_radius),
                             l_.reference(style::kMinBallRadius, style::kMinFloor));
    return r * static_cast<float>(1.0 + std::max(0.0, z) * style::kBallGrowthPerHeight);
  }

  void ball_trail(const TraceFrame& frame, std::span<const TrailPoint> trail) {
    const double oldest = frame.t - style::kTrailDuration;
    const float width = ball_radius(0.0);
    std::vector<GlVec2>& points = trail_points_;
    std::vector<Color>& colors = trail_colors_;
    points.clear();
    colors.clear();
    auto flush = [&] {
      list_.polyline(points, colors, width);
      points.clear();
      colors.clear();
    };
    const TrailPoint* previous = nullptr;
    for (const TrailPoint& p : trail) {
      if (p.t < oldest || p.t > frame.t || !l_.in_view(p.x, p.y, kCullMargin)) continue;
      if (previous && std::hypot(p.x - previous->x, p.y - previous->y) > style::kTrailBreakDistance)
        flush();
      const double age = (frame.t - p.t) / style::kTrailDuration;
      points.push_back(px(p.x, p.y));
      colors.push_back(style::kTrail.with_alpha(style::kTrailMaxAlpha * (1.0 - age)));
      previous = &p;
    }
    flush();
  }

  void ball_shadow(const TraceFrame& frame) {
    if (!frame.ball || !l_.in_view(frame.ball->x, frame.ball->y, kCullMargin)) return;
    const TraceBall& b = *frame.ball;
    const double z = std::max(0.0, b.z);
    if (z <= 0.0) return;  // a rolling ball's shadow is hidden under it
    const double offset = z * style::kShadowOffsetPerHeight;
    list_.disc(px(b.x + offset, b.y - offset), ball_radius(0.0), style::kBallShadow);
  }

  void ball(const TraceFrame& frame) {
    if (!frame.ball || !l_.in_view(frame.ball->x, frame.ball->y, kCullMargin)) return;
    const TraceBall& b = *frame.ball;
    const float r = ball_radius(b.z);
    const float outline = l_.reference(style::kBallOutlineWidth, style::kMinFloor / 2.0f);
    list_.disc(px(b.x, b.y), r, style::kBallOutline);
    list_.disc(px(b.x, b.y), std::max(r - outline, r * kMinBallCore), style::kBall);
  }

  // The hull of a robot: a circle of `radius` cut flat at `front` from the centre along the
  // heading. Pixel y points down, so field angles turn the other way on screen.
  void hull(GlVec2 center, double theta, float radius, float front, Color color) {
    const double cut = std::acos(std::clamp(static_cast<double>(front / radius), -1.0, 1.0));
    const int n = list_.circle_segments(radius);
    hull_.clear();
    const int steps = std::max(
        kMinHullSteps, static_cast<int>(std::ceil(n * (2.0 * pi - 2.0 * cut) / (2.0 * pi))));
    for (int i = 0; i <= steps; ++i) {
      const double a = theta + cut + (2.0 * pi - 2.0 * cut) * i / steps;
      hull_.push_back({center.x + radius * static_cast<float>(std::cos(a)),
                       center.y - radius * static_cast<float>(std::sin(a))});
    }
    list_.convex_polygon(hull_, color);
  }

  void robot(const TraceRobot& r) {
    if (!l_.in_view(r.x, r.y, kCullMargin) || !std::isfinite(r.theta)) return;
    const GlVec2 c = px(r.x, r.y);
    const float radius = l_.pixels(field_.max_robot_radius);
    const float front = l_.pixels(std::min(style::kCenterToDribbler, field_.max_robot_radius));
    const float outline = l_.reference(style::kRobotOutlineWidth, style::kMinFloor / 2.0f);
    hull(c, r.theta, radius + outline, front + outline, style::kRobotOutline);
    hull(c, r.theta, radius, front, team_color(r.team));
    // The dribbler bar along the flat front shows the heading.
    const GlVec2 heading{static_cast<float>(std::cos(r.theta)),
                         -static_cast<float>(std::sin(r.theta))};
    const float bar =
        std::max(l_.pixels(style::kDribblerWidth), l_.reference(style::kMinDribblerWidth, 1.0f));
    const float half_span =
        kDribblerSpan * std::sqrt(std::max(0.0f, radius * radius - front * front));
    const GlVec2 mid = c + heading * (front - bar / 2.0f);
    const GlVec2 side = perpendicular(heading) * half_span;
    list_.line(mid - side, mid + side, bar,
               r.ball_contact
                   ? style::kDribblerContact
                   : (r.team == TeamColor::kBlue ? style::kBlueDribbler : style::kYellowDribbler));
    // Two-digit ids shrink to stay inside the hull.
    const std::string id = std::to_string(r.id);
    float id_size = radius * style::kRobotIdText;
    const float id_width = text_.measure(id, id_size, FontFace::kBold);
    if (id_width > radius * style::kRobotIdMaxWidth)
      id_size *= radius * style::kRobotIdMaxWidth / id_width;
    if (id_size >= kMinIdText) {
      text_.draw(list_, id, c, id_size,
                 r.team == TeamColor::kBlue ? style::kBlueId : style::kYellowId, FontFace::kBold,
                 Align::kCenter, VAlign::kMiddle);
    }
  }

  // Each robot's tactic and play, beside it.
  void robot_labels(const TraceFrame& frame, TeamColor team) {
    const float size = l_.reference(style::kAnnotationText, 0.0f);
    if (size < style::kMinAnnotationText) return;
    const float radius = l_.pixels(field_.max_robot_radius);
    for (const RobotAnnotation& ra : frame.annotations(team).robots) {
      std::string label = ra.tactic;
      if (!ra.play.empty()) label += (label.empty() ? "" : " / ") + ra.play;
      if (label.empty()) continue;
      const TraceRobot* r = find_robot(frame, team, ra.id);
      if (r == nullptr || !l_.in_view(r->x, r->y, kCullMargin)) continue;
      const GlVec2 c = px(r->x, r->y);
      text_with_shadow(label,
                       c + GlVec2{radius + l_.reference(style::kLabelGap, kMinLabelGapPx), radius},
                       size, team_light(team), FontFace::kRegular, Align::kLeft, VAlign::kMiddle);
    }
  }

  void header(const TraceFrame& frame) {
    const float w = static_cast<float>(l_.size.width);
    const float h = l_.header_height;
    list_.pixel_rect({0, 0}, {w, h}, style::kHeader);
    const float large = h * style::kHeaderLargeText;
    const float small = h * style::kHeaderSmallText;
    const float pad = std::round(w * style::kHeaderPadding);
    const float row1 = std::round(h * style::kHeaderRow1);
    const float row2 = std::round(h * style::kHeaderRow2);
    const TraceReferee& ref = frame.referee;
    if (large >= kMinHeaderText) {
      text_.draw(list_, format("%.2f s", frame.t), {pad, row1}, large, style::kHeaderText,
                 FontFace::kBold);
      // Score in the middle, team names on either side of it.
      const std::string score =
          std::to_string(ref.blue_score) + " : " + std::to_string(ref.yellow_score);
      const float half_score = text_.measure(score, large, FontFace::kBold) / 2.0f;
      const float gap = large * style::kScoreGap;
      text_.draw(list_, score, {w / 2.0f, row1}, large, style::kHeaderText, FontFace::kBold,
                 Align::kCenter);
      text_.draw(list_, "BLUE", {w / 2.0f - half_score - gap, row1}, large, style::kBlueLight,
                 FontFace::kBold, Align::kRight);
      text_.draw(list_, "YELLOW", {w / 2.0f + half_score + gap, row1}, large, style::kYellowLight,
                 FontFace::kBold, Align::kLeft);
      const std::string command = ref.command.empty() ? "no referee" : ref.command;
      text_.draw(list_, command, {w - pad, row1}, large, command_color(ref.command),
                 FontFace::kBold, Align::kRight);
    }
    if (small >= kMinHeaderText) {
      std::string stage = ref.stage.empty() ? "stage unknown" : ref.stage;
      if (ref.stage_time_left) stage += kSeparator + format("%.0f s left", *ref.stage_time_left);
      text_.draw(list_, stage, {w / 2.0f, row2}, small, style::kHeaderDimText, FontFace::kRegular,
                 Align::kCenter);
      if (options_.annotations) {
        text_.draw(list_, team_summary(frame.blue_annotations), {pad, row2}, small,
                   style::kBlueLight);
        text_.draw(list_, team_summary(frame.yellow_annotations), {w - pad, row2}, small,
                   style::kYellowLight, FontFace::kRegular, Align::kRight);
      }
    }
  }

  DrawList& list_;
  TextRenderer& text_;
  const FrameLayout& l_;
  const FieldGeometry& field_;
  const RenderOptions& options_;
  float line_width_ = 1.0f;
  std::vector<GlVec2> hull_;
  std::vector<GlVec2> trail_points_;
  std::vector<Color> trail_colors_;
};

}  // namespace

struct Renderer::Impl {
  explicit Impl(RenderOptions o)
      : options(std::move(o)),
        context(options.size, options.supersample),
        text(find_fonts(options.font_directory), context.supersample()),
        list(static_cast<float>(context.supersample())) {
    prepare_gl_state();  // GL state that never changes between frames
  }

  // The glyph texture belongs to this context: make it current before `text` deletes it (another
  // renderer's context may be current).
  ~Impl() {
    try {
      context.make_current();
    } catch (const RenderError&) {
      // Nothing to do: the context is destroyed next in any case.
    }
  }

  RenderOptions options;
  OsMesaContext context;
  TextRenderer text;
  DrawList list;
  Image image;
};

Renderer::Renderer(RenderOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Renderer::~Renderer() = default;

const RenderOptions& Renderer::options() const {
  return impl_->options;
}
int Renderer::supersample() const {
  return impl_->context.supersample();
}

const Image& Renderer::render(const TraceFrame& frame, const FieldGeometry& field,
                              std::span<const TrailPoint> trail) {
  Impl& m = *impl_;
  const FrameLayout layout = make_layout(m.options.size, field);
  auto build = [&] {
    m.list.clear();
    Painter(m.list, m.text, layout, field, m.options).paint(frame, trail);
  };
  build();
  if (m.text.overflowed()) {  // the atlas filled up: start it again with this frame's glyphs only
    m.text.reset();
    build();
  }

  m.context.begin_frame();
  m.text.upload_and_bind();
  draw_batches(m.list, style::kCarpet);
  m.context.finish_frame(m.image);
  return m.image;
}

}  // namespace susano::render
