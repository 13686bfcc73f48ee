#include "renderings/bench_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "renderings/draw_list.h"
#include "renderings/gl_batches.h"
#include "renderings/osmesa_context.h"
#include "renderings/style.h"
#include "renderings/text.h"

namespace susano::render {

namespace {

// Layout [output px] and colours of the charts.
constexpr float kMarginLeft = 80.0f;
constexpr float kMarginRight = 30.0f;
constexpr float kMarginTop = 60.0f;
constexpr float kMarginBottom = 70.0f;
constexpr float kTitleSize = 22.0f;
constexpr float kLabelSize = 15.0f;
constexpr float kGridWidth = 1.0f;
constexpr float kAxisWidth = 2.0f;
constexpr float kBarFill = 0.6f;  // of a slot's width
constexpr float kWhiskerWidth = 3.0f;
constexpr float kWhiskerCap = 0.25f;  // of a slot's width
constexpr float kFieldLineWidth = 2.0f;
constexpr float kTickLabelGap = 8.0f;        // between a value label and the axis
constexpr float kFirstLabelRow = 22.0f;      // below the x axis: the slot's name
constexpr float kSecondLabelRow = 44.0f;     // below the x axis: its value(s)
constexpr float kLegendWidth = 220.0f;       // room for the legend, left of the right margin
constexpr float kLegendRise = 18.0f;         // legend centre above the plot area
constexpr float kLegendSwatch = 12.0f;       // legend colour square
constexpr float kLegendTextGap = 6.0f;       // between a swatch and its name
constexpr float kLegendEntry = 110.0f;       // from one legend entry to the next
constexpr float kFieldLabelGap = 24.0f;      // between the field and the text rows below it
constexpr double kCentreCircleRadius = 0.5;  // [m] (rules: 1 m diameter)
constexpr int kPercentSteps = 4;             // grid lines at 25% steps
constexpr Color kChartBackground{250, 250, 252};
constexpr Color kChartText{30, 32, 36};
constexpr Color kChartGrid{215, 218, 224};
constexpr Color kBarColor{60, 110, 200};
constexpr Color kSecondBarColor{210, 80, 60};
constexpr Color kWhisker{20, 22, 26};

std::string format_number(const char* pattern, double value) {
  char text[32];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

/// A round step for an axis up to `max`: 1, 2 or 5 times a power of ten, about 4-8 steps.
double nice_step(double max) {
  const double raw = std::max(max, 1e-9) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

/// Dark blue through purple and orange to light yellow, for t in [0, 1].
Color heat_color(double t) {
  constexpr Color kStops[] = {
      {20, 24, 60}, {90, 30, 120}, {200, 60, 80}, {250, 150, 40}, {255, 240, 150}};
  constexpr int kLast = static_cast<int>(std::size(kStops)) - 1;
  const double x = std::clamp(t, 0.0, 1.0) * kLast;
  const int i = std::min(kLast - 1, static_cast<int>(x));
  const double f = x - i;
  auto mix = [&](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(kStops[i].r, kStops[i + 1].r), mix(kStops[i].g, kStops[i + 1].g),
          mix(kStops[i].b, kStops[i + 1].b), 255};
}

}  // namespace

struct PlotRenderer::Impl {
  explicit Impl(PlotOptions o)
      : options(std::move(o)),
        context(options.size, options.supersample),
        text(find_fonts(options.font_directory), context.supersample()),
        list(static_cast<float>(context.supersample())) {
    prepare_gl_state();
  }
  ~Impl() {
    try {
      context.make_current();
    } catch (const RenderError&) {
      // Nothing to do: the context is destroyed next in any case.
    }
  }

  /// Builds the list with `paint` (again with a fresh atlas if glyphs did not fit) and draws it.
  const Image& draw(const std::function<void()>& paint) {
    context.make_current();
    list.clear();
    paint();
    if (text.overflowed()) {
      text.reset();
      list.clear();
      paint();
    }
    context.begin_frame();
    text.upload_and_bind();
    draw_batches(list, kChartBackground);
    context.finish_frame(image);
    return image;
  }

  float width() const { return static_cast<float>(options.size.width); }
  float height() const { return static_cast<float>(options.size.height); }

  void title(const std::string& t) {
    text.draw(list, t, {width() / 2.0f, kMarginTop / 2.0f}, kTitleSize, kChartText, FontFace::kBold,
              Align::kCenter, VAlign::kMiddle);
  }

  /// Horizontal grid lines and labels from 0 to `max` in `steps`; returns the y of a value.
  std::function<float(double)> value_axis(double max, int steps,
                                          const std::function<std::string(double)>& label) {
    const float top = kMarginTop;
    const float bottom = height() - kMarginBottom;
    auto y_of = [=](double v) { return bottom - static_cast<float>(v / max) * (bottom - top); };
    for (int i = 0; i <= steps; ++i) {
      const double v = max * i / steps;
      const float y = y_of(v);
      list.pixel_line({kMarginLeft, y}, {width() - kMarginRight, y}, kGridWidth, kChartGrid, false);
      text.draw(list, label(v), {kMarginLeft - kTickLabelGap, y}, kLabelSize, kChartText,
                FontFace::kRegular, Align::kRight, VAlign::kMiddle);
    }
    list.pixel_line({kMarginLeft, top}, {kMarginLeft, bottom}, kAxisWidth, kChartText, true);
    list.pixel_line({kMarginLeft, bottom}, {width() - kMarginRight, bottom}, kAxisWidth, kChartText,
                    true);
    return y_of;
  }

  /// Centre x and width of slot `i` of `count` along the x axis.
  std::pair<float, float> slot(std::size_t i, std::size_t count) const {
    const float span = (width() - kMarginLeft - kMarginRight) /
                       static_cast<float>(std::max<std::size_t>(1, count));
    return {kMarginLeft + span * (static_cast<float>(i) + 0.5f), span};
  }

  void slot_label(const std::string& label, float x) {
    text.draw(list, label, {x, height() - kMarginBottom + kFirstLabelRow}, kLabelSize, kChartText,
              FontFace::kRegular, Align::kCenter, VAlign::kMiddle);
  }

  PlotOptions options;
  OsMesaContext context;
  TextRenderer text;
  DrawList list;
  Image image;
};

PlotRenderer::PlotRenderer(PlotOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}
PlotRenderer::~PlotRenderer() = default;

const Image& PlotRenderer::interval_bars(const std::string& title,
                                         std::span<const IntervalBar> bars) {
  Impl& m = *impl_;
  return m.draw([&] {
    m.title(title);
    const auto y_of = m.value_axis(1.0, kPercentSteps,
                                   [](double v) { return format_number("%.0f%%", 100.0 * v); });
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const IntervalBar& b = bars[i];
      const auto [x, span] = m.slot(i, bars.size());
      const float half = span * kBarFill / 2.0f;
      m.list.pixel_rect({x - half, y_of(std::clamp(b.value, 0.0, 1.0))}, {x + half, y_of(0.0)},
                        kBarColor);
      const float cap = span * kWhiskerCap / 2.0f;
      const float low = y_of(std::clamp(b.low, 0.0, 1.0));
      const float high = y_of(std::clamp(b.high, 0.0, 1.0));
      m.list.line({x, low}, {x, high}, kWhiskerWidth, kWhisker);
      m.list.line({x - cap, low}, {x + cap, low}, kWhiskerWidth, kWhisker);
      m.list.line({x - cap, high}, {x + cap, high}, kWhiskerWidth, kWhisker);
      m.slot_label(b.label, x);
      m.text.draw(m.list, format_number("%.0f%%", 100.0 * b.value),
                  {x, m.height() - kMarginBottom + kSecondLabelRow}, kLabelSize, kChartText,
                  FontFace::kBold, Align::kCenter, VAlign::kMiddle);
    }
  });
}

const Image& PlotRenderer::paired_bars(const std::string& title, const std::string& first_name,
                                       const std::string& second_name,
                                       std::span<const PairedBar> bars) {
  Impl& m = *impl_;
  double largest = 0.0;
  for (const PairedBar& b : bars) largest = std::max({largest, b.first, b.second});
  const double step = nice_step(largest);
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / step - 1e-9)));
  const double max = step * steps;
  return m.draw([&] {
    m.title(title);
    const auto y_of = m.value_axis(
        max, steps, [&](double v) { return format_number(step < 1.0 ? "%.1f" : "%.0f", v); });
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const PairedBar& b = bars[i];
      const auto [x, span] = m.slot(i, bars.size());
      const float w = span * kBarFill / 2.0f;
      m.list.pixel_rect({x - w, y_of(std::max(0.0, b.first))}, {x, y_of(0.0)}, kBarColor);
      m.list.pixel_rect({x, y_of(std::max(0.0, b.second))}, {x + w, y_of(0.0)}, kSecondBarColor);
      m.slot_label(b.label, x);
      m.text.draw(m.list, format_number("%.2f", b.first) + " : " + format_number("%.2f", b.second),
                  {x, m.height() - kMarginBottom + kSecondLabelRow}, kLabelSize, kChartText,
                  FontFace::kRegular, Align::kCenter, VAlign::kMiddle);
    }
    // Legend, top right.
    const float ly = kMarginTop - kLegendRise;
    const float half = kLegendSwatch / 2.0f;
    const auto entry = [&](float lx, const std::string& name, Color color) {
      m.list.pixel_rect({lx, ly - half}, {lx + kLegendSwatch, ly + half}, color);
      m.text.draw(m.list, name, {lx + kLegendSwatch + kLegendTextGap, ly}, kLabelSize, kChartText,
                  FontFace::kRegular, Align::kLeft, VAlign::kMiddle);
    };
    const float lx = m.width() - kMarginRight - kLegendWidth;
    entry(lx, first_name, kBarColor);
    entry(lx + kLegendEntry, second_name, kSecondBarColor);
  });
}

const Image& PlotRenderer::heat_map(const HeatGrid& grid) {
  Impl& m = *impl_;
  double largest = 0.0;
  for (double v : grid.values) largest = std::max(largest, v);
  return m.draw([&] {
    m.title(grid.title);
    // The field as large as fits between the margins, with its aspect ratio.
    const float room_w = m.width() - 2.0f * kMarginRight;
    const float room_h = m.height() - kMarginTop - kMarginBottom;
    const float scale = std::min(room_w / static_cast<float>(grid.field_length),
                                 room_h / static_cast<float>(grid.field_width));  // [px/m]
    const float fw = scale * static_cast<float>(grid.field_length);
    const float fh = scale * static_cast<float>(grid.field_width);
    const float left = (m.width() - fw) / 2.0f;
    const float top = kMarginTop + (room_h - fh) / 2.0f;
    m.list.pixel_rect({left, top}, {left + fw, top + fh}, heat_color(0.0));
    if (grid.columns > 0 && grid.rows > 0 &&
        grid.values.size() == static_cast<std::size_t>(grid.columns * grid.rows) && largest > 0.0) {
      const float cw = fw / static_cast<float>(grid.columns);
      const float ch = fh / static_cast<float>(grid.rows);
      for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.columns; ++c) {
          const double v = grid.values[static_cast<std::size_t>(r * grid.columns + c)];
          // +y is up on the field, down in the image: row 0 (-y) at the bottom.
          const float y0 = top + fh - ch * static_cast<float>(r + 1);
          m.list.rect({left + cw * static_cast<float>(c), y0},
                      {left + cw * static_cast<float>(c + 1), y0 + ch},
                      heat_color(std::sqrt(v / largest)));
        }
      }
    }
    const Color line = style::kLine.with_alpha(0.8);
    m.list.line_square_caps({left, top}, {left + fw, top}, kFieldLineWidth, line);
    m.list.line_square_caps({left + fw, top}, {left + fw, top + fh}, kFieldLineWidth, line);
    m.list.line_square_caps({left + fw, top + fh}, {left, top + fh}, kFieldLineWidth, line);
    m.list.line_square_caps({left, top + fh}, {left, top}, kFieldLineWidth, line);
    m.list.line({left + fw / 2.0f, top}, {left + fw / 2.0f, top + fh}, kFieldLineWidth, line);
    m.list.ring({left + fw / 2.0f, top + fh / 2.0f},
                scale * static_cast<float>(kCentreCircleRadius), kFieldLineWidth, line);
    const float label_y = top + fh + kFieldLabelGap;
    m.text.draw(m.list, "AI's goal", {left, label_y}, kLabelSize, kChartText, FontFace::kRegular,
                Align::kLeft, VAlign::kMiddle);
    m.text.draw(m.list, "opponent's goal", {left + fw, label_y}, kLabelSize, kChartText,
                FontFace::kRegular, Align::kRight, VAlign::kMiddle);
    m.text.draw(m.list, "brightness: square root of the count, relative to the busiest cell",
                {left + fw / 2.0f, label_y + kFieldLabelGap}, kLabelSize, kChartText,
                FontFace::kRegular, Align::kCenter, VAlign::kMiddle);
  });
}

}  // namespace susano::render
