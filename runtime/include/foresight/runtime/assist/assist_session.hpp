#pragma once
// Find, follow, find again (docs/assist.md): one robot-side session that
// searches for a person (ch. 6), follows them once found (ch. 5) and, when
// it has lost them for lost_after_s, searches again, handing its belief over
// each way:
//
//  * search -> follow: the particle filter starts at the detection, its legs
//    and destinations weighed by the search belief (Eq. H1,
//    belief_handoff.hpp);
//  * follow -> re-find: the search starts from what following knew per leg
//    of a typical path (the particles and an exact forward filter on the
//    HMM's fine chain) and tracks that chain (Eq. H2-legs; the node-level
//    H2 on request).
//
// It is shaped like search::SearchSession and follow::FollowSession: the
// same Observation in, the same Decision out (core/observation.hpp,
// core/decision.hpp), whose mode says which behaviour decided. The methods
// without a hand-off (kRestart, kRotate) are the baselines of `foresight
// assist-bench`.
//
// A session is a value (movable, not copyable); the map must outlive it
// (load() keeps its own). The contract shared by the three sessions:
// docs/api.md. Eigen and the standard library only.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/assist/belief_handoff.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/observation.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_session.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_session.hpp"

namespace foresight::assist {

enum class AssistMethod : std::uint8_t {
  kHandoff = 0,  // beliefs handed over both ways
  kRestart = 1,  // no hand-off: follow from a uniform guess of the legs, re-find from the prior
  kRotate = 2,   // kRestart, but on a loss first rotate (up to rotate_s), then drive to the last seen position
};
const char* to_string(AssistMethod method);
// "handoff", "restart", "rotate"; false for anything else.
bool parse_assist_method(const std::string& name, AssistMethod& out);

// The searches' options of an assist session: the full selector, and Eq.
// 39's c = 1000 (see AssistSessionOptions::search).
inline search::SearchSessionOptions default_search_options() {
  search::SearchSessionOptions o;
  o.selector = search::SelectorKind::kFull;
  o.selector_options.rotation_gain_c = 1000.0;
  return o;
}

struct AssistSessionOptions {
  AssistMethod method = AssistMethod::kHandoff;
  // Every search's options: the selector (full here), Eq. 39's c and the
  // switch to greedy; initial_belief, initial_fine_belief and
  // max_duration_s are ignored (the session decides them). c is 1000 here,
  // not the dissertation's 2: a search turns at an intersection on
  // the way only when the cone ahead holds practically none of the belief a
  // turn would see. A turn costs ceil(rotate_s / dt) steps, while a
  // handed-over person walks on; c was chosen on the calibration seed
  // among 2, 4 and 1000 (docs/results.md, "Hand-off ablation").
  search::SearchSessionOptions search = default_search_options();
  // Following: particles, i, the filter's seed (max_duration_s and
  // lost_after_s are ignored: see below).
  follow::FollowSessionOptions follow;
  HandoffOptions handoff;
  // Following: the person counts as lost after this long unseen. 6 s was
  // chosen on the calibration seed (docs/results.md, "The loss time"): the
  // sooner the hand-off, the closer the handed-over belief still is to the
  // person, while the learned policy, blind, turns in place.
  double lost_after_s = 6.0;
  // kRotate: how long it turns in place after a loss (the Nav2 following
  // server's 10 s) before it drives to where the person was last seen.
  double rotate_s = 10.0;
  // The session gives up (finished, GiveUpReason::kTimeLimit) at the first
  // observation whose elapsed_s reaches this. Default: never.
  double max_duration_s = std::numeric_limits<double>::infinity();
};

// A change of mode, for logs and pictures.
struct ModeChange {
  double time_s = 0.0;  // the observation's elapsed_s
  SessionMode from = SessionMode::kSearching;
  SessionMode to = SessionMode::kSearching;
};

class AssistSession {
 public:
  // Builds the HMM from map.person and the follow session from `tables`
  // (SessionError, naming the problem, for tables trained on another map, a
  // person model that does not fit, or bad options).
  static AssistSession create(const CompiledMap& map, QTableFile tables, const AssistSessionOptions& options = {});
  static AssistSession create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables,
                              const AssistSessionOptions& options = {});
  // The same with Q-tables shared by several sessions (read only) and the
  // HMM built before (PersonHmm::build(map, map.person)): what a benchmark
  // that starts a session per run uses.
  static AssistSession create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables, search::PersonHmm hmm,
                              const AssistSessionOptions& options = {});
  // Loads both files (ArtifactError / QTableFileError naming the file) and
  // keeps the map inside the session.
  static AssistSession load(const std::string& artifact_path, const std::string& q_tables_path,
                            const AssistSessionOptions& options = {});
  AssistSession(AssistSession&&) noexcept;
  AssistSession& operator=(AssistSession&&) noexcept;
  ~AssistSession();

  // One step. The first observation starts the search (elapsed_s 0 there);
  // SessionError for an observation check_observation refuses. After giving
  // up every call returns the finished decision.
  Decision step(const Observation& observation);
  // Starts afresh: searching from the prior, the clock at 0.
  void reset();

  SessionMode mode() const;
  const std::vector<ModeChange>& mode_changes() const;
  // While searching or re-finding: the belief (else nullptr).
  const search::Belief* search_belief() const;
  // The fine belief behind it while a re-finding search tracks the HMM's
  // fine chain (H2-legs), else null.
  const search::FineBelief* search_fine_belief() const;
  // While following: the particle filter (else nullptr).
  const follow::GraphParticleFilter* filter() const;
  // ε' of the last follow -> re-find hand-off (Eq. H2): the weight the
  // alternative belief got against the filter's (0 before any).
  double refind_alternative_weight() const;
  const search::PersonHmm& hmm() const;
  const CompiledMap& map() const;
  double step_seconds() const;
  const AssistSessionOptions& options() const;

 private:
  struct State;
  explicit AssistSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace foresight::assist
