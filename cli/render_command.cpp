// `susano render`: draws a trace (JSON Lines) or an SSL log file into PNG frames, and optionally a
// contact sheet and a video, off-screen.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.h"
#include "common/ssl_log.h"
#include "common/trace.h"
#include "renderings/contact_sheet.h"
#include "renderings/frame_sequence.h"
#include "renderings/frame_source.h"
#include "renderings/image.h"
#include "renderings/video.h"

namespace susano::cli {

namespace {

constexpr int kMaxEvery = 1000000;
constexpr int kMaxSheetFrames = 256;
constexpr int kMaxSheetColumns = 32;

struct RenderCommandOptions {
  std::string input;
  std::string out;
  int every = 1;
  double from = -std::numeric_limits<double>::infinity();  // [s]
  double to = std::numeric_limits<double>::infinity();     // [s]
  std::string size = "1280x960";
  std::string video;
  std::string sheet;
  int sheet_frames = 16;
  int sheet_columns = 4;
  std::string division;  // empty: the input's geometry, else B
  int supersample = 2;
  bool no_annotations = false;
  double fps = 0.0;  // 0: from the frame times
};

int fail(const std::string& message) {
  std::cerr << "susano render: " << message << "\n";
  return kExitFailure;
}

std::string format_seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", t);
  return buffer;
}

int run_render(const RenderCommandOptions& o) {
  if (o.from > o.to) {
    throw CLI::ValidationError(
        "--from", "--from " + format_seconds(o.from) + " is after --to " + format_seconds(o.to));
  }
  const std::optional<render::ImageSize> size = render::parse_image_size(o.size);  // checked
  if (!o.video.empty() && !render::find_ffmpeg()) {
    return fail("cannot make the video '" + o.video +
                "': ffmpeg is not installed (install Debian's ffmpeg package, e.g. with "
                "scripts/install-deps); no frames rendered");
  }

  const std::unique_ptr<render::FrameSource> source = render::open_frame_source(o.input);

  // The field: the input's own (a trace's first line, a log's geometry packets), else --division,
  // else Division B.
  TraceFrame frame;
  const bool any = source->next(frame);
  const Division fallback = o.division.empty() ? Division::kB : *division_from_string(o.division);
  auto current_field = [&] {
    return source->field().value_or(FieldGeometry::for_division(fallback));
  };

  render::FrameSequenceOptions options;
  options.render.size = *size;
  options.render.supersample = o.supersample;
  options.render.annotations = !o.no_annotations;
  options.every = o.every;
  options.from = o.from;
  options.to = o.to;
  render::FrameSequenceRenderer frames(o.out, options, current_field());
  std::size_t read = 0;
  for (bool more = any; more; more = source->next(frame)) {
    ++read;
    frames.set_field(current_field());
    frames.add(frame);
  }

  if (source->skipped_messages() > 0) {
    std::cerr << "susano render: " << o.input << ": skipped " << source->skipped_messages()
              << " messages that did not parse\n";
  }
  if (frames.frames_written() == 0) {
    return fail(read == 0 ? o.input + ": no frames in the file"
                          : "no frames between --from and --to (" + std::to_string(read) +
                                " frames read)");
  }
  std::cout << "susano render: " << frames.frames_written() << " frames (t "
            << format_seconds(frames.times().front()) << " to "
            << format_seconds(frames.times().back()) << " s) in " << o.out << "\n";

  if (!o.sheet.empty()) {
    render::ContactSheetOptions sheet;
    sheet.count = static_cast<std::size_t>(o.sheet_frames);
    sheet.columns = o.sheet_columns;
    render::write_contact_sheet(frames.paths(), o.sheet, sheet);
    std::cout << "susano render: contact sheet " << o.sheet << "\n";
  }
  if (!o.video.empty()) {
    const double fps = o.fps > 0.0 ? o.fps : render::frames_per_second(frames.times());
    render::assemble_video(o.out, frames.frames_written(), fps, o.video);
    std::cout << "susano render: video " << o.video << "\n";
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Draw a trace (.jsonl) or an SSL log file into PNG frames DIR/frame_000000.png, ... "
      "(existing frames are overwritten), optionally a contact sheet and a video");
  sub->add_option("INPUT", o->input, "Trace from `susano match --trace`, or an SSL log file")
      ->required();
  sub->add_option("--out", o->out, "Directory for the frames (created if missing)")->required();
  sub->add_option("--every", o->every, "Draw every Nth frame")
      ->check(CLI::Range(1, kMaxEvery))
      ->capture_default_str();
  sub->add_option("--from", o->from, "First time drawn [s] (trace time; a log's starts at 0)")
      ->check(CLI::Range(-1e9, 1e9));
  sub->add_option("--to", o->to, "Last time drawn [s]")->check(CLI::Range(-1e9, 1e9));
  sub->add_option("--size", o->size, "Frame size WxH [px]")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            if (render::parse_image_size(text)) return "";
            return "expected WIDTHxHEIGHT in pixels, each from " +
                   std::to_string(render::kMinImageDimension) + " to " +
                   std::to_string(render::kMaxImageDimension) + " (e.g. 1280x960), got '" + text +
                   "'";
          },
          "WxH"))
      ->capture_default_str();
  sub->add_option("--video", o->video, "Assemble the frames into FILE.mp4 or FILE.gif (ffmpeg)")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            return render::video_format_for(text)
                       ? ""
                       : "the video file must end in .mp4 or .gif, got '" + text + "'";
          },
          "FILE.mp4|FILE.gif"));
  sub->add_option("--fps", o->fps, "Frames per second of the video (default: the trace's rate)")
      ->check(CLI::Range(1.0, 120.0));
  sub->add_option("--sheet", o->sheet, "Write a contact sheet of evenly spaced frames to FILE.png");
  sub->add_option("--sheet-frames", o->sheet_frames, "Frames on the contact sheet")
      ->check(CLI::Range(1, kMaxSheetFrames))
      ->capture_default_str();
  sub->add_option("--sheet-columns", o->sheet_columns, "Columns of the contact sheet")
      ->check(CLI::Range(1, kMaxSheetColumns))
      ->capture_default_str();
  sub->add_option("--division", o->division,
                  "Field when the input has no geometry: A or B (default B)")
      ->check(CLI::IsMember({"A", "B"}));
  sub->add_option("--supersample", o->supersample,
                  "Anti-aliasing: samples per pixel along each axis (1 = off)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  sub->add_flag("--no-annotations", o->no_annotations, "Leave out what the controllers report");
  sub->callback([o, &exit_code] {
    try {
      exit_code = run_render(*o);
    } catch (const TraceError& e) {
      exit_code = fail(e.what());
    } catch (const SslLogError& e) {
      exit_code = fail(e.what());
    } catch (const render::RenderError& e) {
      exit_code = fail(e.what());
    }
  });
}

}  // namespace susano::cli
