// The layers of docs/architecture.md, kept: every `#include "..."` under src/
// and ui/ points to its own folder or a lower layer (never up, never across
// geometric/timing, never into ui/ from src/), third-party libraries are seen
// only by their adapters, and no file or function grows past its limit.
// Failures name the file and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

namespace fs = std::filesystem;

// Layers of src/, lowest first. A folder may include its own and lower ranks,
// except geometric and timing, which share a rank and do not include each other.
const std::map<std::string, int> kRank = {{"core", 0},     {"robot", 1}, {"spline", 1}, {"sketch", 2},
                                          {"ik", 3},       {"collision", 3}, {"optim", 4}, {"geometric", 5}, {"timing", 5},
                                          {"solve", 6},    {"baselines", 7}, {"sim", 7}, {"io", 8}, {"plot", 9},
                                          {"cli", 10}};

// Third-party headers and the only places that may include them.
struct Adapter {
  std::regex header;
  std::vector<std::string> allowed;  // file path prefixes relative to the repository
};
const std::vector<Adapter>& Adapters() {
  static const std::vector<Adapter> adapters = {
      {std::regex(R"(^(coin/|coin-or/|Ip[A-Z]))"), {"src/optim/ipopt_plugin.cpp"}},
      {std::regex(R"(^(urdf_|tinyxml2|console_bridge))"), {"src/io/urdf_io.cpp"}},
      {std::regex(R"(^assimp/)"), {"src/io/assimp_plugin.cpp"}},
      {std::regex(R"(^fcl/)"), {"src/collision/fcl_plugin.cpp"}},
      {std::regex(R"(^sndfile)"), {"src/io/sndfile_plugin.cpp"}},
      {std::regex(R"(^mujoco/)"), {"src/sim/mujoco_plugin.cpp"}},
      {std::regex(R"(^libqhull)"), {"src/collision/convex_hull.cpp"}},
      {std::regex(R"(^nlohmann/)"), {"src/io/"}},
      {std::regex(R"(^yaml-cpp/)"), {"src/io/trajectory_read.cpp"}},
      {std::regex(R"(^stb/)"), {"src/io/png_io.cpp", "src/plot/plot.cpp"}},
      {std::regex(R"(^CLI/)"), {"src/cli/", "ui/main.cpp"}},
      {std::regex(R"(^X11/)"), {"ui/platform/x11_motion_times.cpp"}},
      {std::regex(R"(^SDL2?/)"), {"ui/platform/sdl_audio.cpp"}},
      {std::regex(R"(^lib(avcodec|avformat|avutil|swscale)/)"), {"ui/platform/video_writer.cpp"}},
      {std::regex(R"(^(imgui|GL/|GLFW/|osmesa|GL\.h))"), {"ui/"}},
  };
  return adapters;
}

struct Include {
  std::string file;  // relative to the repository
  int line = 0;
  std::string target;
  bool quoted = true;
};

std::vector<std::string> SourceFiles(const std::string& root, const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(root) / folder)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) {
      files.push_back(fs::relative(e.path(), root).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<Include> Includes(const std::string& root, const std::string& file) {
  static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> out;
  const std::vector<std::string> lines = Lines((fs::path(root) / file).string());
  for (size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (std::regex_search(lines[i], m, include)) out.push_back({file, static_cast<int>(i + 1), m[2], m[1] == "\""});
  }
  return out;
}

std::string Folder(const std::string& src_relative) { return src_relative.substr(0, src_relative.find('/')); }

std::string Where(const Include& inc) { return inc.file + ":" + std::to_string(inc.line) + ": #include \"" + inc.target + "\""; }

TEST(Architecture, IncludesUnderSrcPointToTheirOwnOrALowerLayer) {
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  for (const std::string& file : SourceFiles(root, "src")) {
    const std::string folder = Folder(file.substr(4));
    ASSERT_TRUE(kRank.count(folder)) << file << ": folder '" << folder << "' has no layer in docs/architecture.md";
    for (const Include& inc : Includes(root, file)) {
      if (!inc.quoted) continue;
      const std::string to = Folder(inc.target);
      if (!fs::exists(fs::path(root) / "src" / inc.target)) {
        violations.push_back(Where(inc) + " is not a file under src/ (src/ never includes ui/ or bench/)");
      } else if (!kRank.count(to)) {
        violations.push_back(Where(inc) + " names no layer");
      } else if (to != folder && kRank.at(to) >= kRank.at(folder)) {
        violations.push_back(Where(inc) + ": " + folder + " may not include " + to +
                             (kRank.at(to) == kRank.at(folder) ? " (same layer)" : " (a higher layer)"));
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

// timing/ has TOPP-RA's shape (docs/architecture.md): the time scalings
// (scaling/) and the limits' two discretizations over one base
// (constraints/) below the solvers behind one round interface (solvers/),
// with the stage that checks and refines their rounds (the folder's own
// files) on top. timing_problem.hpp (the sketch's timing, the options, how a
// solve ended) is the shared vocabulary below them all.
TEST(Architecture, TimingsConceptFoldersIncludeDownwardsOnly) {
  const std::map<std::string, int> rank = {{"timing/timing_problem.hpp", 0}, {"timing/scaling", 1},
                                           {"timing/constraints", 2},        {"timing/solvers", 3},
                                           {"timing", 4}};
  const auto rank_of = [&](const std::string& src_relative) {
    if (rank.count(src_relative)) return rank.at(src_relative);
    const size_t slash = src_relative.rfind('/');
    const std::string dir = src_relative.substr(0, slash);
    return rank.count(dir) ? rank.at(dir) : -1;
  };
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  int files = 0;
  for (const std::string& file : SourceFiles(root, "src/timing")) {
    const int from = rank_of(file.substr(4));
    if (from < 0) {
      violations.push_back(file + ": a folder of timing/ with no rank here");
      continue;
    }
    ++files;
    for (const Include& inc : Includes(root, file)) {
      if (!inc.quoted || Folder(inc.target) != "timing") continue;
      const int to = rank_of(inc.target);
      if (to > from) {
        violations.push_back(Where(inc) + ": " + file.substr(4) + " may not include a higher part of timing/");
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
  EXPECT_GT(files, 20);
}

TEST(Architecture, TheEditorsFoldersIncludeDownwardsOnly) {
  // ui/'s parts, lowest first (docs/architecture.md): the GL-free state, then
  // GL drawing and the platform (which do not include each other), the
  // viewport, the panels, the app that ties them, the scripts that drive it,
  // and main.cpp. The state sees no ImGui and no GL: it is built and tested
  // without them.
  const std::map<std::string, int> rank = {{"state", 0},  {"render", 1}, {"platform", 1}, {"viewport", 2},
                                           {"panels", 3}, {"app", 4},    {"script", 5},   {"main.cpp", 6}};
  const std::string root = testing::SourcePath("");
  static const std::regex gui(R"(^(imgui|GL/|GLFW/|osmesa|GL\.h))");
  std::vector<std::string> violations;
  int files = 0;
  for (const std::string& file : SourceFiles(root, "ui")) {
    const std::string part = Folder(file.substr(3));
    if (!rank.count(part)) {
      violations.push_back(file + ": a part of ui/ with no rank here");
      continue;
    }
    ++files;
    const int from = rank.at(part);
    for (const Include& inc : Includes(root, file)) {
      if (part == "state" && std::regex_search(inc.target, gui)) {
        violations.push_back(Where(inc) + ": ui/state/ is built without ImGui and GL");
      }
      if (!inc.quoted || !fs::exists(fs::path(root) / "ui" / inc.target)) continue;
      const std::string to_part = Folder(inc.target);
      const int to = rank.count(to_part) ? rank.at(to_part) : 99;
      if (to > from || (to == from && to_part != part)) {
        violations.push_back(Where(inc) + ": ui/" + part + "/ may not include ui/" + to_part + "/");
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
  EXPECT_GT(files, 40);
}

TEST(Architecture, TheEditorIncludesNothingAboveTheCore) {
  // ui/ sits above solve, io and plot: it may include any core folder but the CLI's.
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  for (const std::string& file : SourceFiles(root, "ui")) {
    for (const Include& inc : Includes(root, file)) {
      if (!inc.quoted) continue;
      const bool in_src = fs::exists(fs::path(root) / "src" / inc.target);
      if (in_src && Folder(inc.target) == "cli") violations.push_back(Where(inc) + ": the editor may not include the CLI");
      if (inc.target.rfind("paper/", 0) == 0) violations.push_back(Where(inc) + ": the editor may not include bench/");
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

TEST(Architecture, TheBenchmarksIncludeTheCoreAndTheirOwnFolderOnly) {
  // bench/ measures the core (and keeps the independent references the
  // tests check against, bench/reference/): it includes src/ and bench/,
  // never the tests' support or the editor.
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  for (const std::string& file : SourceFiles(root, "bench")) {
    for (const Include& inc : Includes(root, file)) {
      if (!inc.quoted) continue;
      const bool in_src = fs::exists(fs::path(root) / "src" / inc.target);
      const bool in_bench = fs::exists(fs::path(root) / "bench" / inc.target) ||
                            fs::exists((fs::path(root) / file).parent_path() / inc.target);
      if (!in_src && !in_bench) violations.push_back(Where(inc) + " is neither under src/ nor under bench/");
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

TEST(Architecture, OurHeadersAreIncludedWithQuotes) {
  // An angle-bracket include of one of our headers would pass the layer
  // checks above unseen (they read quoted includes).
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  for (const std::string folder : {"src", "ui", "bench", "tests"}) {
    for (const std::string& file : SourceFiles(root, folder)) {
      for (const Include& inc : Includes(root, file)) {
        if (inc.quoted) continue;
        for (const char* ours : {"src", "ui", "bench", "tests"}) {
          if (fs::exists(fs::path(root) / ours / inc.target)) {
            violations.push_back(inc.file + ":" + std::to_string(inc.line) + ": <" + inc.target + "> is ours (" +
                                 ours + "/): include it with quotes");
            break;
          }
        }
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

TEST(Architecture, ThirdPartyLibrariesAreSeenOnlyByTheirAdapters) {
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  std::vector<std::string> files = SourceFiles(root, "src");
  const std::vector<std::string> ui = SourceFiles(root, "ui");
  files.insert(files.end(), ui.begin(), ui.end());
  for (const std::string& file : files) {
    for (const Include& inc : Includes(root, file)) {
      if (inc.quoted) continue;
      for (const Adapter& a : Adapters()) {
        if (!std::regex_search(inc.target, a.header)) continue;
        const bool allowed = std::any_of(a.allowed.begin(), a.allowed.end(),
                                         [&](const std::string& prefix) { return file.rfind(prefix, 0) == 0; });
        if (!allowed) violations.push_back(inc.file + ":" + std::to_string(inc.line) + ": <" + inc.target + "> belongs behind its adapter");
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

// ---------------------------------------------------------------------------
// Sizes: files and functions.

constexpr int kMaxFileLines = 600;
constexpr int kMaxFunctionLines = 120;

// Source text with comments, string and character literals blanked (newlines kept).
std::string Code(const std::string& text) {
  std::string out = text;
  size_t i = 0;
  const auto blank = [&](size_t from, size_t to) {
    for (size_t k = from; k < to && k < out.size(); ++k) {
      if (out[k] != '\n') out[k] = ' ';
    }
  };
  while (i < text.size()) {
    if (text[i] == '#' && (i == 0 || text[i - 1] == '\n')) {
      // A preprocessor line (with its continuations).
      size_t end = i;
      while (end < text.size() && !(text[end] == '\n' && text[end - 1] != '\\')) ++end;
      blank(i, end);
      i = end;
    } else if (text.compare(i, 2, "//") == 0) {
      const size_t end = text.find('\n', i);
      blank(i, end == std::string::npos ? text.size() : end);
      i = end == std::string::npos ? text.size() : end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      blank(i, end == std::string::npos ? text.size() : end + 2);
      i = end == std::string::npos ? text.size() : end + 2;
    } else if (text.compare(i, 2, "R\"") == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])))) {
      const size_t open = text.find('(', i);
      const std::string delimiter = ")" + text.substr(i + 2, open - i - 2) + "\"";
      const size_t end = text.find(delimiter, open);
      blank(i, end == std::string::npos ? text.size() : end + delimiter.size());
      i = end == std::string::npos ? text.size() : end + delimiter.size();
    } else if (text[i] == '"' || (text[i] == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(text[i - 1]))))) {
      const char quote = text[i];
      size_t k = i + 1;
      while (k < text.size() && text[k] != quote && text[k] != '\n') k += text[k] == '\\' ? 2 : 1;
      blank(i, k + 1);
      i = k + 1;
    } else {
      ++i;
    }
  }
  return out;
}

struct FunctionSpan {
  int first_line = 0, last_line = 0;
  std::string signature;
};

// Function bodies: braces opened at namespace or class scope after a
// parenthesized parameter list (not an initializer `= {`, not a type).
std::vector<FunctionSpan> Functions(const std::string& text) {
  const std::string code = Code(text);
  enum class Scope { kDefinitions, kFunction, kOther };
  std::vector<Scope> scopes;
  std::vector<FunctionSpan> out;
  std::vector<FunctionSpan> open;
  std::string pending;  // text since the last ; { or } at definition scope
  int line = 1;
  const auto at_definitions = [&] { return scopes.empty() || scopes.back() == Scope::kDefinitions; };
  for (size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '\n') ++line;
    if (!at_definitions()) {
      if (c == '{') scopes.push_back(Scope::kOther);
      if (c == '}') {
        if (!scopes.empty() && scopes.back() == Scope::kFunction && !open.empty()) {
          open.back().last_line = line;
          out.push_back(open.back());
          open.pop_back();
        }
        scopes.pop_back();
      }
      continue;
    }
    if (c == ';') {
      pending.clear();
    } else if (c == '}') {
      if (!scopes.empty()) scopes.pop_back();
      pending.clear();
    } else if (c == '{') {
      static const std::regex type_head(R"(^\s*(template\s*<.*>\s*)?(class|struct|union|enum|namespace|extern)\b)");
      static const std::regex init_list_brace(R"(\)\s*(const\s*)?(noexcept\s*)?:.*[\w>]\s*$)");
      static const std::regex access(R"(\b(public|private|protected)\s*:)");
      pending = std::regex_replace(pending, access, " ");
      const bool is_type = std::regex_search(pending, type_head);
      const size_t eq = pending.find('=');
      const bool initializer = eq != std::string::npos && pending.find('(') > eq &&
                               pending.compare(eq, 2, "==") != 0 && pending.find("operator") == std::string::npos;
      if (!is_type && std::regex_search(pending, init_list_brace)) {
        // A member's brace initializer in a constructor's list: skip it.
        int depth = 1;
        for (++i; i < code.size() && depth > 0; ++i) {
          if (code[i] == '\n') ++line;
          depth += code[i] == '{' ? 1 : code[i] == '}' ? -1 : 0;
        }
        --i;
        pending += " init ";
        continue;
      }
      if (!is_type && !initializer && pending.find(')') != std::string::npos) {
        scopes.push_back(Scope::kFunction);
        std::string sig = std::regex_replace(pending, std::regex(R"(\s+)"), " ");
        open.push_back(FunctionSpan{line, line, sig.substr(0, 120)});
      } else {
        scopes.push_back(is_type ? Scope::kDefinitions : Scope::kOther);
      }
      pending.clear();
    } else {
      pending += c;
    }
  }
  return out;
}

TEST(Architecture, FunctionScannerFindsBodies) {
  const std::string sample =
      "namespace a {\n"
      "struct S {\n"
      "  int f() const { return 1; }\n"
      "  S() : x_{2}, y_(3) {\n"
      "    x_ = 4;\n"
      "  }\n"
      "  int x_ = 0, y_{0};\n"
      "};\n"
      "static const int kTable[] = {1, 2};\n"
      "void g(int x) {\n"
      "  auto l = [](int y) { return y; };\n"
      "  const char* s = \"}{\";\n"
      "}\n"
      "}  // namespace a\n";
  const auto functions = Functions(sample);
  ASSERT_EQ(functions.size(), 3u);
  EXPECT_EQ(functions[0].first_line, 3);
  EXPECT_EQ(functions[1].first_line, 4);
  EXPECT_EQ(functions[1].last_line, 6);
  EXPECT_EQ(functions[2].first_line, 10);
  EXPECT_EQ(functions[2].last_line, 13);
}

// docs/architecture.md states these figures between two markers; the
// size test below rewrites them there when they changed (so the figures a
// reader sees are those of the last test run, committed with the change).
void RefreshDocumentedSizes(const std::string& root, int files, int longest_file, const std::string& file_where,
                            int functions, int longest_function, const std::string& function_where) {
  const std::string begin = "<!-- sizes: written by tests/architecture/architecture_test.cpp -->\n";
  const std::string end = "<!-- /sizes -->";
  const fs::path doc = fs::path(root) / "docs" / "architecture.md";
  std::ifstream in(doc);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t b = text.find(begin), e = text.find(end);
  ASSERT_TRUE(b != std::string::npos && e != std::string::npos && e > b)
      << doc.string() << " has lost its size markers (" << begin.substr(0, begin.size() - 1) << " ... " << end << ")";
  const std::string figures = std::to_string(files) + " files under `src/`, `ui/` and `bench/`, the longest " +
                              std::to_string(longest_file) + " lines (`" + file_where + "`); " +
                              std::to_string(functions) + " functions, the longest " +
                              std::to_string(longest_function) + " lines (`" + function_where + "`).\n";
  const std::string updated = text.substr(0, b + begin.size()) + figures + text.substr(e);
  if (updated == text) return;
  const fs::path tmp = doc.string() + ".sizes.tmp";
  std::ofstream(tmp) << updated;
  std::error_code ec;
  fs::rename(tmp, doc, ec);
  std::printf("%s: the size figures were refreshed%s\n", doc.string().c_str(), ec ? " (failed: read-only?)" : "");
}

TEST(Architecture, NoFileOrFunctionIsTooLong) {
  const std::string root = testing::SourcePath("");
  std::vector<std::string> violations;
  int files = 0, functions = 0, longest_function = 0, longest_file = 0;
  std::string longest_function_where, longest_file_where;
  for (const std::string folder : {"src", "ui", "bench"}) {
    for (const std::string& file : SourceFiles(root, folder)) {
      std::ifstream in(fs::path(root) / file);
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string text = ss.str();
      const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
      ++files;
      if (lines > longest_file) {
        longest_file = lines;
        longest_file_where = file;
      }
      if (lines > kMaxFileLines) violations.push_back(file + ": " + std::to_string(lines) + " lines");
      for (const FunctionSpan& f : Functions(text)) {
        ++functions;
        const int length = f.last_line - f.first_line + 1;
        if (length > longest_function) {
          longest_function = length;
          longest_function_where = file + ":" + std::to_string(f.first_line);
        }
        if (length > kMaxFunctionLines) {
          violations.push_back(file + ":" + std::to_string(f.first_line) + ": a function of " + std::to_string(length) +
                               " lines: " + f.signature);
        }
      }
    }
  }
  std::printf("architecture: %d files (longest %d lines, %s), %d functions (longest %d lines, %s)\n", files,
              longest_file, longest_file_where.c_str(), functions, longest_function, longest_function_where.c_str());
  RefreshDocumentedSizes(root, files, longest_file, longest_file_where, functions, longest_function,
                         longest_function_where);
  EXPECT_GT(functions, 500) << "the scanner should find the functions";
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

}  // namespace
}  // namespace sketchmimic
