// What the file-opening panels (Robot, Mimicked points, Files) ask of the
// editor beyond its state: loads on the library's thread, the file browser,
// and reading and writing files. App implements it.
#pragma once

#include <future>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/status.hpp"
#include "panels/file_browser.hpp"

namespace sketchmimic::ui {

class EditorActions {
 public:
  virtual ~EditorActions() = default;
  /// Loads on the library's thread; the newest load wins, its errors come as a message.
  virtual void LoadRobotInBackground(const std::string& urdf_path) = 0;
  virtual void LoadSceneInBackground(const std::string& path) = 0;
  /// What is loading now ("" for nothing).
  virtual std::string Loading() const = 0;
  /// The robots and example scenes the robot menu offers.
  virtual const std::vector<std::string>& robot_paths() const = 0;
  virtual const std::vector<std::string>& example_paths() const = 0;
  virtual FileBrowser& browser() = 0;
  virtual void FitView() = 0;
  virtual Status AddPoint(const std::string& link, const Eigen::Vector3d& offset) = 0;
  virtual Status ImportSketch(const std::string& path) = 0;
  virtual Status OpenBvh(const std::string& path) = 0;
  virtual Status SaveScene(const std::string& path) = 0;
  /// Samples the result shown and writes it on a thread of its own; the
  /// future says how it went (a refusal checked on the UI thread is ready at once).
  virtual std::shared_future<Status> StartExportTrajectory(const std::string& path, const std::string& format,
                                                           double rate_hz) = 0;
  virtual Status ExportPath(const std::string& path) = 0;
  /// Shows how an export ended (its refusal stays until the result or the document changes).
  virtual void ReportExport(const Status& status, const std::string& done) = 0;
  virtual void RequestScreenshot(const std::string& path) = 0;
  /// Records the shown result's playback, frame by frame at the timeline's
  /// frame rate, to an MP4 or GIF (the viewport, and the plots below it with
  /// `with_plots`); InvalidInput at once without a result. A message says
  /// when it is written; Escape cancels it.
  virtual Status StartVideo(const std::string& path, bool with_plots) = 0;
  /// The file browser for opening (or saving) a scene.
  virtual void BrowseScene(bool save) = 0;
};

}  // namespace sketchmimic::ui
