// Exact status sequences of the composites over several ticks, with halting.
#include <gtest/gtest.h>

#include "tests/core/bt/scripted_leaf.h"

namespace vsss::bt::testing {
namespace {

struct TickRun {
  std::vector<Status> statuses;
  std::vector<std::vector<std::string>> logs;  // per tick
};

TickRun run(const std::string& root_xml, int ticks, ScriptEnv& env,
            const std::function<void(int)>& before_tick = {}) {
  const auto factory = make_script_factory();
  Tree tree = build_tree(factory, wrap(root_xml), env);
  TickRun r;
  for (int i = 0; i < ticks; ++i) {
    if (before_tick) before_tick(i);
    env.log.clear();
    r.statuses.push_back(tree.tick(nullptr));
    r.logs.push_back(env.log);
  }
  return r;
}

using S = Status;
using Log = std::vector<std::string>;

TEST(Selector, ReturnsFirstSuccessOrRunningAndFailsWhenAllFail) {
  ScriptEnv env;
  const TickRun r = run(R"(<Selector>
      <Scripted label="A" script="FFS"/>
      <Scripted label="B" script="RSF"/>
      <Scripted label="C" script="F"/>
    </Selector>)",
                        4, env);
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Success, S::Success, S::Success}));
  EXPECT_EQ(r.logs[0], (Log{"tick A", "tick B"}));
  EXPECT_EQ(r.logs[1], (Log{"tick A", "tick B"}));
  EXPECT_EQ(r.logs[2], (Log{"tick A"}));  // A succeeds: B and C are not ticked

  ScriptEnv env2;
  const TickRun all_fail = run(
      R"(<Selector><Scripted label="A" script="F"/><Scripted label="B" script="F"/></Selector>)", 2,
      env2);
  EXPECT_EQ(all_fail.statuses, (std::vector<S>{S::Failure, S::Failure}));
  EXPECT_EQ(all_fail.logs[1], (Log{"tick A", "tick B"}));
}

TEST(Selector, HaltsARunningLaterChildWhenAnEarlierOneTakesOver) {
  ScriptEnv env;
  // B runs for two ticks; then A (a condition) becomes true and B must be halted.
  const TickRun r = run(R"(<Selector><Flag label="A"/><Scripted label="B" script="R"/></Selector>)",
                        4, env, [&](int i) { env.flags["A"] = i >= 2; });
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Running, S::Success, S::Success}));
  EXPECT_EQ(r.logs[1], (Log{"check A", "tick B"}));
  EXPECT_EQ(r.logs[2], (Log{"check A", "halt B"}));
  EXPECT_EQ(r.logs[3], (Log{"check A"}));  // halted once only
}

TEST(Sequence, ReturnsFirstFailureOrRunningAndSucceedsWhenAllSucceed) {
  ScriptEnv env;
  const TickRun r = run(R"(<Sequence>
      <Scripted label="A" script="SSSF"/>
      <Scripted label="B" script="RS"/>
      <Scripted label="C" script="S"/>
    </Sequence>)",
                        4, env);
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Success, S::Success, S::Failure}));
  EXPECT_EQ(r.logs[0], (Log{"tick A", "tick B"}));
  EXPECT_EQ(r.logs[1], (Log{"tick A", "tick B", "tick C"}));
  EXPECT_EQ(r.logs[3], (Log{"tick A"}));
}

TEST(Sequence, IsReactiveAndHaltsTheRunningChildWhenAConditionFails) {
  ScriptEnv env;
  const TickRun r =
      run(R"(<Sequence><Flag label="ok"/><Scripted label="Act" script="R"/></Sequence>)", 4, env,
          [&](int i) { env.flags["ok"] = i != 2; });
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Running, S::Failure, S::Running}));
  EXPECT_EQ(r.logs[2], (Log{"check ok", "halt Act"}));
  EXPECT_EQ(r.logs[3], (Log{"check ok", "tick Act"}));
}

TEST(Parallel, TicksEveryChildAndCombines) {
  ScriptEnv env;
  const TickRun r = run(R"(<Parallel>
      <Scripted label="A" script="RSSF"/>
      <Scripted label="B" script="SRSS"/>
    </Parallel>)",
                        4, env);
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Running, S::Success, S::Failure}));
  for (const Log& l : r.logs) EXPECT_EQ(l, (Log{"tick A", "tick B"}));
}

TEST(Parallel, FailureHaltsTheStillRunningChildren) {
  ScriptEnv env;
  const TickRun r = run(
      R"(<Parallel><Scripted label="A" script="RF"/><Scripted label="B" script="R"/></Parallel>)",
      2, env);
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Failure}));
  EXPECT_EQ(r.logs[1], (Log{"tick A", "tick B", "halt B"}));
}

TEST(Nested, SelectorOfSequencesSwitchesBranchAndHaltsTheOldOne) {
  ScriptEnv env;
  const TickRun r = run(R"(<Selector>
      <Sequence><Flag label="attack"/><Scripted label="Shoot" script="R"/></Sequence>
      <Sequence><Flag label="defend"/><Scripted label="Clear" script="R"/></Sequence>
    </Selector>)",
                        4, env, [&](int i) {
                          env.flags["attack"] = i == 0 || i == 3;
                          env.flags["defend"] = true;
                        });
  EXPECT_EQ(r.statuses, (std::vector<S>{S::Running, S::Running, S::Running, S::Running}));
  EXPECT_EQ(r.logs[0], (Log{"check attack", "tick Shoot"}));
  EXPECT_EQ(r.logs[1], (Log{"check attack", "halt Shoot", "check defend", "tick Clear"}));
  EXPECT_EQ(r.logs[2], (Log{"check attack", "check defend", "tick Clear"}));
  EXPECT_EQ(r.logs[3], (Log{"check attack", "tick Shoot", "halt Clear"}));
}

TEST(Tree, HaltStopsEveryRunningNode) {
  ScriptEnv env;
  const auto factory = make_script_factory();
  Tree tree = build_tree(
      factory,
      wrap(
          R"(<Sequence><Scripted label="A" script="S"/><Parallel><Scripted label="B" script="R"/><Scripted label="C" script="R"/></Parallel></Sequence>)"),
      env);
  EXPECT_EQ(tree.tick(nullptr), Status::Running);
  env.log.clear();
  tree.halt(nullptr);
  EXPECT_EQ(env.log, (Log{"halt B", "halt C"}));
  env.log.clear();
  tree.halt(nullptr);
  EXPECT_TRUE(env.log.empty());
}

}  // namespace
}  // namespace vsss::bt::testing
