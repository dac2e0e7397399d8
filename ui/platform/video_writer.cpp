#include "platform/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cstring>

#include "core/file_util.hpp"

namespace sketchmimic::ui {

namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

struct VideoWriter::Impl {
  std::string path, codec_name;
  int width = 0, height = 0, fps = 30, frames = 0;
  bool gif = false;
  std::string bytes;  // the muxed stream
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int source_width = 0, source_height = 0;

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    if (format) avformat_free_context(format);
    if (io) {
      av_freep(&io->buffer);
      avio_context_free(&io);
    }
  }

  static int Write(void* opaque, uint8_t* data, int size) {
    static_cast<Impl*>(opaque)->bytes.append(reinterpret_cast<const char*>(data), static_cast<size_t>(size));
    return size;
  }

  Status Fail(const std::string& what, int code) const {
    return IoError(path + ": " + what + (code < 0 ? ": " + AvError(code) : std::string()));
  }

  // Sends a frame (or null: flush) and muxes every packet the encoder gives back.
  Status Encode(AVFrame* input) {
    int r = avcodec_send_frame(codec, input);
    if (r < 0) return Fail("encoding a frame failed", r);
    while ((r = avcodec_receive_packet(codec, packet)) >= 0) {
      packet->duration = 1;  // a frame, in the codec's time base
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(format, packet);
      if (r < 0) return Fail("writing a frame failed", r);
    }
    if (r != AVERROR(EAGAIN) && r != AVERROR_EOF) return Fail("encoding failed", r);
    return Status::Ok();
  }
};

VideoWriter::VideoWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoWriter::~VideoWriter() = default;
int VideoWriter::frames() const { return impl_->frames; }
const std::string& VideoWriter::codec() const { return impl_->codec_name; }

Status VideoWriter::CheckPath(const std::string& path) {
  const std::string lower = Lower(path);
  if (!EndsWith(lower, ".gif") && !EndsWith(lower, ".mp4")) {
    return InvalidInput(path + ": a video is written as .mp4 or .gif (the name says which)");
  }
  return Status::Ok();
}

Expected<std::unique_ptr<VideoWriter>> VideoWriter::Open(const std::string& path, int width, int height, int fps) {
  SM_RETURN_IF_ERROR(CheckPath(path));
  av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not the user's business
  const bool gif = EndsWith(Lower(path), ".gif");
  if (width < 16 || height < 16) return InvalidInput(path + ": the video's frame is too small");
  if (!(fps >= 1 && fps <= 120)) return InvalidInput(path + ": the frame rate must be 1..120");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->gif = gif;
  impl->fps = fps;
  impl->source_width = width;
  impl->source_height = height;
  impl->width = gif ? width : width & ~1;
  impl->height = gif ? height : height & ~1;
  const AVOutputFormat* out = av_guess_format(gif ? "gif" : "mp4", nullptr, nullptr);
  if (!out) return InvalidInput(path + ": this FFmpeg has no " + std::string(gif ? "GIF" : "MP4") + " muxer");
  int r = avformat_alloc_output_context2(&impl->format, out, nullptr, nullptr);
  if (r < 0 || !impl->format) return impl->Fail("cannot start the video", r);
  const AVCodec* encoder = nullptr;
  if (gif) {
    encoder = avcodec_find_encoder(AV_CODEC_ID_GIF);
    impl->codec_name = "GIF";
  } else {
    encoder = avcodec_find_encoder_by_name("libx264");
    impl->codec_name = "H.264";
    if (!encoder) {
      encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
      impl->codec_name = "MPEG-4";
    }
  }
  if (!encoder) return InvalidInput(path + ": this FFmpeg has no " + impl->codec_name + " encoder");
  impl->stream = avformat_new_stream(impl->format, nullptr);
  impl->codec = avcodec_alloc_context3(encoder);
  if (!impl->stream || !impl->codec) return impl->Fail("out of memory", 0);
  AVCodecContext* c = impl->codec;
  c->width = impl->width;
  c->height = impl->height;
  c->time_base = AVRational{1, fps};
  c->framerate = AVRational{fps, 1};
  c->pix_fmt = gif ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_YUV420P;
  if (!gif) {
    c->gop_size = fps;
    c->bit_rate = std::max<int64_t>(2'000'000, int64_t{4} * impl->width * impl->height);
  }
  if (impl->format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (impl->codec_name == "H.264") {
    av_dict_set(&options, "preset", "veryfast", 0);
    av_dict_set(&options, "crf", "20", 0);
  }
  r = avcodec_open2(c, encoder, &options);
  av_dict_free(&options);
  if (r < 0) return impl->Fail("cannot open the " + impl->codec_name + " encoder", r);
  r = avcodec_parameters_from_context(impl->stream->codecpar, c);
  if (r < 0) return impl->Fail("cannot describe the stream", r);
  impl->stream->time_base = c->time_base;
  constexpr int kBuffer = 1 << 16;
  auto* buffer = static_cast<uint8_t*>(av_malloc(kBuffer));
  impl->io = avio_alloc_context(buffer, kBuffer, 1, impl.get(), nullptr, &Impl::Write, nullptr);
  if (!impl->io) return impl->Fail("out of memory", 0);
  impl->format->pb = impl->io;
  impl->format->flags |= AVFMT_FLAG_CUSTOM_IO;
  AVDictionary* mux = nullptr;
  if (!gif) av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  r = avformat_write_header(impl->format, &mux);
  av_dict_free(&mux);
  if (r < 0) return impl->Fail("cannot write the video's header", r);
  impl->sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, impl->width, impl->height, c->pix_fmt,
                             gif ? SWS_POINT | SWS_ERROR_DIFFUSION : SWS_BILINEAR, nullptr, nullptr, nullptr);
  impl->frame = av_frame_alloc();
  impl->packet = av_packet_alloc();
  if (!impl->sws || !impl->frame || !impl->packet) return impl->Fail("cannot convert the frames", 0);
  impl->frame->format = c->pix_fmt;
  impl->frame->width = c->width;
  impl->frame->height = c->height;
  r = av_frame_get_buffer(impl->frame, 0);
  if (r < 0) return impl->Fail("out of memory", r);
  return std::unique_ptr<VideoWriter>(new VideoWriter(std::move(impl)));
}

Status VideoWriter::AddFrame(const std::vector<uint8_t>& rgba) {
  Impl& d = *impl_;
  const size_t row = static_cast<size_t>(d.source_width) * 4;
  if (rgba.size() != row * static_cast<size_t>(d.source_height)) return Internal("a video frame of the wrong size");
  int r = av_frame_make_writable(d.frame);
  if (r < 0) return d.Fail("out of memory", r);
  const uint8_t* src[1] = {rgba.data()};
  const int stride[1] = {static_cast<int>(row)};
  sws_scale(d.sws, src, stride, 0, d.source_height, d.frame->data, d.frame->linesize);
  d.frame->pts = d.frames++;
  return d.Encode(d.frame);
}

Status VideoWriter::Finish() {
  Impl& d = *impl_;
  SM_RETURN_IF_ERROR(d.Encode(nullptr));
  const int r = av_write_trailer(d.format);
  if (r < 0) return d.Fail("cannot finish the video", r);
  avio_flush(d.io);
  return WriteFileAtomic(d.path, d.bytes);
}

}  // namespace sketchmimic::ui
