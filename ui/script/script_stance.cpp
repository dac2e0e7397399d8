// Script commands for a standing robot (issue 29, item 5): the stance set as
// the Collisions panel sets it, and what the balance views show.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/app.hpp"
#include "core/text.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

// stance LINK,LINK... [no-balance] | stance off: the links the robot stands
// on (undoable); "no-balance" turns the balance rows off (the panel's
// "balance rows").
bool ScriptPlayer::CmdStance(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string links, rows;
  if (!(in >> links)) return Fail(c, "stance needs LINK,LINK... [no-balance] or off"), true;
  in >> rows;
  if (!rows.empty() && rows != "no-balance") return Fail(c, "stance takes no-balance after its links"), true;
  CollisionSettings collision = app.document().collision;
  collision.stance.balance = rows.empty();
  collision.stance.links.clear();
  std::istringstream names(links == "off" ? "" : links);
  for (std::string name; std::getline(names, name, ',');) {
    if (!name.empty()) collision.stance.links.push_back(name);
  }
  app.SetCollision(collision);
  return true;
}

// expect_balance [kept|broken]: the shown result stands (its view has the
// support polygon and, at every plot sample, the centre of mass and the ZMP
// with their margins); "kept": the ZMP stays inside the shrunk polygon and
// the balance ratio within 1 (0.1 % over the certificate's tolerance is
// allowed the 100 Hz samples); "broken": somewhere it does not, and the
// result says it is not feasible. Prints the
// margins' minima and the ratio's maximum.
bool ScriptPlayer::CmdExpectBalance(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string want;
  in >> want;
  if (!want.empty() && want != "kept" && want != "broken") return Fail(c, "expect_balance takes kept or broken"), true;
  const ResultView* view = app.state().view();
  if (!view) return Fail(c, "expect_balance: there is no result"), true;
  if (!view->stance) return Fail(c, "expect_balance: the shown result does not stand"), true;
  const size_t n = view->t.size();
  if (view->com.size() != n || view->zmp.size() != n || view->zmp_margin_mm.size() != n ||
      view->com_margin_mm.size() != n || view->balance_ratio.size() != n || n < 2) {
    return Fail(c, "expect_balance: the balance traces do not cover the plot samples"), true;
  }
  float zmp = INFINITY, com = INFINITY, ratio = 0.0f;
  for (size_t k = 0; k < n; ++k) {
    zmp = std::isfinite(view->zmp_margin_mm[k]) ? std::min(zmp, view->zmp_margin_mm[k]) : -INFINITY;
    com = std::min(com, view->com_margin_mm[k]);
    ratio = std::max(ratio, view->balance_ratio[k]);
  }
  std::printf("balance: %zu samples, ZMP at least %.1f mm inside the margin, resting COM %.1f mm, ratio at most %.4f, "
              "polygon %zu vertices\n",
              n, zmp, com, ratio, view->stance->polygon.size());
  const bool kept = zmp >= -0.1f && ratio <= 1.001f;
  if (want == "kept" && !kept) Fail(c, "the balance is broken (ratio " + FormatNumber(ratio) + ")");
  if (want == "broken" && kept) Fail(c, "the balance is kept");
  if (want == "broken" && view->result.metrics.feasible) Fail(c, "the balance is broken but the result says feasible");
  return true;
}

}  // namespace sketchmimic::ui
