// Test leaves whose results follow a script, and which log every tick and halt, so tests can
// assert exact status sequences.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/bt/bt.h"

namespace vsss::bt::testing {

struct ScriptEnv {
  std::vector<std::string> log;       // "tick A", "halt B", in order
  std::map<std::string, bool> flags;  // read by the Flag condition
};

// <Scripted label="A" script="RRS"/>: returns R(UNNING), S(UCCESS), F(AILURE) per tick, the last
// letter repeating.
class ScriptedAction final : public ActionNode {
 public:
  ScriptedAction(const Params& p, ScriptEnv& env);

 protected:
  Status tick(TickRecorder*) override;
  void on_halt() override;

 private:
  std::string label_;
  std::string script_;
  std::size_t next_ = 0;
  ScriptEnv& env_;
};

class FlagCondition final : public ConditionNode {
 public:
  FlagCondition(const Params& p, ScriptEnv& env);

 protected:
  bool check() override;

 private:
  std::string label_;
  ScriptEnv& env_;
};

Factory<ScriptEnv> make_script_factory();

// Loads `xml` (must be valid) and builds it on `env`.
Tree build_tree(const Factory<ScriptEnv>& factory, const std::string& xml, ScriptEnv& env);

// A tree with `root` as the body of a single BehaviorTree.
std::string wrap(const std::string& root);

}  // namespace vsss::bt::testing
