// learn-habits on synthetic open floors (scripts/habit_open_floor.py, the
// calibration of docs/results.md "Destinations on open floors"): people
// crossing a room between exits, seen by a camera that covers part of it,
// with missed detections, lost tracks and position noise. The table states
// which exit spacings are recovered: every exit in view within 0.5 m of a
// learned destination and no learned destination farther than 0.5 m from
// one, from 2 m spacing up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/point2.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;

struct FloorResult {
  int learned = 0;
  double far_m = 0.0;   // the farthest learned destination from an exit in view
  double miss_m = 0.0;  // the farthest exit in view from a learned destination
  bool held() const { return far_m <= 0.5 && miss_m <= 0.5; }
};

class LearnHabitsFloorsCli : public test::CliFixture {
 protected:
  LearnHabitsFloorsCli() : CliFixture("learn_habits_floors_cli") {}

  // Writes the floor with scripts/habit_open_floor.py, simulates 200
  // walkers crossing it as the calibration does (seed 11, default noise),
  // learns it with the defaults, and pairs the destinations with the exits.
  FloorResult floor(int exits, double spacing_m) {
    const std::string dir = path("floor-" + std::to_string(exits) + "-" + std::to_string(spacing_m));
    const std::string script = test::source_dir() + "/scripts/habit_open_floor.py";
    std::ostringstream cmd;
    cmd << "python3 '" << script << "' --out '" << dir << "' --exits " << exits << " --spacing " << spacing_m;
    std::string view;
    if (FILE* p = popen(cmd.str().c_str(), "r")) {
      char buf[256];
      while (std::fgets(buf, sizeof buf, p) != nullptr) view += buf;
      EXPECT_EQ(pclose(p), 0) << cmd.str();
    }
    while (!view.empty() && (view.back() == '\n' || view.back() == '\r')) view.pop_back();
    EXPECT_FALSE(view.empty()) << cmd.str();
    const CliRun walks = run("simulate-walks '" + dir + "/scenario.yaml' -o '" + dir +
                             "/w.csv' --people 200 --visits 5 --seed 11 --hide-waits --view " + view +
                             " --missed-detections 0.1 --track-loss-per-s 0.01 -q");
    EXPECT_EQ(walks.exit_code, 0) << walks.err;
    const CliRun learned =
        run("learn-habits '" + dir + "/scenario.yaml' '" + dir + "/w.csv' -o '" + dir + "/l.yaml' --json -q");
    EXPECT_EQ(learned.exit_code, 0) << learned.err;
    std::vector<Point2> truth, found;
    std::ifstream t(dir + "/truth.txt");
    for (double x = 0.0, y = 0.0; t >> x >> y;) truth.push_back(Point2{x, y});
    if (learned.exit_code == 0) {
      const json j = json::parse(learned.out);
      for (const json& d : j["destinations"]) found.push_back(Point2{d["x"].get<double>(), d["y"].get<double>()});
    }
    const auto farthest = [](const std::vector<Point2>& from, const std::vector<Point2>& to) {
      double worst = from.empty() ? INFINITY : 0.0;
      for (Point2 p : from) {
        double best = INFINITY;
        for (Point2 q : to) best = std::min(best, distance_m(p, q));
        worst = std::max(worst, best);
      }
      return worst;
    };
    EXPECT_EQ(truth.size(), static_cast<std::size_t>(exits));
    return FloorResult{static_cast<int>(found.size()), farthest(found, truth), farthest(truth, found)};
  }
};

TEST_F(LearnHabitsFloorsCli, ExitsFromTwoMetresApartAreRecoveredWithinHalfAMetre) {
  const std::vector<double> spacings{1.5, 2.0, 3.0, 4.0, 6.0};
  const std::vector<int> exit_counts{3, 5, 7};
  std::ostringstream table;
  table << "| spacing |";
  for (int e : exit_counts) table << " " << e << " exits |";
  table << "\n";
  for (double s : spacings) {
    table << "| " << s << " m |";
    for (int e : exit_counts) {
      const FloorResult r = floor(e, s);
      char cell[96];
      std::snprintf(cell, sizeof cell, " %s %d learned, %.2f / %.2f m |", r.held() ? "yes" : "no", r.learned, r.far_m,
                    r.miss_m);
      table << cell;
      if (s >= 2.0) {
        EXPECT_TRUE(r.held()) << e << " exits, " << s << " m apart: " << r.learned << " learned, farthest " << r.far_m
                              << " / " << r.miss_m << " m";
      } else {
        // Closer exits may merge into one destination between them, no farther than 1 m from either.
        EXPECT_LE(r.miss_m, 1.0) << e << " exits, " << s << " m apart";
      }
    }
    table << "\n";
  }
  std::cout << "exits recovered within 0.5 m both ways (learned destinations, farthest learned / farthest exit):\n"
            << table.str();
}

}  // namespace
}  // namespace foresight
