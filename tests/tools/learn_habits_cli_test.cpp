// `foresight learn-habits`: the round trip (walks made by our own walker on a
// find1 scenario with known habits, learned back), the scenario it writes
// compiling unchanged, the shipped THÖR recording, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "foresight/preprocess/compile_map.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;

std::string habits_fixture() { return test::fixtures_dir() + "/habits/find1_habits.yaml"; }

const CompiledMap& truth_map() {
  static const CompiledMap map = [] {
    NullProgress quiet;
    return compile_file(habits_fixture(), CompileOptions{}, quiet);
  }();
  return map;
}

// Distance from p to the polyline.
double distance_to_polyline(Point2 p, const std::vector<Point2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 a = line[i], b = line[i + 1];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance_m(p, Point2{a.x_m + t * dx, a.y_m + t * dy}));
  }
  return best;
}

// Mean distance of `truth`'s points, resampled every 0.25 m, to `learned`.
double mean_deviation_m(const std::vector<Point2>& truth, const std::vector<Point2>& learned) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i + 1 < truth.size(); ++i) {
    const double len = distance_m(truth[i], truth[i + 1]);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.25)));
    for (int s = 0; s < steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      sum += distance_to_polyline(Point2{truth[i].x_m + f * (truth[i + 1].x_m - truth[i].x_m),
                                         truth[i].y_m + f * (truth[i + 1].y_m - truth[i].y_m)},
                                  learned);
      ++n;
    }
  }
  return n == 0 ? 0.0 : sum / n;
}

struct PathRecovery {
  int checked = 0, recovered = 0;
  double mean_deviation_m = 0.0;  // over the checked paths, of the closest learned path
};

// Every true typical path the walkers took at least 8 times (expected: the
// pair's walks times the path's weight share) has a learned path of its pair
// within 0.75 m on average (half a node spacing).
PathRecovery path_recovery(const CompiledMap& map, const std::string& learned_yaml, const json& j,
                           const std::vector<std::size_t>& learned_of) {
  NullProgress quiet;
  const CompiledMap learned = compile_file(learned_yaml, CompileOptions{}, quiet);
  PathRecovery out;
  EXPECT_EQ(learned.destinations.size(), map.destinations.size());
  double sum = 0.0;
  for (const TypicalPath& truth : map.person.paths) {
    double pair_weight = 0.0;
    for (std::size_t k : map.person.paths_between(truth.from, truth.to)) pair_weight += map.person.paths[k].weight;
    const std::size_t from = learned_of[static_cast<std::size_t>(truth.from)];
    const std::size_t to = learned_of[static_cast<std::size_t>(truth.to)];
    const int pair_walks = j["walk_counts"][from][to].get<int>();
    if (pair_walks * truth.weight / pair_weight < 8.0) continue;
    ++out.checked;
    double best = 1e9;
    for (const TypicalPath& p : learned.person.paths) {
      if (static_cast<std::size_t>(p.from) == from && static_cast<std::size_t>(p.to) == to) {
        best = std::min(best, mean_deviation_m(truth.points, p.points));
      }
    }
    if (best <= 0.75) ++out.recovered;
    sum += std::min(best, 10.0);
  }
  out.mean_deviation_m = out.checked == 0 ? 0.0 : sum / out.checked;
  return out;
}

// The rows of a simulate-walks CSV by "t,p<k>" (the walker without its
// return suffix): "x,y".
std::map<std::string, std::string> rows_by_time_and_walker(const std::string& csv) {
  std::map<std::string, std::string> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const std::string id = line.substr(a + 1, b - a - 1);
    out[line.substr(0, a) + "," + id.substr(0, id.find('.'))] = line.substr(b + 1);
  }
  return out;
}

class LearnHabitsCli : public test::CliFixture {
 protected:
  LearnHabitsCli() : CliFixture("learn_habits_cli") {}
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  std::string read(const std::string& name) const {
    std::ifstream in(path(name));
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
};

// The round trip. Tolerances: destinations within 1 m (the issue's); each
// row's total-variation distance to the true row <= 0.12 with ~100 walks
// per row (the sampling error of a 5-way multinomial at n = 100 is about
// 0.07 on average); every true typical path the walkers took at least 8
// times is recovered: a learned path of its pair lies within 0.75 m of it
// on average (half a node spacing).
TEST_F(LearnHabitsCli, RoundTripRecoversDestinationsTransitionsAndPaths) {
  const CompiledMap& map = truth_map();
  // 400 walkers of the known model, 5 legs each (`foresight simulate-walks`:
  // an AR(1) drift of stationary sigma 0.34 m per axis plus 0.1 m noise).
  const CliRun walks =
      run("simulate-walks '" + habits_fixture() + "' -o " + file("walks.csv") + " --people 400 --visits 5 --seed 7 -q");
  ASSERT_EQ(walks.exit_code, 0) << walks.err;
  const CliRun r = run("learn-habits '" + habits_fixture() + "' " + file("walks.csv") + " -o " + file("learned.yaml") +
                       " --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);

  // Destinations: each true one within 1 m of exactly one learned one.
  const std::size_t d = map.destinations.size();
  double worst_destination_m = 0.0, worst_tv = 0.0;
  ASSERT_EQ(j.at("destinations").size(), d) << j.at("destinations").dump();
  std::vector<std::size_t> learned_of(d);
  for (std::size_t t = 0; t < d; ++t) {
    const Point2 truth = map.nodes[map.destinations[t].node.index()].position;
    double best = 1e9;
    for (std::size_t l = 0; l < d; ++l) {
      const Point2 p{j["destinations"][l]["x"].get<double>(), j["destinations"][l]["y"].get<double>()};
      if (distance_m(truth, p) < best) {
        best = distance_m(truth, p);
        learned_of[t] = l;
      }
    }
    EXPECT_LE(best, 1.0) << map.destinations[t].name;
    worst_destination_m = std::max(worst_destination_m, best);
  }
  std::vector<std::size_t> sorted = learned_of;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_TRUE(std::unique(sorted.begin(), sorted.end()) == sorted.end()) << "two true destinations share a learned one";

  // Transitions: total variation per row of the smoothed counts (what was
  // learned of the walkers' habits). These habits do not change over time,
  // so auto keeps the counted prior and the scenario gets the counts.
  EXPECT_EQ(j["transitions_form"], "counted") << j["prior_check"].dump();
  EXPECT_EQ(j["transition"], j["transition_counted"]);
  for (std::size_t a = 0; a < d; ++a) {
    double tv = 0.0;
    for (std::size_t b = 0; b < d; ++b) {
      tv += std::abs(map.person.transition[a][b] - j["transition_counted"][learned_of[a]][learned_of[b]].get<double>());
    }
    worst_tv = std::max(worst_tv, tv / 2.0);
    EXPECT_LE(tv / 2.0, 0.12) << "row " << map.destinations[a].name << " counts "
                              << j["walk_counts"][learned_of[a]].dump() << " map "
                              << testing::PrintToString(learned_of);
  }

  // Typical paths, from the written scenario compiled unchanged (nearest-node
  // matching, the default); the same walks matched by Viterbi for comparison
  // (the default is the matcher that lies closer here).
  const PathRecovery nearest = path_recovery(map, path("learned.yaml"), j, learned_of);
  const CliRun viterbi_run = run("learn-habits '" + habits_fixture() + "' " + file("walks.csv") + " -o " +
                                 file("viterbi.yaml") + " --map-matching viterbi --json -q");
  ASSERT_EQ(viterbi_run.exit_code, 0) << viterbi_run.err;
  const PathRecovery viterbi = path_recovery(map, path("viterbi.yaml"), json::parse(viterbi_run.out), learned_of);
  EXPECT_GE(nearest.checked, 20);
  EXPECT_EQ(nearest.recovered, nearest.checked);
  EXPECT_EQ(viterbi.recovered, viterbi.checked);
  EXPECT_LE(nearest.mean_deviation_m, viterbi.mean_deviation_m);
  std::cout << "round trip: " << j["walks"] << " walks, worst destination " << worst_destination_m
            << " m, worst row TV " << worst_tv << ", typical paths recovered " << nearest.recovered << " / "
            << nearest.checked << " (mean deviation " << nearest.mean_deviation_m
            << " m; Viterbi: " << viterbi.recovered << " / " << viterbi.checked << ", " << viterbi.mean_deviation_m
            << " m), held-out log-likelihood " << j["prediction"]["learned_log_likelihood"] << " vs uniform "
            << j["prediction"]["uniform_log_likelihood"] << "\n";

  // Timing: speeds inside the walker's [0.5, 1.2] m/s (walks measured between
  // visit radii), waits inside [10, 60] s.
  ASSERT_TRUE(j["speed_mps"].is_array());
  EXPECT_GE(j["speed_mps"][0].get<double>(), 0.4);
  EXPECT_LE(j["speed_mps"][1].get<double>(), 1.3);
  ASSERT_TRUE(j["wait_s"].is_array());
  EXPECT_GE(j["wait_s"][0].get<double>(), 8.0);
  EXPECT_LE(j["wait_s"][1].get<double>(), 62.0);
  // Held-out prediction beats the uniform guess on habits that are not uniform.
  EXPECT_GT(j["prediction"]["learned_log_likelihood"].get<double>(),
            j["prediction"]["uniform_log_likelihood"].get<double>());
}

// simulate-walks: the same seed gives the same file, another seed other walks;
// one track per walker, time in steps of dt; bad options name themselves.
TEST_F(LearnHabitsCli, SimulateWalksWritesSeededTracksOfTheModel) {
  const std::string base = "simulate-walks '" + habits_fixture() + "' --people 4 --visits 2 -q --json -o ";
  const CliRun a = run(base + file("a.csv") + " --seed 3");
  const CliRun b = run(base + file("b.csv") + " --seed 3");
  const CliRun c = run(base + file("c.csv") + " --seed 4");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(read("a.csv"), read("b.csv"));
  EXPECT_NE(read("a.csv"), read("c.csv"));
  const json j = json::parse(a.out);
  EXPECT_EQ(j["people"].get<int>(), 4);
  std::istringstream lines(read("a.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,person_id,x,y");
  std::map<std::string, int> rows;
  int total = 0;
  while (std::getline(lines, line)) {
    ++rows[line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1)];
    ++total;
  }
  EXPECT_EQ(rows.size(), 4u);
  EXPECT_EQ(total, j["rows"].get<int>());
  // Two legs with waits of 10-60 s each: longer than one wait.
  EXPECT_GT(j["duration_s"].get<double>(), 10.0);
  // learn-habits reads it.
  const CliRun learned =
      run("learn-habits '" + habits_fixture() + "' " + file("a.csv") + " -o " + file("a.yaml") + " -q");
  EXPECT_NE(learned.exit_code, 1) << learned.err;
  expect_usage_error("simulate-walks '" + habits_fixture() + "' -o " + file("d.csv") + " --people 0 -q", "--people");
  expect_usage_error("simulate-walks '" + habits_fixture() + "' -q", "missing -o walks.csv");
  expect_usage_error("simulate-walks '" + file("missing.yaml") + "' -o " + file("d.csv") + " -q", "missing.yaml");
  EXPECT_FALSE(std::filesystem::exists(path("d.csv")));
}

// Track loss: the same walkers, with samples dropped in gaps and the pieces
// after a gap under new ids p<k>.<n>; seeded; 0 changes nothing.
TEST_F(LearnHabitsCli, SimulateWalksLosesTracksLikeATracker) {
  const std::string base = "simulate-walks '" + habits_fixture() + "' --people 6 --visits 3 --seed 5 -q --json -o ";
  const CliRun whole = run(base + file("whole.csv"));
  const CliRun zero = run(base + file("zero.csv") + " --track-loss-per-s 0");
  const CliRun lost = run(base + file("lost.csv") + " --track-loss-per-s 0.05 --track-gap-s 2,4");
  const CliRun again = run(base + file("again.csv") + " --track-loss-per-s 0.05 --track-gap-s 2,4");
  ASSERT_EQ(lost.exit_code, 0) << lost.err;
  EXPECT_EQ(read("whole.csv"), read("zero.csv"));
  EXPECT_EQ(read("lost.csv"), read("again.csv"));
  const json w = json::parse(whole.out), l = json::parse(lost.out);
  EXPECT_EQ(w["tracks"].get<int>(), 6);
  EXPECT_GT(l["tracks"].get<int>(), 6);
  EXPECT_LT(l["rows"].get<int>(), w["rows"].get<int>());
  // Every row of the lossy file is a row of the whole one (same time and
  // place), under the walker's id or one of its returns.
  const std::map<std::string, std::string> whole_rows = rows_by_time_and_walker(read("whole.csv"));
  std::string line;
  std::istringstream lossy(read("lost.csv"));
  std::getline(lossy, line);
  std::set<std::string> ids;
  int checked = 0;
  while (std::getline(lossy, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const std::string id = line.substr(a + 1, b - a - 1);
    ids.insert(id);
    const std::string walker = id.substr(0, id.find('.'));
    const auto it = whole_rows.find(line.substr(0, a) + "," + walker);
    ASSERT_NE(it, whole_rows.end()) << line;
    EXPECT_EQ(it->second, line.substr(b + 1));
    ++checked;
  }
  EXPECT_EQ(checked, l["rows"].get<int>());
  EXPECT_EQ(static_cast<int>(ids.size()), l["tracks"].get<int>());
  expect_usage_error("simulate-walks '" + habits_fixture() + "' -o " + file("e.csv") + " --track-gap-s 4,2 -q",
                     "--track-gap-s");
}

// What a camera watching part of the floor records. Every row is one of the
// walker's (same time and sample), and the same seed gives the same file.
// Hidden waits: every walk its own track, from the destination it leaves
// to the one it reaches. A view (x <= 20 of find1): no sample of a walker
// beyond it (the noise aside), and a walk that leaves it is cut. Missed
// detections: rows dropped, the tracks go on.
TEST_F(LearnHabitsCli, SimulateWalksSeesWhatACameraSees) {
  const std::string base = "simulate-walks '" + habits_fixture() + "' --people 8 --visits 3 --seed 5 -q --json -o ";
  const CliRun whole = run(base + file("whole.csv"));
  const CliRun hidden = run(base + file("hidden.csv") + " --hide-waits");
  const CliRun view = run(base + file("view.csv") + " --hide-waits --view -5,-5,20,30");
  const CliRun missed = run(base + file("missed.csv") + " --missed-detections 0.2");
  const CliRun again = run(base + file("again.csv") + " --missed-detections 0.2");
  for (const CliRun* r : {&whole, &hidden, &view, &missed}) ASSERT_EQ(r->exit_code, 0) << r->err;
  EXPECT_EQ(read("missed.csv"), read("again.csv"));
  const std::map<std::string, std::string> whole_rows = rows_by_time_and_walker(read("whole.csv"));
  const auto tracks_of = [&](const std::string& name) {
    std::map<std::string, std::vector<Point2>> tracks;
    std::istringstream in(read(name));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
      const std::string id = line.substr(a + 1, b - a - 1);
      const auto it = whole_rows.find(line.substr(0, a) + "," + id.substr(0, id.find('.')));
      EXPECT_TRUE(it != whole_rows.end() && it->second == line.substr(b + 1)) << name << ": " << line;
      tracks[id].push_back(Point2{std::stod(line.substr(b + 1, c - b - 1)), std::stod(line.substr(c + 1))});
    }
    return tracks;
  };
  const CompiledMap& map = truth_map();
  const auto near_destination = [&](Point2 p) {
    for (const Destination& d : map.destinations) {
      if (distance_m(p, map.nodes[d.node.index()].position) < 1.5) return true;
    }
    return false;
  };
  const auto walks = tracks_of("hidden.csv");
  EXPECT_EQ(walks.size(), 8u * 3u);  // one track per walk
  for (const auto& [id, points] : walks) {
    EXPECT_TRUE(near_destination(points.front())) << id;
    EXPECT_TRUE(near_destination(points.back())) << id;
  }
  const auto seen = tracks_of("view.csv");
  int cut = 0;  // tracks that end or start where a walk crosses the view's edge, at no destination
  for (const auto& [id, points] : seen) {
    for (Point2 p : points) EXPECT_LT(p.x_m, 21.5) << id;  // the walker within the view, the sample within the noise
    for (Point2 end : {points.front(), points.back()}) cut += end.x_m > 18.0 && !near_destination(end) ? 1 : 0;
  }
  EXPECT_GT(cut, 0);
  const json w = json::parse(whole.out), m = json::parse(missed.out);
  EXPECT_EQ(m["tracks"].get<int>(), 8);
  EXPECT_GT(m["rows"].get<double>(), 0.7 * w["rows"].get<double>());
  EXPECT_LT(m["rows"].get<double>(), 0.9 * w["rows"].get<double>());
  EXPECT_EQ(static_cast<std::size_t>(m["rows"].get<int>()), [&] {
    std::size_t n = 0;
    for (const auto& [id, points] : tracks_of("missed.csv")) n += points.size();
    return n;
  }());
  expect_usage_error("simulate-walks '" + habits_fixture() + "' -o " + file("e.csv") + " --view 5,5,1,1 -q", "--view");
  expect_usage_error("simulate-walks '" + habits_fixture() + "' -o " + file("e.csv") + " --missed-detections 1 -q",
                     "--missed-detections");
  EXPECT_FALSE(std::filesystem::exists(path("e.csv")));
}

// Fragments of walks a tracker lost pile up along the paths as the walks
// do: with a fixed core count of 3 (--core-share 0) DBSCAN chains the
// floor's destinations together (its clusters as they are, --clustering
// dbscan); the default core share keeps them apart.
TEST_F(LearnHabitsCli, LostTracksDoNotChainDestinations) {
  const CliRun walks = run("simulate-walks '" + habits_fixture() + "' -o " + file("lossy.csv") +
                           " --people 100 --visits 5 --seed 9 --track-loss-per-s 0.03 -q");
  ASSERT_EQ(walks.exit_code, 0) << walks.err;
  const std::string learn = "learn-habits '" + habits_fixture() + "' " + file("lossy.csv") + " --json -q -o ";
  const CliRun fixed = run(learn + file("fixed.yaml") + " --core-share 0 --clustering dbscan");
  const CliRun scaled = run(learn + file("scaled.yaml"));
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  ASSERT_EQ(scaled.exit_code, 0) << scaled.err;
  const json f = json::parse(fixed.out), d = json::parse(scaled.out);
  const CompiledMap& map = truth_map();
  EXPECT_LT(f["destinations"].size(), map.destinations.size()) << f["destinations"].dump();
  ASSERT_EQ(d["destinations"].size(), map.destinations.size()) << d["destinations"].dump();
  EXPECT_GT(d["core_count"].get<int>(), 3);
  for (const Destination& t : map.destinations) {
    const Point2 truth = map.nodes[t.node.index()].position;
    double best = 1e9;
    for (const json& l : d["destinations"])
      best = std::min(best, distance_m(truth, Point2{l["x"].get<double>(), l["y"].get<double>()}));
    EXPECT_LE(best, 1.0) << t.name;
  }
}

TEST_F(LearnHabitsCli, BadInputGetsOneLineAndExitCode2) {
  write("bad.csv", "t,person_id,x,y\n0,a,1,2\n1,a,oops,2\n");
  expect_usage_error("learn-habits '" + habits_fixture() + "' " + file("bad.csv") + " -o " + file("out.yaml") + " -q",
                     "bad.csv: row 3: x: 'oops' is not a number");
  EXPECT_FALSE(std::filesystem::exists(path("out.yaml")));
  write("far.csv", "t,person_id,x,y\n0,a,500,500\n1,a,501,500\n");
  expect_usage_error("learn-habits '" + habits_fixture() + "' " + file("far.csv") + " -o " + file("out.yaml") + " -q",
                     "is the recording in the map's frame?");
  expect_usage_error("learn-habits '" + habits_fixture() + "' -o " + file("out.yaml") + " -q",
                     "missing trajectory CSV files");
  expect_usage_error(
      "learn-habits '" + habits_fixture() + "' " + file("missing.csv") + " -o " + file("out.yaml") + " -q",
      "missing.csv: cannot open the trajectory file");
  write("one.csv", "t,person_id,x,y\n0,a,4.5,2.5\n1,a,4.6,2.5\n");
  expect_usage_error("learn-habits '" + habits_fixture() + "' " + file("one.csv") + " -o " + file("out.yaml") + " -q",
                     "no destination found");
  expect_usage_error("learn-habits '" + habits_fixture() + "' " + file("one.csv") + " -o " + file("out.txt") + " -q",
                     "must end in .yaml");
}

// Censoring: people already walking when the file begins did not start
// there. Five tracks begin at t = 0 mid-corridor (14, 2.5), walk to the office
// and on to the copy room, waiting at each; a sixth, still waiting at the
// office when the file ends, ends cut too. Their first and last samples are
// no candidates, so the corridor is no destination; with --no-censor it is one.
TEST_F(LearnHabitsCli, TrackEndsCutByTheRecordingAreNoDestinations) {
  std::ostringstream csv;
  csv << "t,person_id,x,y\n";
  const auto leg = [&csv](const std::string& id, double& t_s, Point2 from, Point2 to) {
    const int steps = std::max(1, static_cast<int>(std::ceil(distance_m(from, to) / 0.4)));  // 1 m/s at 2.5 Hz
    for (int k = 0; k < steps; ++k, t_s += 0.4) {
      const double f = static_cast<double>(k) / steps;
      csv << t_s << "," << id << "," << from.x_m + f * (to.x_m - from.x_m) << "," << from.y_m + f * (to.y_m - from.y_m)
          << "\n";
    }
  };
  const auto wait = [&csv](const std::string& id, double& t_s, Point2 at, double for_s) {
    for (const double until = t_s + for_s; t_s < until; t_s += 0.4)
      csv << t_s << "," << id << "," << at.x_m << "," << at.y_m << "\n";
  };
  const Point2 corridor{14.0, 2.5}, office{4.5, 2.5}, copy{24.0, 2.5};
  for (int p = 0; p < 5; ++p) {
    const std::string id = "p" + std::to_string(p);
    double t = 0.0;
    leg(id, t, corridor, office);
    wait(id, t, office, 10.0 + p);
    leg(id, t, office, copy);
    wait(id, t, copy, 10.0);
  }
  double t = 100.0;
  wait("z", t, copy, 5.0);
  leg("z", t, copy, office);
  wait("z", t, office, 30.0);
  write("censored.csv", csv.str());
  const std::string learn = "learn-habits '" + habits_fixture() + "' " + file("censored.csv") + " --json -q -o ";
  const CliRun censored = run(learn + file("censored.yaml"));
  const CliRun uncensored = run(learn + file("uncensored.yaml") + " --no-censor");
  ASSERT_EQ(censored.exit_code, 0) << censored.err;
  ASSERT_EQ(uncensored.exit_code, 0) << uncensored.err;
  const auto nearest_m = [](const json& j, Point2 p) {
    double best = 1e9;
    for (const json& d : j["destinations"])
      best = std::min(best, distance_m(p, Point2{d["x"].get<double>(), d["y"].get<double>()}));
    return best;
  };
  const json c = json::parse(censored.out), u = json::parse(uncensored.out);
  EXPECT_EQ(c["censored_track_ends"].get<int>(), 6);  // five starts at t = 0, z's end at the file's end
  EXPECT_EQ(u["censored_track_ends"].get<int>(), 0);
  EXPECT_EQ(c["destinations"].size(), 2u) << c["destinations"].dump();
  EXPECT_GT(nearest_m(c, corridor), 2.0);
  EXPECT_LE(nearest_m(u, corridor), 1.0);
  for (const json* j : {&c, &u}) {
    EXPECT_LE(nearest_m(*j, office), 1.0);
    EXPECT_LE(nearest_m(*j, copy), 1.0);
  }
  EXPECT_EQ(c["walks"].get<int>(), 6);  // office -> copy five times, copy -> office once
}

// The shipped THÖR recording (real motion capture, data/thor_lab): the five
// goal stations, each within 1 m of the hand-written scenario's (read off by eye).
TEST_F(LearnHabitsCli, ThorRecordingGivesItsGoalStations) {
  const std::string dir = test::source_dir() + "/data/thor_lab";
  const CliRun r = run("learn-habits '" + dir + "/map.yaml' '" + dir + "/recording.csv' -o " + file("thor.yaml") +
                       " --json -q --plot " + file("thor.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["destinations"].size(), 5u) << j["destinations"].dump();
  EXPECT_EQ(j["unmatched_walks"].get<int>(), 0);
  EXPECT_EQ(j["samples_off_free_space"].get<int>(), 0);  // the recording's own layout
  NullProgress progress;
  const CompiledMap hand = compile_file(dir + "/scenario.yaml", CompileOptions{}, progress);
  for (const json& d : j["destinations"]) {
    const Point2 p{d["x"].get<double>(), d["y"].get<double>()};
    double best = 1e9;
    for (const Destination& h : hand.destinations)
      best = std::min(best, distance_m(p, hand.nodes[h.node.index()].position));
    EXPECT_LE(best, 1.0) << d.dump();
  }
  EXPECT_TRUE(std::filesystem::exists(path("thor.svg")));
  // auto decides by blocked cross-validation of the counted prior
  // (prior_check); balanced columns sum to 1 too; counted is the counts.
  ASSERT_TRUE(j["prior_check"].is_object()) << j.dump();
  EXPECT_EQ(j["prior_check"]["blocks"].get<int>(), 5);
  const std::string learn = "learn-habits '" + dir + "/map.yaml' '" + dir + "/recording.csv' --json -q -o ";
  const CliRun balanced_run = run(learn + file("thor-balanced.yaml") + " --transitions balanced");
  const CliRun counted_run = run(learn + file("thor-counted.yaml") + " --transitions counted");
  ASSERT_EQ(balanced_run.exit_code, 0) << balanced_run.err;
  ASSERT_EQ(counted_run.exit_code, 0) << counted_run.err;
  const json balanced = json::parse(balanced_run.out), counted = json::parse(counted_run.out);
  for (std::size_t b = 0; b < balanced["transition"].size(); ++b) {
    double column = 0.0;
    for (const json& row : balanced["transition"]) column += row[b].get<double>();
    EXPECT_NEAR(column, 1.0, 1e-3) << "column " << b;
  }
  EXPECT_NE(balanced["transition"], balanced["transition_counted"]);
  EXPECT_EQ(counted["transition"], counted["transition_counted"]);
  EXPECT_EQ(counted["transition_counted"], balanced["transition_counted"]);
  EXPECT_TRUE(counted["prior_check"].is_null());
  EXPECT_EQ(j["transition"], (j["transitions_form"] == "counted" ? counted : balanced)["transition"]);
  // The tracks before 180 s: their counted prior predicts their own later
  // blocks worse than a uniform one (THÖR's habits change), so auto balances.
  const CliRun early_run = run(learn + file("thor-early.yaml") + " --until-s 180");
  ASSERT_EQ(early_run.exit_code, 0) << early_run.err;
  const json early = json::parse(early_run.out);
  EXPECT_EQ(early["transitions_form"], "balanced");
  EXPECT_LT(early["prior_check"]["counted_log_likelihood"].get<double>(),
            early["prior_check"]["uniform_log_likelihood"].get<double>());
  expect_usage_error(learn + file("x.yaml") + " --transitions sorted",
                     "--transitions: 'sorted' must be auto, counted or balanced");
  const CompiledMap learned = compile_file(path("thor.yaml"), CompileOptions{}, progress);
  EXPECT_EQ(learned.destinations.size(), 5u);
  // find-bench and follow-train take the learned scenario unchanged.
  const CliRun find = run("find-bench " + file("thor.yaml") + " --runs 3 --seed 1 --json -q");
  EXPECT_EQ(find.exit_code, 0) << find.err;
  const CliRun train = run("follow-train " + file("thor.yaml") + " -o " + file("thor.fsq") + " --episodes 5 -q");
  EXPECT_EQ(train.exit_code, 0) << train.err;
}

// The THÖR lab turned by a yaw (nav2's origin yaw) and its recording turned
// with it: the learned destinations are the unturned ones turned, snapped to
// the same cells (docs/maps-and-scenarios.md, "Rotated maps").
TEST_F(LearnHabitsCli, RotatedMapLearnsTheTurnedDestinations) {
  const std::string dir = test::source_dir() + "/data/thor_lab";
  constexpr double kYaw = 0.7;
  const Point2 origin{-11.0, -10.0};  // map.yaml's origin corner
  const auto turned = [&](Point2 p) {
    const double dx = p.x_m - origin.x_m, dy = p.y_m - origin.y_m;
    return Point2{origin.x_m + std::cos(kYaw) * dx - std::sin(kYaw) * dy,
                  origin.y_m + std::sin(kYaw) * dx + std::cos(kYaw) * dy};
  };
  std::ofstream(path("map.yaml")) << "image: " << dir << "/map.pgm\nresolution: 0.05\norigin: [-11.0, -10.0, " << kYaw
                                  << "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  {
    std::ifstream in(dir + "/recording.csv");
    std::ofstream out(path("recording.csv"));
    std::string line;
    out.precision(17);
    while (std::getline(in, line)) {
      double t = 0, x = 0, y = 0, speed = 0, heading = 0;
      long long id = 0;
      if (std::sscanf(line.c_str(), "%lf,%lld,%lf,%lf,%lf,%lf", &t, &id, &x, &y, &speed, &heading) != 6) {
        out << line << "\n";  // a header or comment
        continue;
      }
      const Point2 p = turned({x, y});
      out << t << "," << id << "," << p.x_m << "," << p.y_m << "," << speed << "," << heading + kYaw << "\n";
    }
  }
  const CliRun flat =
      run("learn-habits '" + dir + "/map.yaml' '" + dir + "/recording.csv' -o " + file("flat.yaml") + " --json -q");
  const CliRun rotated = run("learn-habits " + file("map.yaml") + " " + file("recording.csv") + " -o " +
                             file("rotated.yaml") + " --json -q");
  ASSERT_EQ(flat.exit_code, 0) << flat.err;
  ASSERT_EQ(rotated.exit_code, 0) << rotated.err;
  const json f = json::parse(flat.out), r = json::parse(rotated.out);
  EXPECT_EQ(r["samples_off_free_space"], f["samples_off_free_space"]);
  ASSERT_EQ(r["destinations"].size(), f["destinations"].size());
  for (std::size_t i = 0; i < f["destinations"].size(); ++i) {
    const Point2 want = turned({f["destinations"][i]["x"].get<double>(), f["destinations"][i]["y"].get<double>()});
    const Point2 got{r["destinations"][i]["x"].get<double>(), r["destinations"][i]["y"].get<double>()};
    EXPECT_LT(distance_m(want, got), 2.5e-3) << "destination " << i << ": " << r["destinations"][i].dump() << " vs "
                                             << f["destinations"][i].dump() << " turned";
  }
  EXPECT_EQ(r["walks"], f["walks"]);
}

// The held-out layout (data/thor_lab/exp3: experiment 3, another layout of
// the lab; nothing was tuned on it). The learned destinations and the goal
// stations people used there (read by eye, scenario.yaml) pair up within 1 m
// both ways.
TEST_F(LearnHabitsCli, UnseenLayoutGivesItsGoalStations) {
  const std::string dir = test::source_dir() + "/data/thor_lab/exp3";
  const CliRun r = run("learn-habits '" + dir + "/scenario.yaml' '" + dir + "/recording.csv' -o " + file("exp3.yaml") +
                       " --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  NullProgress progress;
  const CompiledMap hand = compile_file(dir + "/scenario.yaml", CompileOptions{}, progress);
  ASSERT_EQ(hand.destinations.size(), 5u);
  std::vector<Point2> learned;
  for (const json& d : j["destinations"]) learned.push_back(Point2{d["x"].get<double>(), d["y"].get<double>()});
  EXPECT_EQ(learned.size(), 5u) << j["destinations"].dump();
  const auto nearest_m = [](Point2 p, const std::vector<Point2>& among) {
    double best = 1e9;
    for (const Point2& q : among) best = std::min(best, distance_m(p, q));
    return best;
  };
  std::vector<Point2> stations;
  for (const Destination& h : hand.destinations) stations.push_back(hand.nodes[h.node.index()].position);
  for (const Point2& p : learned) EXPECT_LE(nearest_m(p, stations), 1.0) << p.x_m << ", " << p.y_m;
  for (const Point2& s : stations) EXPECT_LE(nearest_m(s, learned), 1.0) << s.x_m << ", " << s.y_m;
  EXPECT_GT(j["censored_track_ends"].get<int>(), 0);
  EXPECT_EQ(j["unmatched_walks"].get<int>(), 0);
  // Experiment 1's map: a few samples of this layout fall in its obstacles.
  EXPECT_GT(j["samples_off_free_space"].get<int>(), 0);
  EXPECT_LT(j["samples_off_free_space"].get<int>(), 27);  // under 1 % of 2721
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

class ReplayCli : public test::CliFixture {
 protected:
  ReplayCli() : CliFixture("replay_cli") {}
  static std::string lab(const std::string& f) { return "'" + test::source_dir() + "/data/thor_lab/" + f + "'"; }
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
};

// find-bench --replay: the recorded person, the same at any thread count;
// --against tests another scenario on the same episodes.
TEST_F(ReplayCli, FindBenchReplaysTheRecordingAndComparesScenarios) {
  const std::string bench =
      "find-bench " + lab("scenario.yaml") + " --runs 12 --seed 3 --replay " + lab("recording.csv") + " --json -q";
  const CliRun one = run(bench + " --threads 1");
  const CliRun two = run(bench + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const json j = json::parse(one.out);
  EXPECT_EQ(j["replay"]["walks"].get<int>(), 79);  // 87 tracks, 8 of one sample
  EXPECT_EQ(j["replay"]["visits"].get<int>(), 4);
  // Another seed meets another recorded person.
  const CliRun other = run("find-bench " + lab("scenario.yaml") + " --runs 12 --seed 4 --replay " +
                           lab("recording.csv") + " --json -q --threads 2");
  EXPECT_NE(json::parse(other.out)["methods"], j["methods"]);
  // The scenario against itself: every difference is zero.
  const CliRun self = run(bench + " --against " + lab("scenario.yaml"));
  ASSERT_EQ(self.exit_code, 0) << self.err;
  const json against = json::parse(self.out)["against"]["methods"];  // kept: items() does not own its json
  for (const auto& [name, m] : against.items()) {
    EXPECT_EQ(m["mean_difference_s"].get<double>(), 0.0) << name;
  }
  // Split by time: only the late tracks.
  const CliRun late = run(bench + " --replay-from-s 180");
  ASSERT_EQ(late.exit_code, 0) << late.err;
  EXPECT_LT(json::parse(late.out)["replay"]["walks"].get<int>(), 79);
}

// Blocked cross-validation by time (scripts/reproduce-habits.sh): learn-habits
// --exclude-s keeps the tracks outside a window, find-bench --replay-from-s /
// --replay-until-s replays the window; the two sides partition the recording.
TEST_F(ReplayCli, ABlockOfTheRecordingIsLearnedWithoutAndReplayedAlone) {
  const std::string learn = "learn-habits " + lab("scenario.yaml") + " " + lab("recording.csv") + " --json -q -o ";
  const CliRun all = run(learn + file("all.yaml"));
  const CliRun before = run(learn + file("before.yaml") + " --until-s 100");
  const CliRun outside = run(learn + file("outside.yaml") + " --exclude-s 0,100");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  ASSERT_EQ(before.exit_code, 0) << before.err;
  ASSERT_EQ(outside.exit_code, 0) << outside.err;
  const int tracks_all = json::parse(all.out)["tracks"].get<int>();
  const int tracks_before = json::parse(before.out)["tracks"].get<int>();
  const int tracks_outside = json::parse(outside.out)["tracks"].get<int>();
  EXPECT_GT(tracks_before, 0);
  EXPECT_GT(tracks_outside, 0);
  EXPECT_EQ(tracks_before + tracks_outside, tracks_all);
  std::ifstream yaml(path("outside.yaml"));
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("(tracks not starting in [0.0 s, 100.0 s))"), std::string::npos) << text.substr(0, 300);

  const std::string bench = "find-bench " + lab("scenario.yaml") + " --runs 20 --seed 2 --replay " +
                            lab("recording.csv") + " --json -q --methods full";
  const CliRun early = run(bench + " --replay-from-s 0 --replay-until-s 100");
  const CliRun late = run(bench + " --replay-from-s 100");
  ASSERT_EQ(early.exit_code, 0) << early.err;
  ASSERT_EQ(late.exit_code, 0) << late.err;
  const json e = json::parse(early.out);
  EXPECT_EQ(e["replay"]["until_s"].get<double>(), 100.0);
  EXPECT_EQ(e["replay"]["walks"].get<int>() + json::parse(late.out)["replay"]["walks"].get<int>(), 79);

  // The clustered test: the scenario against itself starts every episode on
  // the same walk; against its uniform twin the episodes cluster on at most
  // as many walks as the block holds.
  const CliRun self = run(bench + " --replay-from-s 0 --replay-until-s 100 --against " + lab("scenario.yaml"));
  ASSERT_EQ(self.exit_code, 0) << self.err;
  const json by_walk = json::parse(self.out)["against"]["methods"]["full"]["by_start_walk"];
  EXPECT_EQ(by_walk["episodes_other_start_walk"].get<int>(), 0);
  EXPECT_EQ(by_walk["p"].get<double>(), 1.0);
  EXPECT_GE(by_walk["walks"].get<int>(), 2);
  EXPECT_LE(by_walk["walks"].get<int>(), e["replay"]["walks"].get<int>());
}

// Two scenarios whose graphs differ (the hand-written one and a copy with
// every destination moved 0.25 m): drawn as a node index, the robot starts at
// another place on the other graph, and the person's start (redrawn out of
// the robot's first view) often differs too; drawn as a cell, both meet the
// same person in almost every episode.
TEST_F(ReplayCli, RobotStartByPositionPairsScenariosWithDifferentGraphs) {
  const std::string dir = test::source_dir() + "/data/thor_lab";
  std::ifstream in(dir + "/scenario.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("map: map.yaml", "map: '" + dir + "/map.yaml'");
  replace("x: 0.5,  y: -3.0", "x: 0.75, y: -3.25");
  replace("x: -4.5, y: -4.5", "x: -4.25, y: -4.25");
  replace("x: 4.5,  y: 7.5", "x: 4.25, y: 7.25");
  std::ofstream(path("moved.yaml")) << text;
  const std::string bench = "find-bench " + lab("scenario.yaml") + " --runs 100 --seed 5 --methods full --replay " +
                            lab("recording.csv") + " --against " + file("moved.yaml") + " --json -q --robot-start ";
  const CliRun by_node = run(bench + "node");
  const CliRun by_position = run(bench + "position");
  const CliRun by_default = run(bench.substr(0, bench.size() - std::string(" --robot-start ").size()));
  ASSERT_EQ(by_node.exit_code, 0) << by_node.err;
  ASSERT_EQ(by_position.exit_code, 0) << by_position.err;
  const auto other_start = [](const CliRun& r) {
    return json::parse(r.out)["against"]["methods"]["full"]["by_start_walk"]["episodes_other_start_walk"].get<int>();
  };
  EXPECT_LE(other_start(by_position), 3);
  EXPECT_GT(other_start(by_node), 3 * std::max(1, other_start(by_position)));
  EXPECT_EQ(json::parse(by_position.out)["replay"]["robot_start"], "position");
  EXPECT_EQ(by_default.out, by_position.out);  // --against: position by default
  expect_usage_error(bench + "anywhere", "--robot-start: 'anywhere' must be node, position or auto");
}

TEST_F(ReplayCli, BadReplayInputGetsOneLineAndExitCode2) {
  expect_usage_error("find-bench " + lab("scenario.yaml") + " --runs 2 --against " + lab("scenario.yaml") + " -q",
                     "--against compares scenarios on one recorded person: it needs --replay");
  std::ofstream(path("far.csv")) << "t,person_id,x,y\n0,a,500,500\n1,a,501,500\n";
  expect_usage_error("find-bench " + lab("scenario.yaml") + " --runs 2 --replay '" + path("far.csv") + "' -q",
                     "is the recording in the map's frame?");
  expect_usage_error(
      "find-bench " + lab("scenario.yaml") + " --runs 2 --replay " + lab("recording.csv") + " --replay-wait-s 9 -q",
      "--replay-wait-s: '9' must be MIN,MAX");
  expect_usage_error(
      "find-bench " + lab("scenario.yaml") + " --runs 2 --replay " + lab("recording.csv") + " --replay-from-s 9999 -q",
      "no track starts between");
  expect_usage_error("find-bench " + lab("scenario.yaml") + " --runs 2 --replay " + lab("recording.csv") +
                         " --replay-from-s 50 --replay-until-s 50 -q",
                     "--replay-from-s must be below --replay-until-s");
  const std::string learn =
      "learn-habits " + lab("scenario.yaml") + " " + lab("recording.csv") + " -q -o " + file("x.yaml");
  expect_usage_error(learn + " --exclude-s 100,50", "--exclude-s: MIN 100 is above MAX");
  expect_usage_error(learn + " --exclude-s 0,1000", "every track starts between");
  EXPECT_FALSE(std::filesystem::exists(path("x.yaml")));
}

}  // namespace
}  // namespace foresight
