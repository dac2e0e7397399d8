// A video of the result's playback (issue 27, item 14): one frame per frame
// of the timeline's rate, each rendered paused at its time (so a slow frame
// never drops one), read back and encoded by platform/video_writer.
#include <cmath>

#include "app/app.hpp"
#include "core/file_util.hpp"
#include "core/text.hpp"
#include "platform/video_writer.hpp"

namespace sketchmimic::ui {

Status App::StartVideo(const std::string& path, bool with_plots) {
  if (video_.active) return InvalidInput("a video is being recorded: wait for it, or Escape to cancel it");
  const ResultView* view = state_.view();
  if (!view || view->result.metrics.preview) return InvalidInput("no result to record yet: wait for the solve");
  for (const std::string& input : {state_.doc().audio.file_resolved, state_.doc().robot_path}) {
    if (!input.empty() && SameFile(path, input)) return InvalidInput(path + ": is an input of this scene: refusing to overwrite it");
  }
  SM_RETURN_IF_ERROR(VideoWriter::CheckPath(path));
  video_ = {};
  video_.active = true;
  video_.with_plots = with_plots;
  video_.path = path;
  video_.fps = state_.doc().frame_rate;
  const auto [from, to] = ExportSection();
  const double end = to > 0.0 ? to : view->result.trajectory.duration();
  video_.start = from;
  video_.frames = static_cast<int>(std::floor((end - from) * video_.fps + 1e-9)) + 1;
  video_.frame = -1;  // a frame to let the file browser close and lay the window out
  video_.revision = state_.revision();
  SetPlayback(from, false);
  // No message meanwhile: it would be in every frame of the video.
  messages_.Dismiss();
  return Status::Ok();
}

std::pair<double, double> App::ExportSection() const {
  const ResultView* view = state_.view();
  if (!view || !view_.export_range_only) return {0.0, 0.0};
  const double duration = view->result.trajectory.duration();
  if (!playback_.HasRange(duration)) return {0.0, 0.0};
  return {playback_.RangeIn(duration), playback_.RangeOut(duration)};
}

void App::CancelVideo() {
  if (!video_.active) return;
  video_ = {};
  video_.error = "the video was cancelled (nothing written)";
  SetMessage(video_.error, false);
}

void App::CaptureVideoFrame(int fb_w, int fb_h) {
  if (!video_.active) return;
  if (state_.revision() != video_.revision || !state_.view()) {
    video_ = {};
    video_.error = "the result changed while the video was recorded: it was cancelled (nothing written)";
    SetMessage(video_.error, true);
    return;
  }
  if (video_.frame < 0) {  // the frame's size is the viewport's as laid out now
    auto writer = VideoWriter::Open(video_.path, viewport_.width(),
                                    video_.with_plots ? framebuffer_height_ : viewport_.height(), video_.fps);
    if (!writer.ok()) {
      video_ = {};
      video_.error = writer.status().message();
      SetMessage(video_.error, true);
      return;
    }
    video_.writer = std::move(writer).value();
  } else {
    // The viewport's rectangle (with the timeline and plots below it), from
    // the window's top left (ReadPixels' rows run top down).
    const int x0 = std::clamp(viewport_.x(), 0, fb_w - 1);
    const int w = std::min(viewport_.width(), fb_w - x0);
    const int h = std::min(video_.with_plots ? framebuffer_height_ : viewport_.height(), fb_h);
    const std::vector<unsigned char> all = ReadPixels(fb_w, fb_h);
    std::vector<uint8_t> frame(static_cast<size_t>(w) * h * 4);
    for (int row = 0; row < h; ++row) {
      const size_t from = (static_cast<size_t>(row) * fb_w + x0) * 4;
      std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(from), static_cast<size_t>(w) * 4,
                  frame.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(row) * w * 4));
    }
    Status s = Status::Ok();
    // The window was resized since the video began: its frames must keep one size.
    if (w != viewport_.width() || (w * h * 4) != static_cast<int>(frame.size())) s = InvalidInput("the window changed size");
    if (s.ok()) s = video_.writer->AddFrame(frame);
    if (!s.ok()) {
      video_ = {};
      video_.error = "the video was not written: " + s.message();
      SetMessage(video_.error, true);
      return;
    }
  }
  ++video_.frame;
  if (video_.frame < video_.frames) {
    SetPlayback(video_.start + video_.frame / static_cast<double>(video_.fps), false);
    return;
  }
  const Status s = video_.writer->Finish();
  const std::string written = StrFormat("wrote %s: %d frames, %.2f s at %d fps (%s)", video_.path.c_str(),
                                        video_.writer->frames(), video_.writer->frames() / double(video_.fps),
                                        video_.fps, video_.writer->codec().c_str());
  video_ = {};
  video_.error = s.ok() ? "" : "the video was not written: " + s.message();
  SetMessage(s.ok() ? written : video_.error, !s.ok());
}

}  // namespace sketchmimic::ui
