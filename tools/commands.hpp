#pragma once
// The `foresight` subcommands. Each parses its arguments, calls the libraries,
// prints, and returns the exit code: 0 ok, 1 no solution / runtime failure,
// 2 bad input or usage (one line on `err` naming file, field and problem).
#include <iosfwd>
#include <string>
#include <vector>

namespace foresight::cli {

using Args = std::vector<std::string>;

int run_compile(const Args& args, std::ostream& out, std::ostream& err);
int run_info(const Args& args, std::ostream& out, std::ostream& err);
int run_export(const Args& args, std::ostream& out, std::ostream& err);
int run_render(const Args& args, std::ostream& out, std::ostream& err);
// The interactive map viewer: one self-contained HTML page (render/view_page.hpp).
int run_view(const Args& args, std::ostream& out, std::ostream& err);
// An executable SE(2) route for the robot's footprint (OMPL).
int run_route(const Args& args, std::ostream& out, std::ostream& err);
// People finding (chapter 6): paired evaluation, time-limit calibration, bar charts.
int run_find_bench(const Args& args, std::ostream& out, std::ostream& err);
int run_find_calibrate(const Args& args, std::ostream& out, std::ostream& err);
int run_find_plot(const Args& args, std::ostream& out, std::ostream& err);
int run_known_bench(const Args& args, std::ostream& out, std::ostream& err);  // chapter 4: Table 1

// Following under occlusions (chapter 5): trajectories, SARSA(λ) training, paired evaluation.
int run_follow_trajectories(const Args& args, std::ostream& out, std::ostream& err);
int run_follow_train(const Args& args, std::ostream& out, std::ostream& err);
int run_follow_bench(const Args& args, std::ostream& out, std::ostream& err);
// Find, follow, find again (docs/assist.md): paired long runs.
int run_assist_bench(const Args& args, std::ostream& out, std::ostream& err);
// Habits from recorded walks (docs/habits.md): a scenario learned from CSV trajectories.
int run_learn_habits(const Args& args, std::ostream& out, std::ostream& err);
// Walks of a scenario's own person model as a trajectory CSV (what learn-habits reads).
int run_simulate_walks(const Args& args, std::ostream& out, std::ostream& err);

// The parts of a sharded bench back into its JSON (docs/cluster.md).
int run_merge(const Args& args, std::ostream& out, std::ostream& err);
// The parts of `follow-train --start` back into one Q-table file.
int run_merge_policies(const Args& args, std::ostream& out, std::ostream& err);

// Dispatches argv[1] to a subcommand; handles --help and --version.
int run_main(const Args& args, std::ostream& out, std::ostream& err);

}  // namespace foresight::cli
