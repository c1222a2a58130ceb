#include "tests/core/bt/scripted_leaf.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vsss::bt::testing {

ScriptedAction::ScriptedAction(const Params& p, ScriptEnv& env)
    : label_(p.get_string("label")), script_(p.get_string("script")), env_(env) {}

Status ScriptedAction::tick(TickRecorder*) {
  env_.log.push_back("tick " + label_);
  const char c = script_[std::min(next_, script_.size() - 1)];
  ++next_;
  switch (c) {
    case 'S': return Status::Success;
    case 'F': return Status::Failure;
    case 'R': return Status::Running;
  }
  throw std::logic_error("bad script letter");
}

void ScriptedAction::on_halt() {
  env_.log.push_back("halt " + label_);
}

FlagCondition::FlagCondition(const Params& p, ScriptEnv& env)
    : label_(p.get_string("label")), env_(env) {}

bool FlagCondition::check() {
  env_.log.push_back("check " + label_);
  return env_.flags[label_];
}

Factory<ScriptEnv> make_script_factory() {
  Factory<ScriptEnv> f;
  f.register_leaf<ScriptedAction>(
      {"Scripted",
       NodeKind::Action,
       {{"label", ParamType::String, "", ""}, {"script", ParamType::String, "", ""}},
       "scripted results"});
  f.register_leaf<FlagCondition>(
      {"Flag", NodeKind::Condition, {{"label", ParamType::String, "", ""}}, "reads a flag"});
  return f;
}

Tree build_tree(const Factory<ScriptEnv>& factory, const std::string& xml, ScriptEnv& env) {
  const LoadResult r = factory.load_text(xml, "test.xml");
  if (!r.ok()) throw std::runtime_error(r.error_text());
  return factory.instantiate(r.tree, env);
}

std::string wrap(const std::string& root) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n<BehaviorTree ID=\"T\">\n" + root +
         "\n</BehaviorTree>\n</root>\n";
}

}  // namespace vsss::bt::testing
