// foresight.TeamSession and foresight.TeamMethod (docs/team-search.md,
// docs/python.md): K robots sharing one belief, one Observation in and one
// Decision out per robot and step, as the other sessions with a list.
#include <mutex>

#include "bindings.hpp"
#include "foresight/runtime/search/team_session.hpp"
#include "options.hpp"

namespace foresight::python {
namespace {

using search::TeamMethod;
using search::TeamSessionOptions;

// The method option: a TeamMethod or its name.
TeamMethod team_method_from(const py::handle& v) {
  if (py::isinstance<TeamMethod>(v)) return v.cast<TeamMethod>();
  return search::team_method_from_string(v.cast<std::string>());
}

const std::vector<OptionField<TeamSessionOptions>>& team_fields() {
  using O = TeamSessionOptions;
  static const std::vector<OptionField<O>> fields = {
      {"method", "'coordinated', 'shared' or 'independent' (or a TeamMethod)",
       [](const O& o) { return py::cast(std::string(search::to_string(o.method))); },
       [](O& o, const py::handle& v) { o.method = team_method_from(v); }},
      {"selector", "every robot's selector: 'greedy', 'one-step', 'limited', 'full' or 'pomcp'",
       [](const O& o) { return py::cast(std::string(search::to_string(o.selector))); },
       [](O& o, const py::handle& v) { o.selector = search::selector_from_string(v.cast<std::string>()); }},
      field<O, int>("robots", "robots in the team at the start (ids 0 .. robots - 1)",
                    [](O& o) -> int& { return o.robots; }),
      field<O, std::uint64_t>("seed", "the POMCP selector's random stream (the other selectors draw nothing)",
                              [](O& o) -> std::uint64_t& { return o.selector_options.pomcp.seed; }),
      field<O, double>("switch_to_greedy_after_s", "each robot hands over to greedy after this search time",
                       [](O& o) -> double& { return o.switch_to_greedy_after_s; }),
      field<O, double>("arrival_tolerance_m", "a route node counts as reached within this distance",
                       [](O& o) -> double& { return o.arrival_tolerance_m; }),
      field<O, double>("max_duration_s", "give up ('time_limit') once elapsed_s reaches this",
                       [](O& o) -> double& { return o.max_duration_s; }),
      field<O, double>("rotation_gain_c", "Eq. 39's c (the full selector)",
                       [](O& o) -> double& { return o.selector_options.rotation_gain_c; }),
  };
  return fields;
}

struct PyTeamSession {
  MapHandle map;
  TeamSessionOptions options;
  std::optional<search::TeamSession> session;
  std::mutex lock;
};

py::object belief_array(const search::Belief& b) { return vector_array(b.data(), static_cast<std::size_t>(b.size())); }

// Runs `f(session)` under the wrapper's lock, without the GIL.
template <typename F>
auto locked(PyTeamSession& w, F f) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> guard(w.lock);
  return f(*w.session);
}

}  // namespace

void bind_team(py::module_& m) {
  py::enum_<TeamMethod>(m, "TeamMethod", "How a team's robots choose their search locations (docs/team-search.md).")
      .value("coordinated", TeamMethod::kCoordinated,
             "one shared belief; each robot's choice discounts the other robots' planned looks")
      .value("shared", TeamMethod::kShared, "one shared belief; every robot picks alone")
      .value("independent", TeamMethod::kIndependent, "every robot keeps its own belief from its own views");

  const TeamSessionOptions defaults;
  py::class_<PyTeamSession, std::shared_ptr<PyTeamSession>>(
      m, "TeamSession",
      ("Several robots searching for one person together (docs/team-search.md): one HMM belief that every "
       "robot's observations update. Call step() once per step with one Observation per robot, in the order "
       "of `robots`; it returns one Decision per robot. A detection by any robot ends the search. Options "
       "(keyword, the C++ TeamSessionOptions' defaults):" +
       options_doc(team_fields()))
          .c_str())
      .def(py::init([](const MapHandle& map, const py::object& method, int robots, const py::kwargs& kw) {
             auto w = std::make_shared<PyTeamSession>();
             w->map = map;
             w->options.method = team_method_from(method);
             w->options.robots = robots;
             apply_options("TeamSession", team_fields(), kw, w->options);
             py::gil_scoped_release release;
             w->session.emplace(search::TeamSession::create(*map->map, w->options));
             return w;
           }),
           py::arg("map"), py::arg("method") = std::string(search::to_string(defaults.method)),
           py::arg("robots") = defaults.robots,
           "TeamSession(map, method='coordinated', robots=1, **options); SessionError for bad options.")
      .def(
          "step",
          [](PyTeamSession& w, const std::vector<Observation>& observations) {
            return locked(w, [&](search::TeamSession& s) { return s.step(observations); });
          },
          py::arg("observations"),
          "One step: a list of Observations (one per robot, robots order, all of the same step); returns the "
          "list of Decisions in that order. SessionError for the wrong number of observations, observations of "
          "different steps or one a session refuses.")
      .def(
          "add_robot", [](PyTeamSession& w) { return locked(w, [](search::TeamSession& s) { return s.add_robot(); }); },
          "A robot joins (it reports from the next step on); returns its id (ids are never reused).")
      .def(
          "remove_robot",
          [](PyTeamSession& w, int id) { locked(w, [&](search::TeamSession& s) { s.remove_robot(id); }); },
          py::arg("id"), "The robot leaves; its plan no longer counts. SessionError for an id not in the team.")
      .def_property_readonly(
          "robots", [](const PyTeamSession& w) { return w.session->robots(); },
          "The robots' ids, in the order step() takes and returns them.")
      .def_property_readonly(
          "belief", [](const PyTeamSession& w) { return belief_array(w.session->belief()); },
          "The shared belief over the N nodes (independent: the first robot's), a copy.")
      .def(
          "robot_belief", [](const PyTeamSession& w, int id) { return belief_array(w.session->belief(id)); },
          py::arg("id"), "The belief robot `id` plans on, a copy. SessionError for an unknown id.")
      .def(
          "last_decision", [](const PyTeamSession& w, int id) { return w.session->last_decision(id); }, py::arg("id"),
          "Robot `id`'s last Decision. SessionError for an unknown id.")
      .def_property_readonly(
          "method", [](const PyTeamSession& w) { return w.session->method(); }, "The TeamMethod.")
      .def_property_readonly(
          "finished", [](const PyTeamSession& w) { return w.session->finished(); },
          "The person was found, or the session gave up.")
      .def_property_readonly(
          "step_seconds", [](const PyTeamSession& w) { return w.session->step_seconds(); },
          "The step the HMM was learned for: call step() this often.")
      .def_property_readonly(
          "map", [](const PyTeamSession& w) { return w.map; }, "The map the team searches.")
      .def_property_readonly(
          "options", [](const PyTeamSession& w) { return options_dict(team_fields(), w.options); },
          "The session's options (robots: the team at the start).")
      .def_static(
          "defaults", [] { return options_dict(team_fields(), TeamSessionOptions{}); },
          "The default options (those of the C++ TeamSessionOptions).");
}

}  // namespace foresight::python
