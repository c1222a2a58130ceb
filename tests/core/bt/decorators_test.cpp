// Exact status sequences of every decorator over several ticks.
#include <gtest/gtest.h>

#include "tests/core/bt/scripted_leaf.h"

namespace vsss::bt::testing {
namespace {

using S = Status;

std::vector<S> statuses(const std::string& decorator, const std::string& script, int ticks,
                        const std::string& attrs = "") {
  ScriptEnv env;
  const auto factory = make_script_factory();
  Tree tree = build_tree(factory,
                         wrap("<" + decorator + attrs + "><Scripted label=\"A\" script=\"" +
                              script + "\"/></" + decorator + ">"),
                         env);
  std::vector<S> out;
  for (int i = 0; i < ticks; ++i) out.push_back(tree.tick(nullptr));
  return out;
}

TEST(Decorators, AlwaysFail) {
  EXPECT_EQ(statuses("AlwaysFail", "SFR", 3), (std::vector<S>{S::Failure, S::Failure, S::Running}));
  EXPECT_EQ(statuses("ForceFailure", "SFR", 3), statuses("AlwaysFail", "SFR", 3));
}

TEST(Decorators, AlwaysSucceed) {
  EXPECT_EQ(statuses("AlwaysSucceed", "SFR", 3),
            (std::vector<S>{S::Success, S::Success, S::Running}));
  EXPECT_EQ(statuses("ForceSuccess", "SFR", 3), statuses("AlwaysSucceed", "SFR", 3));
}

TEST(Decorators, UntilFail) {
  EXPECT_EQ(statuses("UntilFail", "SRSF", 5),
            (std::vector<S>{S::Running, S::Running, S::Running, S::Failure, S::Failure}));
  EXPECT_EQ(statuses("KeepRunningUntilFailure", "SRSF", 5), statuses("UntilFail", "SRSF", 5));
}

TEST(Decorators, UntilSucceed) {
  EXPECT_EQ(statuses("UntilSucceed", "FRFS", 5),
            (std::vector<S>{S::Running, S::Running, S::Running, S::Success, S::Success}));
  EXPECT_EQ(statuses("RetryUntilSuccessful", "FRFS", 5, " num_attempts=\"-1\""),
            statuses("UntilSucceed", "FRFS", 5));
}

TEST(Decorators, Invert) {
  EXPECT_EQ(statuses("Invert", "SFR", 3), (std::vector<S>{S::Failure, S::Success, S::Running}));
  EXPECT_EQ(statuses("Inverter", "SFR", 3), statuses("Invert", "SFR", 3));
}

TEST(Decorators, HaltPropagatesToTheRunningChild) {
  ScriptEnv env;
  const auto factory = make_script_factory();
  Tree tree = build_tree(
      factory,
      wrap(
          R"(<Selector><Flag label="stop"/><Invert><Scripted label="A" script="R"/></Invert></Selector>)"),
      env);
  EXPECT_EQ(tree.tick(nullptr), S::Running);
  env.flags["stop"] = true;
  env.log.clear();
  EXPECT_EQ(tree.tick(nullptr), S::Success);
  EXPECT_EQ(env.log, (std::vector<std::string>{"check stop", "halt A"}));
}

}  // namespace
}  // namespace vsss::bt::testing
