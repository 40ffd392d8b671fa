#include "foresight/runtime/follow/follow_variant.hpp"

#include "foresight/runtime/follow/follow_relative_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace foresight::follow {
namespace {

// The guard's patience: one 360° observation (4 steps of 1.5 s on the
// shipped floors) and two more steps, well inside the 20 s a robot may stand
// still while it has lost the person.
constexpr int kStillGuardSteps = 6;
// A greedy action tried fewer times than this in training is not trusted.
constexpr int kMinVisits = 3;
// Trail: how long the robot looks round where it last saw the person before
// it heads for the prediction (12 s on the shipped floors: people who turned
// back into a side room come out again within it).
constexpr int kSearchSteps = 8;
// Prior: a learned action must be worth this much more than the heuristic's
// (in units of Eq. 31, where R_max = 10 000 and a step costs metres). Chosen on
// data/follow's training trajectories (docs/results.md, "Override margin").
constexpr double kOverrideMargin = 5000.0;
// Intercept: the predicted destination's weight above which the robot meets
// the person there rather than trail them. Chosen on data/follow's training
// trajectories (docs/results.md, "Intercept confidence").
constexpr double kInterceptConfidence = 0.9;
// Recover: the rates of the filter's augmented-MCL running means
// (particle_filter.hpp). The slow one is ROS amcl's default; the fast one was
// chosen on data/follow's training trajectories (docs/results.md, "Recovery
// rate"; amcl's default is 0.1).
constexpr double kRecoveryAlphaSlow = 0.001;
constexpr double kRecoveryAlphaFast = 0.03;
// Lean: the share of the particles the prediction moves ahead.
constexpr double kPredictionSample = 0.25;
// Relative: an action other than the rule is trusted where training took it
// this often with every feature of the state active (chosen on data/follow's
// training trajectories, docs/results.md).
constexpr int kRelativeMinVisits = 20;
// Detour: the robot's way from the person to the predicted destination is
// this much longer than the person's (1.5 times) before the robot stops
// trailing them: the robot drives no faster than they walk, so half as far
// again is a lead it can no longer make up by following.
constexpr double kDetourRatio = 0.5;
// Price: the 200 m failure price chosen on data/follow's training
// trajectories (kPathFailureCostM, follow_training.cpp), in units of their
// mean walk (27.2 m).
constexpr double kFailureWalks = 200.0 / FollowFeatures::kReferenceWalkM;

const std::vector<std::string>& chain() {
  static const std::vector<std::string> names = {
      "dissertation", "replacing", "unstuck",  "fallback", "trail", "prior", "sweep", "intercept", "recover", "pace",
      "lean",         "relative",  "pathcost", "detour",   "guard", "price", "scale", "meet",      "trust"};
  return names;
}

void apply(FollowVariant& v, const std::string& change, const std::string& whole) {
  if (change == "dissertation") return;
  if (change == "replacing")
    v.replacing_traces = true;
  else if (change == "seen")
    v.seen_in_state = true;
  else if (change == "shaping")
    v.potential_shaping = true;
  else if (change == "unstuck")
    v.still_guard_steps = kStillGuardSteps;
  else if (change == "fallback")
    v.min_visits = kMinVisits;
  else if (change == "trail") {
    v.heuristic = FollowHeuristic::kTrail;
    v.search_steps = kSearchSteps;
  } else if (change == "prior") {
    v.heuristic_prior = true;
    v.override_margin = kOverrideMargin;
  } else if (change == "sweep") {
    v.search_destinations = true;
  } else if (change == "intercept") {
    v.intercept_confidence = kInterceptConfidence;
  } else if (change == "recover") {
    v.recovery_alpha_slow = kRecoveryAlphaSlow;
    v.recovery_alpha_fast = kRecoveryAlphaFast;
  } else if (change == "pace") {
    v.speed_per_particle = true;
  } else if (change == "lean") {
    v.prediction_sample = kPredictionSample;
  } else if (change == "relative") {
    v.relative_state = true;
    // The rule is one of the relative actions (ties go to it), so no prior;
    // the visit counts are per (feature, action).
    v.min_visits = kRelativeMinVisits;
    v.heuristic_prior = false;
    v.override_margin = 0.0;
  } else if (change == "pathcost") {
    v.reward = FollowReward::kPath;
    v.gamma = 1.0;
  } else if (change == "pursue") {
    v.pursue = true;
  } else if (change == "detour") {
    v.detour_ratio = kDetourRatio;
  } else if (change == "guard") {
    v.hold_guard = true;
  } else if (change == "price") {
    v.failure_walks = kFailureWalks;
  } else if (change == "scale") {
    v.walk_scaled_features = true;
  } else if (change == "meet") {
    v.meet_tour = true;
  } else if (change == "trust") {
    v.values_in_view_only = true;
  } else if (change == "weigh") {
    v.weigh_look = true;
  } else if (change == "sure") {
    v.sure_hold = true;
  } else if (change == "coming") {
    v.coming_hold = true;
  } else if (change == "vouch") {
    v.vouch_values = true;
  } else if (change == "heuristic") {
    v.heuristic_only = true;
  } else {
    throw std::invalid_argument("unknown change '" + change + "' in following variant '" + whole +
                                "' (expected replacing, unstuck, fallback, trail, prior, sweep, intercept, recover, "
                                "pace, lean, relative, pathcost, pursue, detour, guard, price, scale, meet, trust, "
                                "weigh, sure, coming, vouch, seen, shaping, heuristic)");
  }
}

}  // namespace

const char* default_follow_variant() { return "scale"; }

double FollowVariant::feature_scale() const {
  return walk_scaled_features && walk_m > 0.0 ? walk_m / FollowFeatures::kReferenceWalkM : 1.0;
}

std::vector<std::string> FollowVariant::names() {
  std::vector<std::string> out = chain();
  out.insert(out.end(), {"seen", "shaping", "pursue", "weigh", "sure", "coming", "vouch", "heuristic", "default"});
  return out;
}

FollowVariant FollowVariant::named(const std::string& name) {
  const std::string resolved = name == "default" ? default_follow_variant() : name;
  FollowVariant v;
  v.name = resolved;
  if (resolved.find('+') != std::string::npos) {  // an explicit set of changes
    std::size_t from = 0;
    while (from <= resolved.size()) {
      const std::size_t to = std::min(resolved.find('+', from), resolved.size());
      apply(v, resolved.substr(from, to - from), name);
      from = to + 1;
    }
    return v;
  }
  const auto& list = chain();
  const auto at = std::find(list.begin(), list.end(), resolved);
  if (at != list.end()) {
    for (auto it = list.begin(); it <= at; ++it) apply(v, *it, name);
    return v;
  }
  if (resolved == "pursue") {  // side change, on the default
    v = named(default_follow_variant());
    v.name = resolved;
    apply(v, resolved, name);
    return v;
  }
  if (resolved == "weigh" || resolved == "sure" || resolved == "coming" || resolved == "vouch") {  // on the tour
    v = named(resolved == "weigh" ? "meet" : "weigh");
    v.name = resolved;
    apply(v, resolved, name);
    return v;
  }
  if (resolved == "seen" || resolved == "shaping") {  // side changes, on top of replacing traces
    apply(v, "replacing", name);
    apply(v, resolved, name);
    return v;
  }
  if (resolved == "heuristic") {  // the default's heuristic step with the guard, no Q-table
    for (const char* c :
         {"replacing", "unstuck", "trail", "sweep", "intercept", "recover", "pace", "lean", "detour", "heuristic"})
      apply(v, c, name);
    return v;
  }
  std::string known;
  for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown following variant '" + name + "' (expected " + known + ")");
}

std::map<std::string, std::string> FollowVariant::to_manifest() const {
  char margin[64], confidence[64];
  std::snprintf(margin, sizeof margin, "%.17g", override_margin);
  std::snprintf(confidence, sizeof confidence, "%.17g", intercept_confidence);
  std::map<std::string, std::string> m = {
      {"variant", name},
      {"variant.replacing_traces", replacing_traces ? "1" : "0"},
      {"variant.seen_in_state", seen_in_state ? "1" : "0"},
      {"variant.potential_shaping", potential_shaping ? "1" : "0"},
      {"variant.still_guard_steps", std::to_string(still_guard_steps)},
      {"variant.min_visits", std::to_string(min_visits)},
      {"variant.heuristic", heuristic == FollowHeuristic::kTrail ? "trail" : "prediction"},
      {"variant.search_steps", std::to_string(search_steps)},
      {"variant.heuristic_prior", heuristic_prior ? "1" : "0"},
      {"variant.override_margin", margin},
      {"variant.heuristic_only", heuristic_only ? "1" : "0"},
      {"variant.search_destinations", search_destinations ? "1" : "0"},
      {"variant.intercept_confidence", confidence}};
  // Written only when on, so tables of the variants without it stay as they were.
  if (recovery_alpha_fast > 0.0) {
    char slow[64], fast[64];
    std::snprintf(slow, sizeof slow, "%.17g", recovery_alpha_slow);
    std::snprintf(fast, sizeof fast, "%.17g", recovery_alpha_fast);
    m["variant.recovery_alpha_slow"] = slow;
    m["variant.recovery_alpha_fast"] = fast;
  }
  if (speed_per_particle) m["variant.speed_per_particle"] = "1";
  if (prediction_sample < 1.0) {
    char share[64];
    std::snprintf(share, sizeof share, "%.17g", prediction_sample);
    m["variant.prediction_sample"] = share;
  }
  if (relative_state) m["variant.relative_state"] = "1";
  if (pursue) m["variant.pursue"] = "1";
  if (detour_ratio > 0.0) {
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, "%.17g", detour_ratio);
    m["variant.detour_ratio"] = ratio;
  }
  if (hold_guard) m["variant.hold_guard"] = "1";
  if (meet_tour) m["variant.meet_tour"] = "1";
  if (weigh_look) m["variant.weigh_look"] = "1";
  if (sure_hold) m["variant.sure_hold"] = "1";
  if (coming_hold) m["variant.coming_hold"] = "1";
  if (vouch_values) m["variant.vouch_values"] = "1";
  if (values_in_view_only) m["variant.values_in_view_only"] = "1";
  auto put = [&m](const char* key, double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    m[key] = text;
  };
  if (failure_walks > 0.0) put("variant.failure_walks", failure_walks);
  if (walk_scaled_features) {
    m["variant.walk_scaled_features"] = "1";
    put("variant.walk_m", walk_m);
  }
  if (reward == FollowReward::kPath) m["variant.reward"] = "path";
  if (gamma > 0.0) {
    char g[64];
    std::snprintf(g, sizeof g, "%.17g", gamma);
    m["variant.gamma"] = g;
  }
  return m;
}

ParticleFilterOptions FollowVariant::filter_options(ParticleFilterOptions base) const {
  base.recovery_alpha_slow = recovery_alpha_slow;
  base.recovery_alpha_fast = recovery_alpha_fast;
  base.speed_per_particle = speed_per_particle;
  base.prediction_sample = prediction_sample;
  return base;
}

FollowVariant FollowVariant::from_manifest(const std::map<std::string, std::string>& manifest) {
  FollowVariant v;
  auto text = [&](const char* key) -> const std::string* {
    const auto it = manifest.find(key);
    return it == manifest.end() ? nullptr : &it->second;
  };
  auto bad = [](const char* key, const std::string& what, const std::string& got) {
    return std::invalid_argument(std::string("Q-table manifest: ") + key + " must be " + what + " (got '" + got + "')");
  };
  auto flag = [&](const char* key) {
    const std::string* t = text(key);
    if (t == nullptr) return false;
    if (*t != "0" && *t != "1") throw bad(key, "0 or 1", *t);
    return *t == "1";
  };
  auto count = [&](const char* key) {
    const std::string* t = text(key);
    if (t == nullptr) return 0;
    std::size_t used = 0;
    int value = -1;
    try {
      value = std::stoi(*t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t->size() || value < 0) throw bad(key, "a count >= 0", *t);
    return value;
  };
  auto number = [&](const char* key) {
    const std::string* t = text(key);
    if (t == nullptr) return 0.0;
    std::size_t used = 0;
    double value = -1.0;
    try {
      value = std::stod(*t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t->size() || !std::isfinite(value) || value < 0.0) throw bad(key, "a finite number >= 0", *t);
    return value;
  };
  if (const std::string* n = text("variant")) v.name = *n;
  v.replacing_traces = flag("variant.replacing_traces");
  v.seen_in_state = flag("variant.seen_in_state");
  v.potential_shaping = flag("variant.potential_shaping");
  v.still_guard_steps = count("variant.still_guard_steps");
  v.min_visits = count("variant.min_visits");
  if (const std::string* h = text("variant.heuristic")) {
    if (*h == "trail")
      v.heuristic = FollowHeuristic::kTrail;
    else if (*h != "prediction")
      throw bad("variant.heuristic", "prediction or trail", *h);
  }
  v.search_steps = count("variant.search_steps");
  v.heuristic_prior = flag("variant.heuristic_prior");
  v.override_margin = number("variant.override_margin");
  v.heuristic_only = flag("variant.heuristic_only");
  v.search_destinations = flag("variant.search_destinations");
  v.intercept_confidence = number("variant.intercept_confidence");
  if (v.intercept_confidence > 1.0)
    throw bad("variant.intercept_confidence", "a weight in [0, 1]",
              text("variant.intercept_confidence") ? *text("variant.intercept_confidence") : "");
  v.recovery_alpha_slow = number("variant.recovery_alpha_slow");
  v.recovery_alpha_fast = number("variant.recovery_alpha_fast");
  if (!valid_recovery_rates(v.recovery_alpha_slow, v.recovery_alpha_fast))
    throw bad("variant.recovery_alpha_fast", "above variant.recovery_alpha_slow (> 0) and at most 1",
              text("variant.recovery_alpha_fast") ? *text("variant.recovery_alpha_fast") : "");
  v.speed_per_particle = flag("variant.speed_per_particle");
  if (text("variant.prediction_sample") != nullptr) {
    v.prediction_sample = number("variant.prediction_sample");
    if (!(v.prediction_sample > 0.0 && v.prediction_sample <= 1.0))
      throw bad("variant.prediction_sample", "a share in (0, 1]", *text("variant.prediction_sample"));
  }
  v.relative_state = flag("variant.relative_state");
  v.pursue = flag("variant.pursue");
  v.detour_ratio = number("variant.detour_ratio");
  v.hold_guard = flag("variant.hold_guard");
  v.meet_tour = flag("variant.meet_tour");
  v.weigh_look = flag("variant.weigh_look");
  v.sure_hold = flag("variant.sure_hold");
  v.coming_hold = flag("variant.coming_hold");
  v.vouch_values = flag("variant.vouch_values");
  v.values_in_view_only = flag("variant.values_in_view_only");
  v.failure_walks = number("variant.failure_walks");
  v.walk_scaled_features = flag("variant.walk_scaled_features");
  v.walk_m = number("variant.walk_m");
  if (const std::string* r = text("variant.reward")) {
    if (*r == "path")
      v.reward = FollowReward::kPath;
    else if (*r != "eq31")
      throw bad("variant.reward", "eq31 or path", *r);
  }
  v.gamma = number("variant.gamma");
  if (v.gamma > 1.0) throw bad("variant.gamma", "a discount in [0, 1]", *text("variant.gamma"));
  return v;
}

}  // namespace foresight::follow
