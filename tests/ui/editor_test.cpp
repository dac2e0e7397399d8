// The editor, driven as a user would: headless (OSMesa) screenshots checked
// for real content, scenes, and a scripted click-and-drag through the real
// window under Xvfb whose exported trajectory `sketchmimic check` accepts.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "io/trajectory_io.hpp"
#include "support/cli_fixture.hpp"
#include "support/run_command.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::BuiltExecutable;
using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

Image LoadPng(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
  if (data) {
    image.rgba.assign(data, data + static_cast<size_t>(image.width) * image.height * 4);
    stbi_image_free(data);
  }
  return image;
}

// Counts pixels in [x0, x1) x [y0, y1) that satisfy a colour predicate.
template <typename Pred>
int Count(const Image& im, int x0, int y0, int x1, int y1, Pred pred) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) n += pred(im.at(x, y));
  }
  return n;
}

bool Orange(const unsigned char* p) { return p[0] > 120 && p[0] > p[1] + 40 && p[1] > p[2] + 20; }
// The speed colour map's cyan, green and yellow (not the grey grid or dark background).
bool StrokeColour(const unsigned char* p) {
  const int r = p[0], g = p[1], b = p[2];
  const bool cyan = g > 150 && b > 150 && r < 110;
  const bool green = g > 160 && r < 140 && b < 140 && g > r + 50;
  return cyan || green;
}

// Every editor the tests start autosaves into one private folder, never the user's.
const std::string& TestStateDir() {
  static testing::TempDir dir;
  return dir.path();
}
std::string EditorCommand() {
  return "env SKETCHMIMIC_STATE_DIR=" + Quote(TestStateDir()) + " " + Quote(BuiltExecutable("sketchmimic-editor"));
}

class Editor : public ::testing::Test {
 protected:
  testing::TempDir dir_;
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  // The editor without a window, running the script file `script` (args: its other options).
  testing::CommandResult Headless(const std::string& args, const std::string& script) const {
    return RunCommand(EditorCommand() + " --headless " + args + " --script " + Quote(script));
  }
  Image Shot(const std::string& args, const std::string& name = "shot.png") {
    const auto r = RunCommand(EditorCommand() + " --headless --size 960x640 --screenshot " + Quote(Path(name)) + " " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return LoadPng(Path(name));
  }
  // The editor in a real window under Xvfb at 140 ms a frame, driven by the
  // real keyboard and mouse: the script's `setup` lines end by writing
  // Ready(); then the shell lines `drive` run (xdotool), and once every event
  // they sent has reached the editor, the script's `checks` lines.
  std::string Ready() const { return Path("ready"); }
  // `tall`: a 1280x1400 window on a 1280x1440 screen, every sidebar panel open in view.
  testing::CommandResult DriveRealWindow(const std::string& editor_args, const std::string& setup,
                                         const std::string& drive, const std::string& checks, bool tall = false) const {
    const std::string done = Path("driven");
    std::ofstream(Path("real.txt")) << "real_input\nframe_sleep 140\n" << setup << "wait_file " << done
                                    << " 120\nwait_input 60\nwait 0.5\n" << checks << "quit\n";
    std::ofstream(Path("drive.sh")) << EditorCommand() << " --no-autosave --size " << (tall ? "1280x1400 " : "1280x800 ")
                                    << editor_args
                                    << " --script " << Quote(Path("real.txt")) << " &\n"
                                    << "pid=$!\n"
                                    << "n=0; while [ ! -f " << Quote(Ready()) << " ] && [ $n -lt 1200 ]; do sleep 0.1; "
                                    << "n=$((n+1)); done\n"
                                    << drive << "touch " << Quote(done) << "\nwait $pid\n";
    return RunCommand(std::string("xvfb-run -a -s ' -screen 0 ") + (tall ? "1280x1440x24" : "1280x800x24") + "' sh " +
                      Quote(Path("drive.sh")));
  }
};

TEST_F(Editor, DefaultRobotAndStrokeAreDrawn) {
  const Image im = Shot("");
  ASSERT_EQ(im.width, 960);
  ASSERT_EQ(im.height, 640);
  // The 3D viewport is right of the sidebar (a quarter of the width) and above the plots.
  const int x0 = 260, y1 = 640 - 160;
  EXPECT_GT(Count(im, x0, 0, 960, y1, Orange), 300) << "planar4's orange link is missing";
  EXPECT_GT(Count(im, x0, 0, 960, y1, StrokeColour), 400) << "the speed-coloured stroke is missing";
}

TEST_F(Editor, Tx90lMeshesAreDrawn) {
  const Image im = Shot("--robot " + Quote(SourcePath("robots/staubli_tx90l.urdf")));
  EXPECT_GT(Count(im, 260, 0, 960, 640, Orange), 5000) << "the TX90L's orange meshes are missing";
}

bool LightGrey(const unsigned char* p) {
  return p[0] > 170 && std::abs(p[0] - p[1]) < 20 && std::abs(p[1] - p[2]) < 20;
}

// Every scene the robot menu offers (assets/scenes/*.scene.json).
TEST_F(Editor, EveryExampleSceneLoadsAndRenders) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("assets/scenes"))) {
    const std::string file = entry.path().filename().string();
    if (file.size() < 11 || file.compare(file.size() - 11, 11, ".scene.json") != 0) continue;
    ++scenes;
    const Image im = Shot("--scene " + Quote(entry.path().string()) + " --time 1", file + ".png");
    const int robot = std::max(Count(im, 260, 0, 960, 480, Orange), Count(im, 260, 0, 960, 480, LightGrey) / 4);
    EXPECT_GT(robot, 300) << file << ": the robot is missing";
    EXPECT_GT(Count(im, 260, 0, 960, 480, StrokeColour), 200) << file << ": the strokes are missing";
  }
  EXPECT_GE(scenes, 4) << "the paper's examples: planar4 loops and hammer, G1 golf, TX90L hello";
}

// Music on the timeline (issue 27, item 8): the headless editor draws the
// waveform under both clocks; the same scene without its music draws none.
bool WaveformBlue(const unsigned char* p) { return p[2] > 150 && p[1] > 120 && p[0] < 130 && p[2] > p[0] + 50; }

TEST_F(Editor, TheMusicsWaveformIsDrawnUnderBothClocks) {
  std::ifstream in(SourcePath("assets/scenes/planar4_loops_music.scene.json"));
  nlohmann::json scene = nlohmann::json::parse(in);
  ASSERT_TRUE(scene.contains("audio"));
  scene["robot"] = SourcePath("robots/planar4.urdf");  // written elsewhere: absolute paths
  scene["audio"]["file"] = SourcePath("assets/audio/click_120bpm.wav");
  const std::string with = Path("with.scene.json"), without = Path("without.scene.json");
  std::ofstream(with) << scene.dump();
  scene.erase("audio");
  std::ofstream(without) << scene.dump();
  const Image music = Shot("--scene " + Quote(with) + " --time 1", "music.png");
  const Image none = Shot("--scene " + Quote(without) + " --time 1", "none.png");
  ASSERT_EQ(music.width, 960);
  ASSERT_EQ(none.width, 960);
  // The timeline lies between the viewport and the plots, right of the sidebar.
  int best = 0, rows = 0;
  for (int y = 300; y < 620; ++y) {
    const int gained = Count(music, 300, y, 960, y + 1, WaveformBlue) - Count(none, 300, y, 960, y + 1, WaveformBlue);
    best = std::max(best, gained);
    rows += gained > 100;
  }
  EXPECT_GT(best, 300) << "a row of the timeline filled with the waveform";
  EXPECT_GE(rows, 4) << "two bars, some rows each";
}

// The music's sound sets the clock (issue 27, item 8): headless, through
// SDL's dummy driver, which pulls samples at the real-time rate in silence,
// the robot shows the time of the sample being heard, within a frame at
// 30 fps, counted from what the device pulled; and the robot keeps pace.
TEST_F(Editor, TheRobotPlaysInStepWithTheMusic) {
  const std::string script = Path("sync.txt");
  std::ofstream(script) << "wait_solve\nwait 0.3\nexpect_music_sync\nwait 0.5\nexpect_music_sync\n"
                           "key space\nwait 0.3\nkey space\nwait 0.3\nexpect_music_sync\nquit\n";
  const auto r = Headless("--no-autosave --size 1000x650 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops_music.scene.json")),
                          script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("music sync: robot"));
  EXPECT_THAT(r.out, HasSubstr("device none (silent)"));
}

// Issue 27, item 12: the timing clean-up smooths the active stroke's speed in
// one undoable edit that is solved like any other.
TEST_F(Editor, TheStrokesTimingIsSmoothedAndSolvedAndUndone) {
  const std::string script = Path("smooth.txt");
  std::ofstream(script) << "wait_solve\nsmooth_timing 0.5\nwait_solve\nexpect_result\nundo\nexpect_stroke_samples 181\nquit\n";
  const auto r = Headless("--no-autosave --size 1000x650 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                          script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("smoothed timing: 181 samples over 3.000 s -> 181 over 3.000 s"));
}

// A 16-bit PCM WAV of `seconds` of a tone, `channels` channels at `rate` Hz.
void WriteToneWav(const std::string& path, int rate, int channels, double seconds) {
  const uint32_t frames = static_cast<uint32_t>(rate * seconds), bytes = frames * channels * 2;
  std::ofstream out(path, std::ios::binary);
  const auto u32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  const auto u16 = [&](uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
  out << "RIFF";
  u32(36 + bytes);
  out << "WAVEfmt ";
  u32(16), u16(1), u16(static_cast<uint16_t>(channels)), u32(rate), u32(rate * channels * 2);
  u16(static_cast<uint16_t>(channels * 2)), u16(16);
  out << "data";
  u32(bytes);
  for (uint32_t f = 0; f < frames; ++f) {
    for (int ch = 0; ch < channels; ++ch) u16(static_cast<uint16_t>(static_cast<int16_t>(8000 * std::sin(0.06 * f * (ch + 1)))));
  }
}

// The music as a user changes it (issue 27, item 8): a file that is not
// audio is refused in the browser, which stays open; a stereo 48 kHz file
// replaces the 22.05 kHz mono one and plays in step; the scene saved
// elsewhere keeps it relative and reopens with it playing.
TEST_F(Editor, MusicIsRefusedReplacedSavedAndReopened) {
  std::ofstream(Path("notes.wav")) << "not audio\n";
  WriteToneWav(Path("stereo.wav"), 48000, 2, 3.0);
  std::filesystem::create_directories(Path("sub"));
  const std::string script = Path("music.txt");
  std::ofstream(script) << "wait_solve\ndialog music\ndialog_choose " << Path("notes.wav") << "\n"
                        << "expect_dialog open\ndialog_choose " << Path("stereo.wav") << "\nexpect_dialog closed\n"
                        << "wait 0.5\nexpect_music_sync\nsave_scene " << Path("sub/saved.scene.json") << "\n"
                        << "undo\nwait 0.2\nopen_scene " << Path("sub/saved.scene.json") << "\nwait_solve\nwait 0.5\n"
                        << "expect_music_sync\nquit\n";
  const auto r = Headless("--no-autosave --size 1000x650 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops_music.scene.json")),
                          script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream saved(Path("sub/saved.scene.json"));
  const nlohmann::json scene = nlohmann::json::parse(saved);
  EXPECT_EQ(scene["audio"]["file"], "../stereo.wav");
  EXPECT_EQ(scene["audio"]["bpm"], 120.0);
}

TEST_F(Editor, ChangingBetaChangesThePicture) {
  std::ifstream in(SourcePath("assets/scenes/planar4_loops.scene.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json scene = nlohmann::json::parse(ss.str());
  scene["robot"] = SourcePath("robots/planar4.urdf");
  scene.erase("result");  // solve with the new weights
  std::vector<Image> images;
  for (double beta : {0.0, 30.0}) {
    scene["solver"]["beta"] = beta;
    const std::string file = Path("beta" + std::to_string(static_cast<int>(beta)) + ".scene.json");
    std::ofstream(file) << scene.dump();
    images.push_back(Shot("--scene " + Quote(file) + " --time 2", "beta" + std::to_string(static_cast<int>(beta)) + ".png"));
  }
  ASSERT_EQ(images[0].rgba.size(), images[1].rgba.size());
  long differing = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 260; x < 960; ++x) {
      const unsigned char *a = images[0].at(x, y), *b = images[1].at(x, y);
      differing += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 60;
    }
  }
  EXPECT_GT(differing, 500) << "the robot should be elsewhere at t = 2 s with a different timing weight";
}

TEST_F(Editor, BadScenesAndArgumentsExitTwo) {
  std::ofstream(Path("bad.scene.json")) << R"({"robot": "nowhere.urdf"})";
  const auto r = RunCommand(EditorCommand() + " --headless --screenshot " + Quote(Path("x.png")) + " --scene " +
                            Quote(Path("bad.scene.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nowhere.urdf"));
  std::ofstream(Path("broken.scene.json")) << "{\"robot\": ";
  const auto broken = RunCommand(EditorCommand() + " --headless --screenshot " + Quote(Path("x.png")) + " --scene " +
                                 Quote(Path("broken.scene.json")));
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_THAT(broken.err, HasSubstr("broken.scene.json"));
  EXPECT_EQ(RunCommand(EditorCommand() + " --headless --size 12 --screenshot " + Quote(Path("x.png"))).exit_code, 2);
  EXPECT_EQ(RunCommand(EditorCommand() + " --headless").exit_code, 2);
}

// The full gesture: press on planar4's tip, drag a stroke, wait for the solve,
// export; the trajectory must pass the independent checker.
void ClickDragSolveExport(const std::string& editor_prefix, const std::string& out_dir, const std::string& extra = "") {
  const std::string traj = out_dir + "/traj.csv", script = out_dir + "/session.txt", png = out_dir + "/after.png";
  std::ofstream(script) << "wait 0.3\n"
                           "stroke tip 1.5 -40 -60 -120 -80 -200 -40 -240 40 -180 120 -80 140\n"
                           "wait_solve 120\n"
                        << extra <<
                           "expect_result\n"
                           "export " << traj << "\n"
                           "screenshot " << png << "\n"
                           "wait 0.1\n"
                           "quit\n";
  const auto r = RunCommand(editor_prefix + " --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --size 1024x700 --script " +
                            Quote(script));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::printf("%s", r.out.c_str());  // the figures the script printed
  const auto check = RunCommand(Quote(BuiltExecutable("sketchmimic")) + " check --robot " +
                                Quote(SourcePath("robots/planar4.urdf")) + " --traj " + Quote(traj));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const Image im = LoadPng(png);
  EXPECT_GT(Count(im, 256, 0, 1024, 500, StrokeColour), 100) << "the drawn stroke should be on screen";
}

TEST_F(Editor, ScriptedClickAndDragHeadless) {
  // Also: the UI kept drawing frames while the worker solved.
  ClickDragSolveExport(EditorCommand() + " --headless", dir_.path(), "expect_smooth_solve\n");
}

TEST_F(Editor, ScriptedClickAndDragThroughTheRealWindowUnderXvfb) {
  const auto probe = RunCommand("command -v xvfb-run");
  ASSERT_EQ(probe.exit_code, 0) << "xvfb-run is missing: scripts/setup installs the xvfb package";
  // The release-to-result latency with solve while drawing is printed (how
  // many fits a 1.5 s stroke gets depends on the machine: none under ASan).
  ClickDragSolveExport("xvfb-run -a -s ' -screen 0 1280x800x24' " + EditorCommand(), dir_.path(),
                       "expect_drawing_fits 0\n");
}

// Issue 27, item 9: pose pins in the editor. On the music scene (a beat
// every 0.5 s) a pin made at the playhead (P) lands on the nearest beat and a
// typed one at its time; the re-timed motion passes both within 1 ms without
// refitting the path; undo takes a pin back; the scene keeps them, and a pin
// that runs against another says which and keeps the last good result.
TEST_F(Editor, PosePinsAreMetSavedAndUndone) {
  const std::string scene = Path("pinned.scene.json");
  std::ofstream(Path("pins.txt")) << "wait_solve 120\nexpect_result\npause_at 1.37\nkey P\nwait_solve 120\n"
                                     "expect_pin 0 met\npin 120 4.5\nwait_solve 120\nexpect_pin 0 met\n"
                                     "expect_pin 1 met\nexpect_result retimed\nsave_scene " << scene << "\n"
                                     "undo\nwait_solve 120\nexpect_pin 0 met\npin 150 1.0\nwait_solve 120\n"
                                     "expect_status comes before pin 2\nexpect_pin 0 met\nquit\n";
  const auto r = Headless("--no-autosave --scene " + Quote(SourcePath("assets/scenes/planar4_loops_music.scene.json")),
                          Path("pins.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto doc = nlohmann::json::parse(testing::Slurp(scene));
  const auto& pins = doc["points"][0]["pins"];
  ASSERT_EQ(pins.size(), 2u);
  EXPECT_DOUBLE_EQ(pins[0]["time"].get<double>(), 1.5) << "snapped to the beat";
  EXPECT_EQ(pins[1]["sample"], 120);
  EXPECT_DOUBLE_EQ(pins[1]["time"].get<double>(), 4.5);
  // Reopened, the pins are there and met.
  std::ofstream(Path("reopen.txt")) << "wait_solve 120\nexpect_pin 0 met\nexpect_pin 1 met\nexpect_result\nquit\n";
  const auto reopened = Headless("--no-autosave --scene " + Quote(scene), Path("reopen.txt"));
  EXPECT_EQ(reopened.exit_code, 0) << reopened.err << reopened.out;
}

// Issue 28, item 5: the replay in MuJoCo, headless. The toggle replays the
// scene's certified result on the worker; the tracking error is the fifth
// plot; off, the replay is gone. The real window's test clicks the toggle.
TEST_F(Editor, TheReplayInMuJoCoIsShownPlottedAndSwitchedOff) {
  const std::string png = Path("replay.png");
  std::ofstream(Path("replay.txt")) << "wait_solve 120\nexpect_result\nexpect_replay none\nset simulate 1\n"
                                       "wait_solve 120\nexpect_replay tracked\nview panels open\nwait 0.1\n"
                                       "expect_no_clipping\npause_at 2.0\nscreenshot " << png << "\n"
                                       "set simulate 0\nexpect_replay none\nquit\n";
  const auto r = Headless("--no-autosave --size 1280x800 --scene " +
                              Quote(SourcePath("assets/scenes/tx90l_hello.scene.json")),
                          Path("replay.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("replay: tracked in MuJoCo: worst"));
  const Image im = LoadPng(png);
  EXPECT_EQ(im.width, 1280);
}

TEST_F(Editor, TheSimulateToggleIsClickedInTheRealWindowUnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  const std::string drive = "read x y < " + Quote(Ready()) + "; x=${x%.*}; y=${y%.*}\n"
                            "xdotool mousemove $((x+8)) $y sleep 0.4 click 1 sleep 0.6\n";
  const auto r = DriveRealWindow("--scene " + Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                                 "wait 1.0\nwait_solve 120\nview panels open\nwait 0.5\nexpect_replay none\n"
                                 "write_widget_position simulate_in_MuJoCo " + Ready() + "\n",
                                 drive, "wait_solve 120\nexpect_replay tracked\n", true);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("replay: tracked in MuJoCo"));
}

// Issue 27, item 10: takes. A second take of planar4's stroke, compared with
// the first (its result solved in the background, its path violet in the
// viewport, its figures in the panel, nothing cut off at 1000x650), saved,
// reopened, switched to at once and undone.
TEST_F(Editor, TakesAreComparedSwitchedSavedAndUndone) {
  const std::string scene = Path("takes.scene.json"), png = Path("takes.png");
  std::ofstream(Path("takes.txt")) << "wait_solve 120\nexpect_result\ntake new\nexpect_takes 2 take 2\n"
                                      "stroke tip 1.5 -40 -60 -120 -80 -200 -40 -240 40\nwait_solve 120\nexpect_result\n"
                                      "take compare take 1\nwait_solve 120\nexpect_compare\nview panels open\nwait 0.1\n"
                                      "expect_no_clipping\n"
                                      "pause_at 1.0\nscreenshot " << png << "\nsave_scene " << scene << "\n"
                                      "take use take 1\nexpect_result\nexpect_takes 2 take 1\nundo\n"
                                      "expect_takes 2 take 2\nexpect_result\ntake delete take 1\nexpect_takes 1 take 2\n"
                                      "undo\nexpect_takes 2 take 2\nquit\n";
  const auto r = Headless("--no-autosave --size 1000x650 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                          Path("takes.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("compare: shown"));
  const Image im = LoadPng(png);
  const auto violet = [](const unsigned char* p) { return p[2] > 200 && p[0] > 130 && p[0] < 215 && p[1] < 150; };
  EXPECT_GT(Count(im, 280, 0, 1000, 420, violet), 100) << "the compared take's path is missing";
  const auto doc = nlohmann::json::parse(testing::Slurp(scene));
  const auto& takes = doc["points"][0]["takes"];
  ASSERT_EQ(takes.size(), 2u);
  EXPECT_EQ(takes[0]["name"], "take 1");
  EXPECT_GT(takes[0]["sketch"].size(), 100u) << "the loops, kept";
  EXPECT_EQ(takes[1]["active"], true);
  EXPECT_FALSE(takes[1].contains("sketch"));
  // Reopened: take 2 shown, take 1 there to switch to.
  std::ofstream(Path("reopen.txt")) << "wait_solve 120\nexpect_takes 2 take 2\ntake use take 1\nwait_solve 120\n"
                                       "expect_result\nexpect_takes 2 take 1\nquit\n";
  const auto reopened = Headless("--no-autosave --scene " + Quote(scene), Path("reopen.txt"));
  EXPECT_EQ(reopened.exit_code, 0) << reopened.err << reopened.out;
}

// Issue 27, item 14: a video of the result, headless. One frame per frame
// of the scene's rate from t = 0 to the end, as an MP4 (a fragmented ISO
// media file) or a GIF, the same frames for both; bad targets are refused
// before anything renders and write nothing. (The frames' pictures were
// looked at by hand: the test has no decoder.)
TEST_F(Editor, AVideoOfThePlaybackIsWrittenHeadless) {
  const std::string scene = " --scene " + Quote(SourcePath("assets/scenes/planar4_loops.scene.json"));
  const std::string editor = EditorCommand() + " --headless --no-autosave --size 640x400" + scene;
  const auto mp4 = RunCommand(editor + " --video " + Quote(Path("loops.mp4")));
  ASSERT_EQ(mp4.exit_code, 0) << mp4.err;
  EXPECT_THAT(mp4.out, HasSubstr("frames, "));
  EXPECT_THAT(mp4.out, HasSubstr("at 30 fps (H.264)"));
  const std::string bytes = testing::Slurp(Path("loops.mp4"));
  ASSERT_GT(bytes.size(), 20000u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  EXPECT_NE(bytes.find("moof"), std::string::npos) << "fragmented: written without seeking";
  // Frames: the scene's duration at 30 fps, from t = 0 to its end.
  int frames = 0;
  double seconds = 0.0;
  ASSERT_EQ(std::sscanf(mp4.out.c_str() + mp4.out.find(": ") + 2, "%d frames, %lf s", &frames, &seconds), 2) << mp4.out;
  const auto gif = RunCommand(editor + " --video " + Quote(Path("loops.gif")) + " --video-plots");
  ASSERT_EQ(gif.exit_code, 0) << gif.err;
  EXPECT_THAT(gif.out, HasSubstr(std::to_string(frames) + " frames"));
  EXPECT_EQ(testing::Slurp(Path("loops.gif")).substr(0, 6), "GIF89a");
  EXPECT_GE(frames, 30 * 8);
  EXPECT_NEAR(seconds, frames / 30.0, 0.005);  // printed to 0.01 s
  // Refused before anything renders, nothing written.
  const std::pair<std::string, std::string> refused[] = {
      {" --video " + Quote(Path("x.avi")), "a video is written as .mp4 or .gif"},
      {" --video " + Quote(Path("missing/x.mp4")), "does not exist"},
      {" --video " + Quote(SourcePath("assets/scenes/planar4_loops.scene.json")), "is the --scene file"},
      {" --video " + Quote(Path("y.mp4")) + " --screenshot " + Quote(Path("y.png")), "--video records on its own"},
  };
  for (const auto& [args, message] : refused) {
    const auto r = RunCommand(editor + args);
    EXPECT_EQ(r.exit_code, 2) << args << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
  }
  EXPECT_FALSE(testing::FileExists(Path("x.avi")));
  EXPECT_FALSE(testing::FileExists(Path("y.mp4")));
  // Without a result there is nothing to record.
  const auto empty = RunCommand(EditorCommand() + " --headless --no-autosave --size 640x400 --robot " +
                                Quote(SourcePath("robots/planar4.urdf")) + " --video " + Quote(Path("none.mp4")));
  EXPECT_EQ(empty.exit_code, 2) << empty.err;
  EXPECT_THAT(empty.err, HasSubstr("no result to record"));
  EXPECT_FALSE(testing::FileExists(Path("none.mp4")));
}

// Issue 27, item 11: the loop range only, exported and recorded. planar4's
// loops between 1 s and 3 s (I and O at the playhead): the trajectory starts
// at t = 0 with the whole motion's state at 1 s, its header says it is a
// section that starts moving, and the video has the range's 61 frames.
TEST_F(Editor, TheLoopRangeAloneIsExportedAndRecorded) {
  const std::string range = Path("range.csv"), whole = Path("whole.csv");
  std::ofstream(Path("range.txt")) << "wait_solve 120\npause_at 1.0\nkey I\npause_at 3.0\nkey O\n"
                                      "set export_range 1\nexport " << range << " csv 250\nvideo " << Path("range.mp4")
                                   << "\nexpect_message 61 frames\nset export_range 0\nexport " << whole
                                   << " csv 250\nquit\n";
  const auto r = Headless("--no-autosave --size 640x400 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                          Path("range.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string text = testing::Slurp(range);
  EXPECT_THAT(text, HasSubstr("SECTION: robot time 1 .. 3 s of the"));
  EXPECT_THAT(text, HasSubstr("it starts moving"));
  const auto model = testing::LoadOrDie(SourcePath("robots/planar4.urdf"));
  auto part = ReadTrajectoryCsv(range, *model, model->NeutralConfiguration());
  auto all = ReadTrajectoryCsv(whole, *model, model->NeutralConfiguration());
  ASSERT_TRUE(part.ok()) << part.status().message();
  ASSERT_TRUE(all.ok()) << all.status().message();
  ASSERT_EQ(part->samples(), 501);
  EXPECT_DOUBLE_EQ(part->t.front(), 0.0);
  EXPECT_NEAR(part->t.back(), 2.0, 1e-9);
  ASSERT_NEAR(all->t[250], 1.0, 1e-9);
  EXPECT_LT((part->q.row(0) - all->q.row(250)).norm(), 1e-9);
  EXPECT_LT((part->qd.row(500) - all->qd.row(750)).norm(), 1e-9);
  EXPECT_GT(part->qd.row(0).norm(), 0.01) << "the section starts moving";
  EXPECT_THAT(testing::Slurp(whole), ::testing::Not(HasSubstr("SECTION")));
}

// Issue 27, item 13: an obstacle dragged in the viewport moves in the
// drawing plane (XZ here: its y stays), with Ctrl along the plane's normal
// (only its y changes), each release one undo step that re-solves.
TEST_F(Editor, ObstaclesAreDraggedInTheDrawingPlaneAndAlongItsNormal) {
  std::ofstream(Path("drag.txt")) << "wait_solve 120\nobstacle sphere 2.6 0 0.5 0.15\nwait_solve 120\n"
                                     "drag_obstacle 0 80 0 0.5\nwait 0.3\nwait_solve 120\nexpect_result\n"
                                     "expect_obstacle 0 4.007 0 0.5 0.02\n"
                                     "drag_obstacle 0 0 -60 0.5 ctrl\nwait 0.5\nwait_solve 120\n"
                                     "expect_obstacle 0 4.007 1.019 0.5 0.02\n"
                                     "undo\nwait 0.2\nexpect_obstacle 0 4.007 0 0.5 0.02\n"
                                     "undo\nwait 0.2\nexpect_obstacle 0 2.6 0 0.5 1e-9\nquit\n";
  const auto r = Headless("--no-autosave --size 1280x800 --scene " +
                              Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                          Path("drag.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  // In the plane, y is held exactly; along the normal, x and z are.
  const std::string out = r.out;
  EXPECT_THAT(out, HasSubstr(" 0.0000 0.5000\n"));
  EXPECT_THAT(out, HasSubstr("obstacle 0 at 4.0070 1.0192 0.5000"));
}

// Issue 27, item 11: M adds a marker at the playhead (one undo step; a
// second tap on the same frame adds none: under Xvfb three quick taps made
// three markers on top of each other); the scene keeps markers with their
// names and reopens with them.
TEST_F(Editor, MarkersAreAddedAtThePlayheadAndKeptInTheScene) {
  const std::string scene = Path("marked.scene.json");
  std::ofstream(Path("m.txt")) << "wait_solve 120\npause_at 1.25\nkey M\nwait 0.1\nkey M\nwait 0.1\n"
                                  "expect_message is at 1.25 s already\npause_at 3.5\nkey M\nwait 0.1\n"
                                  "undo\nwait 0.1\npause_at 2\nkey M\nwait 0.1\nsave_scene " << scene << "\nquit\n";
  const auto r = Headless("--no-autosave --scene " + Quote(SourcePath("assets/scenes/planar4_loops.scene.json")),
                          Path("m.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto doc = nlohmann::json::parse(testing::Slurp(scene));
  const auto& markers = doc["timeline"]["markers"];
  ASSERT_EQ(markers.size(), 2u) << doc["timeline"].dump();
  EXPECT_NEAR(markers[0]["time"].get<double>(), 1.25, 1e-9);
  EXPECT_EQ(markers[0]["name"], "marker 1");
  EXPECT_NEAR(markers[1]["time"].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(markers[1]["name"], "marker 2");
  // Renamed in the file, reopened and saved again: the names stay.
  std::string text = testing::Slurp(scene);
  text.replace(text.find("\"marker 2\""), 10, "\"the hit\"");
  std::ofstream(scene) << text;
  const std::string again = Path("again.scene.json");
  std::ofstream(Path("m2.txt")) << "wait_solve 120\nsave_scene " << again << "\nquit\n";
  const auto reopened = Headless("--no-autosave --scene " + Quote(scene), Path("m2.txt"));
  ASSERT_EQ(reopened.exit_code, 0) << reopened.err;
  EXPECT_EQ(nlohmann::json::parse(testing::Slurp(again))["timeline"]["markers"][1]["name"], "the hit");
}

// Regression (issue 24, item 12): at 10 frames a second, pointer moves 20 ms
// apart were stamped when the frame polled them, 56 of 75 gaps under 1 ms,
// and the sketch's speed read 250,914 m/s. The real pointer (xdotool under
// Xvfb) moves 75 times, 20 ms apart, while every frame lasts 100 ms: the
// stroke keeps the gaps, with X11's event times and with the fallback that
// spreads a frame's moves over its interval.
TEST_F(Editor, PointerMovesKeepTheirTimesAtTenFramesASecondUnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  for (const std::string& x11_times : {"1", "0"}) {
    const std::string pos = Path("pos"), done = Path("done"), scene = Path("drawn.scene.json");
    for (const std::string& f : {pos, done, scene}) std::filesystem::remove(f);
    std::ofstream(Path("real.txt")) << "real_input\nframe_sleep 100\nwait 1.0\nwrite_link_position tip " << pos
                                    << "\nwait_file " << done << " 120\nwait 0.5\nsave_scene " << scene << "\nquit\n";
    std::string moves;
    for (int i = 1; i <= 75; ++i) {
      moves += " sleep 0.02 mousemove $((x - " + std::to_string(3 * i) + ")) $((y - " + std::to_string(i) + "))";
    }
    std::ofstream(Path("drive.sh")) << "SKETCHMIMIC_X11_MOTION_TIMES=" << x11_times << " " << EditorCommand()
                                    << " --no-autosave --robot " << Quote(SourcePath("robots/planar4.urdf"))
                                    << " --size 1024x700 --script " << Quote(Path("real.txt")) << " &\n"
                                    << "pid=$!\n"
                                    << "n=0; while [ ! -f " << Quote(pos) << " ] && [ $n -lt 1200 ]; do sleep 0.1; n=$((n+1)); done\n"
                                    << "read x y < " << Quote(pos) << "\n"
                                    << "xdotool mousemove $x $y sleep 0.3 mousedown 1" << moves << " mouseup 1\n"
                                    << "touch " << Quote(done) << "\nwait $pid\n";
    const auto r = RunCommand("xvfb-run -a -s ' -screen 0 1280x800x24' sh " + Quote(Path("drive.sh")));
    ASSERT_EQ(r.exit_code, 0) << x11_times << r.err << r.out;
    const auto doc = nlohmann::json::parse(testing::Slurp(scene));
    const auto& sketch = doc["points"][0]["sketch"];
    ASSERT_GE(sketch.size(), 60u) << x11_times;
    std::vector<double> gaps, speeds;
    for (size_t k = 1; k < sketch.size(); ++k) {
      const double dt = sketch[k][0].get<double>() - sketch[k - 1][0].get<double>();
      gaps.push_back(dt);
      double d2 = 0.0;
      for (int c = 1; c <= 3; ++c) d2 += std::pow(sketch[k][c].get<double>() - sketch[k - 1][c].get<double>(), 2);
      speeds.push_back(std::sqrt(d2) / dt);
    }
    const auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    EXPECT_NEAR(median(gaps), 0.020, 0.002) << "X11 times " << x11_times;
    // Not bunched. The X server stamps a move when it takes xdotool's event,
    // and on a loaded machine one now and then arrives late and the next on
    // time (CI: 37 ms then 2.8 ms), so a short gap is allowed only right
    // after a late one, the pair keeping the pace (the bug stamped 56 of 75
    // moves within 1 ms of each other).
    int short_gaps = 0;
    for (size_t k = 0; k < gaps.size(); ++k) {
      if (gaps[k] >= 0.005) continue;
      ++short_gaps;
      EXPECT_TRUE(k > 0 && gaps[k - 1] + gaps[k] >= 0.030)
          << "X11 times " << x11_times << ": moves bunched at sample " << k << " (" << gaps[k] * 1e3 << " ms after "
          << (k > 0 ? gaps[k - 1] * 1e3 : 0.0) << " ms)";
    }
    EXPECT_LE(short_gaps, 4) << "X11 times " << x11_times << ": moves bunched";
    // Every move is 3.2 px: the speed is even (no sample 1000 times faster than the stroke).
    std::string listed;
    for (size_t k = 0; k < gaps.size(); ++k) listed += " " + std::to_string(gaps[k] * 1e3) + "ms/" + std::to_string(speeds[k]);
    EXPECT_LT(*std::max_element(speeds.begin(), speeds.end()), 2.5 * median(speeds)) << "X11 times " << x11_times << ":" << listed;
  }
}

// Issue 27, item 1: at 7 frames a second, Ctrl+click on beta and "250",
// "450", "300" typed quickly committed 0.88, 50 and 0, and a stray "5"
// toggled the orthographic view: keys and characters reached ImGui in
// different frames and out of order. The real keyboard (xdotool under Xvfb)
// types each value 12 ms a key, the next Ctrl+click 150 ms after Enter,
// while every frame lasts 140 ms; every value
// is committed as typed, Ctrl+A selects what a field holds, and no typed key
// is a view shortcut.
TEST_F(Editor, FastTypingAtSevenFramesASecondReachesTheFieldInOrderUnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  // xdotool's `type` takes the rest of its command line as text: one command each.
  std::string keys = "read x y < " + Quote(Ready()) + "\nxdotool mousemove $x $y sleep 0.3\n";
  for (const char* value : {"250", "450", "300"}) {
    keys += std::string("xdotool keydown ctrl click 1 keyup ctrl\nxdotool type --delay 12 ") + value +
            "\nxdotool key Return sleep 0.15\n";
  }
  // Ctrl+A in a field that holds text: what is typed next replaces all of it.
  keys += "xdotool sleep 0.6 keydown ctrl click 1 keyup ctrl sleep 0.4 key End\nxdotool type --delay 12 12\n"
          "xdotool key ctrl+a\nxdotool type 7\nxdotool key Return sleep 0.8\n";
  const auto r = DriveRealWindow("--robot " + Quote(SourcePath("robots/planar4.urdf")),
                                 "wait 1.0\nwrite_widget_position beta " + Ready() + "\n", keys,
                                 "expect_view any perspective\nexpect beta 7\nundo\nwait 0.5\nexpect beta 300\n"
                                 "undo\nwait 0.5\nexpect beta 450\nundo\nwait 0.5\nexpect beta 250\n");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Issue 27, item 2: instant Ctrl+Z / Ctrl+Y taps were sometimes ignored,
// e.g. the first Ctrl+Z after Delete: a Delete and a Ctrl+Z typed within
// one frame were both pressed in it, and the frame undid before it deleted.
// The real keyboard deletes the point and takes it back 50 ms later, 12
// times, then deletes, undoes and redoes, at 140 ms a frame.
TEST_F(Editor, QuickUndoRedoTapsAtSevenFramesASecondAreEachTakenUnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  std::string keys = "xdotool mousemove 900 600 sleep 0.3\n";
  for (int i = 0; i < 12; ++i) keys += "xdotool key Delete sleep 0.05 key ctrl+z sleep 0.05\n";
  keys += "xdotool key Delete sleep 0.05 key ctrl+z sleep 0.05 key ctrl+y sleep 0.05\n";
  const auto r = DriveRealWindow("", "wait 1.0\nwait_solve 120\nexpect_points 1\nwrite_widget_position beta " +
                                         Ready() + "\n",
                                 keys, "expect_points 0\nundo\nwait 0.5\nexpect_points 1\n");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Issue 27, item 2: stroke editing needed 3 undos where 2 were expected.
// With the real mouse at 140 ms a frame: E typed, the stroke grabbed at its
// middle and dragged up (press, two moves and the release within a frame),
// then grabbed where it went and dragged sideways; two undos give the stroke
// as drawn, each one step back.
TEST_F(Editor, TwoRealStrokeEditsAreTakenBackByTwoUndosUnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  const std::string before = Path("before.scene.json"), after = Path("after.scene.json"), one = Path("one.scene.json"),
                    two = Path("two.scene.json");
  std::string drive = "read x y < ";
  drive += Quote(Ready());
  drive += "; x=${x%.*}; y=${y%.*}\n"
                            "xdotool mousemove 900 300 sleep 0.2 key e sleep 0.4\n"
                            "xdotool mousemove $x $y mousedown 1 mousemove $x $((y-20)) mousemove $x $((y-40)) mouseup 1 "
                            "sleep 1.5\n"
                            "xdotool mousemove $x $((y-40)) mousedown 1 mousemove $((x+20)) $((y-40)) "
                            "mousemove $((x+40)) $((y-40)) mouseup 1 sleep 1.5\n";
  const auto r = DriveRealWindow("", "wait 1.0\nwait_solve 120\nsave_scene " + before + "\nwait 0.1\n" +
                                         "write_stroke_position 0.5 " + Ready() + "\n",
                                 drive,
                                 "wait_solve 120\nsave_scene " + after + "\nundo\nwait 0.3\nsave_scene " + one +
                                     "\nundo\nwait 0.3\nsave_scene " + two + "\n");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto sketch_of = [](const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in)["points"][0]["sketch"];
  };
  const auto a = sketch_of(before), b = sketch_of(after), u1 = sketch_of(one), u2 = sketch_of(two);
  EXPECT_NE(b, a) << "the edits moved the stroke";
  EXPECT_NE(u1, a) << "one undo takes back only the second edit";
  EXPECT_NE(u1, b);
  EXPECT_EQ(u2, a) << "two undos give the stroke as drawn";
}

// Issue 27, item 7: a stroke out of reach was only coloured magenta, with no
// message. A stroke drawn outwards past planar4's stretched tip says, at the
// release, how much of it the tip cannot reach and when.
TEST_F(Editor, AStrokeBeyondReachSaysSo) {
  const std::string script = Path("reach.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "stroke tip 0.5 -20 -20 -40 -10\n"  // picks the tip; its reach is sampled meanwhile
                           "wait 1.0\n"
                           "stroke tip 1.0 100 0 200 0 300 -20\n"
                           "wait 0.1\n"
                           "expect_message leaves its reach\n"
                           "expect_message (magenta\n"
                           "quit\n";
  const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --robot " +
                            Quote(SourcePath("robots/planar4.urdf")) + " --size 1280x800 --script " + Quote(script));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Issue 27, item 7: pressing near the tip made a point named "link4" that
// replaced "tip" (the press hit the link beside the marker). A press on or
// beside a point's marker redraws that point.
TEST_F(Editor, APressBesideAPointsMarkerRedrawsThatPoint) {
  // Where the tip and link4 are on screen at t = 0, paused.
  const std::string where = Path("where.txt"), tip = Path("tip_pos"), link4 = Path("link4_pos");
  std::ofstream(where) << "wait 0.2\nwrite_link_position tip " << tip << "\nwrite_link_position link4 " << link4
                       << "\nquit\n";
  const std::string editor = EditorCommand() + " --headless --no-autosave --size 1280x800 --time 0 --script ";
  ASSERT_EQ(RunCommand(editor + Quote(where)).exit_code, 0);
  double tx = 0, ty = 0, lx = 0, ly = 0;
  std::ifstream(tip) >> tx >> ty;
  std::ifstream(link4) >> lx >> ly;
  const double len = std::hypot(lx - tx, ly - ty);
  ASSERT_GT(len, 30.0) << "link4 is long enough on screen to press beside the tip";
  // 8 px from the tip's centre towards link4: on link4, beside the tip's marker.
  const int dx = static_cast<int>(std::lround(8.0 * (lx - tx) / len)), dy = static_cast<int>(std::lround(8.0 * (ly - ty) / len));
  const int fx = static_cast<int>(std::lround(0.5 * (lx - tx))), fy = static_cast<int>(std::lround(0.5 * (ly - ty)));
  const std::string script = Path("marker.txt");
  std::ofstream(script) << "wait 0.2\n"
                        << "expect_points 1 tip\n"
                        << "stroke tip@" << dx << "," << dy << " 1.0 -40 -60 -120 -80 -200 -40\n"
                        << "wait 0.2\n"
                        << "expect_points 1 tip\n"
                        // Halfway along link4, away from the marker: a point on link4.
                        << "undo\nwait 0.2\n"
                        << "stroke tip@" << fx << "," << fy << " 1.0 -40 -60 -120 -80 -200 -40\n"
                        << "wait 0.2\n"
                        << "expect_points 1 link4\n"
                        << "quit\n";
  const auto r = RunCommand(editor + Quote(script));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Issue 27, item 7: a press on a thin link 150 ms after moving there
// orbited instead. While the result plays, the press was picked against the
// pose playback had advanced to, not the one on screen when the button went
// down. At 3 frames a second and 8x playback speed (2 s of motion between
// frames) a press on the tip where it was drawn redraws the tip's stroke.
TEST_F(Editor, APressPicksThePoseThatWasOnScreenWhilePlaybackRuns) {
  const std::string script = Path("moving.txt"), before = Path("before.scene.json"), after = Path("after.scene.json");
  std::ofstream(script) << "wait 0.2\nwait_solve 120\nwait 0.3\nexpect playing 1\nset speed 8\n"
                        << "save_scene " << before << "\n"
                        << "frame_rate 3\nwait 0.7\n"
                        << "stroke tip 1.0 -40 -60 -120 -80 -200 -40\n"
                        << "wait 1.5\nframe_rate 30\n"
                        << "save_scene " << after << "\nquit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto points_of = [](const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in)["points"];
  };
  const auto a = points_of(before), b = points_of(after);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0]["link"], "tip");
  EXPECT_NE(b[0]["sketch"], a[0]["sketch"]) << "the press drew a new stroke for the tip (it orbited the view)";
}

// Issue 27, item 6: at 1000x650 and 1280x800 buttons ran past the sidebar
// ("Trajec", "Scree", "Plane"), combos cut their choice ("relative (pape",
// "fast (decouple", "unitree_g1_29d") and the result table its values
// ("velocity / lim1.000"), and the plots their legends ("ro...") and
// titles. With every panel open, no panel's widgets reach past the
// sidebar's edge, every combo's choice fits in it, and no plot's title or
// legend is cut (they wrap, or give way to their short forms).
TEST_F(Editor, NoPanelIsCutOffAtSmallWindowSizes) {
  const std::string script = Path("layout.txt");
  // The balance plot where the robot stands (elsewhere the speed plot stays).
  std::ofstream(script) << "wait 0.3\nwait_solve 120\nview panels open\nview plot balance\nwait 0.2\n"
                           "expect_no_clipping\nquit\n";
  for (const std::string size : {"1000x650", "1280x800"}) {
    for (const std::string scene : {"planar4_loops", "tx90l_hello", "g1_golf", "planar4_loops_music", "g1_golf_standing"}) {
      const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --size " + size + " --scene " +
                                Quote(SourcePath("assets/scenes/" + scene + ".scene.json")) + " --script " +
                                Quote(script));
      EXPECT_EQ(r.exit_code, 0) << size << " " << scene << ": " << r.err << r.out;
    }
  }
  // A scene whose music is missing (the Music panel says so, wrapped) and
  // with no stroke (the Result panel's long status line, wrapped).
  const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --size 1000x650 --scene " +
                            Quote(SourcePath("tests/data/bad/missing_music.scene.json")) + " --script " + Quote(script));
  EXPECT_EQ(r.exit_code, 0) << "missing music: " << r.err << r.out;
}

// Regression (issue 24, item 14): messages never closed and outlived what
// they said ("not exported" after a clean re-solve, "re-timed ... Ctrl+Z"
// after undoing it). A message tied to a state goes when the state goes;
// notes fade; errors stay until then; all stay in the log (F4). And a
// script's wait is bounded (`wait 1e12` hung the editor).
TEST_F(Editor, MessagesGoWithTheStateTheyDescribe) {
  const std::string script = Path("messages.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_fails export /nonexistent/folder/t.csv does not exist\n"
                           "expect_message does not exist\n"
                           "wait 10\n"
                           "expect_message does not exist\n"  // an error stays while its result is shown
                           "set beta 2\n"
                           "wait 0.1\n"
                           "wait_solve 120\n"
                           "expect_no_message\n"  // a new result: the refusal was about the old one
                           "key e\n"
                           "wait 0.1\n"
                           "drag_handle 8 40 0.4\n"
                           "wait 0.1\n"
                           "expect_message re-timed the stroke of tip\n"
                           "undo\n"
                           "wait 0.1\n"
                           "expect_no_message\n"  // undone: nothing to take back any more
                           "key delete\n"
                           "wait 0.1\n"
                           "expect_message deleted the point\n"
                           "wait 9\n"
                           "expect_no_message\n"  // a note fades
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ofstream(Path("forever.txt")) << "wait 1e12\nquit\n";
  const auto forever = RunCommand("timeout 60 " + EditorCommand() + " --headless --no-autosave --script " +
                                  Quote(Path("forever.txt")));
  EXPECT_EQ(forever.exit_code, 1) << forever.err;
  EXPECT_THAT(forever.err, HasSubstr("wait needs SECONDS in [0, 3600]"));
}

// Regression (issue 24, item 15): a result restored from a scene said
// "objective J 0", and the speed legend's maximum (1.44 m/s on the hello,
// from two mouse samples) disagreed with the speed plot's (0.766 m/s).
TEST_F(Editor, ARestoredResultHasItsObjectiveAndTheLegendAgreesWithThePlot) {
  const std::string script = Path("restored.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "expect_result\n"
                           "expect min_objective 1e-6\n"
                           "expect legend_matches_plot 1e-6\n"
                           "quit\n";
  for (const std::string scene : {"tx90l_hello", "planar4_loops"}) {
    const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --scene " +
                              Quote(SourcePath("assets/scenes/" + scene + ".scene.json")) + " --script " + Quote(script));
    EXPECT_EQ(r.exit_code, 0) << scene << r.err << r.out;
  }
}

// Defect: a scene's saved result was restored without a collision check, so
// a box added over its stroke (the result passes through it) opened as
// "feasible at 1 kHz (collisions not checked)". It is checked on opening
// now, as a solve would be: it collides, and the clearance plot shows it.
TEST_F(Editor, ARestoredResultIsCheckedForCollisionsWithTheScenesObstacles) {
  std::ifstream in(SourcePath("assets/scenes/tx90l_hello.scene.json"));
  nlohmann::json scene = nlohmann::json::parse(in);
  scene["robot"] = SourcePath("robots/staubli_tx90l.urdf");  // written elsewhere: absolute paths
  const nlohmann::json& first = scene["points"][0]["sketch"][0];  // t, x, y, z
  scene["collision"]["obstacles"].push_back({{"name", "crate"},
                                             {"type", "box"},
                                             {"size", {0.2, 0.2, 0.2}},
                                             {"xyz", {first[1], first[2], first[3]}},
                                             {"rpy", {0.0, 0.0, 0.0}}});
  const std::string path = Path("crate.scene.json"), script = Path("crate.txt");
  std::ofstream(path) << scene.dump();
  std::ofstream(script) << "wait 0.2\n"
                           "expect collision_free 0\n"
                           "expect plot_clearance -1\n"
                           "quit\n";
  const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --scene " + Quote(path) + " --script " +
                            Quote(script));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  // And the unchanged scene restores collision-free.
  std::ofstream(script) << "wait 0.2\n"
                           "expect collision_free 1\n"
                           "quit\n";
  const auto clear = RunCommand(EditorCommand() + " --headless --no-autosave --scene " +
                                Quote(SourcePath("assets/scenes/tx90l_hello.scene.json")) + " --script " + Quote(script));
  EXPECT_EQ(clear.exit_code, 0) << clear.err << clear.out;
}

// Regression (issue 25, item 5): after opening a scene, the first re-tune
// fitted the path again (the G1 golf scene: 22 s). The scene's saved path is
// stage 1's result for its strokes and settings: a beta change re-times it,
// an alpha change fits a path of its own.
TEST_F(Editor, TheFirstRetuneAfterOpeningASceneOnlyRetimesItsPath) {
  const std::string script = Path("retune.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "expect_result\n"
                           "set beta 2\n"
                           "wait 0.1\n"
                           "wait_solve 120\n"
                           "expect_result retimed\n"
                           "set alpha 1e-6\n"
                           "wait 0.1\n"
                           "wait_solve 120\n"
                           "expect_result refitted\n"
                           "quit\n";
  const auto r = RunCommand(EditorCommand() + " --headless --no-autosave --scene " +
                            Quote(SourcePath("assets/scenes/planar4_loops.scene.json")) + " --script " + Quote(script));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Bad files opened mid-session: the editor shows the reader's message and
// keeps the scene the designer had (tests/data/bad/ is the CLI's corpus too).
TEST_F(Editor, BadFilesMidSessionKeepTheCurrentScene) {
  const std::string bad = SourcePath("tests/data/bad/");
  const std::string script = Path("bad.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_points 1\n"
                           "expect_fails open_scene " << bad << "not_json.scene.json parse error\n"
                           "expect_fails open_scene " << bad << "unknown_link.scene.json unknown link 'gripper'\n"
                           "expect_fails open_scene " << bad << "missing_robot_file.scene.json no such file\n"
                           "expect_fails import_sketch " << bad << "nan_sketch.csv value 'nan' is not finite\n"
                           "expect_fails import_sketch " << bad << "time_backwards_sketch.csv time must increase\n"
                           "expect_fails open_bvh " << bad << "huge_frame_count.bvh 10000000 frames\n"
                           "expect_fails open_robot " << bad << "cyclic_tree.urdf a URDF must be a tree\n"
                           "expect_points 1\n"
                           "expect_result\n"
                           "screenshot " << Path("after_bad.png") << "\n"
                           "wait 0.1\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const Image im = LoadPng(Path("after_bad.png"));
  EXPECT_GT(Count(im, 260, 0, 960, 480, Orange), 300) << "planar4 is still shown";
  EXPECT_GT(Count(im, 260, 0, 960, 480, StrokeColour), 200) << "its stroke is still shown";
}

// Held keys step once (issue 14, defect 1): holding Ctrl+Z for a second undid
// the whole history, 0.3 s sometimes two steps (ImGui's key repeat).
TEST_F(Editor, HoldingUndoStepsOnce) {
  const std::string script = Path("hold.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "set beta 2\nset beta 3\nset beta 4\n"
                           "hold ctrl+z 1.0\n"
                           "expect beta 3\n"
                           "hold ctrl+shift+z 1.0\n"
                           "expect beta 4\n"
                           "hold ctrl+z 0.3\n"
                           "expect beta 3\n"
                           "key ctrl+z\n"
                           "wait 0.1\n"
                           "expect beta 2\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Every pointer move is a stroke sample, with its own time (issue 13): at 10
// frames per second a 1 s stroke once kept about 11 samples (one a frame);
// with the pointer reported every 8 ms it keeps over 100.
TEST_F(Editor, AStrokeDrawnAtTenFramesPerSecondKeepsEveryPointerMove) {
  const std::string script = Path("ten_fps.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "frame_rate 10\n"
                           "stroke tip 1.0 -100 0 -100 -100 0 -100\n"
                           "wait 0.3\n"
                           "expect_stroke_samples 100\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Solve while drawing (issue 13): stage 1 runs on the growing stroke while it
// is drawn, and the solve after the release starts from those fits. The test
// prints the release-to-result latency (a figure, not a pass mark: it depends
// on the machine; docs/performance.md has the stroke set's).
TEST_F(Editor, AStrokeIsFittedWhileItIsDrawnAndTheReleaseSolveStartsFromThat) {
  const std::string script = Path("drawing.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "stroke tip 3.0 -60 -40 -120 0 -60 40 0 0 -60 -40 -120 0\n"
                           "wait_solve 120\n"
                           "expect_drawing_fits 1\n"
                           "expect_status none\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::printf("%s", r.out.c_str());
}

// Issue 14, defect 10: a double-click on a slider jumped its value. Now the
// clicks' jump is taken back and the slider becomes a text field: Enter
// commits the typed value once (one undo step); a single click still sets
// the value where it lands.
TEST_F(Editor, DoubleClickOnASliderTypesAValueWithoutJumpingIt) {
  const std::string script = Path("double_click.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect beta 1\n"
                           "move_to_slider beta 0.4\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "down\n"
                           "up\n"
                           "wait 0.2\n"
                           "expect beta 1\n"
                           "type 0.5\n"
                           "key enter\n"
                           "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect beta 0.5\n"
                           "undo\n"
                           "wait_solve 120\n"
                           "expect beta 1\n"
                           "move_to_slider gamma 0.0\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "wait 0.6\n"
                           "wait_solve 120\n"
                           "expect gamma 0\n"
                           "expect_status none\n"
                           // Issue 27, item 3: every slider of the document does the same. The
                           // weight's field never opened, its value jumped to 5.00 and the typed
                           // "2.5" went to the view shortcuts (5: orthographic).
                           "move_to_slider weight 0.5\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "down\n"
                           "up\n"
                           "wait 0.2\n"
                           "expect weight 1\n"
                           "type 2.5\n"
                           "key enter\n"
                           "wait 0.2\n"
                           "expect weight 2.5\n"
                           "expect_view any perspective\n"
                           "wait_solve 120\n"  // the panels settle (a result's lines move the sliders below)
                           "wait 0.1\n"
                           "move_to_slider margin 0.9\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "down\n"
                           "up\n"
                           "wait 0.2\n"
                           "expect collision_margin 0.01\n"
                           "key escape\n"
                           "wait 0.8\n"
                           "expect collision_margin 0.01\n"
                           "expect obstacles 0\n"
                           "wait_solve 120\n"
                           "wait 0.1\n"
                           "move_to_slider limit 0.5\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "down\n"
                           "up\n"
                           "wait 0.2\n"
                           "type 0.8\n"
                           "key enter\n"
                           "wait 0.2\n"
                           "expect limit_scale 0.8\n"
                           "undo\n"
                           "wait 0.2\n"
                           "expect limit_scale 1\n"
                           "undo\n"
                           "wait 0.2\n"
                           "expect weight 1\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Issue 14, defect 8: the file browser forgot its folder, hid a scene saved
// without its extension and closed on an error.
TEST_F(Editor, TheFileBrowserRemembersItsFolderAppendsTheExtensionAndStaysOpenOnErrors) {
  const std::string mine = Path("mine");
  std::filesystem::create_directories(mine);
  const std::string script = Path("browser.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "dialog save_scene\n"
                           "wait 0.1\n"
                           "dialog_choose " << Path("nowhere/x") << "\n"
                           "expect_dialog open\n"
                           "dialog_choose " << mine << "/take2\n"
                           "expect_dialog closed\n"
                           "dialog open_scene\n"
                           "wait 0.1\n"
                           "expect_dialog open " << mine << "\n"
                           "dialog_choose missing.scene.json\n"
                           "wait 0.1\n"
                           "expect_dialog open " << mine << " no file\n"
                           "dialog_choose take2.scene.json\n"
                           "expect_dialog closed\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(std::filesystem::exists(mine + "/take2.scene.json")) << "saved with its extension";
}

// F3 shows the frame time and the edit-to-result latency (issue 13), and hides them.
TEST_F(Editor, F3TogglesTheTimingReadout) {
  const std::string script = Path("f3.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect timings 0\n"
                           "key f3\n"
                           "wait 0.2\n"
                           "expect timings 1\n"
                           "key f3\n"
                           "wait 0.2\n"
                           "expect timings 0\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Sliders are live (issue 13): while beta is dragged the result follows it
// (each solve waits for the one before, so results keep coming), the whole
// drag is one undoable edit, and the value released at is solved and current.
// The drag pauses, button held, until each new value's result is shown, so a
// slow machine (ASan) checks the same thing; the one-go drag prints the rate.
TEST_F(Editor, ASliderSolvesWhileItIsDragged) {
  const std::string script = Path("live.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "drag_slider beta 0.3 0.45 0.5 held\n"
                           "wait_previews 1\n"
                           "drag_slider beta 0.45 0.6 0.5 held\n"
                           "wait_previews 2\n"
                           "drag_slider beta 0.6 0.7 0.5 held\n"
                           "wait_previews 3\n"
                           "up\n"
                           "wait_solve 60\n"
                           "expect_status none\n"
                           "undo\n"
                           "wait 0.1\n"
                           "expect beta 1\n"
                           "wait_solve 60\n"
                           "drag_slider beta 0.3 0.7 2.0\n"
                           "expect_previews 1\n"
                           "wait_solve 60\n"
                           "expect_status none\n"
                           "undo\n"
                           "wait 0.1\n"
                           "expect beta 1\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  // The rate, for the log (a speed figure, not a pass mark).
  std::printf("%s", r.out.c_str());
}

// Quick taps are never lost (issue 14, defect 2): at 8 frames per second a tap
// lasts less than a frame, and ImGui 1.86 saw its press and release at once.
TEST_F(Editor, QuickTapsAtALowFrameRateAreNotLost) {
  const std::string script = Path("tap.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "frame_rate 8\n"
                           "expect playing 1\n"
                           "key space\n"
                           "wait 0.5\n"
                           "expect playing 0\n"
                           "key space\n"
                           "wait 0.5\n"
                           "expect playing 1\n"
                           "set beta 5\n"
                           "key ctrl+z\n"
                           "wait 0.5\n"
                           "expect beta 1\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Switching robot or opening an example keeps the work (issue 14, defect 3):
// it was discarded silently, Undo greyed out. Now the switch is an edit.
TEST_F(Editor, SwitchingRobotIsUndoable) {
  const std::string script = Path("switch.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "point link2\n"
                           "stroke link2 0.8 -30 -20 -60 0 -90 30\n"
                           "wait_solve 120\n"
                           "expect_points 2\n"
                           "open_robot " << SourcePath("robots/staubli_tx90l.urdf") << "\n"
                           "expect_robot staubli_tx90l\n"
                           "expect_points 0\n"
                           "key ctrl+z\n"
                           "wait 0.1\n"
                           "expect_robot planar4\n"
                           "expect_points 2\n"
                           "expect_result\n"
                           "open_scene " << SourcePath("assets/scenes/tx90l_hello.scene.json") << "\n"
                           "expect_robot staubli_tx90l\n"
                           "undo\n"
                           "expect_robot planar4\n"
                           "expect_points 2\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Strokes of different lengths (issue 14, defect 5): the tip's 3 s stroke and
// a 0.8 s one on link2 were merged into a 0.8 s sketch without a word. Now
// each keeps its timing on the shared timeline (link2 holds its end), the
// message says so, stretch and trim are explicit choices, and the choice and
// the tempo are undoable and come back with the scene.
TEST_F(Editor, StrokesOfDifferentLengthsShareTheTimelineAsChosen) {
  const std::string script = Path("align.txt"), saved = Path("aligned.scene.json");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "point link2\n"
                           "stroke link2 0.8 -30 -20 -60 0 -90 30\n"
                           "wait 0.1\n"
                           "expect_message link2 (\n"
                           "expect_message holds its last position for 2.\n"
                           "wait_solve 120\n"
                           "expect_timeline relative hold longest\n"
                           "set align 2\n"
                           "wait_solve 120\n"
                           "expect_timeline relative trim shortest\n"
                           "set align 1\n"
                           "wait_solve 120\n"
                           "expect_timeline relative stretch longest\n"
                           "set tempo 1\n"
                           "wait_solve 120\n"
                           "expect_timeline sketch stretch longest\n"
                           "save_scene " << saved << "\n"
                           "undo\n"
                           "undo\n"
                           "wait_solve 120\n"
                           "expect_timeline relative trim shortest\n"
                           "open_scene " << saved << "\n"
                           "wait_solve 120\n"
                           "expect_timeline sketch stretch longest\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(saved);
  const nlohmann::json scene = nlohmann::json::parse(in);
  EXPECT_EQ(scene["solver"]["align"], "stretch");
  EXPECT_EQ(scene["solver"]["tempo"], "sketch");
}

// The quality toggle (issue 15): "time-aware path" runs decoupled+ on the
// worker, the status counts its outer steps, Esc cancels it there, and a
// finished one has a lower J than the decoupled solve it started from; the
// scene keeps the choice.
TEST_F(Editor, TheTimeAwareQualityShowsItsStepsAndCancels) {
  const std::string script = Path("quality.txt"), saved = Path("quality.scene.json");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "set quality 1\n"
                           "wait_status time-aware path: outer step\n"
                           "key escape\n"
                           "wait 0.2\n"
                           "expect_status solve cancelled\n"
                           "set quality 0\n"
                           "wait_solve 120\n"
                           "set quality 1\n"
                           "wait_solve 120\n"
                           "expect_time_aware 1\n"
                           "save_scene " << saved << "\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream in(saved);
  const nlohmann::json scene = nlohmann::json::parse(in);
  EXPECT_EQ(scene["solver"]["method"], "decoupled+");
}

// View presets and the orthographic toggle (issue 14): the numpad-style keys
// (top-row digits and the keypad) turn the camera, 9 looks along the drawing
// plane, 5 switches the projection; a stroke drawn in the parallel view lands
// where it was drawn, and the scene keeps the projection. Onion skin on.
TEST_F(Editor, ViewPresetsAndTheOrthographicToggle) {
  const std::string script = Path("views.txt"), saved = Path("ortho.scene.json"), shot = Path("onion.png");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_view any perspective\n"
                           "key 7\n"
                           "wait 0.05\n"
                           "expect_view top perspective\n"
                           "key 5\n"
                           "wait 0.05\n"
                           "expect_view top orthographic\n"
                           "key 3\n"
                           "wait 0.05\n"
                           "expect_view side orthographic\n"
                           "key 9\n"
                           "wait 0.05\n"
                           "expect_view front orthographic\n"
                           "stroke tip 0.6 -40 -30 -80 0 -120 30\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "set onion 6\n"
                           "pause_at 0.5\n"
                           "screenshot " << shot << "\n"
                           "save_scene " << saved << "\n"
                           "key 5\n"
                           "wait 0.05\n"
                           "expect_view front perspective\n"
                           "open_scene " << saved << "\n"
                           "wait 0.05\n"
                           "expect_view front orthographic\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(std::filesystem::exists(shot));
  std::ifstream in(saved);
  const nlohmann::json scene = nlohmann::json::parse(in);
  EXPECT_EQ(scene["camera"]["orthographic"], true);
}

// The timeline (issue 14): frame stepping with the arrows, the loop range
// from I and O at the playhead (playback stays inside it, Alt+I clears it),
// and a press on the sketch's clock puts the robot where the sketch is then.
TEST_F(Editor, TheTimelineStepsLoopsAndScrubsEitherClock) {
  const std::string script = Path("timeline.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "pause_at 1.0\n"
                           "key right\n"
                           "wait 0.05\n"
                           "expect_time 1.033333 none\n"
                           "key left\n"
                           "key left\n"
                           "wait 0.05\n"
                           "expect_time 0.966667\n"
                           "key i\n"
                           "pause_at 1.5\n"
                           "key o\n"
                           "wait 0.05\n"
                           "expect_time 1.5 0.966667 1.5\n"
                           "key space\n"
                           "wait 2.0\n"
                           "expect playing 1\n"
                           "key space\n"
                           "wait 0.05\n"
                           "expect_time inrange 0.966667 1.5\n"
                           "key alt+i\n"
                           "wait 0.05\n"
                           "expect_time inrange none\n"
                           "move_to_slider timeline_sketch 0.5\n"
                           "down\n"
                           "wait 0.05\n"
                           "up\n"
                           "wait 0.05\n"
                           "expect_time sketch 0.5 none\n"
                           "expect playing 0\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Stroke editing (issue 14): with E on, dragging the stroke moves it (the
// timing kept, far samples untouched) and its solve starts from the last
// path; dragging the last timing handle makes the stroke end later; both are
// undoable edits.
TEST_F(Editor, AStrokeIsMovedAndRetimedAfterItIsDrawn) {
  const std::string script = Path("edit.txt"), before = Path("before.scene.json"), moved = Path("moved.scene.json"),
                    retimed = Path("retimed.scene.json");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "save_scene " << before << "\n"
                           "key e\n"
                           "wait 0.1\n"
                           "grab_stroke 0.5 0 -40 0.4\n"
                           "wait 0.1\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "expect_grown 1\n"
                           "save_scene " << moved << "\n"
                           "drag_handle 8 40 0.4\n"
                           "wait 0.1\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "expect_message re-timed the stroke of tip\n"
                           "save_scene " << retimed << "\n"
                           "undo\n"
                           "undo\n"
                           "wait_solve 120\n"
                           "save_scene " << Path("undone.scene.json") << "\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::printf("%s", r.out.c_str());
  const auto sketch_of = [](const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in)["points"][0]["sketch"];
  };
  const auto a = sketch_of(before), b = sketch_of(moved), c = sketch_of(retimed), u = sketch_of(Path("undone.scene.json"));
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(b[k][0], a[k][0]) << "sample " << k << ": the timing is kept";
    changed += b[k][1] != a[k][1] || b[k][3] != a[k][3];
  }
  EXPECT_GT(changed, 3) << "the grabbed part moved";
  EXPECT_LT(changed, static_cast<int>(a.size())) << "the far ends stayed";
  EXPECT_EQ(b.front(), a.front());
  EXPECT_GT(c.back()[0].get<double>(), b.back()[0].get<double>() + 0.1) << "the last handle moved the end later";
  EXPECT_EQ(u, a) << "two undos give the stroke as drawn";
}

// Plots on a 29-joint robot (issue 14, defect 9): the golf swing opened on
// a flat first joint and the joint was chosen with a slider over 29; now the
// joint that moves most is shown first, and the joint list is filtered by
// what is typed (Enter takes the first match). At 1000x650.
TEST_F(Editor, TheJointPlotStartsOnAMovingJointAndIsChosenByTyping) {
  const std::string script = Path("joints.txt");
  std::ofstream(script) << "open_scene " << SourcePath("assets/scenes/g1_golf.scene.json") << "\n"
                           "wait_solve 600\n"
                           "expect_result\n"
                           "wait 0.1\n"
                           "expect_plot moving\n"
                           "move_to_slider joint 0.3\n"
                           "wait 0.1\n"
                           "down\n"
                           "up\n"
                           "wait 0.1\n"
                           "type elbow\n"
                           "wait 0.1\n"
                           "key enter\n"
                           "wait 0.1\n"
                           "expect_plot left_elbow\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1000x650", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// One source of truth for the solve state (issue 14, defect 4): an undo on a
// fresh start left "out of date: re-solving" for ever, and after Escape the
// panel said "last solve failed" while the viewport said "solve cancelled".
TEST_F(Editor, TheSolveStatusNeverSticks) {
  const std::string script = Path("status.txt");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_status none\n"
                           "set beta 30\n"
                           "key escape\n"
                           "wait 0.1\n"
                           "expect_status solve cancelled\n"
                           "key ctrl+z\n"
                           "wait 0.1\n"
                           "expect beta 1\n"
                           "expect_status none\n"
                           "expect_result\n"
                           "set beta 30\n"
                           "wait_solve 120\n"
                           "expect_status none\n"
                           "expect_result\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// Defect: reopening a scene changed the camera (the first result refitted
// the view) and the drawing plane. A scene saved without its result, opened
// and saved again after the solve, keeps both exactly.
TEST_F(Editor, ReopeningASceneKeepsItsCameraAndDrawingPlane) {
  std::ifstream in(SourcePath("assets/scenes/planar4_loops.scene.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json scene = nlohmann::json::parse(ss.str());
  scene["robot"] = SourcePath("robots/planar4.urdf");
  scene.erase("result");  // opening solves it: the first result must not move the camera
  scene["camera"] = {{"target", {0.4, -0.2, 0.9}}, {"distance", 7.5}, {"yaw", -1.1}, {"pitch", 0.6}};
  scene["drawing_plane"] = "camera";
  const std::string first = Path("first.scene.json"), second = Path("second.scene.json"), script = Path("reopen.txt");
  std::ofstream(first) << scene.dump();
  std::ofstream(script) << "open_scene " << first << "\n"
                           "wait_solve 120\n"
                           "expect_result\n"
                           "wait 0.5\n"
                           "save_scene " << second << "\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream saved_in(second);
  const nlohmann::json saved = nlohmann::json::parse(saved_in);
  ASSERT_TRUE(saved.contains("camera"));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(saved["camera"]["target"][i].get<double>(), scene["camera"]["target"][i].get<double>(), 1e-9) << i;
  }
  for (const char* key : {"distance", "yaw", "pitch"}) {
    EXPECT_NEAR(saved["camera"][key].get<double>(), scene["camera"][key].get<double>(), 1e-9) << key;
  }
  EXPECT_EQ(saved["drawing_plane"], "camera");
}

// Defect: a restored session came back with an old camera, since only edits
// were autosaved. Orbiting the view alone is saved too (after the same half
// second), so a killed session restores the view it had.
TEST_F(Editor, ACameraMoveAloneIsAutosaved) {
  // The session orbits the view after its last edit and saves a scene by hand
  // (its camera is the one on screen); the autosave must come to hold that camera.
  const std::string state = Path("state"), script = Path("orbit.txt"), by_hand = Path("by_hand.scene.json");
  std::ofstream(script) << "wait 0.3\n"
                           "stroke tip 1.5 -40 -60 -120 -80 -200 -40 -240 40 -180 120 -80 140\n"
                           "wait_solve 120\n"
                           "wait 1.5\n"
                           "move 700 150\n"
                           "down left\n"
                           "wait 0.1\n"
                           "move 760 190\n"
                           "wait 0.1\n"
                           "move 820 230\n"
                           "wait 0.1\n"
                           "up left\n"
                           "wait 0.2\n"
                           "save_scene " << by_hand << "\n"
                           "wait 3600\n";  // until killed
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("SKETCHMIMIC_STATE_DIR", state.c_str(), 1);
    const std::string editor = BuiltExecutable("sketchmimic-editor"), robot = SourcePath("robots/planar4.urdf");
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execl(editor.c_str(), editor.c_str(), "--headless", "--robot", robot.c_str(), "--script", script.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto camera_of = [](const std::string& path) -> std::optional<nlohmann::json> {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const auto doc = nlohmann::json::parse(ss.str(), nullptr, false);
    if (doc.is_discarded() || !doc.contains("camera")) return std::nullopt;
    return doc["camera"];
  };
  const std::string autosave = state + "/autosave-" + std::to_string(pid) + ".scene.json";
  std::optional<nlohmann::json> shown, saved;
  for (int i = 0; i < 900 && !(shown && saved && *shown == *saved); ++i) {
    if (!shown) shown = camera_of(by_hand);
    saved = camera_of(autosave);
    if (!(shown && saved && *shown == *saved)) ::usleep(100000);
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(shown.has_value()) << "the session did not save " << by_hand;
  ASSERT_TRUE(saved.has_value()) << "no autosave appeared at " << autosave;
  EXPECT_EQ(*saved, *shown) << "the orbit alone was not autosaved";
}

// Defect: Delete removed the active point without a word and was nowhere
// documented. It says what it did and how to undo it, Ctrl+Z brings the point
// back, and F1 (or the Keys button) lists every shortcut.
TEST_F(Editor, DeleteSaysWhatItDidAndF1ListsTheShortcuts) {
  const std::string script = Path("delete.txt"), png = Path("keys.png");
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_points 1\n"
                           "key delete\n"
                           "wait 0.1\n"
                           "expect_points 0\n"
                           "expect_message deleted the point on tip and its stroke (Ctrl+Z brings them back)\n"
                           "key ctrl+z\n"
                           "wait 0.1\n"
                           "expect_points 1\n"
                           "expect shortcuts 0\n"
                           "key f1\n"
                           "wait 0.1\n"
                           "expect shortcuts 1\n"
                           "screenshot " << png << "\n"
                           "key f1\n"
                           "wait 0.1\n"
                           "expect shortcuts 0\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(LoadPng(png).width, 1280);
}

// Jerk limits and the limit scale are undoable document settings: a margin
// keeps every ratio (to the full limits) under it, the jerk toggle switches
// between smooth and constant-acceleration timing, and the binding colouring,
// the phase plane and the acceleration/jerk plots render.
TEST_F(Editor, LimitSettingsAndBindingViews) {
  const std::string script = Path("limits.txt"), binding = Path("binding.png"), jerk = Path("jerk.png");
  // Without the floor and with 16 control points: on the loops the velocity
  // limits then bind most of the way (the automatic 25 give a faster path that
  // the torques bind more).
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "set control_points 16\n"
                           "wait_solve 120\n"
                           "set floor 0\n"
                           "wait_solve 120\n"
                           "expect_status none\n"
                           "expect jerk_limits 1\n"
                           "expect jerk_limited 1\n"
                           "pause_at 0\n"  // the arm at the stroke's start, whatever the solve took
                           "view color binding\n"
                           "view plot phase\n"
                           "screenshot " << binding << "\n"
                           "view joints acceleration\n"
                           "view plot speed\n"
                           "view color speed\n"
                           "screenshot " << jerk << "\n"
                           "set limit_scale 0.8\n"
                           "wait_solve 120\n"
                           "expect_status none\n"
                           "expect limit_scale 0.8\n"
                           // planned with 0.8 of every limit, held to the solver's feasibility tolerance (1e-3)
                           "expect max_velocity 0.8008\n"
                           "set jerk_limits 0\n"
                           "wait_solve 120\n"
                           "expect jerk_limited 0\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect jerk_limits 1\n"
                           "expect jerk_limited 1\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect limit_scale 1\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect floor 1\n"
                           "quit\n";
  const auto r = Headless("--size 1280x800", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  // Coloured by binding, the executed path is mostly the velocity's blue and
  // the speed-coloured strokes recede; coloured by speed, they are back.
  const Image by_binding = LoadPng(binding), by_speed = LoadPng(jerk);
  ASSERT_EQ(by_binding.width, 1280);
  ASSERT_EQ(by_speed.width, 1280);
  const auto velocity_blue = [](const unsigned char* p) { return p[2] > 200 && p[0] < 110 && p[1] > 100 && p[1] < 170; };
  const int x0 = 740, y0 = 250, x1 = 1040, y1 = 385;  // around the loops at this window size (arm folded under its base)
  const int blue_binding = Count(by_binding, x0, y0, x1, y1, velocity_blue);
  const int blue_speed = Count(by_speed, x0, y0, x1, y1, velocity_blue);
  const int stroke_binding = Count(by_binding, x0, y0, x1, y1, StrokeColour);
  const int stroke_speed = Count(by_speed, x0, y0, x1, y1, StrokeColour);
  EXPECT_GT(blue_binding, 2 * blue_speed) << blue_binding << " vs " << blue_speed;
  EXPECT_GT(blue_binding, 800) << "the executed path is hardly drawn";
  EXPECT_GT(stroke_speed, 2 * stroke_binding) << stroke_speed << " vs " << stroke_binding;
  EXPECT_GT(stroke_speed, 800) << "the strokes are hardly drawn";
  const std::string bad = Path("bad_view.txt");
  std::ofstream(bad) << "view color sideways\nquit\n";
  const auto refused = Headless("--size 640x480", bad);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.err, HasSubstr("view color takes speed or binding"));
}

// The one export pipeline from the editor: the rate field, and the refusal of
// a result that breaks a limit (a scene whose saved timing is twice too fast).
TEST_F(Editor, ExportsAtTheChosenRateAndRefusesAnInfeasibleResult) {
  std::ifstream in(SourcePath("assets/scenes/planar4_loops.scene.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json scene = nlohmann::json::parse(ss.str());
  scene["robot"] = SourcePath("robots/planar4.urdf");
  const std::string good = Path("good.scene.json"), fast = Path("fast.scene.json");
  std::ofstream(good) << scene.dump();
  for (auto& x : scene["result"]["scaling"]) x = x.get<double>() * 4.0;  // path speed doubled
  if (scene["result"].contains("profile")) {
    for (auto& c : scene["result"]["profile"]) c = c.get<double>() * 4.0;
  }
  std::ofstream(fast) << scene.dump();
  const std::string script = Path("export.txt"), traj = Path("traj.csv"), refused = Path("refused.csv");
  const std::string mine = Path("exports");
  std::filesystem::create_directories(mine);
  // The Files panel's browser writes on a thread of its own (issue 26, item 4):
  // the same file, the same refusal, which keeps the browser open.
  std::ofstream(script) << "open_scene " << good << "\n"
                           "expect_result\n"
                           "export " << traj << " csv 100\n"
                           "dialog export json\n"
                           "wait 0.1\n"
                           "dialog_choose " << mine << "/browsed\n"
                           "expect_dialog closed\n"
                           "expect_message wrote " << mine << "/browsed.json\n"
                           "open_scene " << fast << "\n"
                           "expect_fails export " << refused << " breaks a limit when re-sampled at 1 kHz\n"
                           "dialog export csv\n"
                           "wait 0.1\n"
                           "dialog_choose " << mine << "/refused\n"
                           "expect_dialog open " << mine << " breaks a limit when re-sampled at 1 kHz\n"
                           "expect_message breaks a limit\n"
                           "quit\n";
  const auto r = Headless("--size 960x640", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::ifstream csv(traj);
  std::string line, first, second;
  while (std::getline(csv, line) && (line.empty() || line[0] == '#' || line[0] == 't')) {
  }
  first = line;
  std::getline(csv, second);
  EXPECT_EQ(first.substr(0, 2), "0,");
  EXPECT_EQ(second.substr(0, 5), "0.01,") << "100 Hz";
  EXPECT_FALSE(testing::FileExists(refused)) << "nothing is written for an infeasible result";
  EXPECT_TRUE(testing::FileExists(mine + "/browsed.json"));
  EXPECT_FALSE(testing::FileExists(mine + "/refused.csv"));
}

// An editor run in the background on a script, with its own state folder,
// as a user's session that something outside ends.
pid_t SpawnEditor(const std::string& state, const std::string& script, const std::vector<std::string>& args) {
  const std::string editor = BuiltExecutable("sketchmimic-editor");
  std::vector<std::string> argv = {editor, "--headless"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--script");
  argv.push_back(script);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("SKETCHMIMIC_STATE_DIR", state.c_str(), 1);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    std::vector<char*> c_argv;
    for (std::string& a : argv) c_argv.push_back(a.data());
    c_argv.push_back(nullptr);
    ::execv(editor.c_str(), c_argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits (up to a minute) until `file` exists and holds `text`.
bool WaitForFileWith(const std::string& file, const std::string& text) {
  for (int i = 0; i < 600; ++i) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    if (in && ss.str().find(text) != std::string::npos) return true;
    ::usleep(100000);
  }
  return false;
}

int JsonFilesIn(const std::string& folder) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) count += e.path().extension() == ".json";
  return count;
}

const char* kSessionScript =
    "wait 0.3\n"
    "stroke tip 1.5 -40 -60 -120 -80 -200 -40 -240 40 -180 120 -80 140\n"
    "wait_solve 120\n"
    "wait 1\n"
    "wait 3600\n";  // until ended from outside

// Autosave and crash restore: a session killed mid-edit is offered back, with
// its stroke and result, by the next editor; a clean exit leaves nothing.
TEST_F(Editor, KilledSessionIsOfferedForRestore) {
  const std::string state = Path("state");
  const std::string first = Path("first.txt"), second = Path("second.txt");
  std::ofstream(first) << kSessionScript;
  const pid_t pid = SpawnEditor(state, first, {"--robot", SourcePath("robots/planar4.urdf")});
  ASSERT_GE(pid, 0);
  // Wait until the autosave holds the solved result, then kill the editor mid-session.
  const std::string autosave = state + "/autosave-" + std::to_string(pid) + ".scene.json";
  const bool saved = WaitForFileWith(autosave, "\"result\"");
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(saved) << "no autosave with a result appeared at " << autosave;
  ASSERT_TRUE(WIFSIGNALED(status));

  std::ofstream(second) << "wait 0.2\n"
                           "expect_restore_offer crash\n"
                           "restore_autosave\n"
                           "expect_points 1\n"
                           "expect_result\n"
                           "screenshot " << Path("restored.png") << "\n"
                           "wait 0.1\n"
                           "quit\n";
  const auto r = RunCommand("env SKETCHMIMIC_STATE_DIR=" + Quote(state) + " " +
                            Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --size 960x640 --script " +
                            Quote(second));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(testing::FileExists(autosave)) << "a restored autosave is removed";
  const Image im = LoadPng(Path("restored.png"));
  EXPECT_GT(Count(im, 260, 0, 960, 480, StrokeColour), 100) << "the restored stroke is drawn";

  // That clean exit left nothing: the next editor offers nothing.
  std::ofstream(second) << "wait 0.2\nexpect_no_restore_offer\nquit\n";
  const auto again = RunCommand("env SKETCHMIMIC_STATE_DIR=" + Quote(state) + " " +
                                Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --script " + Quote(second));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(JsonFilesIn(state), 0);
}

// Defect (issue 27, item 7): a plain SIGTERM (logout, `kill`) counted as a
// crash at the next start. Now the editor ends its loop, keeps the edits it
// has not saved to a scene in its autosave, marked with the signal, and exits
// with 128 + the signal; the next editor offers them back as closed by
// SIGTERM. A session without such edits leaves nothing.
TEST_F(Editor, SigtermKeepsUnsavedEditsAndIsNotACrash) {
  const std::string state = Path("state_term");
  const std::string first = Path("term_first.txt"), second = Path("term_second.txt");
  std::ofstream(first) << kSessionScript;
  const pid_t pid = SpawnEditor(state, first, {"--robot", SourcePath("robots/planar4.urdf")});
  ASSERT_GE(pid, 0);
  const std::string autosave = state + "/autosave-" + std::to_string(pid) + ".scene.json";
  const bool saved = WaitForFileWith(autosave, "\"result\"");
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(saved) << "no autosave with a result appeared at " << autosave;
  ASSERT_TRUE(WIFEXITED(status)) << "SIGTERM ends the main loop, not the process";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_TRUE(testing::FileExists(autosave)) << "the unsaved stroke is kept";

  std::ofstream(second) << "wait 0.2\n"
                           "expect_restore_offer SIGTERM\n"
                           "restore_autosave\n"
                           "expect_message closed by SIGTERM\n"
                           "expect_points 1\n"
                           "expect_result\n"
                           "quit\n";
  const auto r = RunCommand("env SKETCHMIMIC_STATE_DIR=" + Quote(state) + " " +
                            Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --script " + Quote(second));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_FALSE(testing::FileExists(autosave)) << "a restored autosave is removed";
  EXPECT_FALSE(testing::FileExists(autosave + ".closed")) << "with its mark";

  // A robot opened and nothing drawn: nothing to keep, nothing offered.
  std::ofstream(first) << "wait 3600\n";
  const pid_t idle = SpawnEditor(state, first, {"--robot", SourcePath("robots/planar4.urdf")});
  ASSERT_GE(idle, 0);
  const std::string idle_autosave = state + "/autosave-" + std::to_string(idle) + ".scene.json";
  const bool idle_saved = WaitForFileWith(idle_autosave, "planar4");
  ::kill(idle, SIGINT);
  ::waitpid(idle, &status, 0);
  ASSERT_TRUE(idle_saved) << "no autosave appeared at " << idle_autosave;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_FALSE(testing::FileExists(idle_autosave)) << "nothing unsaved: nothing kept";
  std::ofstream(second) << "wait 0.2\nexpect_no_restore_offer\nquit\n";
  const auto again = RunCommand("env SKETCHMIMIC_STATE_DIR=" + Quote(state) + " " +
                                Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --script " + Quote(second));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(JsonFilesIn(state), 0);
}

// Collisions are document settings: a new document checks self-collision, the
// floor is one setting away, the result is collision-free at 1 kHz, an obstacle added in the
// arm's way is kept clear of, and undo takes it away again.
TEST_F(Editor, CollisionSettingsAndObstacles) {
  const std::string script = Path("collision.txt"), png = Path("collision.png");
  // A new document checks self-collision and the floor.
  std::ofstream(script) << "wait 0.2\n"
                           "wait_solve 120\n"
                           "expect_status none\n"
                           "expect self_collision 1\n"
                           "expect floor 1\n"
                           "expect collision_margin 0.01\n"
                           "expect collision_free 1\n"
                           "expect min_distance 0.0099\n"
                           "obstacle sphere 0.8 0 1.0 0.3\n"
                           "wait_solve 120\n"
                           "expect obstacles 1\n"
                           "expect collision_free 1\n"
                           "expect min_distance 0.0099\n"
                           "expect plot_clearance 0.0099\n"
                           "view plot clearance\n"
                           "pause_at 0\n"
                           "screenshot " << png << "\n"
                           "set collision_margin 0.05\n"
                           "wait_solve 120\n"
                           "expect collision_free 1\n"
                           "expect min_distance 0.0499\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect collision_margin 0.01\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect obstacles 0\n"
                           "set floor 0\n"
                           "wait_solve 120\n"
                           "expect floor 0\n"
                           "key ctrl+z\n"
                           "wait 0.2\n"
                           "expect floor 1\n"
                           "set self_collision 0\n"
                           "wait_solve 120\n"
                           "expect self_collision 0\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(LoadPng(png).width, 1280);
}

// A standing robot in the editor (issue 29, item 5): the feet named (as the
// Collisions panel names them) re-solve the bolted golf swing standing; the
// result shows its support polygon on the floor, the centre of mass and the
// ZMP, and the balance plot; a stance that cannot be is refused naming the
// link and undone; with the balance rows off the result breaks its balance
// and says so. The standing example's saved result is judged on its stance
// when it is opened.
TEST_F(Editor, AStandingRobotShowsItsBalance) {
  const std::string script = Path("standing.txt");
  std::ofstream(script) << "open_scene " << SourcePath("assets/scenes/g1_golf.scene.json") << "\n"
                           "wait_solve 600\n"
                           "expect_result\n"
                           "stance left_ankle_roll_link,right_ankle_roll_link\n"
                           "wait 0.1\n"
                           "wait_solve 600\n"
                           "expect_result\n"
                           "expect_balance kept\n"
                           "view plot balance\n"
                           "pause_at 4.0\n"
                           "wait 0.1\n"
                           "screenshot " << Path("on.png") << "\n"
                           "wait 0.1\n"
                           "view balance off\n"
                           "wait 0.1\n"
                           "screenshot " << Path("off.png") << "\n"
                           "wait 0.1\n"
                           "view balance on\n"
                           "stance pelvis\n"
                           "wait 0.1\n"
                           "wait_solve 600\n"
                           "expect_status does not rest on the floor\n"
                           "key ctrl+z\n"
                           "wait 0.1\n"
                           "wait_solve 600\n"
                           "expect_balance kept\n"
                           "stance left_ankle_roll_link,right_ankle_roll_link no-balance\n"
                           "wait 0.1\n"
                           "wait_solve 600\n"
                           "expect_balance broken\n"
                           "open_scene " << SourcePath("assets/scenes/g1_golf_standing.scene.json") << "\n"
                           "wait_solve 600\n"
                           "expect_result\n"
                           "expect_balance kept\n"
                           "quit\n";
  const auto r = Headless("--no-autosave --size 1280x800", script);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("balance: "));
  const Image on = LoadPng(Path("on.png")), off = LoadPng(Path("off.png"));
  ASSERT_GT(on.width, 0);
  ASSERT_EQ(on.width, off.width);
  // The polygon's light green on the floor (the viewport), the ZMP's cyan in the first plot.
  const auto support = [](const unsigned char* p) { return p[1] > 200 && p[0] > 120 && p[0] < 210 && p[2] < 180 && p[1] > p[0] + 30; };
  const auto zmp = [](const unsigned char* p) { return p[1] > 170 && p[2] > 170 && p[0] < 90; };
  EXPECT_GT(Count(on, 360, 0, 1280, 540, support), Count(off, 360, 0, 1280, 540, support) + 80)
      << "the support polygon is not drawn";
  EXPECT_GT(Count(on, 360, 620, 600, 760, zmp), 100) << "the balance plot's ZMP is missing";
}

// The Collisions panel's "feet" clicked with the real mouse under Xvfb (the
// node opened first): the bolted golf swing stands on the G1's ankle roll
// links and is solved again, balanced.
TEST_F(Editor, TheFeetButtonStandsTheG1UnderXvfb) {
  ASSERT_EQ(RunCommand("command -v xvfb-run && command -v xdotool").exit_code, 0)
      << "scripts/setup installs xvfb and xdotool";
  const std::string opened = Path("opened"), feet = Path("feet");
  const std::string setup = "wait 1.0\nwait_solve 600\nview panels open\nwait 0.5\n"
                            "write_widget_position standing " + Ready() + "\nwait_file " + opened +
                            " 120\nwait_input 60\nwait 0.3\nwrite_widget_position feet " + feet + "\n";
  const std::string drive = "read x y < " + Quote(Ready()) + "; x=${x%.*}; y=${y%.*}\n"
                            "xdotool mousemove $x $y sleep 0.4 click 1 sleep 0.4\n"
                            "touch " + Quote(opened) + "\n"
                            "n=0; while [ ! -f " + Quote(feet) + " ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n+1)); done\n"
                            "read x y < " + Quote(feet) + "; x=${x%.*}; y=${y%.*}\n"
                            "xdotool mousemove $x $y sleep 0.4 click 1 sleep 0.6\n";
  const auto r = DriveRealWindow("--scene " + Quote(SourcePath("assets/scenes/g1_golf.scene.json")), setup, drive,
                                 "expect_message standing on left_ankle_roll_link, right_ankle_roll_link\n"
                                 "wait_solve 600\nexpect_result\nexpect_balance kept\n",
                                 true);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("balance: "));
}

}  // namespace
}  // namespace sketchmimic
