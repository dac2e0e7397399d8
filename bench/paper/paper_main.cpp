// sketchmimic-paper: the paper's experiments as a program of their own
// (scripts/paper-results runs it to regenerate docs/results.md).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "paper/paper.hpp"

namespace {

std::string DefaultEditor() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (self.parent_path() / "sketchmimic-editor").string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sketchmimic;
  using namespace sketchmimic::paper;
  CLI::App app{"sketchmimic-paper: rerun the paper's experiments and write docs/results.md with figures"};
  PaperArgs a;
  app.add_option("--root", a.root, "Repository root (robots/, assets/)")->capture_default_str();
  app.add_option("--out-dir", a.out_dir, "Where results.md and results/*.png go (default: ROOT/docs)");
  app.add_option("--scenes-dir", a.scenes_dir, "Also write the example scenes here (e.g. ROOT/assets/scenes)");
  app.add_option("--editor", a.editor, "Editor binary for scene renders (default: next to this binary)");
  app.add_option("--budget", a.budget, "Seconds per coupled / iterative-decoupled solve")->capture_default_str();
  app.add_option("--keep-trajectories", a.keep_trajectories, "Keep the checked 1 kHz trajectory CSVs in this folder");
  app.add_flag("--quick", a.quick, "Short baseline budgets (2 s) for a smoke run; needs --out-dir");
  app.add_flag("--no-render", a.no_render, "Skip the editor renders of the scenes");
  app.add_flag("--only-standing", a.only_standing, "Write docs/standing.md and its figure alone (the standing G1)");
  app.add_flag("--only-tracking", a.only_tracking,
               "Only replay the scenes in MuJoCo and rewrite that section of an existing results.md");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "sketchmimic-paper: " << e.what() << " (see --help)\n";
    return kExitBadInput;
  }
  if (a.quick) {
    if (a.out_dir.empty()) {
      return ReportError(InvalidInput("--quick needs --out-dir (it would overwrite the published results)"));
    }
    a.budget = std::min(a.budget, 2.0);
  }
  if (!(a.budget > 0)) return ReportError(InvalidInput("--budget must be positive"));
  if (a.editor.empty()) a.editor = DefaultEditor();
  if (a.only_standing) {
    const Status s = WriteStandingPage(a.root, a.out_dir.empty() ? a.root + "/docs" : a.out_dir);
    return s.ok() ? kExitOk : ReportError(s);
  }
  return a.only_tracking ? Paper(a).RunTrackingOnly() : Paper(a).Run();
}
