#include "foresight/runtime/sim/person_walker.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "foresight/runtime/core/polyline.hpp"

namespace foresight::sim {
namespace {

constexpr std::uint64_t kStartStream = 1;
constexpr std::uint64_t kWalkStream = 2;

std::int32_t destination_at_node(const CompiledMap& map, NodeId node) {
  for (std::size_t d = 0; d < map.destinations.size(); ++d) {
    if (map.destinations[d].node == node) return static_cast<std::int32_t>(d);
  }
  return -1;
}

std::int32_t nearest_destination(const CompiledMap& map, NodeId node) {
  const std::size_t n = map.node_count();
  std::int32_t best = map.destinations.empty() ? -1 : 0;
  double best_m = std::numeric_limits<double>::infinity();
  // Graph distance first; Euclidean only when no destination is reachable by the table.
  for (int pass = 0; pass < 2 && !std::isfinite(best_m); ++pass) {
    for (std::size_t d = 0; d < map.destinations.size(); ++d) {
      const NodeId dn = map.destinations[d].node;
      if (!dn.valid() || dn.index() >= n) continue;
      const double m = pass == 0 ? static_cast<double>(map.human_distance(node, dn))
                                 : distance_m(map.nodes[node.index()].position, map.nodes[dn.index()].position);
      if (m < best_m) {
        best_m = m;
        best = static_cast<std::int32_t>(d);
      }
    }
  }
  return best;
}

}  // namespace

PersonPlacement placement_at_node(const CompiledMap& map, const PersonModel& model, NodeId node, Rng& rng) {
  PersonPlacement out;
  if (!node.valid() || node.index() >= map.node_count()) {
    out.destination = map.destinations.empty() ? -1 : 0;
    return out;
  }
  if (const std::int32_t d = destination_at_node(map, node); d >= 0) {
    out.destination = d;
    return out;
  }
  std::vector<std::size_t> candidates;
  std::vector<double> weights;
  for (std::size_t i = 0; i < model.paths.size(); ++i) {
    const TypicalPath& p = model.paths[i];
    if (p.points.empty() || std::find(p.nodes.begin(), p.nodes.end(), node) == p.nodes.end()) continue;
    double pair_weight = 0.0;
    for (std::size_t j : model.paths_between(p.from, p.to)) pair_weight += std::max(0.0, model.paths[j].weight);
    const double share = pair_weight > 0.0 ? std::max(0.0, p.weight) / pair_weight : 0.0;
    const bool have_row = p.from >= 0 && static_cast<std::size_t>(p.from) < model.transition.size() && p.to >= 0 &&
                          static_cast<std::size_t>(p.to) < model.transition[p.from].size();
    candidates.push_back(i);
    weights.push_back(share * (have_row ? model.transition[p.from][p.to] : 1.0));
  }
  if (candidates.empty()) {
    out.destination = nearest_destination(map, node);
    return out;
  }
  std::size_t pick = rng.discrete(weights);
  if (pick == weights.size()) {
    pick = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(candidates.size()) - 1));
  }
  const TypicalPath& path = model.paths[candidates[pick]];
  out.path = static_cast<std::int32_t>(candidates[pick]);
  out.along_m = nearest_arc_length(path.points, cumulative_lengths(path.points), map.nodes[node.index()].position);
  return out;
}

Point2 placement_position(const CompiledMap& map, const PersonModel& model, const PersonPlacement& placement) {
  if (placement.path >= 0 && static_cast<std::size_t>(placement.path) < model.paths.size()) {
    const auto& points = model.paths[placement.path].points;
    if (!points.empty()) return point_at(points, cumulative_lengths(points), placement.along_m);
    const std::int32_t to = model.paths[placement.path].to;
    return placement_position(map, model, PersonPlacement{to, -1, 0.0});
  }
  if (placement.destination >= 0 && static_cast<std::size_t>(placement.destination) < map.destinations.size()) {
    const NodeId n = map.destinations[placement.destination].node;
    if (n.valid() && n.index() < map.node_count()) return map.nodes[n.index()].position;
  }
  return {};
}

PersonWalker::PersonWalker(const CompiledMap& map, const PersonModel& model, const PersonStartOptions& start, Rng rng)
    : map_(&map),
      model_(&model),
      rng_(rng.split(kWalkStream)),
      dt_s_(step_seconds(map.parameters)),
      route_(start.route) {
  Rng start_rng = rng.split(kStartStream);
  visits_planned_ = route_.empty() ? model.human.visits : static_cast<int>(route_.size());
  if (start.replay && !start.replay->walks.empty()) {
    start_replay(start, start_rng);
    return;
  }

  auto acceptable = [&](const PersonPlacement& p) {
    return !start.accept || start.accept(placement_position(map, model, p));
  };

  PersonPlacement chosen;
  if (!route_.empty() || start.destination >= 0) {
    // One fixed start: nothing to redraw.
    if (!route_.empty()) {
      assert(route_.front() >= 0 && static_cast<std::size_t>(route_.front()) < model.paths.size());
      chosen.destination = model.paths[route_.front()].from;
    } else {
      chosen.destination = start.destination;
    }
    start_accepted_ = acceptable(chosen);
  } else {
    assert(start.node_likelihood.empty() || start.node_likelihood.size() == map.node_count());
    bool by_node =
        start.node_likelihood.size() == map.node_count() &&
        std::any_of(start.node_likelihood.begin(), start.node_likelihood.end(), [](double w) { return w > 0.0; });
    std::vector<double> weights = by_node ? start.node_likelihood : std::vector<double>(map.destinations.size(), 1.0);
    auto make = [&](std::size_t i) {
      if (by_node) return placement_at_node(map, model, NodeId(static_cast<std::int32_t>(i)), start_rng);
      PersonPlacement p;
      p.destination = static_cast<std::int32_t>(i);
      return p;
    };
    bool found = false;
    bool have_first = false;
    PersonPlacement first;
    for (int attempt = 0; attempt < std::max(1, start.max_attempts) && !found; ++attempt) {
      const std::size_t i = start_rng.discrete(weights);
      if (i == weights.size()) break;
      const PersonPlacement p = make(i);
      if (!have_first) {
        first = p;
        have_first = true;
      }
      if (acceptable(p)) {
        chosen = p;
        found = true;
      }
    }
    if (!found) {
      // Deterministic sweep over the candidates, heaviest first.
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < weights.size(); ++i) {
        if (weights[i] > 0.0) order.push_back(i);
      }
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
      for (std::size_t i : order) {
        const PersonPlacement p = make(i);
        if (acceptable(p)) {
          chosen = p;
          found = true;
          break;
        }
      }
    }
    if (!found) {
      if (have_first) {
        chosen = first;
      } else {
        chosen.destination = map.destinations.empty() ? -1 : 0;
      }
      start_accepted_ = false;
    }
  }

  place(chosen);
  if (waiting_ && !finished_) {
    const HumanParameters& h = model.human;
    switch (start.initial_wait) {
      case InitialWait::kFull:
        wait_remaining_steps_ = wait_steps(start_rng.uniform(h.wait_min_s, std::max(h.wait_min_s, h.wait_max_s)));
        break;
      case InitialWait::kResidual: {
        const double fraction = start_rng.uniform01();
        wait_remaining_steps_ =
            wait_steps(fraction * start_rng.uniform(h.wait_min_s, std::max(h.wait_min_s, h.wait_max_s)));
        break;
      }
      case InitialWait::kNone:
        wait_remaining_steps_ = 0;
        break;
    }
  }
}

int PersonWalker::wait_steps(double wait_s) const {
  if (!(dt_s_ > 0.0) || !(wait_s > 0.0)) return 0;
  return static_cast<int>(std::ceil(wait_s / dt_s_ - 1e-9));
}

void PersonWalker::place(const PersonPlacement& placement) {
  start_ = placement;
  if (placement.path >= 0 && static_cast<std::size_t>(placement.path) < model_->paths.size()) {
    begin_walk(placement.path);
    along_m_ = std::clamp(placement.along_m, 0.0, cumulative_m_.empty() ? 0.0 : cumulative_m_.back());
  } else {
    target_destination_ = placement.destination;
    waiting_ = true;
    finished_ = visits_completed_ >= visits_planned_;
  }
  update_position();
  if (!node_.valid()) {
    // Start on a cell without a node: use the node the placement names.
    if (waiting_ && target_destination_ >= 0 &&
        static_cast<std::size_t>(target_destination_) < map_->destinations.size()) {
      node_ = map_->destinations[target_destination_].node;
    } else if (path_ >= 0 && !model_->paths[path_].nodes.empty()) {
      node_ = model_->paths[path_].nodes.front();
    }
  }
}

void PersonWalker::begin_walk(std::int32_t path) {
  const TypicalPath& p = model_->paths[path];
  path_ = path;
  target_destination_ = p.to;
  cumulative_m_ = cumulative_lengths(p.points);
  along_m_ = 0.0;
  const HumanParameters& h = model_->human;
  speed_mps_ = rng_.uniform(h.speed_min_mps, std::max(h.speed_min_mps, h.speed_max_mps));
  waiting_ = false;
  ++legs_started_;
}

bool PersonWalker::begin_next_leg() {
  if (!route_.empty()) {
    if (static_cast<std::size_t>(legs_started_) >= route_.size()) return false;
    const std::int32_t next = route_[legs_started_];
    assert(next >= 0 && static_cast<std::size_t>(next) < model_->paths.size());
    begin_walk(next);
    return true;
  }
  const std::int32_t here = target_destination_;
  const std::size_t count = model_->destination_count();
  if (here < 0 || static_cast<std::size_t>(here) >= count) return false;
  const std::vector<double>& row = model_->transition[here];
  std::vector<double> weights(count, 0.0);
  for (std::size_t j = 0; j < count && j < row.size(); ++j) {
    if (static_cast<std::int32_t>(j) == here) continue;
    if (!model_->paths_between(here, static_cast<std::int32_t>(j)).empty()) weights[j] = row[j];
  }
  const std::size_t next = rng_.discrete(weights);
  if (next == count) return false;
  const std::vector<std::size_t> candidates = model_->paths_between(here, static_cast<std::int32_t>(next));
  std::vector<double> path_weights;
  path_weights.reserve(candidates.size());
  for (std::size_t i : candidates) path_weights.push_back(model_->paths[i].weight);
  std::size_t pick = rng_.discrete(path_weights);
  if (pick == path_weights.size()) {
    pick = static_cast<std::size_t>(rng_.uniform_int(0, static_cast<std::int64_t>(candidates.size()) - 1));
  }
  begin_walk(static_cast<std::int32_t>(candidates[pick]));
  return true;
}

void PersonWalker::start_replay(const PersonStartOptions& start, Rng& start_rng) {
  replay_ = start.replay;
  visits_planned_ = replay_->visits;
  const RecordedWalks& h = *replay_;
  const std::int64_t walks = static_cast<std::int64_t>(replay_->walks.size());
  struct Draw {
    std::size_t walk;
    double u, wait;
  };
  auto position_of = [&](const Draw& d) {
    const RecordedWalk& w = replay_->walks[d.walk];
    return w.at(std::min(d.u, w.duration_s()));
  };
  Draw first{0, 0.0, 0.0}, chosen{0, 0.0, 0.0};
  bool found = false;
  for (int attempt = 0; attempt < std::max(1, start.max_attempts) && !found; ++attempt) {
    Draw d;
    d.walk = static_cast<std::size_t>(start_rng.uniform_int(0, walks - 1));
    d.wait = start_rng.uniform(h.wait_min_s, std::max(h.wait_min_s, h.wait_max_s));
    d.u = start_rng.uniform(0.0, replay_->walks[d.walk].duration_s() + d.wait);
    if (attempt == 0) first = d;
    if (!start.accept || start.accept(position_of(d))) {
      chosen = d;
      found = true;
    }
  }
  if (!found) {
    chosen = first;
    start_accepted_ = false;
  }
  begin_replay_walk(chosen.walk);
  replay_start_walk_ = static_cast<std::int32_t>(chosen.walk);
  const double duration = replay_->walks[chosen.walk].duration_s();
  if (chosen.u < duration) {
    replay_t_s_ = chosen.u;
  } else {
    replay_t_s_ = duration;
    waiting_ = true;
    replay_wait_s_ = chosen.wait - (chosen.u - duration);
    ++visits_completed_;
    finished_ = visits_completed_ >= visits_planned_;
  }
  position_ = replay_->walks[replay_walk_].at(replay_t_s_);
  update_replay_node();
}

void PersonWalker::begin_replay_walk(std::size_t walk) {
  replay_walk_ = walk;
  replay_t_s_ = 0.0;
  waiting_ = false;
  const RecordedWalk& w = replay_->walks[walk];
  speed_mps_ = 0.0;
  double length = 0.0;
  for (std::size_t i = 1; i < w.positions.size(); ++i) length += distance_m(w.positions[i - 1], w.positions[i]);
  if (w.duration_s() > 0.0) speed_mps_ = length / w.duration_s();
  ++legs_started_;
}

void PersonWalker::update_replay_node() {
  const NodeId at = map_->node_at(position_.x_m, position_.y_m);
  if (at.valid()) {
    node_ = at;
    return;
  }
  if (node_.valid()) return;
  // A start off every node's cells (a sample on a wall pixel): the nearest node.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < map_->nodes.size(); ++i) {
    const double d = distance_m(map_->nodes[i].position, position_);
    if (d < best) {
      best = d;
      node_ = NodeId(static_cast<std::int32_t>(i));
    }
  }
}

void PersonWalker::replay_step() {
  if (waiting_) {
    replay_wait_s_ -= dt_s_;
    if (replay_wait_s_ > 0.0) return;
    std::vector<std::size_t> next;
    for (std::size_t i = 0; i < replay_->walks.size(); ++i) {
      if (distance_m(replay_->walks[i].positions.front(), position_) <= replay_->chain_radius_m) next.push_back(i);
    }
    if (next.empty()) {
      finished_ = true;
      return;
    }
    begin_replay_walk(next[static_cast<std::size_t>(rng_.uniform_int(0, static_cast<std::int64_t>(next.size()) - 1))]);
  }
  replay_t_s_ += dt_s_;
  const RecordedWalk& w = replay_->walks[replay_walk_];
  if (replay_t_s_ >= w.duration_s()) {
    replay_t_s_ = w.duration_s();
    waiting_ = true;
    ++visits_completed_;
    if (visits_completed_ >= visits_planned_) {
      finished_ = true;
    } else {
      replay_wait_s_ = rng_.uniform(replay_->wait_min_s, std::max(replay_->wait_min_s, replay_->wait_max_s));
    }
  }
  position_ = w.at(replay_t_s_);
  update_replay_node();
}

void PersonWalker::step() {
  ++step_count_;
  if (finished_) return;
  if (replay_) {
    replay_step();
    return;
  }
  if (waiting_) {
    if (wait_remaining_steps_ > 0) {
      --wait_remaining_steps_;
      return;
    }
    if (!begin_next_leg()) {
      finished_ = true;
      return;
    }
  }
  along_m_ += speed_mps_ * dt_s_;
  const double total_m = cumulative_m_.empty() ? 0.0 : cumulative_m_.back();
  if (along_m_ >= total_m) {
    along_m_ = total_m;
    waiting_ = true;
    ++visits_completed_;
    if (visits_completed_ >= visits_planned_) {
      finished_ = true;
      wait_remaining_steps_ = 0;
    } else {
      const HumanParameters& h = model_->human;
      wait_remaining_steps_ = wait_steps(rng_.uniform(h.wait_min_s, std::max(h.wait_min_s, h.wait_max_s)));
    }
  }
  update_position();
}

void PersonWalker::update_position() {
  if (path_ >= 0 && !model_->paths[path_].points.empty()) {
    position_ = point_at(model_->paths[path_].points, cumulative_m_, along_m_);
  } else if (path_ >= 0) {
    position_ = placement_position(*map_, *model_, PersonPlacement{model_->paths[path_].to, -1, 0.0});
  } else {
    position_ = placement_position(*map_, *model_, PersonPlacement{target_destination_, -1, 0.0});
  }
  const NodeId at = map_->node_at(position_.x_m, position_.y_m);
  if (at.valid()) node_ = at;
}

}  // namespace foresight::sim
