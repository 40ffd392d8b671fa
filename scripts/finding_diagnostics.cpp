// Diagnostics for the chapter-6 results (docs/finding-analysis.md): why
// one-step-to-estimation is slower than greedy here, and why full is not
// clearly faster than limited. Not part of the library build; compiled and
// run by scripts/finding-diagnostics.sh against an existing build tree.
//
// Uses only the public runtime API (run_search_episode with a trace,
// score_candidates) plus detail::robot_node_at from runtime/src to recover
// the node each selection planned from. Nothing here changes default
// behaviour: the "variants" are map/option copies made inside this program.
//
// usage: finding_diagnostics <env-name> <compiled.fsm> <time-limit-s> <runs> <seed>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "foresight/runtime/sim/rng.hpp"
#include "search/search_executor.hpp"  // runtime/src: detail::robot_node_at

using namespace foresight;
using namespace foresight::search;

namespace {

struct Stat {
  std::vector<double> v;
  void add(double x) {
    if (std::isfinite(x)) v.push_back(x);
  }
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / v.size();
  }
  double ci() const {  // 95 % CI half-width of the mean (normal quantile; n >= 500)
    if (v.size() < 2) return NAN;
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return 1.96 * std::sqrt(s / (v.size() - 1) / v.size());
  }
};

std::string fmt(const Stat& s, int prec = 3, double scale = 1.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", prec, s.mean() * scale, prec, s.ci() * scale);
  return buf;
}

int argmax(const search::Belief& b) {
  int best = 0;
  for (int i = 1; i < b.size(); ++i)
    if (b[i] > b[best]) best = i;
  return best;
}

double entropy(const search::Belief& b) {
  double h = 0;
  for (int i = 0; i < b.size(); ++i)
    if (b[i] > 0) h -= b[i] * std::log(b[i]);
  return h;
}

bool better(const CandidateScore& a, const CandidateScore& b) {  // same rule as search_selector.cpp
  if (a.score > b.score + 1e-12) return true;
  if (b.score > a.score + 1e-12) return false;
  if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
  return a.node < b.node;
}

// Per-episode measurements of one method.
struct EpisodeDiag {
  double time_s = 0;
  bool found = false;
  bool switched = false;
  double frac_rotating = 0;     // steps rotating / steps
  bool found_rotating = false;  // detection happened in a rotation step
  double frac_waiting = 0;      // steps with neither driving nor rotating
  // one-step
  double frac_backtrack = NAN;  // node transitions that return to the node before the previous one
  double reversals_per_min = NAN;
  double frac_argmax_change = NAN;  // steps where the belief argmax node changes
  double frac_argmax_jump10 = NAN;  // steps where it jumps > 10 m (robot distance)
  double mean_max_belief = NAN;
  double mean_entropy = NAN;
  double mean_argmax_dist = NAN;     // robot distance robot -> argmax node (m)
  double frac_argmax_reached = NAN;  // argmax targets reached before the argmax moved
  double argmax_dwell_s = NAN;       // mean time an argmax node stays argmax
  double argmax_on_dest = NAN;       // fraction of steps the argmax is a destination node
  double argmax_aba = NAN;           // argmax changes that return to the argmax before the previous one (A->B->A)
  double argmax_distinct = NAN;      // distinct argmax nodes per episode
  double tenure_min_dist = NAN;      // closest robot distance to an argmax node during its tenure (m)
  double tenure_within10 = NAN;      // tenures during which the robot got within 10 m (sensor range)
  long rot_steps = 0, drive_steps = 0, found_rot = 0, found_drive = 0;  // pooled hazard counts
  double sel_inter_nodes = NAN;  // intersection nodes inside the chosen route (full)
  double cone_share = NAN;       // mean Σ_{cone view} Bel / Σ_{O_k of robot node} Bel (what a rotation would add)
  // limited / full selections (before the switch)
  double sel_count = NAN;
  double sel_route_m = NAN;
  double sel_J = NAN;
  double sel_path_share = NAN;  // path_term / l_k of the chosen goal (full)
  double sel_alpha = NAN;
  double sel_rot_planned = NAN;  // intermediate rotations planned per selection
  double sel_match = NAN;        // recomputed goal == executed goal
  double inter_rot_frac = NAN;   // steps in intermediate (non-goal) rotations / steps
  double steps_to_first_goal = NAN;
};

EpisodeDiag diagnose(const CompiledMap& map, const search::PersonHmm& hmm, SelectorKind kind, std::uint64_t seed,
                     const EpisodeOptions& opt, const std::vector<char>& is_dest, bool detail) {
  EpisodeDiag d;
  std::vector<EpisodeStep> trace;
  const EpisodeResult r = run_search_episode(map, hmm, kind, seed, opt, detail ? &trace : nullptr);
  d.time_s = r.search_time_s;
  d.found = r.found;
  d.switched = r.switched_to_greedy;
  if (!detail) return d;
  const double dt = step_seconds(map.parameters);
  const std::size_t steps = trace.size() - 1;  // steps after step 0
  std::vector<NodeId> node(trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k) node[k] = map.node_at(trace[k].robot.x_m, trace[k].robot.y_m);
  std::size_t rot = 0, wait = 0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    if (trace[k].rotating)
      ++rot;
    else if (std::hypot(trace[k].robot.x_m - trace[k - 1].robot.x_m, trace[k].robot.y_m - trace[k - 1].robot.y_m) <
             1e-9)
      ++wait;
  }
  d.frac_rotating = steps ? double(rot) / steps : 0;
  d.frac_waiting = steps ? double(wait) / steps : 0;
  d.found_rotating = r.found && trace.back().rotating;
  d.rot_steps = rot;
  d.drive_steps = steps - rot - wait;
  if (r.found) (trace.back().rotating ? d.found_rot : d.found_drive) = 1;

  const double switch_s = opt.switch_to_greedy_after_s;
  if (kind == SelectorKind::kOneStep) {
    // node transitions
    std::vector<NodeId> seq;
    for (std::size_t k = 0; k < trace.size(); ++k) {
      if (trace[k].time_s >= switch_s) break;
      if (node[k].valid() && (seq.empty() || seq.back() != node[k])) seq.push_back(node[k]);
    }
    std::size_t back = 0;
    for (std::size_t j = 2; j < seq.size(); ++j)
      if (seq[j] == seq[j - 2]) ++back;
    d.frac_backtrack = seq.size() > 2 ? double(back) / (seq.size() - 2) : NAN;
    // argmax dynamics (belief the selector used at step k = trace[k-1].belief)
    std::size_t changes = 0, jumps = 0, on_dest = 0, n = 0, reached = 0, targets = 0;
    double sum_max = 0, sum_h = 0, sum_dist = 0, sum_cone = 0;
    std::size_t n_cone = 0;
    int prev = -1;
    std::vector<int> amseq;
    std::vector<double> tenure_min;
    double cur_min = std::numeric_limits<double>::infinity();
    std::vector<double> dwell;
    double dwell_start = 0;
    for (std::size_t k = 0; k + 1 < trace.size(); ++k) {
      if (trace[k].time_s >= switch_s) break;
      const search::Belief& b = trace[k].belief;
      const int m = argmax(b);
      ++n;
      sum_max += b[m];
      sum_h += entropy(b);
      if (is_dest[m]) ++on_dest;
      if (node[k].valid()) {
        const double dist = map.robot_distance(node[k], NodeId(m));
        if (std::isfinite(dist)) sum_dist += dist;
      }
      if (prev >= 0 && m != prev) {
        tenure_min.push_back(cur_min);
        cur_min = std::numeric_limits<double>::infinity();
        ++changes;
        const double j = map.robot_distance(NodeId(prev), NodeId(m));
        if (!std::isfinite(j) || j > 10.0) ++jumps;
        dwell.push_back(trace[k].time_s - dwell_start);
        dwell_start = trace[k].time_s;
        ++targets;
      }
      if (prev < 0) ++targets;
      if (amseq.empty() || amseq.back() != m) amseq.push_back(m);
      if (node[k].valid()) cur_min = std::min(cur_min, double(map.robot_distance(node[k], NodeId(m))));
      // robot reached the current argmax (robot at that node at this step)
      if (node[k].valid() && node[k].index() == static_cast<std::size_t>(m) &&
          (k == 0 || node[k - 1] != node[k] || prev != m))
        ++reached;
      prev = m;
      // share of the 360° view's belief that the cone sees from here (k >= 1: robot has a heading)
      if (k >= 1 && node[k].valid()) {
        double o = 0;
        for (NodeId i : map.visible_nodes[node[k].index()]) o += b[i.index()];
        // cone set: the compiled FOV set of the edge the robot just drove, from its start node
        if (node[k - 1].valid() && node[k - 1] != node[k]) {
          for (const Neighbor& nb : map.adjacency[node[k - 1].index()]) {
            if (nb.node != node[k]) continue;
            const bool from_u = map.edges[nb.edge.index()].u == node[k - 1];
            double f = 0;
            for (NodeId i : map.fov_set(nb.edge, from_u)) f += b[i.index()];
            if (o > 1e-12) {
              sum_cone += f / o;
              ++n_cone;
            }
            break;
          }
        }
      }
    }
    d.frac_argmax_change = n > 1 ? double(changes) / (n - 1) : NAN;
    d.frac_argmax_jump10 = n > 1 ? double(jumps) / (n - 1) : NAN;
    d.mean_max_belief = n ? sum_max / n : NAN;
    d.mean_entropy = n ? sum_h / n : NAN;
    d.mean_argmax_dist = n ? sum_dist / n : NAN;
    d.argmax_on_dest = n ? double(on_dest) / n : NAN;
    d.frac_argmax_reached = targets ? double(reached) / targets : NAN;
    if (!dwell.empty()) {
      double s = 0;
      for (double x : dwell) s += x;
      d.argmax_dwell_s = s / dwell.size();
    }
    d.cone_share = n_cone ? sum_cone / n_cone : NAN;
    {
      std::size_t aba = 0;
      for (std::size_t j = 2; j < amseq.size(); ++j)
        if (amseq[j] == amseq[j - 2]) ++aba;
      d.argmax_aba = amseq.size() > 2 ? double(aba) / (amseq.size() - 2) : NAN;
      std::vector<int> u = amseq;
      std::sort(u.begin(), u.end());
      d.argmax_distinct = double(std::unique(u.begin(), u.end()) - u.begin());
      if (!tenure_min.empty()) {
        double s2 = 0, w = 0;
        for (double x : tenure_min) {
          s2 += x;
          if (x <= 10.0) ++w;
        }
        d.tenure_min_dist = s2 / tenure_min.size();
        d.tenure_within10 = w / tenure_min.size();
      }
    }
    // reversals of driving direction per minute
    std::size_t rev = 0;
    for (std::size_t j = 2; j < seq.size(); ++j)
      if (seq[j] == seq[j - 2]) ++rev;
    const double dur = std::min(trace.back().time_s, switch_s);
    d.reversals_per_min = dur > 0 ? rev / (dur / 60.0) : NAN;
  }

  if (kind == SelectorKind::kLimited || kind == SelectorKind::kFull) {
    // Recompute each selection made before the switch.
    std::size_t sel = 0, match = 0;
    double route_m = 0, J = 0, share = 0, alpha = 0, rots = 0, inter_nodes = 0;
    std::vector<char> intersection(map.node_count(), 0);  // as intersection_flags() in search_selector.cpp
    for (std::size_t q = 0; q < map.node_count(); ++q) {
      std::vector<NodeId> nbs;
      for (const Neighbor& nb : map.adjacency[q])
        if (map.edges[nb.edge.index()].robot_passable && std::find(nbs.begin(), nbs.end(), nb.node) == nbs.end())
          nbs.push_back(nb.node);
      intersection[q] = map.nodes[q].kind == NodeKind::kJunction && nbs.size() >= 3;
    }
    NodeId last_goal;
    NodeId last_reached;
    std::size_t inter_rot = 0;
    for (std::size_t k = 1; k < trace.size(); ++k) {
      const bool new_plan = k == 1 || trace[k].goal != trace[k - 1].goal;
      if (new_plan) {
        const double t = trace[k - 1].time_s;
        if (t >= switch_s) break;
        const NodeId fallback = k == 1 ? NodeId() : trace[k - 1].goal;
        const NodeId from = detail::robot_node_at(map, trace[k - 1].robot, fallback);
        const SearchContext ctx{map, hmm, trace[k - 1].belief, from, t};
        const std::vector<CandidateScore> sc = score_candidates(ctx, kind, opt.selector);
        const CandidateScore* best = nullptr;
        for (const CandidateScore& c : sc)
          if (c.candidate && (!best || better(c, *best))) best = &c;
        if (!best) continue;
        ++sel;
        if (best->node == trace[k].goal) ++match;
        route_m += best->distance_m;
        J += best->drive_steps;
        share += best->score > 0 ? best->path_term / best->score : 0;
        alpha += best->alpha;
        rots += best->rotate_at.size();
        for (std::size_t i = 1; i + 1 < best->route.size(); ++i) inter_nodes += intersection[best->route[i].index()];
        if (sel == 1) d.steps_to_first_goal = best->drive_steps;
        last_goal = best->node;
      }
      (void)last_reached;
    }
    // intermediate rotation steps: rotation steps at a node that is not the current goal
    for (std::size_t k = 1; k < trace.size(); ++k) {
      if (!trace[k].rotating) continue;
      if (trace[k].time_s - dt >= switch_s) break;
      const NodeId here = map.node_at(trace[k].robot.x_m, trace[k].robot.y_m);
      if (here != trace[k].goal) ++inter_rot;
    }
    if (sel) {
      d.sel_count = sel;
      d.sel_route_m = route_m / sel;
      d.sel_J = J / sel;
      d.sel_path_share = share / sel;
      d.sel_alpha = alpha / sel;
      d.sel_rot_planned = rots / sel;
      d.sel_match = double(match) / sel;
      d.sel_inter_nodes = kind == SelectorKind::kFull ? inter_nodes / sel : NAN;
    }
    d.inter_rot_frac = steps ? double(inter_rot) / steps : 0;
  }
  return d;
}

template <class F>
void parallel_for(std::size_t n, F f) {
  const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (std::size_t i = t; i < n; i += threads) f(i);
    });
  for (auto& th : pool) th.join();
}

struct Variant {
  std::string name;
  std::function<void(CompiledMap&, EpisodeOptions&)> apply;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s <env> <compiled.fsm> <time-limit-s> <runs> <seed>\n", argv[0]);
    return 2;
  }
  const std::string env = argv[1];
  const CompiledMap base = load_artifact(argv[2]);
  const double limit = std::atof(argv[3]);
  const std::size_t runs = std::strtoull(argv[4], nullptr, 10);
  const std::uint64_t master = std::strtoull(argv[5], nullptr, 10);
  const search::PersonHmm hmm = search::PersonHmm::build(base, base.person);
  const SelectorKind kinds[4] = {SelectorKind::kGreedy, SelectorKind::kOneStep, SelectorKind::kLimited,
                                 SelectorKind::kFull};
  std::vector<char> is_dest(base.node_count(), 0);
  for (const Destination& dd : base.destinations)
    if (dd.node.valid()) is_dest[dd.node.index()] = 1;

  EpisodeOptions opt;
  // The analysis is of one-step's edge reading (to the next node, then select
  // again), its default until issue 15 found the cost of stopping at every node.
  opt.selector.one_step_move = search::OneStepMove::kEdge;
  opt.switch_to_greedy_after_s = limit;
  opt.max_time_s = 3600.0;

  std::printf(
      "\n## %s (runs %zu, seed %llu, time limit %.0f s, dt %.2f s, rotation %d steps, %zu nodes, %zu destinations)\n",
      env.c_str(), runs, (unsigned long long)master, limit, step_seconds(base.parameters), rotation_steps(base),
      base.node_count(), base.destinations.size());

  // ---- default settings, all four methods, with traces
  std::vector<std::vector<EpisodeDiag>> diag(4, std::vector<EpisodeDiag>(runs));
  parallel_for(runs, [&](std::size_t k) {
    const std::uint64_t seed = sim::episode_seed(master, k);
    for (int m = 0; m < 4; ++m) diag[m][k] = diagnose(base, hmm, kinds[m], seed, opt, is_dest, true);
  });
  // initial belief
  {
    const search::Belief& b0 = hmm.occupation_likelihood();
    double dest_mass = 0;
    for (int i = 0; i < b0.size(); ++i)
      if (is_dest[i]) dest_mass += b0[i];
    std::printf(
        "\nInitial belief (occupation likelihood): max %.4f, entropy %.2f nats (uniform over %zu nodes: %.2f), mass on "
        "destination nodes %.3f\n",
        b0[argmax(b0)], entropy(b0), base.node_count(), std::log(double(base.node_count())), dest_mass);
  }

  std::printf("\n### Table A (%s): all methods, default settings\n\n", env.c_str());
  std::printf(
      "| method | mean search (s) | steps rotating | steps waiting | found during a rotation | switched to greedy | "
      "detections per rotation step (pooled) | detections per driving step (pooled) "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int m = 0; m < 4; ++m) {
    Stat t, rot, wait, frot, sw;
    for (const EpisodeDiag& e : diag[m]) {
      t.add(e.time_s);
      rot.add(e.frac_rotating);
      wait.add(e.frac_waiting);
      frot.add(e.found_rotating ? 1 : 0);
      sw.add(e.switched ? 1 : 0);
    }
    long rs = 0, ds = 0, fr = 0, fd = 0;
    for (const EpisodeDiag& e : diag[m]) {
      rs += e.rot_steps;
      ds += e.drive_steps;
      fr += e.found_rot;
      fd += e.found_drive;
    }
    char hz[160];
    std::snprintf(hz, sizeof hz, "%.2f %% (%ld/%ld) | %.2f %% (%ld/%ld)", rs ? 100.0 * fr / rs : 0.0, fr, rs,
                  ds ? 100.0 * fd / ds : 0.0, fd, ds);
    std::printf("| %s | %s | %s %% | %s %% | %s %% | %s %% | %s |\n", to_string(kinds[m]), fmt(t, 1).c_str(),
                fmt(rot, 1, 100).c_str(), fmt(wait, 1, 100).c_str(), fmt(frot, 1, 100).c_str(), fmt(sw, 1, 100).c_str(),
                hz);
  }

  {
    const auto& e1 = diag[1];
    Stat back, revm, chg, jump, maxb, h, dist, dest, reach, dwell, cone, aba, distinct, tmin, t10;
    for (const EpisodeDiag& e : e1) {
      back.add(e.frac_backtrack);
      revm.add(e.reversals_per_min);
      chg.add(e.frac_argmax_change);
      jump.add(e.frac_argmax_jump10);
      maxb.add(e.mean_max_belief);
      h.add(e.mean_entropy);
      dist.add(e.mean_argmax_dist);
      dest.add(e.argmax_on_dest);
      reach.add(e.frac_argmax_reached);
      dwell.add(e.argmax_dwell_s);
      cone.add(e.cone_share);
      aba.add(e.argmax_aba);
      distinct.add(e.argmax_distinct);
      tmin.add(e.tenure_min_dist);
      t10.add(e.tenure_within10);
    }
    std::printf(
        "\n### Table B (%s): one-step-to-estimation, per episode before the switch (mean ± 95 %% CI over episodes)\n\n",
        env.c_str());
    std::printf("| quantity | value |\n|---|---:|\n");
    std::printf("| node moves that go straight back to the node before (A→B→A) | %s %% |\n", fmt(back, 1, 100).c_str());
    std::printf("| such reversals per minute | %s |\n", fmt(revm, 2).c_str());
    std::printf("| steps at which the belief argmax changes node | %s %% |\n", fmt(chg, 1, 100).c_str());
    std::printf("| steps at which the argmax jumps > 10 m (robot distance) | %s %% |\n", fmt(jump, 1, 100).c_str());
    std::printf("| mean time a node stays the argmax (s) | %s |\n", fmt(dwell, 1).c_str());
    std::printf("| argmax changes that go back to the argmax before (A→B→A) | %s %% |\n", fmt(aba, 1, 100).c_str());
    std::printf("| distinct argmax nodes per episode | %s |\n", fmt(distinct, 2).c_str());
    std::printf("| closest robot distance to an argmax node while it is the argmax (m) | %s |\n", fmt(tmin, 1).c_str());
    std::printf("| argmax tenures in which the robot gets within 10 m (sensor range) | %s %% |\n",
                fmt(t10, 1, 100).c_str());
    std::printf("| robot distance from the robot to the argmax (m) | %s |\n", fmt(dist, 1).c_str());
    std::printf("| steps whose argmax is a destination node | %s %% |\n", fmt(dest, 1, 100).c_str());
    std::printf("| max belief (mean over steps) | %s |\n", fmt(maxb, 4).c_str());
    std::printf("| belief entropy, nats (mean over steps) | %s |\n", fmt(h, 2).c_str());
    std::printf("| share of the 360° view's belief inside the driving cone | %s %% |\n", fmt(cone, 1, 100).c_str());
  }

  std::printf("\n### Table C (%s): limited and full selections before the switch (per-episode means)\n\n", env.c_str());
  std::printf(
      "| method | selections | route length (m) | drive steps J | path term / l_k | α | intermediate rotations planned "
      "/ selection | steps in intermediate rotations | recomputed goal = executed | intersections inside the route "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int m = 2; m < 4; ++m) {
    Stat cnt, rm, J, sh, al, rp, ir, ma, in;
    for (const EpisodeDiag& e : diag[m]) {
      cnt.add(e.sel_count);
      rm.add(e.sel_route_m);
      J.add(e.sel_J);
      sh.add(e.sel_path_share);
      al.add(e.sel_alpha);
      rp.add(e.sel_rot_planned);
      ir.add(e.inter_rot_frac);
      ma.add(e.sel_match);
      in.add(e.sel_inter_nodes);
    }
    std::printf("| %s | %s | %s | %s | %s %% | %s | %s | %s %% | %s %% | %s |\n", to_string(kinds[m]),
                fmt(cnt, 2).c_str(), fmt(rm, 1).c_str(), fmt(J, 2).c_str(), fmt(sh, 1, 100).c_str(), fmt(al, 3).c_str(),
                fmt(rp, 3).c_str(), fmt(ir, 1, 100).c_str(), fmt(ma, 1, 100).c_str(),
                in.v.empty() ? "–" : fmt(in, 2).c_str());
  }

  // ---- variants (diagnostic only; never defaults). Paired with the same episodes.
  const std::vector<Variant> variants = {
      {"rotation 0 s (no 360° views at all)",
       [](CompiledMap& m, EpisodeOptions&) { m.parameters.robot.rotate_s = 0.0; }},
      {"rotation 1.5 s (1 step)", [](CompiledMap& m, EpisodeOptions&) { m.parameters.robot.rotate_s = 1.5; }},
      {"rotation 12 s (8 steps)", [](CompiledMap& m, EpisodeOptions&) { m.parameters.robot.rotate_s = 12.0; }},
      {"full with c = 1e9 (no intermediate rotations)",
       [](CompiledMap&, EpisodeOptions& o) { o.selector.rotation_gain_c = 1e9; }},
      {"full with c = 1", [](CompiledMap&, EpisodeOptions& o) { o.selector.rotation_gain_c = 1.0; }},
      {"full with c = 4", [](CompiledMap&, EpisodeOptions& o) { o.selector.rotation_gain_c = 4.0; }},
      {"no time limit (never switch to greedy)",
       [](CompiledMap&, EpisodeOptions& o) { o.switch_to_greedy_after_s = 1e9; }},
  };
  std::printf(
      "\n### Table D (%s): diagnostic variants (same episodes; mean search time in s ± 95 %% CI; Δ = variant − "
      "default, paired)\n\n",
      env.c_str());
  std::printf(
      "| variant | method | mean (s) | Δ vs default (s) | Δ vs default limited (s) |\n|---|---|---:|---:|---:|\n");
  for (const Variant& var : variants) {
    CompiledMap map = base;
    EpisodeOptions o = opt;
    var.apply(map, o);
    const bool only_full = var.name.rfind("full", 0) == 0;
    for (int m = 0; m < 4; ++m) {
      if (only_full && kinds[m] != SelectorKind::kFull) continue;
      if (var.name.rfind("no time limit", 0) == 0 && kinds[m] == SelectorKind::kGreedy) continue;
      std::vector<double> t(runs);
      parallel_for(runs, [&](std::size_t k) {
        t[k] = run_search_episode(map, hmm, kinds[m], sim::episode_seed(master, k), o).search_time_s;
      });
      Stat s, diff, dl;
      for (std::size_t k = 0; k < runs; ++k) {
        s.add(t[k]);
        diff.add(t[k] - diag[m][k].time_s);
        dl.add(t[k] - diag[2][k].time_s);
      }
      std::printf("| %s | %s | %s | %s | %s |\n", var.name.c_str(), to_string(kinds[m]), fmt(s, 1).c_str(),
                  fmt(diff, 1).c_str(), kinds[m] == SelectorKind::kFull ? fmt(dl, 1).c_str() : "–");
    }
  }

  // paired differences of interest at default settings
  std::printf("\n### Table E (%s): paired differences at default settings (a − b, s, ± 95 %% CI)\n\n", env.c_str());
  std::printf("| a | b | mean difference (s) |\n|---|---|---:|\n");
  const int pairs[3][2] = {{1, 0}, {3, 2}, {2, 0}};
  for (const auto& p : pairs) {
    Stat d;
    for (std::size_t k = 0; k < runs; ++k) d.add(diag[p[0]][k].time_s - diag[p[1]][k].time_s);
    std::printf("| %s | %s | %s |\n", to_string(kinds[p[0]]), to_string(kinds[p[1]]), fmt(d, 1).c_str());
  }
  return 0;
}
