// Gauss-Seidel ordering, algebraic-loop refusal and the one-step delay of Jacobi, against mock
// slaves.
#include "master/algorithm.hpp"

#include <gtest/gtest.h>

#include "master/error.hpp"
#include "mock_slave.hpp"

namespace lwr::master {
namespace {

using testing::MockSlave;

VariableId real(std::size_t slave, fmi2ValueReference vr) { return {slave, ValueType::real, vr}; }

std::string name_of(const VariableId& id) {
  return std::string(1, static_cast<char>('A' + id.slave)) + "." + std::to_string(id.reference);
}

// vr 0 is every mock's input u, vr 1 its output y.
constexpr fmi2ValueReference u = 0;
constexpr fmi2ValueReference y = 1;

TEST(GaussSeidelOrder, FollowsAChainAgainstTheIndexOrder) {
  // C feeds B feeds A: the sources must step first whatever their index.
  const std::vector<Connection> connections = {{real(2, y), real(1, u)}, {real(1, y), real(0, u)}};
  EXPECT_EQ(gauss_seidel_order(3, connections, {}), (std::vector<std::size_t>{2, 1, 0}));
}

TEST(GaussSeidelOrder, PutsTheSourceOfAFeedthroughInputFirstInAFeedbackLoop) {
  // Slave 0 (like a contact model) feeds its input straight through; slave 1 (like the arm)
  // does not. In the loop 1.y -> 0.u -> 0.y -> 1.u, slave 1 must step first so that slave 0's
  // output at the end of the step is computed from slave 1's new output.
  const std::vector<Connection> connections = {{real(1, y), real(0, u)}, {real(0, y), real(1, u)}};
  const std::vector<Feedthrough> feedthrough = {{real(0, u), real(0, y)}};
  EXPECT_NO_THROW(check_connections(connections, feedthrough, name_of));
  EXPECT_EQ(gauss_seidel_order(2, connections, feedthrough), (std::vector<std::size_t>{1, 0}));
  // With the feedthrough in slave 1 instead, the order turns around.
  const std::vector<Feedthrough> other = {{real(1, u), real(1, y)}};
  EXPECT_EQ(gauss_seidel_order(2, connections, other), (std::vector<std::size_t>{0, 1}));
}

TEST(GaussSeidelOrder, PutsAPreferredSlaveFirstWhereNothingElseDecides) {
  // A loop without feedthroughs steps in index order, unless a pair (the adaptive algorithm's
  // power bonds: flow side first) says otherwise; a feedthrough still decides over the pair.
  const std::vector<Connection> connections = {{real(1, y), real(0, u)}, {real(0, y), real(1, u)}};
  EXPECT_EQ(gauss_seidel_order(2, connections, {}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(gauss_seidel_order(2, connections, {}, {{1, 0}}), (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(gauss_seidel_order(2, connections, {{real(1, u), real(1, y)}}, {{1, 0}}), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(gauss_seidel_order(2, connections, {{real(0, u), real(0, y)}}, {{0, 1}}), (std::vector<std::size_t>{1, 0}));
}

TEST(CheckConnections, RefusesARealAlgebraicLoopNamingItsVariables) {
  const std::vector<Connection> connections = {{real(0, y), real(1, u)}, {real(1, y), real(0, u)}};
  const std::vector<Feedthrough> both = {{real(0, u), real(0, y)}, {real(1, u), real(1, y)}};
  try {
    check_connections(connections, both, name_of);
    FAIL() << "the loop was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("algebraic loop"), std::string::npos) << message;
    for (const char* variable : {"A.0", "A.1", "B.0", "B.1"}) {
      EXPECT_NE(message.find(variable), std::string::npos) << variable << " in: " << message;
    }
  }
}

TEST(CheckConnections, RefusesTwoSourcesForOneInput) {
  const std::vector<Connection> connections = {{real(0, y), real(2, u)}, {real(1, y), real(2, u)}};
  EXPECT_THROW(check_connections(connections, {}, name_of), Error);
}

TEST(CheckConnections, RefusesATypeMismatch) {
  const std::vector<Connection> connections = {{real(0, y), {1, ValueType::integer, u}}};
  EXPECT_THROW(check_connections(connections, {}, name_of), Error);
}

// A mock whose output y is the time it has reached and which remembers the input it saw.
struct Clock {
  std::vector<std::string> journal;
  MockSlave source{"source", journal};
  MockSlave sink{"sink", journal};
  std::vector<double> seen_by_sink;

  Clock() {
    source.reals[y] = 0.0;
    source.step = [](MockSlave& self, double t, double h) {
      self.reals[y] = t + h;
      return StepResult::accepted;
    };
    sink.reals[u] = -1.0;
    sink.step = [this](MockSlave& self, double, double) {
      seen_by_sink.push_back(self.reals[u]);
      return StepResult::accepted;
    };
  }
};

TEST(Algorithm, GaussSeidelGivesTheTargetTheSourceValueAtTheEndOfTheStep) {
  Clock clock;
  const std::vector<Connection> connections = {{real(0, y), real(1, u)}};
  Algorithm algorithm({&clock.source, &clock.sink}, connections, AlgorithmKind::gauss_seidel,
                      gauss_seidel_order(2, connections, {}));
  algorithm.propagate();
  for (int n = 0; n < 3; ++n) ASSERT_FALSE(algorithm.step(n * 0.5, 0.5));
  EXPECT_EQ(clock.seen_by_sink, (std::vector<double>{0.5, 1.0, 1.5}));
}

TEST(Algorithm, JacobiDelaysEveryConnectionByOneStep) {
  Clock clock;
  const std::vector<Connection> connections = {{real(0, y), real(1, u)}};
  Algorithm algorithm({&clock.source, &clock.sink}, connections, AlgorithmKind::jacobi,
                      gauss_seidel_order(2, connections, {}));
  algorithm.propagate();
  for (int n = 0; n < 3; ++n) ASSERT_FALSE(algorithm.step(n * 0.5, 0.5));
  // The sink sees the source's value from the start of each step: t_n, not t_{n+1}.
  EXPECT_EQ(clock.seen_by_sink, (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST(Algorithm, PropagateCarriesInitialValuesThroughAFeedthroughChain) {
  std::vector<std::string> journal;
  MockSlave sink("sink", journal), middle("middle", journal), source("source", journal);
  source.reals[y] = 7.0;
  // The middle slave is a direct feedthrough y = 2 u, as an FMU in initialization mode is.
  middle.on_input = [](MockSlave& self) { self.reals[y] = 2.0 * self.reals[u]; };
  middle.reals[y] = 0.0;
  // Indices run against the flow (source is 2, sink 0): only the derived order gets it right.
  const std::vector<Connection> connections = {{real(2, y), real(1, u)}, {real(1, y), real(0, u)}};
  Algorithm algorithm({&sink, &middle, &source}, connections, AlgorithmKind::gauss_seidel,
                      gauss_seidel_order(3, connections, {{real(1, u), real(1, y)}}));
  algorithm.propagate();
  EXPECT_EQ(middle.reals[u], 7.0);
  EXPECT_EQ(sink.reals[u], 14.0);
}

TEST(Algorithm, ReportsWhichSlaveDiscarded) {
  std::vector<std::string> journal;
  MockSlave a("a", journal), b("b", journal);
  b.step = [](MockSlave&, double, double) { return StepResult::discarded; };
  Algorithm algorithm({&a, &b}, {}, AlgorithmKind::gauss_seidel, {0, 1});
  const auto refusal = algorithm.step(0.0, 0.1);
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->slave, 1u);
  EXPECT_EQ(refusal->result, StepResult::discarded);
}

}  // namespace
}  // namespace lwr::master
