#include "foresight/runtime/search/fine_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "foresight/runtime/search/person_hmm.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using search::FineBelief;
using search::FineChain;
using search::PersonHmm;

struct Built {
  CompiledMap map;
  PersonHmm hmm;
};

Built build() {
  CompiledMap m = test::loop_map();
  PersonHmm h = PersonHmm::build(m, m.person);
  return {std::move(m), std::move(h)};
}

TEST(FineChain, ColumnsAreStochasticAndTheMassesStationary) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  ASSERT_FALSE(chain.empty());
  ASSERT_EQ(chain.state_count(), b.hmm.fine_states().size());
  const auto& q = chain.transition();
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    double sum = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(q, j); it; ++it) {
      EXPECT_GE(it.value(), 0.0);
      sum += it.value();
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "column " << j;
  }
  const FineBelief mu = chain.stationary();
  EXPECT_NEAR(mu.sum(), 1.0, 1e-12);
  FineBelief next;
  chain.predict_into(mu, next);
  EXPECT_LT((next - mu).cwiseAbs().maxCoeff(), 1e-12);
}

// Lumping the stationary masses and predicting gives P's prediction, and the
// lumped masses are the occupation likelihood: the two chains agree where
// the node chain knows as much as the fine one.
TEST(FineChain, LumpsOntoTheNodeChain) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  search::Belief lumped;
  chain.lump_into(chain.stationary(), lumped);
  EXPECT_LT((lumped - b.hmm.occupation_likelihood()).cwiseAbs().maxCoeff(), 1e-12);
  // A belief proportional to μ within each node, but not across nodes.
  FineBelief x = chain.stationary();
  for (std::size_t s = 0; s < chain.state_count(); ++s) {
    x[static_cast<Eigen::Index>(s)] *= 1.0 + static_cast<double>(chain.states()[s].node.index() % 5);
  }
  x /= x.sum();
  search::Belief nodes, predicted_nodes, lumped_prediction;
  chain.lump_into(x, nodes);
  FineBelief next;
  chain.predict_into(x, next);
  chain.lump_into(next, lumped_prediction);
  predicted_nodes = b.hmm.predict(nodes);
  EXPECT_LT((lumped_prediction - predicted_nodes).cwiseAbs().maxCoeff(), 1e-12);
}

// The point of the fine chain: a person known to walk one way keeps walking
// that way, while the node chain spreads them both ways along the corridor.
TEST(FineChain, KeepsTheDirectionTheNodeChainForgets) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  // A walking state in the middle of a path of at least 5 nodes.
  int start = -1;
  for (std::size_t s = 0; s < chain.state_count() && start < 0; ++s) {
    const search::FineState& x = chain.states()[s];
    if (x.path >= 0 && x.path_index == 2 && b.map.person.paths[static_cast<std::size_t>(x.path)].nodes.size() >= 6) {
      start = static_cast<int>(s);
    }
  }
  ASSERT_GE(start, 0);
  const search::FineState& x0 = chain.states()[static_cast<std::size_t>(start)];
  const std::vector<NodeId>& path = b.map.person.paths[static_cast<std::size_t>(x0.path)].nodes;
  FineBelief fine = FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
  fine[start] = 1.0;
  search::Belief nodes = search::Belief::Zero(static_cast<Eigen::Index>(b.map.node_count()));
  nodes[static_cast<Eigen::Index>(x0.node.index())] = 1.0;
  FineBelief next;
  for (int step = 0; step < 2; ++step) {
    chain.predict_into(fine, next);
    fine = next;
    nodes = b.hmm.predict(nodes);
  }
  search::Belief lumped;
  chain.lump_into(fine, lumped);
  // Behind the start (path nodes 0 and 1): the fine chain has nothing there.
  double behind_fine = 0.0, behind_nodes = 0.0;
  for (std::size_t k = 0; k < 2; ++k) {
    behind_fine += lumped[static_cast<Eigen::Index>(path[k].index())];
    behind_nodes += nodes[static_cast<Eigen::Index>(path[k].index())];
  }
  EXPECT_EQ(behind_fine, 0.0);
  EXPECT_GT(behind_nodes, 0.01);
}

TEST(FineChain, NegativeObservationScalesTheStatesAtSeenNodes) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  const FineBelief mu = chain.stationary();
  const std::vector<NodeId> seen = {NodeId(0), NodeId(1), NodeId(1)};
  const Point2 robot = b.map.nodes[0].position;
  const FineBelief post = chain.observe_negative(mu, seen, robot);
  EXPECT_NEAR(post.sum(), 1.0, 1e-12);
  // Lumped, it is the node chain's update of the lumped belief.
  search::Belief lumped_post, lumped_prior;
  chain.lump_into(post, lumped_post);
  chain.lump_into(mu, lumped_prior);
  const search::Belief node_post = b.hmm.observe_negative(lumped_prior, seen, robot).belief;
  EXPECT_LT((lumped_post - node_post).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FineChain, StatesOfParticlesFallBackAlongThePath) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  for (std::size_t s = 0; s < chain.state_count(); ++s) {
    const search::FineState& x = chain.states()[s];
    if (x.path < 0) {
      EXPECT_EQ(chain.waiting_state(x.destination), static_cast<int>(s));
    } else {
      EXPECT_EQ(chain.walking_state(x.path, x.path_index), static_cast<int>(s));
    }
  }
  EXPECT_EQ(chain.walking_state(-1, 0), -1);
  EXPECT_EQ(chain.waiting_state(1000), -1);
  // Past the end of a path: its last state.
  const int last = chain.walking_state(0, 1000);
  ASSERT_GE(last, 0);
  EXPECT_EQ(chain.states()[static_cast<std::size_t>(last)].path, 0);
}

TEST(FineChain, RejectsBeliefsOfTheWrongSize) {
  const Built b = build();
  const FineChain& chain = b.hmm.fine_chain();
  FineBelief out;
  EXPECT_THROW(chain.predict_into(FineBelief::Ones(3), out), std::invalid_argument);
  EXPECT_THROW(chain.observe_negative(FineBelief::Ones(3), {}, {0.0, 0.0}), std::invalid_argument);
  search::Belief nodes;
  EXPECT_THROW(chain.lump_into(FineBelief::Ones(3), nodes), std::invalid_argument);
}

}  // namespace
}  // namespace foresight

namespace foresight {
namespace {

// K speed classes: every walking state once per class, the chain still
// stochastic with its masses stationary, and a slow walker behind a fast one.
TEST(FineChain, SpeedClassesWalkAtTheirOwnSpeeds) {
  const CompiledMap m = test::loop_map();
  const search::PersonHmm one = search::PersonHmm::build(m, m.person);
  const search::PersonHmm three = search::PersonHmm::build(m, m.person, 3);
  const search::FineChain& chain = three.fine_chain();
  EXPECT_EQ(chain.speed_class_count(), 3);
  EXPECT_EQ(one.fine_chain().speed_class_count(), 1);
  // P, the occupation and fine_states() do not depend on the classes.
  EXPECT_EQ((one.transition() - three.transition()).norm(), 0.0);
  EXPECT_EQ(one.fine_states().size(), three.fine_states().size());
  const search::FineBelief mu = chain.stationary();
  EXPECT_NEAR(mu.sum(), 1.0, 1e-12);
  search::FineBelief next;
  chain.predict_into(mu, next);
  EXPECT_LT((next - mu).cwiseAbs().maxCoeff(), 1e-12);
  // Walk path 0 from its start in the slowest and in the fastest class.
  const std::vector<NodeId>& path = m.person.paths[0].nodes;
  auto mean_index_after = [&](int speed_class, int steps) {
    search::FineBelief b = search::FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
    b[chain.walking_state(0, 0, speed_class)] = 1.0;
    for (int i = 0; i < steps; ++i) {
      chain.predict_into(b, next);
      b = next;
    }
    double mean = 0.0, on_path = 0.0;
    for (std::size_t s = 0; s < chain.state_count(); ++s) {
      const search::FineState& x = chain.states()[s];
      if (x.path != 0) continue;
      EXPECT_TRUE(x.speed_class == speed_class || b[static_cast<Eigen::Index>(s)] == 0.0) << "a walk keeps its speed";
      mean += x.path_index * b[static_cast<Eigen::Index>(s)];
      on_path += b[static_cast<Eigen::Index>(s)];
    }
    return mean / on_path;
  };
  ASSERT_GE(path.size(), 5u);
  EXPECT_LT(mean_index_after(0, 3), mean_index_after(2, 3));
  EXPECT_EQ(chain.walking_state(0, 0, 3), -1);
  EXPECT_THROW(search::PersonHmm::build(m, m.person, 0), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
