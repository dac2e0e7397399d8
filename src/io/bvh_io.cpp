#include "io/bvh_io.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/file_util.hpp"
#include "core/guard.hpp"

namespace sketchmimic {

namespace {

// A whitespace tokenizer that tracks line numbers.
class Tokens {
 public:
  explicit Tokens(const std::string& text) : text_(text) {}
  bool Next(std::string& token) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) {
      token.clear();
      return false;
    }
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token = text_.substr(start, pos_ - start);
    return true;
  }
  int line() const { return line_; }

 private:
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

Expected<BvhMotion> ParseBvh(const std::string& text, const std::string& source) {
  return GuardApi("reading a BVH file", [&]() -> Expected<BvhMotion> {
    if (text.find('\0') != std::string::npos) return InvalidInput(source + ": binary data, expected BVH text");
    Tokens tokens(text);
    std::string tok;
    const auto error = [&](const std::string& what) { return InvalidInput(source + ":" + std::to_string(tokens.line()) + ": " + what); };
    const auto number = [&](double& out) -> bool {
      if (!tokens.Next(tok)) return false;
      char* end = nullptr;
      out = std::strtod(tok.c_str(), &end);
      return end == tok.c_str() + tok.size() && std::isfinite(out);
    };
    if (!tokens.Next(tok) || tok != "HIERARCHY") return error("expected HIERARCHY at the start (is this a BVH file?)");
    BvhMotion motion;
    std::vector<int> stack;  // open joints
    int channels = 0;
    int pending_parent = -1;
    bool expect_brace = false;
    while (tokens.Next(tok)) {
      if (tok == "ROOT" || tok == "JOINT" || tok == "End") {
        BvhJoint joint;
        if (tok == "End") {
          if (!tokens.Next(tok) || tok != "Site") return error("expected 'End Site'");
          joint.end_site = true;
          joint.name = (stack.empty() ? std::string("root") : motion.joints[stack.back()].name) + "_end";
        } else {
          if (tok == "ROOT" && !stack.empty()) return error("ROOT inside another joint");
          if (!tokens.Next(joint.name)) return error("joint without a name");
        }
        joint.parent = stack.empty() ? -1 : stack.back();
        if (tok == "ROOT" && !motion.joints.empty() && stack.empty()) return error("more than one ROOT");
        motion.joints.push_back(joint);
        pending_parent = static_cast<int>(motion.joints.size()) - 1;
        expect_brace = true;
      } else if (tok == "{") {
        if (!expect_brace) return error("unexpected '{'");
        stack.push_back(pending_parent);
        expect_brace = false;
      } else if (tok == "}") {
        if (stack.empty()) return error("unbalanced '}'");
        stack.pop_back();
      } else if (tok == "OFFSET") {
        if (stack.empty()) return error("OFFSET outside a joint");
        Eigen::Vector3d& o = motion.joints[stack.back()].offset;
        for (int k = 0; k < 3; ++k) {
          if (!number(o[k])) return error("OFFSET needs 3 finite numbers");
        }
      } else if (tok == "CHANNELS") {
        if (stack.empty()) return error("CHANNELS outside a joint");
        double count = 0;
        if (!number(count) || count < 0 || count > 6 || count != std::floor(count)) return error("CHANNELS count must be 0..6");
        BvhJoint& j = motion.joints[stack.back()];
        j.first_channel = channels;
        for (int k = 0; k < static_cast<int>(count); ++k) {
          if (!tokens.Next(tok)) return error("missing channel name");
          static const char* kNames[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
          int kind = -1;
          for (int n = 0; n < 6; ++n) {
            if (tok == kNames[n]) kind = n;
          }
          if (kind < 0) return error("unknown channel '" + tok + "'");
          j.channels.push_back(kind);
        }
        channels += static_cast<int>(count);
      } else if (tok == "MOTION") {
        break;
      } else {
        return error("unexpected '" + tok.substr(0, 30) + "' in the hierarchy");
      }
    }
    if (!stack.empty()) return error("the hierarchy is not closed before MOTION");
    if (motion.joints.empty()) return error("no joints");
    double frames = 0;
    if (!tokens.Next(tok) || tok != "Frames:" || !number(frames) || frames < 1 || frames != std::floor(frames)) {
      return error("expected 'Frames: N' with a whole number N >= 1");
    }
    if (frames > 1e7) return error("Frames: " + tok + " is more than the 10000000 frames this reader accepts");
    if (!tokens.Next(tok) || tok != "Frame" || !tokens.Next(tok) || tok != "Time:" || !number(motion.frame_time) ||
        !(motion.frame_time > 0.0)) {
      return error("expected 'Frame Time: T' with T > 0");
    }
    // Each value takes at least two characters: refuse a frame count the rest of the file cannot hold
    // before allocating for it.
    if (frames * std::max(channels, 1) * 2.0 > static_cast<double>(text.size()) + 2.0) {
      return error("'Frames: " + std::to_string(static_cast<long long>(frames)) + "' with " + std::to_string(channels) +
                   " channels needs more values than the file holds");
    }
    motion.frames.resize(static_cast<int>(frames), channels);
    for (int f = 0; f < static_cast<int>(frames); ++f) {
      for (int c = 0; c < channels; ++c) {
        double v = 0;
        if (!number(v)) {
          if (tok.empty()) {
            return error("the file ends in frame " + std::to_string(f + 1) + " of " +
                         std::to_string(static_cast<long long>(frames)) + " (value " + std::to_string(c + 1) + " of " +
                         std::to_string(channels) + ")");
          }
          return error("frame " + std::to_string(f + 1) + ", value " + std::to_string(c + 1) + ": '" + tok.substr(0, 20) +
                       "' is not a finite number");
        }
        if (std::abs(v) > 1e7) return error("frame " + std::to_string(f) + ": value " + tok + " is out of range");
        motion.frames(f, c) = v;
      }
    }
    if (tokens.Next(tok)) return error("more values than Frames x CHANNELS");
    return motion;
  });
}

Expected<BvhMotion> ReadBvh(const std::string& path) {
  return GuardApi("reading a BVH file", [&]() -> Expected<BvhMotion> {
    auto text = ReadFile(path, size_t(512) << 20);
    if (!text.ok()) return text.status();
    return ParseBvh(*text, path);
  });
}

}  // namespace sketchmimic
