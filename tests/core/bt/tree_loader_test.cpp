// Loading tree files: every node type and alias, SubTrees, parameters, and every error case
// naming the file and the line.
#include <gtest/gtest.h>

#include "tests/core/bt/scripted_leaf.h"

namespace vsss::bt::testing {
namespace {

LoadResult load(const std::string& xml, const ParamDefaults& defaults = {}) {
  static const auto factory = make_script_factory();
  return factory.load_text(xml, "trees/broken.xml", defaults);
}

// The single error of `xml`, asserting it names the file and `line`.
std::string single_error(const std::string& xml, int line) {
  const LoadResult r = load(xml);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.errors.size(), 1u) << r.error_text();
  if (r.errors.empty()) return "";
  EXPECT_EQ(r.errors[0].file, "trees/broken.xml");
  EXPECT_EQ(r.errors[0].line, line) << r.error_text();
  EXPECT_EQ(r.errors[0].to_string().rfind("trees/broken.xml:" + std::to_string(line) + ": ", 0),
            0u);
  return r.errors[0].message;
}

TEST(TreeLoader, LoadsEveryNodeTypeAndAliasWithDepthFirstIds) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Selector name="root">
      <Fallback><Scripted label="a" script="S"/></Fallback>
      <ReactiveFallback><Scripted label="b" script="S"/></ReactiveFallback>
      <Sequence><Scripted label="c" script="S"/></Sequence>
      <ReactiveSequence><Scripted label="d" script="S"/></ReactiveSequence>
      <Parallel success_count="-1" failure_count="1"><Scripted label="e" script="S"/></Parallel>
      <AlwaysFail><Flag label="f"/></AlwaysFail>
      <ForceFailure><Flag label="g"/></ForceFailure>
      <AlwaysSucceed><Flag label="h"/></AlwaysSucceed>
      <ForceSuccess><Flag label="i"/></ForceSuccess>
      <UntilFail><Flag label="j"/></UntilFail>
      <KeepRunningUntilFailure><Flag label="k"/></KeepRunningUntilFailure>
      <UntilSucceed><Flag label="l"/></UntilSucceed>
      <RetryUntilSuccessful num_attempts="-1"><Flag label="m"/></RetryUntilSuccessful>
      <Invert><Flag label="n"/></Invert>
      <Inverter><Action ID="Scripted" label="o" script="S"/></Inverter>
      <Condition ID="Flag" label="p"/>
      <SubTree ID="Other"/>
    </Selector>
  </BehaviorTree>
  <BehaviorTree ID="Other">
    <Sequence name="other root"><Flag label="q"/></Sequence>
  </BehaviorTree>
  <TreeNodesModel><Action ID="Scripted"/></TreeNodesModel>
</root>)";
  const LoadResult r = load(xml);
  ASSERT_TRUE(r.ok()) << r.error_text();
  const TreeDefinition& t = *r.tree;
  EXPECT_EQ(t.main_tree, "Main");
  const std::vector<std::string> expected_types = {
      "Selector", "Selector",     "Scripted", "Selector",      "Scripted", "Sequence",
      "Scripted", "Sequence",     "Scripted", "Parallel",      "Scripted", "AlwaysFail",
      "Flag",     "AlwaysFail",   "Flag",     "AlwaysSucceed", "Flag",     "AlwaysSucceed",
      "Flag",     "UntilFail",    "Flag",     "UntilFail",     "Flag",     "UntilSucceed",
      "Flag",     "UntilSucceed", "Flag",     "Invert",        "Flag",     "Invert",
      "Scripted", "Flag",         "SubTree",  "Sequence",      "Flag"};
  ASSERT_EQ(t.size(), expected_types.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t.nodes[i].id, i);
    EXPECT_EQ(t.nodes[i].type, expected_types[i]) << "node " << i;
  }
  EXPECT_EQ(t.nodes[0].name, "root");
  EXPECT_EQ(t.nodes[0].line, 3);
  EXPECT_EQ(t.nodes[2].path, "Main/root/Selector[0]/Scripted");
  EXPECT_EQ(t.nodes[2].params.get_string("label"), "a");
  EXPECT_EQ(t.nodes[31].kind, NodeKind::Condition);
  EXPECT_EQ(t.nodes[32].kind, NodeKind::SubTree);
  EXPECT_EQ(t.nodes[32].name, "Other");
  EXPECT_EQ(t.nodes[33].path, "Main/root/Other/other root");
  EXPECT_EQ(t.nodes[34].parent, 33);
  EXPECT_EQ(t.nodes[34].line, 24);

  // And it runs: the first Fallback's leaf succeeds.
  ScriptEnv env;
  Tree tree = make_script_factory().instantiate(r.tree, env);
  EXPECT_EQ(tree.tick(nullptr), Status::Success);
}

TEST(TreeLoader, ParametersComeFromAttributesThenDefaults) {
  const LoadResult r = load(wrap(R"(<Scripted label="x"/>)"), {{"Scripted", {{"script", "RS"}}}});
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.tree->nodes[0].params.get_string("script"), "RS");
}

TEST(TreeLoaderErrors, UnknownNodeNamesItAndSuggests) {
  const std::string m =
      single_error(wrap("<Sequence>\n<Scriptd label=\"a\" script=\"S\"/>\n</Sequence>"), 4);
  EXPECT_NE(m.find("unknown node 'Scriptd'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean Scripted"), std::string::npos) << m;
}

TEST(TreeLoaderErrors, AFileOfManyErrorsListsTheFirstFiftyAndSaysThereAreMore) {
  std::string body = "<Sequence>\n";
  for (int i = 0; i < 80; ++i) body += "<Scriptd label=\"a\" script=\"S\"/>\n";
  const LoadResult r = load(wrap(body + "</Sequence>"));
  ASSERT_EQ(r.errors.size(), 51u) << r.error_text();
  EXPECT_NE(r.errors[49].message.find("unknown node 'Scriptd'"), std::string::npos);
  EXPECT_EQ(r.errors[50].message, "more errors follow; only the first 50 are listed");
  EXPECT_EQ(r.errors[50].line, r.errors[49].line + 1);
}

TEST(TreeLoaderErrors, MissingSubTree) {
  const std::string m = single_error(wrap("<Sequence>\n<SubTree ID=\"Nowhere\"/>\n</Sequence>"), 4);
  EXPECT_NE(m.find("missing SubTree 'Nowhere'"), std::string::npos) << m;
}

TEST(TreeLoaderErrors, RecursiveSubTree) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="A">
<BehaviorTree ID="A"><Sequence><SubTree ID="B"/></Sequence></BehaviorTree>
<BehaviorTree ID="B"><Sequence>
  <SubTree ID="A"/>
</Sequence></BehaviorTree>
</root>)";
  const std::string m = single_error(xml, 4);
  EXPECT_NE(m.find("recursive SubTree 'A' (A -> B -> A)"), std::string::npos) << m;
}

TEST(TreeLoaderErrors, WrongNumberOfChildren) {
  EXPECT_NE(single_error(wrap("<Sequence>\n<Invert>\n<Flag label=\"a\"/><Flag "
                              "label=\"b\"/>\n</Invert>\n</Sequence>"),
                         4)
                .find("needs exactly one child, it has 2"),
            std::string::npos);
  EXPECT_NE(
      single_error(wrap("<Sequence>\n<Selector/>\n</Sequence>"), 4).find("at least one child"),
      std::string::npos);
  EXPECT_NE(
      single_error(wrap("<Sequence>\n<Flag label=\"a\"><Flag label=\"b\"/></Flag>\n</Sequence>"), 4)
          .find("takes no children"),
      std::string::npos);
  EXPECT_NE(single_error("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Flag "
                         "label=\"a\"/><Flag label=\"b\"/>\n</BehaviorTree></root>",
                         2)
                .find("exactly one root node"),
            std::string::npos);
}

TEST(TreeLoaderErrors, BadMissingAndUnknownParameters) {
  EXPECT_NE(
      single_error(wrap("<Sequence>\n<Flag/>\n</Sequence>"), 4).find("missing parameter 'label'"),
      std::string::npos);
  EXPECT_NE(single_error(wrap("<Sequence>\n<Flag label=\"a\" speed=\"2\"/>\n</Sequence>"), 4)
                .find("unknown parameter 'speed' of Flag (it takes label)"),
            std::string::npos);
  EXPECT_NE(single_error(wrap("<Sequence>\n<RetryUntilSuccessful num_attempts=\"3\"><Flag "
                              "label=\"a\"/></RetryUntilSuccessful>\n</Sequence>"),
                         4)
                .find("num_attempts=\"-1\""),
            std::string::npos);
  EXPECT_NE(single_error(wrap("<Sequence>\n<Parallel success_count=\"1\"><Flag "
                              "label=\"a\"/></Parallel>\n</Sequence>"),
                         4)
                .find("Parallel supports only"),
            std::string::npos);
}

TEST(TreeLoaderErrors, TypedParameterIsValidated) {
  Factory<ScriptEnv> f = make_script_factory();
  struct Dummy final : ActionNode {
    Dummy(const Params&, ScriptEnv&) {}
    Status tick(TickRecorder*) override { return Status::Success; }
  };
  f.register_leaf<Dummy>({"Drive", NodeKind::Action, {number_param("speed_mps", "")}, ""});
  const LoadResult r =
      f.load_text(wrap("<Sequence>\n<Drive speed_mps=\"fast\"/>\n</Sequence>"), "x.xml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].to_string(),
            "x.xml:4: bad parameter speed_mps=\"fast\" of Drive: expected a number");
  const LoadResult nan = f.load_text(wrap("<Drive speed_mps=\"nan\"/>"), "x.xml");
  EXPECT_FALSE(nan.ok());
}

TEST(TreeLoaderErrors, ANumberOutsideItsRangeIsNamedWithTheRange) {
  Factory<ScriptEnv> f = make_script_factory();
  struct Dummy final : ActionNode {
    Dummy(const Params&, ScriptEnv&) {}
    Status tick(TickRecorder*) override { return Status::Success; }
  };
  f.register_leaf<Dummy>({"Near",
                          NodeKind::Condition,
                          {number_param("distance_m", "how near"),
                           number_param("heading_rad", "how aligned"), number_param("gain", "k")},
                          ""});
  const LoadResult r =
      f.load_text(wrap("<Sequence>\n<Near distance_m=\"-5\" heading_rad=\"0.3\" gain=\"-7\"/>\n"
                       "<Near distance_m=\"0.1\" heading_rad=\"4\" gain=\"1e300\"/>\n</Sequence>"),
                  "x.xml");
  ASSERT_EQ(r.errors.size(), 2u) << r.error_text();
  EXPECT_EQ(r.errors[0].to_string(),
            "x.xml:4: bad parameter distance_m=\"-5\" of Near: must be a number from 0 to 2 m "
            "(is -5)");
  EXPECT_EQ(r.errors[1].to_string(),
            "x.xml:5: bad parameter heading_rad=\"4\" of Near: must be a number from 0 to "
            "3.141592653589793 rad (is 4)");
  // A default from strategy.json is held to the same range.
  const LoadResult d = f.load_text(wrap("<Near heading_rad=\"0.3\" gain=\"1\"/>"), "x.xml",
                                   {{"Near", {{"distance_m", "3"}}}});
  ASSERT_EQ(d.errors.size(), 1u) << d.error_text();
  EXPECT_NE(d.errors[0].message.find("bad default for parameter distance_m of Near: must be a "
                                     "number from 0 to 2 m (is 3)"),
            std::string::npos)
      << d.error_text();
}

TEST(TreeLoaderErrors, BytesThatAreNotUtf8AreRefusedWithTheirLine) {
  EXPECT_NE(single_error(wrap("<Sequence>\n<Flag label=\"caf\xE9\"/>\n</Sequence>"), 4)
                .find("byte 0xE9 at offset"),
            std::string::npos);
  // Overlong forms and surrogates are not UTF-8 either; real multi-byte text is.
  EXPECT_FALSE(load(wrap("<Flag label=\"\xC0\xAF\"/>")).ok());
  EXPECT_FALSE(load(wrap("<Flag label=\"\xED\xA0\x80\"/>")).ok());
  EXPECT_FALSE(load(wrap("<Flag label=\"\xF4\x90\x80\x80\"/>")).ok());
  EXPECT_FALSE(load(wrap("<Flag label=\"\xE2\x82\"/>")).ok());
  const LoadResult ok = load(wrap("<Flag name=\"gol\xC3\xA3o \xE2\x9A\xBD\" label=\"a\"/>"));
  EXPECT_TRUE(ok.ok()) << ok.error_text();
}

TEST(TreeLoaderErrors, UnitsAndRangesFollowTheName) {
  EXPECT_EQ(number_param("speed_mps", "").rule(), "a number from 0 to 5 m/s");
  EXPECT_EQ(number_param("spin_radps", "").rule(), "a number from 0 to 200 rad/s");
  EXPECT_EQ(number_param("decel_mps2", "").rule(), "a number from 0 to 100 m/s^2");
  EXPECT_EQ(number_param("window_s", "").rule(), "a number from 0 to 60 s");
  EXPECT_EQ(number_param("gain", "").rule(), "a number");
}

TEST(TreeLoaderErrors, MalformedXmlAndWrongRoot) {
  EXPECT_NE(single_error("<root BTCPP_format=\"4\">\n<BehaviorTree "
                         "ID=\"T\">\n<Sequence>\n</BehaviorTree>\n</root>",
                         4)
                .find("malformed XML"),
            std::string::npos);
  EXPECT_NE(single_error("<tree/>", 1).find("top element"), std::string::npos);
  EXPECT_NE(single_error("<root BTCPP_format=\"3\"><BehaviorTree ID=\"T\"><Flag "
                         "label=\"a\"/></BehaviorTree></root>",
                         1)
                .find("only version 4"),
            std::string::npos);
  EXPECT_NE(single_error("<root BTCPP_format=\"4\" main_tree_to_execute=\"X\"><BehaviorTree "
                         "ID=\"T\"><Flag label=\"a\"/></BehaviorTree></root>",
                         1)
                .find("'X', which is not defined"),
            std::string::npos);
}

TEST(TreeLoaderErrors, NeverCrashesOnGarbage) {
  const std::vector<std::string> inputs = {
      "",       "\x01\x02\xff",           "<root",
      "<<<>>>", std::string(100000, '<'), "<root BTCPP_format=\"4\"><BehaviorTree/></root>"};
  for (const std::string& in : inputs) {
    const LoadResult r = load(in);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.errors.empty());
  }
  std::string deep = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">";
  for (int i = 0; i < 5000; ++i) deep += "<Invert>";
  deep += "<Flag label=\"a\"/>";
  for (int i = 0; i < 5000; ++i) deep += "</Invert>";
  deep += "</BehaviorTree></root>";
  const LoadResult r = load(deep);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error_text().find("nested deeper"), std::string::npos);
}

TEST(TreeLoaderErrors, MissingFileIsAnError) {
  const LoadResult r = make_script_factory().load_file("/nonexistent/tree.xml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].file, "/nonexistent/tree.xml");
}

TEST(NearestNames, BestFirstCaseInsensitiveTiesInCandidateOrder) {
  const std::vector<std::string> candidates = {"GoToBall",    "Spin", "GoToGoal",
                                               "ShootToGoal", "spin", "Spin"};
  // Distances 1 and 2; "ShootToGoal" (6 of 11 letters) and "Spin" (7) are too far to suggest.
  EXPECT_EQ(nearest_names("GoToBal", candidates),
            (std::vector<std::string>{"GoToBall", "GoToGoal"}));
  // "Spin" and "spin" are both at distance 0 case-insensitively; the repeated "Spin" counts once.
  EXPECT_EQ(nearest_names("SPIN", candidates, 2), (std::vector<std::string>{"Spin", "spin"}));
  EXPECT_EQ(nearest_names("SPIN", candidates, 1), (std::vector<std::string>{"Spin"}));
  EXPECT_EQ(nearest_names("x", candidates, 0), std::vector<std::string>{});
  EXPECT_EQ(nearest_names("x", {}, 3), std::vector<std::string>{});
}

TEST(NearestNames, OnlyNamesDifferingInAtMostHalfTheirLettersAreSuggested) {
  EXPECT_EQ(nearest_names("Xyzzy", {"Spin", "GoToBall", "BallFar"}), std::vector<std::string>{});
  EXPECT_EQ(did_you_mean("Xyzzy", {"Spin", "GoToBall", "BallFar"}), "");
  // Half of "BallFast" (8 letters) is 4: "BallFa" is 2 away, "Ball" 4, "Fast" 4 (kept), "F" 7.
  EXPECT_EQ(nearest_names("BallFast", {"F", "Fast", "BallFa", "Ball"}),
            (std::vector<std::string>{"BallFa", "Fast", "Ball"}));
  EXPECT_EQ(did_you_mean("BallFast", {"BallFa"}), " (did you mean BallFa?)");
  // A long misspelling still finds its name; one padded far beyond it finds none.
  EXPECT_EQ(nearest_names("ShootToGoallll", {"Spin", "ShootToGoal", "GoToGoal"}, 2),
            (std::vector<std::string>{"ShootToGoal", "GoToGoal"}));
  EXPECT_EQ(nearest_names("ShootToGoa" + std::string(5000, 'l'), {"ShootToGoal"}),
            std::vector<std::string>{});
}

}  // namespace
}  // namespace vsss::bt::testing
