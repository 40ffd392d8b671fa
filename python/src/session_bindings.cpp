// foresight.SearchSession, FollowSession and AssistSession (docs/api.md,
// docs/python.md): each keeps its map alive, answers step() with the GIL
// released, and takes keyword options that mirror its C++ options struct.
#include <mutex>

#include "bindings.hpp"
#include "foresight/runtime/assist/assist_session.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_session.hpp"
#include "foresight/runtime/search/search_session.hpp"
#include "options.hpp"

namespace foresight::python {
namespace {

using assist::AssistSessionOptions;
using follow::FollowSessionOptions;
using search::SearchSessionOptions;

std::string selector_name(search::SelectorKind k) { return search::to_string(k); }

py::object belief_array(const Eigen::VectorXd& b) { return vector_array(b.data(), static_cast<std::size_t>(b.size())); }

py::object particle_positions(const follow::GraphParticleFilter& f) {
  std::vector<Point2> p;
  p.reserve(f.particles().size());
  for (const follow::Particle& x : f.particles()) p.push_back(f.particle_position(x));
  return points_array(p);
}

py::object histogram_array(const follow::GraphParticleFilter& f) {
  const std::vector<double> h = f.node_histogram();
  return vector_array(h.data(), h.size());
}

// ---- Option tables.

const std::vector<OptionField<SearchSessionOptions>>& search_fields() {
  using O = SearchSessionOptions;
  static const std::vector<OptionField<O>> fields = {
      {"selector", "'greedy', 'one-step', 'limited', 'full' or 'pomcp'",
       [](const O& o) { return py::cast(selector_name(o.selector)); },
       [](O& o, const py::handle& v) { o.selector = search::selector_from_string(v.cast<std::string>()); }},
      field<O, std::uint64_t>("seed", "the POMCP selector's random stream (the other selectors draw nothing)",
                              [](O& o) -> std::uint64_t& { return o.selector_options.pomcp.seed; }),
      field<O, double>("switch_to_greedy_after_s", "hand over to greedy after this search time (Table 4)",
                       [](O& o) -> double& { return o.switch_to_greedy_after_s; }),
      field<O, double>("arrival_tolerance_m", "a route node counts as reached within this distance",
                       [](O& o) -> double& { return o.arrival_tolerance_m; }),
      field<O, double>("max_duration_s", "give up ('time_limit') once elapsed_s reaches this",
                       [](O& o) -> double& { return o.max_duration_s; }),
      field<O, double>("rotation_gain_c", "Eq. 39's c (the full selector)",
                       [](O& o) -> double& { return o.selector_options.rotation_gain_c; }),
      {"one_step_target", "one-step's target: 'node' or 'destination'",
       [](const O& o) { return py::cast(std::string(search::to_string(o.selector_options.one_step_target))); },
       [](O& o, const py::handle& v) {
         o.selector_options.one_step_target = search::one_step_target_from_string(v.cast<std::string>());
       }},
      {"one_step_move", "one-step's move: 'time-step' or 'edge'",
       [](const O& o) { return py::cast(std::string(search::to_string(o.selector_options.one_step_move))); },
       [](O& o, const py::handle& v) {
         o.selector_options.one_step_move = search::one_step_move_from_string(v.cast<std::string>());
       }},
      field<O, int>("pomcp_simulations", "POMCP: simulations per decision",
                    [](O& o) -> int& { return o.selector_options.pomcp.simulations; }),
      field<O, double>("pomcp_time_budget_ms", "POMCP: > 0 simulates for this wall time instead",
                       [](O& o) -> double& { return o.selector_options.pomcp.time_budget_ms; }),
      field<O, int>("pomcp_particles", "POMCP: belief particles",
                    [](O& o) -> int& { return o.selector_options.pomcp.particles; }),
      field<O, int>("pomcp_horizon_steps", "POMCP: planning horizon in steps",
                    [](O& o) -> int& { return o.selector_options.pomcp.horizon_steps; }),
      field<O, double>("pomcp_discount", "POMCP: discount per step",
                       [](O& o) -> double& { return o.selector_options.pomcp.discount; }),
      field<O, double>("pomcp_ucb_c", "POMCP: UCB exploration constant",
                       [](O& o) -> double& { return o.selector_options.pomcp.ucb_c; }),
      field<O, double>("pomcp_reinvigorate_share", "POMCP: share of particles reinvigorated",
                       [](O& o) -> double& { return o.selector_options.pomcp.reinvigorate_share; }),
      {"initial_belief", "None, or N non-negative floats with a positive sum to start from",
       [](const O& o) { return o.initial_belief ? belief_array(*o.initial_belief) : py::object(py::none()); },
       [](O& o, const py::handle& v) {
         if (v.is_none()) {
           o.initial_belief.reset();
           return;
         }
         const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
         if (!a || a.ndim() != 1) throw py::value_error("initial_belief must be a 1-D array of N floats");
         o.initial_belief = Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
       }},
  };
  return fields;
}

// The particle filter's fields, reached through `filter` of an options struct.
template <typename O, typename Filter>
void add_filter_fields(std::vector<OptionField<O>>& out, Filter filter) {
  out.push_back(field<O, std::size_t>("particles", "particle count",
                                      [filter](O& o) -> std::size_t& { return filter(o).particle_count; }));
  out.push_back(field<O, int>("prediction_steps", "i of the i-steps-ahead prediction",
                              [filter](O& o) -> int& { return filter(o).prediction_steps; }));
  out.push_back(field<O, double>("speed_mps", "the filter's walking speed (<= 0: the middle of the person's range)",
                                 [filter](O& o) -> double& { return filter(o).speed_mps; }));
  out.push_back(field<O, double>("motion_sigma_fraction", "sigma of the step length, as a share of v dt",
                                 [filter](O& o) -> double& { return filter(o).motion_sigma_fraction; }));
  out.push_back(field<O, double>("detour_probability", "per step: leave the path",
                                 [filter](O& o) -> double& { return filter(o).detour_probability; }));
  out.push_back(field<O, double>("observation_sigma_m", "detection likelihood width",
                                 [filter](O& o) -> double& { return filter(o).observation_sigma_m; }));
  out.push_back(field<O, double>("resample_threshold", "resample when N_eff < this share of the particles",
                                 [filter](O& o) -> double& { return filter(o).resample_threshold; }));
}

const std::vector<OptionField<FollowSessionOptions>>& follow_fields() {
  using O = FollowSessionOptions;
  static const std::vector<OptionField<O>> fields = [] {
    std::vector<OptionField<O>> f = {
        field<O, std::uint64_t>("seed", "the particle filter's random streams",
                                [](O& o) -> std::uint64_t& { return o.seed; }),
        field<O, double>("max_duration_s", "give up ('time_limit') once elapsed_s reaches this",
                         [](O& o) -> double& { return o.max_duration_s; }),
        field<O, double>("lost_after_s", "give up ('person_lost') after this long without a detection",
                         [](O& o) -> double& { return o.lost_after_s; }),
    };
    add_filter_fields(f, [](O& o) -> follow::ParticleFilterOptions& { return o.filter; });
    return f;
  }();
  return fields;
}

const std::vector<OptionField<AssistSessionOptions>>& assist_fields() {
  using O = AssistSessionOptions;
  static const std::vector<OptionField<O>> fields = [] {
    std::vector<OptionField<O>> f = {
        {"method", "'handoff', 'restart' or 'rotate'",
         [](const O& o) { return py::cast(std::string(assist::to_string(o.method))); },
         [](O& o, const py::handle& v) {
           const std::string name = v.cast<std::string>();
           if (!assist::parse_assist_method(name, o.method))
             throw py::value_error("method must be 'handoff', 'restart' or 'rotate', not '" + name + "'");
         }},
        {"selector", "the searches' selector: 'greedy', 'one-step', 'limited', 'full' or 'pomcp'",
         [](const O& o) { return py::cast(selector_name(o.search.selector)); },
         [](O& o, const py::handle& v) { o.search.selector = search::selector_from_string(v.cast<std::string>()); }},
        {"seed", "the particle filter's streams and the POMCP selector's",
         [](const O& o) { return py::cast(o.follow.seed); },
         [](O& o, const py::handle& v) {
           o.follow.seed = o.search.selector_options.pomcp.seed = v.cast<std::uint64_t>();
         }},
        field<O, double>("lost_after_s", "search again after this long without a detection",
                         [](O& o) -> double& { return o.lost_after_s; }),
        field<O, double>("rotate_s", "method 'rotate': how long it turns after a loss",
                         [](O& o) -> double& { return o.rotate_s; }),
        field<O, double>("max_duration_s", "give up ('time_limit') once elapsed_s reaches this",
                         [](O& o) -> double& { return o.max_duration_s; }),
        field<O, double>("switch_to_greedy_after_s", "the searches hand over to greedy after this search time",
                         [](O& o) -> double& { return o.search.switch_to_greedy_after_s; }),
        field<O, double>("rotation_gain_c", "the searches' Eq. 39 c",
                         [](O& o) -> double& { return o.search.selector_options.rotation_gain_c; }),
        field<O, double>("arrival_tolerance_m", "a route node counts as reached within this distance",
                         [](O& o) -> double& { return o.search.arrival_tolerance_m; }),
        field<O, double>("handoff_detection_sigma_m", "hand-off: the detection's sigma",
                         [](O& o) -> double& { return o.handoff.detection_sigma_m; }),
        field<O, double>("handoff_radius_m", "hand-off: legs within this distance of a detection",
                         [](O& o) -> double& { return o.handoff.radius_m; }),
        field<O, double>("handoff_prior_mix", "hand-off: the prior's share in a re-find belief",
                         [](O& o) -> double& { return o.handoff.prior_mix; }),
        field<O, double>("handoff_fine_filter_share", "hand-off: the fine forward filter's share",
                         [](O& o) -> double& { return o.handoff.fine_filter_share; }),
        field<O, int>("speed_classes", "hand-off: speed classes of the HMM's fine chain",
                      [](O& o) -> int& { return o.handoff.speed_classes; }),
    };
    add_filter_fields(f, [](O& o) -> follow::ParticleFilterOptions& { return o.follow.filter; });
    return f;
  }();
  return fields;
}

std::shared_ptr<const QTableFile> load_policy(const std::string& path) {
  py::gil_scoped_release release;
  return std::make_shared<const QTableFile>(load_q_tables(path));
}

// ---- The wrappers: the session, the map it needs, a lock for step().

struct PySearchSession {
  MapHandle map;
  SearchSessionOptions options;
  std::optional<search::SearchSession> session;
  std::mutex lock;
};

struct PyFollowSession {
  MapHandle map;
  FollowSessionOptions options;
  std::optional<std::string> start;
  std::optional<follow::FollowSession> session;
  std::mutex lock;
};

struct PyAssistSession {
  MapHandle map;
  AssistSessionOptions options;
  std::optional<assist::AssistSession> session;
  std::mutex lock;
};

template <typename W>
Decision step_locked(W& w, const Observation& o) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> guard(w.lock);
  return w.session->step(o);
}

template <typename W>
void reset_locked(W& w) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> guard(w.lock);
  w.session->reset();
}

// Runs `f(session)` under the wrapper's lock, without the GIL.
template <typename W, typename F>
void locked(W& w, F f) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> guard(w.lock);
  f(*w.session);
}

}  // namespace

void bind_sessions(py::module_& m) {
  const SearchSessionOptions search_defaults;
  py::class_<PySearchSession, std::shared_ptr<PySearchSession>>(
      m, "SearchSession",
      ("Finding a person (dissertation ch. 6): an HMM belief over the graph nodes and a search-location "
       "selector. Call step() once per step (every step_seconds) with an Observation; a detection ends the "
       "search. Options (keyword, the C++ SearchSessionOptions' defaults):" +
       options_doc(search_fields()))
          .c_str())
      .def(py::init([](const MapHandle& map, const std::string& selector, std::uint64_t seed, const py::kwargs& kw) {
             auto w = std::make_shared<PySearchSession>();
             w->map = map;
             w->options.selector = search::selector_from_string(selector);
             w->options.selector_options.pomcp.seed = seed;
             apply_options("SearchSession", search_fields(), kw, w->options);
             py::gil_scoped_release release;
             w->session.emplace(search::SearchSession::create(*map->map, w->options));
             return w;
           }),
           py::arg("map"), py::arg("selector") = selector_name(search_defaults.selector),
           py::arg("seed") = search_defaults.selector_options.pomcp.seed,
           "SearchSession(map, selector='limited', seed=1, **options); SessionError for bad options.")
      .def("step", &step_locked<PySearchSession>, py::arg("observation"),
           "One step: the belief is predicted and updated, the plan advanced; returns the Decision. "
           "SessionError for an observation the session refuses (NaN pose, time running backwards, a person "
           "outside the map).")
      .def("reset", &reset_locked<PySearchSession>, "Starts the search afresh (initial belief, no plan, clock 0).")
      .def_property_readonly(
          "belief", [](const PySearchSession& w) { return belief_array(w.session->belief()); },
          "The belief over the N nodes after the last step (sums to 1), a copy.")
      .def_property_readonly(
          "finished", [](const PySearchSession& w) { return w.session->finished(); },
          "The person was found, or the session gave up.")
      .def_property_readonly(
          "step_seconds", [](const PySearchSession& w) { return w.session->step_seconds(); },
          "The step the HMM was learned for: call step() this often.")
      .def_property_readonly(
          "rotation_steps", [](const PySearchSession& w) { return w.session->rotation_steps(); },
          "Steps of one 360° observation.")
      .def_property_readonly(
          "map", [](const PySearchSession& w) { return w.map; }, "The map the session searches.")
      .def_property_readonly(
          "options", [](const PySearchSession& w) { return options_dict(search_fields(), w.options); },
          "The session's options.")
      .def_static(
          "defaults", [] { return options_dict(search_fields(), SearchSessionOptions{}); },
          "The default options (those of the C++ SearchSessionOptions).");

  py::class_<PyFollowSession, std::shared_ptr<PyFollowSession>>(
      m, "FollowSession",
      ("Following a person under occlusions (dissertation ch. 5): a particle filter over the typical paths and "
       "a policy (learned Q-tables, or without `policy` the heuristic rule). It starts at the first observation "
       "with a detection (or at `start`, a destination's name). Options (keyword, the C++ "
       "FollowSessionOptions' defaults):" +
       options_doc(follow_fields()))
          .c_str())
      .def(py::init([](const MapHandle& map, const py::object& policy, std::uint64_t seed,
                       const std::optional<std::string>& start, const py::kwargs& kw) {
             auto w = std::make_shared<PyFollowSession>();
             w->map = map;
             w->options.seed = seed;
             w->start = start;
             apply_options("FollowSession", follow_fields(), kw, w->options);
             std::shared_ptr<const QTableFile> tables;
             if (!policy.is_none()) tables = load_policy(py::str(policy));
             py::gil_scoped_release release;
             w->session.emplace(tables ? follow::FollowSession::create(*map->map, tables, w->options)
                                       : follow::FollowSession::create(*map->map, w->options));
             if (start) w->session->start(*start);
             return w;
           }),
           py::arg("map"), py::arg("policy") = py::none(), py::arg("seed") = FollowSessionOptions{}.seed,
           py::arg("start") = py::none(),
           "FollowSession(map, policy=None or a .fsq path, seed=1, start=None or a destination name, **options)")
      .def("step", &step_locked<PyFollowSession>, py::arg("observation"),
           "One step: the filter takes the detection (or the nodes in view) and the policy decides. Before the "
           "person was seen it answers 'wait'. SessionError for an observation the session refuses.")
      .def(
          "reset",
          [](PyFollowSession& w) {
            locked(w, [&](follow::FollowSession& s) {
              s.reset();
              if (w.start) s.start(*w.start);
            });
          },
          "Back to the start: waiting for the first detection (or at `start` again).")
      .def(
          "start",
          [](PyFollowSession& w, const std::string& destination) {
            locked(w, [&](follow::FollowSession& s) { s.start(destination); });
          },
          py::arg("destination"), "The person sets off from this destination now.")
      .def(
          "start_at",
          [](PyFollowSession& w, const py::object& xy) {
            const Point2 p = point_from(xy, "position");
            locked(w, [&](follow::FollowSession& s) { s.start_at(p); });
          },
          py::arg("position"), "The person was just seen at (x, y): follow from there.")
      .def_property_readonly(
          "started", [](const PyFollowSession& w) { return w.session->started(); }, "Someone is being followed.")
      .def_property_readonly(
          "particles",
          [](const PyFollowSession& w) {
            return w.session->started() ? particle_positions(w.session->filter()) : py::object(py::none());
          },
          "The particles' positions, a P x 2 array (None before the start).")
      .def_property_readonly(
          "belief",
          [](const PyFollowSession& w) {
            return w.session->started() ? histogram_array(w.session->filter()) : py::object(py::none());
          },
          "The particles' weight per node (N floats summing to 1; None before the start).")
      .def_property_readonly(
          "step_seconds", [](const PyFollowSession& w) { return w.session->step_seconds(); }, "The filter's step.")
      .def_property_readonly(
          "map", [](const PyFollowSession& w) { return w.map; }, "The map.")
      .def_property_readonly(
          "options", [](const PyFollowSession& w) { return options_dict(follow_fields(), w.options); },
          "The session's options.")
      .def_static(
          "defaults", [] { return options_dict(follow_fields(), FollowSessionOptions{}); },
          "The default options (those of the C++ FollowSessionOptions).");

  const AssistSessionOptions assist_defaults;
  py::class_<PyAssistSession, std::shared_ptr<PyAssistSession>>(
      m, "AssistSession",
      ("Find, follow, find again (docs/assist.md): searches until the person is seen, follows them, searches "
       "again from what following knew after losing them for lost_after_s. Options (keyword, the C++ "
       "AssistSessionOptions' defaults):" +
       options_doc(assist_fields()))
          .c_str())
      .def(py::init([](const MapHandle& map, const std::string& policy, std::uint64_t seed, const py::kwargs& kw) {
             auto w = std::make_shared<PyAssistSession>();
             w->map = map;
             w->options.follow.seed = w->options.search.selector_options.pomcp.seed = seed;
             apply_options("AssistSession", assist_fields(), kw, w->options);
             std::shared_ptr<const QTableFile> tables = load_policy(policy);
             py::gil_scoped_release release;
             w->session.emplace(assist::AssistSession::create(*map->map, tables, w->options));
             return w;
           }),
           py::arg("map"), py::arg("policy"), py::arg("seed") = assist_defaults.follow.seed,
           "AssistSession(map, policy=a .fsq path, seed=1, **options)")
      .def("step", &step_locked<PyAssistSession>, py::arg("observation"),
           "One step; the decision's mode says which behaviour decided. SessionError for an observation the "
           "session refuses.")
      .def("reset", &reset_locked<PyAssistSession>, "Starts afresh: searching from the prior, clock 0.")
      .def_property_readonly(
          "mode", [](const PyAssistSession& w) { return std::string(to_string(w.session->mode())); },
          "'searching', 'following' or 'refinding'.")
      .def_property_readonly(
          "belief",
          [](const PyAssistSession& w) -> py::object {
            if (const search::Belief* b = w.session->search_belief()) return belief_array(*b);
            if (const follow::GraphParticleFilter* f = w.session->filter()) return histogram_array(*f);
            return py::none();
          },
          "The belief over the N nodes: the search's while searching, the particles' weight per node while "
          "following (sums to 1).")
      .def_property_readonly(
          "particles",
          [](const PyAssistSession& w) {
            const follow::GraphParticleFilter* f = w.session->filter();
            return f ? particle_positions(*f) : py::object(py::none());
          },
          "While following: the particles' positions (P x 2); else None.")
      .def_property_readonly(
          "step_seconds", [](const PyAssistSession& w) { return w.session->step_seconds(); }, "The step.")
      .def_property_readonly(
          "map", [](const PyAssistSession& w) { return w.map; }, "The map.")
      .def_property_readonly(
          "options", [](const PyAssistSession& w) { return options_dict(assist_fields(), w.options); },
          "The session's options.")
      .def_static(
          "defaults", [] { return options_dict(assist_fields(), AssistSessionOptions{}); },
          "The default options (those of the C++ AssistSessionOptions).");
}

}  // namespace foresight::python
