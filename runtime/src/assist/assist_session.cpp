// Find, follow, find again: the mode machine of docs/assist.md.
#include "foresight/runtime/assist/assist_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::assist {
namespace {

constexpr const char* kSession = "AssistSession";

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw SessionError(kSession, field, what); }

// The same observation on a session's own clock (its start at `start_s`).
Observation shifted(const Observation& o, double start_s) {
  Observation out = o;
  out.elapsed_s = std::max(0.0, o.elapsed_s - start_s);
  return out;
}

}  // namespace

const char* to_string(AssistMethod method) {
  switch (method) {
    case AssistMethod::kHandoff:
      return "handoff";
    case AssistMethod::kRestart:
      return "restart";
    case AssistMethod::kRotate:
      return "rotate";
  }
  return "?";
}

bool parse_assist_method(const std::string& name, AssistMethod& out) {
  for (AssistMethod m : {AssistMethod::kHandoff, AssistMethod::kRestart, AssistMethod::kRotate}) {
    if (name == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

struct AssistSession::State {
  State(const CompiledMap& m, search::PersonHmm h, follow::FollowSession f, const AssistSessionOptions& o)
      : map(&m), hmm(std::move(h)), follow(std::move(f)), options(o), dt_s(follow.step_seconds()) {}

  // The phases of the kRotate baseline's loss (reported as kRefinding).
  enum class Recovery { kNone, kRotating, kDriving };

  std::shared_ptr<const CompiledMap> owned;  // set by load()
  const CompiledMap* map;
  search::PersonHmm hmm;
  follow::FollowSession follow;
  AssistSessionOptions options;
  double dt_s;
  std::optional<search::SearchSession> search;
  SessionMode mode = SessionMode::kSearching;
  std::vector<ModeChange> changes;
  double mode_start_s = 0.0;  // elapsed_s at which the current sub-session started
  double last_seen_s = 0.0;   // following: the last detection
  Point2 last_seen;           // following: where
  bool started = false;
  double last_elapsed_s = 0.0;
  // Following (kHandoff with kTracked, Eq. H2'): the HMM tracked from the last sighting
  // through the unseen steps, and both models' log evidence for those steps.
  search::Belief tracked;
  double log_evidence_filter = 0.0, log_evidence_tracked = 0.0;
  std::int64_t tracked_step = 0;
  // Following (kHandoff with kLegs and fine_filter_share > 0, Eq. H2-legs):
  // the exact forward filter on the HMM's fine chain, from the hand-off's
  // legs, through every following step (detections and negative views).
  search::FineBelief fine_filter;
  std::int64_t fine_filter_step = 0;
  Recovery recovery = Recovery::kNone;
  double recovery_start_s = 0.0;
  NodeId recovery_target;
  std::vector<NodeId> view_scratch;
  double last_alternative_weight = 0.0;
  std::optional<Decision> finished;  // once given up

  void change(SessionMode to, double now_s) {
    changes.push_back({now_s, mode, to});
    mode = to;
    mode_start_s = now_s;
  }

  // A new search from `belief` (the occupation likelihood when none), its clock starting at now_s.
  // With `fine`, the search tracks the finer chain from it (H2-legs).
  void start_search(std::optional<search::Belief> belief, double now_s,
                    std::optional<search::FineBelief> fine = std::nullopt) {
    search::SearchSessionOptions so = options.search;
    so.initial_belief = std::move(belief);
    so.initial_fine_belief = std::move(fine);
    so.max_duration_s = std::numeric_limits<double>::infinity();  // the assist session's own limit counts
    search.emplace(search::SearchSession::create(*map, hmm, so));
    mode_start_s = now_s;
  }

  // Search -> follow at a detection; `belief` is the search's (before this step).
  Decision start_following(const Observation& o) {
    const Point2 z = *o.person;
    std::vector<follow::LegHypothesis> legs;
    if (options.method == AssistMethod::kHandoff && search && search->fine_belief() != nullptr) {
      search::FineBelief predicted;
      hmm.fine_chain().predict_into(*search->fine_belief(), predicted);
      legs = hypotheses_from_fine_belief(*map, hmm, predicted, z, options.handoff);
    } else if (options.method == AssistMethod::kHandoff && search) {
      legs = hypotheses_from_belief(*map, hmm, hmm.predict(search->belief()), z, options.handoff);
    } else {
      legs = hypotheses_uniform(*map, hmm, z, options.handoff);
    }
    search.reset();
    follow.start_from(legs);
    change(SessionMode::kFollowing, o.elapsed_s);
    last_seen_s = o.elapsed_s;
    last_seen = z;
    seen_at(o);
    if (filtering_fine()) {
      fine_filter = fine_belief_from_hypotheses(hmm, legs);
      fine_filter_step = std::llround(o.elapsed_s / dt_s);
    }
    Decision d = follow.step(shifted(o, mode_start_s));
    d.mode = mode;
    return d;
  }

  bool tracking() const {
    return options.method == AssistMethod::kHandoff && options.handoff.states == RefindStates::kNodes &&
           options.handoff.alternative != RefindAlternative::kOccupation;
  }

  // The nodes a step saw: the robot's report, else the compiled view of its pose.
  const std::vector<NodeId>& view_of(const Observation& o) {
    if (o.observed_nodes) return *o.observed_nodes;
    view_scratch =
        sim::nodes_in_view(o.pose, {}, *map, o.rotated_last_step ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone);
    return view_scratch;
  }

  bool filtering_fine() const {
    return options.method == AssistMethod::kHandoff && options.handoff.states == RefindStates::kLegs &&
           options.handoff.fine_filter_share > 0.0;
  }

  // A following step of the fine forward filter: predicted to this step,
  // then the detection's likelihood or the negative view.
  void filter_fine(const Observation& o) {
    if (!filtering_fine() || fine_filter.size() == 0) return;
    const search::FineChain& chain = hmm.fine_chain();
    const std::int64_t now = std::llround(o.elapsed_s / dt_s);
    search::FineBelief next;
    for (; fine_filter_step < now; ++fine_filter_step) {
      chain.predict_into(fine_filter, next);
      fine_filter.swap(next);
    }
    if (o.person) {
      fine_filter = detection_update(*map, hmm, fine_filter, *o.person, options.handoff);
      return;
    }
    const std::vector<NodeId>& view = view_of(o);
    fine_filter = chain.observe_negative(fine_filter, view, o.pose.position());
  }

  // A detection while following: the tracked alternative restarts there.
  void seen_at(const Observation& o) {
    if (!tracking()) return;
    const std::size_t n = map->node_count();
    NodeId k = map->node_at(o.person->x_m, o.person->y_m);
    if (!k.valid()) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n; ++i) {
        const double d = distance_m(map->nodes[i].position, *o.person);
        if (d < best) {
          best = d;
          k = NodeId(static_cast<std::int32_t>(i));
        }
      }
    }
    tracked = search::Belief::Zero(static_cast<Eigen::Index>(n));
    tracked[static_cast<Eigen::Index>(k.index())] = 1.0;
    log_evidence_filter = log_evidence_tracked = 0.0;
    tracked_step = std::llround(o.elapsed_s / dt_s);
  }

  // An unseen step while following: the tracked HMM predicts and takes the
  // negative observation; both models' evidence grows by this step's.
  void unseen(const Observation& o) {
    if (!tracking() || tracked.size() == 0) return;
    const std::int64_t now = std::llround(o.elapsed_s / dt_s);
    for (; tracked_step < now; ++tracked_step) tracked = hmm.predict(tracked);
    const std::vector<NodeId>& view = view_of(o);
    const search::NegativeObservationUpdate u = hmm.observe_negative(tracked, view, o.pose.position());
    tracked = u.belief;
    log_evidence_tracked += std::log(std::max(u.miss_likelihood, 1e-300));
    log_evidence_filter += std::log(std::max(follow.filter().last_update_likelihood(), 1e-300));
  }

  // Follow -> re-find after lost_after_s unseen.
  Decision lose(const Observation& o) {
    if (options.method == AssistMethod::kRotate) {
      change(SessionMode::kRefinding, o.elapsed_s);
      recovery = Recovery::kRotating;
      recovery_start_s = o.elapsed_s;
      recovery_target = map->node_at(last_seen.x_m, last_seen.y_m);
      return recover(o);
    }
    std::optional<search::Belief> belief;
    if (options.method == AssistMethod::kHandoff && options.handoff.states == RefindStates::kLegs) {
      change(SessionMode::kRefinding, o.elapsed_s);
      last_alternative_weight = options.handoff.prior_mix;
      start_search(std::nullopt, o.elapsed_s,
                   fine_belief_from_filter(follow.filter(), hmm, options.handoff,
                                           filtering_fine() && fine_filter.size() > 0 ? &fine_filter : nullptr));
      return searched(o);
    }
    if (options.method == AssistMethod::kHandoff) {
      const search::Belief& alternative = tracked.size() > 0 ? tracked : hmm.occupation_likelihood();
      belief = belief_from_filter(follow.filter(), hmm, alternative, log_evidence_filter, log_evidence_tracked,
                                  options.handoff, &last_alternative_weight);
    }
    change(SessionMode::kRefinding, o.elapsed_s);
    start_search(std::move(belief), o.elapsed_s);
    return searched(o);
  }

  Decision decide(const Observation& o);

  Decision searched(const Observation& o) {
    Decision d = search->step(shifted(o, mode_start_s));
    d.mode = mode;
    d.finished = false;
    return d;
  }

  // The kRotate baseline: turn in place, then drive to the last seen node,
  // then search from the prior.
  Decision recover(const Observation& o) {
    Decision d;
    d.mode = mode;
    d.step = static_cast<std::int64_t>(std::llround(o.elapsed_s / dt_s));
    const Point2 here = o.pose.position();
    NodeId robot = map->node_at(here.x_m, here.y_m);
    d.robot_node = robot;
    if (recovery == Recovery::kRotating) {
      if (o.elapsed_s - recovery_start_s < options.rotate_s - 1e-9) {
        d.kind = DecisionKind::kObserve;
        d.target_node = robot;
        d.target_position = here;
        return d;
      }
      recovery = Recovery::kDriving;
    }
    if (recovery == Recovery::kDriving) {
      std::vector<NodeId> route;
      if (robot.valid() && recovery_target.valid()) route = robot_route(*map, robot, recovery_target);
      if (route.size() >= 2) {
        d.kind = DecisionKind::kMove;
        d.target_node = recovery_target;
        d.target_position = map->nodes[recovery_target.index()].position;
        d.route.assign(route.begin() + 1, route.end());
        for (NodeId v : d.route) d.waypoints.push_back(map->nodes[v.index()].position);
        d.stop = d.route.size() - 1;
        d.path = node_route_polyline(*map, route, /*robot=*/true);
        if (!d.path.empty()) d.path.front() = here;  // from where the robot stands
        return d;
      }
      // There (or no way there): search from the prior.
      recovery = Recovery::kNone;
      start_search(std::nullopt, o.elapsed_s);  // still re-finding: no change of mode
      return searched(o);
    }
    return searched(o);
  }
};

AssistSession::AssistSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
AssistSession::AssistSession(AssistSession&&) noexcept = default;
AssistSession& AssistSession::operator=(AssistSession&&) noexcept = default;
AssistSession::~AssistSession() = default;

AssistSession AssistSession::create(const CompiledMap& map, QTableFile tables, const AssistSessionOptions& options) {
  return create(map, std::make_shared<const QTableFile>(std::move(tables)), options);
}

AssistSession AssistSession::create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables,
                                    const AssistSessionOptions& options) {
  const std::string handoff = check_handoff_options(options.handoff);
  if (!handoff.empty()) fail("options.handoff", handoff);
  search::PersonHmm hmm = [&] {
    try {
      return search::PersonHmm::build(map, map.person, options.handoff.speed_classes);
    } catch (const std::invalid_argument& e) {
      fail("map.person", std::string("the person model does not fit the map: ") + e.what());
    }
  }();
  return create(map, std::move(tables), std::move(hmm), options);
}

AssistSession AssistSession::create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables,
                                    search::PersonHmm hmm, const AssistSessionOptions& options) {
  if (!(std::isfinite(options.lost_after_s) && options.lost_after_s > 0.0)) {
    fail("options.lost_after_s", "must be > 0 and finite");
  }
  if (!(std::isfinite(options.rotate_s) && options.rotate_s >= 0.0)) fail("options.rotate_s", "must be >= 0");
  if (!(options.max_duration_s > 0.0)) fail("options.max_duration_s", "must be > 0");
  const std::string handoff = check_handoff_options(options.handoff);
  if (!handoff.empty()) fail("options.handoff", handoff);
  if (hmm.node_count() != map.node_count() || hmm.fine_states().empty())
    fail("hmm", "the HMM is not PersonHmm::build of this map");
  if (hmm.fine_chain().speed_class_count() != options.handoff.speed_classes)
    fail("hmm", "the HMM's fine chain has " + std::to_string(hmm.fine_chain().speed_class_count()) +
                    " speed classes, the options ask for " + std::to_string(options.handoff.speed_classes) +
                    " (PersonHmm::build(map, person, speed_classes))");
  follow::FollowSessionOptions follow_options = options.follow;
  follow_options.max_duration_s = follow_options.lost_after_s = std::numeric_limits<double>::infinity();
  follow::FollowSession follow = follow::FollowSession::create(map, std::move(tables), follow_options);
  auto state = std::make_unique<State>(map, std::move(hmm), std::move(follow), options);
  // Checks the map for searching now, not at the first step.
  state->start_search(std::nullopt, 0.0);
  return AssistSession(std::move(state));
}

AssistSession AssistSession::load(const std::string& artifact_path, const std::string& q_tables_path,
                                  const AssistSessionOptions& options) {
  auto map = std::make_shared<const CompiledMap>(load_artifact(artifact_path));
  AssistSession session = create(*map, load_q_tables(q_tables_path), options);
  session.state_->owned = std::move(map);
  return session;
}

void AssistSession::reset() {
  State& s = *state_;
  s.follow.reset();
  auto fresh = std::make_unique<State>(*s.map, std::move(s.hmm), std::move(s.follow), s.options);
  fresh->owned = std::move(s.owned);
  fresh->start_search(std::nullopt, 0.0);
  state_ = std::move(fresh);
}

Decision AssistSession::step(const Observation& o) {
  Decision d = state_->decide(o);
  d.step = static_cast<std::int64_t>(std::llround(o.elapsed_s / state_->dt_s));  // the session's own clock
  return d;
}

Decision AssistSession::State::decide(const Observation& o) {
  State& s = *this;
  if (s.finished) return *s.finished;
  check_observation(o, *s.map, kSession, s.started ? std::optional<double>(s.last_elapsed_s) : std::nullopt);
  s.started = true;
  s.last_elapsed_s = o.elapsed_s;
  if (o.elapsed_s >= s.options.max_duration_s) {
    Decision d;
    d.mode = s.mode;
    d.finished = true;
    d.reason = GiveUpReason::kTimeLimit;
    d.robot_node = s.map->node_at(o.pose.x_m, o.pose.y_m);
    d.target_node = d.robot_node;
    d.target_position = o.pose.position();
    d.person_visible = o.person.has_value();
    d.person_position = o.person;
    s.finished = d;
    return d;
  }

  if (s.mode == SessionMode::kFollowing) {
    if (o.person) {
      s.last_seen_s = o.elapsed_s;
      s.last_seen = *o.person;
    } else if (o.elapsed_s - s.last_seen_s >= s.options.lost_after_s - 1e-9) {
      return s.lose(o);
    }
    Decision d = s.follow.step(shifted(o, s.mode_start_s));
    if (o.person) {
      s.seen_at(o);
    } else {
      s.unseen(o);
    }
    s.filter_fine(o);
    d.mode = s.mode;
    return d;
  }
  // Searching or re-finding.
  if (o.person) return s.start_following(o);
  if (s.recovery != State::Recovery::kNone) return s.recover(o);
  return s.searched(o);
}

SessionMode AssistSession::mode() const { return state_->mode; }
const std::vector<ModeChange>& AssistSession::mode_changes() const { return state_->changes; }
const search::Belief* AssistSession::search_belief() const {
  return state_->search ? &state_->search->belief() : nullptr;
}
const search::FineBelief* AssistSession::search_fine_belief() const {
  return state_->search ? state_->search->fine_belief() : nullptr;
}
const follow::GraphParticleFilter* AssistSession::filter() const {
  return state_->mode == SessionMode::kFollowing ? &state_->follow.filter() : nullptr;
}
double AssistSession::refind_alternative_weight() const { return state_->last_alternative_weight; }
const search::PersonHmm& AssistSession::hmm() const { return state_->hmm; }
const CompiledMap& AssistSession::map() const { return *state_->map; }
double AssistSession::step_seconds() const { return state_->dt_s; }
const AssistSessionOptions& AssistSession::options() const { return state_->options; }

}  // namespace foresight::assist
