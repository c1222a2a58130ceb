// The viewer's JSON API over HTTP (docs/viewer.md), on a short simulated match: every endpoint
// answers what the replay module says of the log; every bad request gets a 4xx JSON error and
// nothing from outside the page's assets; 20 clients at once get the right answers; a client
// leaving mid-answer harms nothing; the log's bytes are the same after.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "replay/replay.h"
#include "sim/match_recording.h"
#include "tests/support/config_overrides.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "view/view.h"

namespace vsss::view {
namespace {

using nlohmann::json;

// Long enough for role switches and RRT trees in both teams, short enough to record in a second.
constexpr double kDurationS = 12.0;

class ViewerApiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("vsss-view-test");
    sim::MatchSettings s;
    s.seed = 3;
    s.duration_s = kDurationS;
    s.yellow = s.blue = TeamKind::strategy();
    // The univector approaches plan no tree near the ball: off, so that the RRT endpoint has
    // trees to regenerate (as in the replay tests).
    s.yellow_config = std::make_shared<const TeamConfig>(test::rrt_only_config(s.field));
    s.blue_config = s.yellow_config;
    SteadyClock clock;
    sim::record_match(s, sim::match_metadata(s), path(), clock);
    bytes_ = new std::string(test::read_file(path()));
  }
  static void TearDownTestSuite() {
    delete bytes_;
    delete dir_;
  }
  static std::string path() { return dir_->file("match.vsslog"); }

  void SetUp() override {
    log_ = LoadedLog::open(path());
    source_ = std::make_unique<FixedLog>(log_);
    server_ = std::make_unique<ViewerServer>(*source_, ServerOptions{});
    thread_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    // Listening starts on the thread: wait for the first answer.
    for (int i = 0; i < 200 && !client_->Get("/api/match"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
  }

  json get_json(const std::string& url, int expected_status = 200) {
    const auto res = client_->Get(url.c_str());
    EXPECT_TRUE(res) << url;
    if (!res) return json();
    EXPECT_EQ(res->status, expected_status) << url << ": " << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json") << url;
    return json::parse(res->body);
  }
  // A refused request: the status, and a JSON body that says why.
  void expect_error(const std::string& url, int status, const std::string& says = "") {
    const json j = get_json(url, status);
    ASSERT_TRUE(j.is_object()) << url;
    EXPECT_EQ(j.value("status", 0), status) << url;
    EXPECT_NE(j.value("error", std::string()).find(says), std::string::npos)
        << url << ": " << j.dump();
  }
  const replay::MatchLogReader& reader() const { return log_->reader(); }
  // The frames where `team` made an RRT call that grew a tree.
  std::vector<std::int64_t> tree_frames(TeamColor team) const {
    std::vector<std::int64_t> frames;
    reader().for_each_trace(team, [&](const TickTrace& t) {
      for (const RobotTrace& r : t.robots)
        for (const RrtCall& c : r.rrt_calls)
          if (c.tree_vertices > 1) {
            frames.push_back(t.frame_number);
            return;
          }
    });
    return frames;
  }

  static test::TempDir* dir_;
  static std::string* bytes_;
  std::shared_ptr<const LoadedLog> log_;
  std::unique_ptr<FixedLog> source_;
  std::unique_ptr<ViewerServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

test::TempDir* ViewerApiTest::dir_ = nullptr;
std::string* ViewerApiTest::bytes_ = nullptr;

TEST_F(ViewerApiTest, MatchGivesTheFramesTeamsAndField) {
  const json j = get_json("/api/match");
  EXPECT_EQ(j["first_frame"], reader().first_frame());
  EXPECT_EQ(j["last_frame"], reader().last_frame());
  EXPECT_EQ(j["frames"], reader().frame_count());
  EXPECT_GE(reader().frame_count(), static_cast<std::int64_t>(kDurationS * 60) - 1);
  EXPECT_EQ(j["follow"], false);
  EXPECT_DOUBLE_EQ(j["field"]["length_m"].get<double>(), reader().metadata().field.length_m);
  EXPECT_DOUBLE_EQ(j["budget_ms"].get<double>(), 10.0);
  ASSERT_EQ(j["teams"].size(), 2u);
  for (const json& t : j["teams"]) {
    EXPECT_EQ(t["kind"], "vsss");
    EXPECT_EQ(t["traced"], true);
    EXPECT_EQ(t["runs_strategy"], true);
  }
  const json summary = get_json("/api/summary");
  EXPECT_EQ(summary, json::parse(replay::log_summary_json(replay::summarize_log(reader()))));
  EXPECT_EQ(summary["frames"], reader().frame_count());
}

TEST_F(ViewerApiTest, FrameIsTheInspectionOfInspectJson) {
  for (std::int64_t n : {reader().first_frame(), std::int64_t{300}, reader().last_frame()}) {
    json j = get_json("/api/frame?frame=" + std::to_string(n));
    json expected = json::parse(replay::inspection_json(log_->inspector().inspect(n, {}), 0.0));
    j["inspection"].erase("wall_s");
    expected.erase("wall_s");
    EXPECT_EQ(j["inspection"], expected) << "frame " << n;
    const auto ball = reader().frame(n)->ball;
    if (ball.seen && ball.has_velocity) {
      ASSERT_GE(j["ball_prediction_m"].size(), 2u);
      EXPECT_DOUBLE_EQ(j["ball_prediction_m"][0][0].get<double>(), ball.position_m.x);
    }
    EXPECT_TRUE(j["defends_positive_x"].contains("yellow"));
    EXPECT_NE(j["defends_positive_x"]["yellow"], j["defends_positive_x"]["blue"]);
  }
}

TEST_F(ViewerApiTest, FramesGivesARunOfFramesAndRefusesTooMany) {
  const json j = get_json("/api/frames?first=100&count=30");
  ASSERT_EQ(j["frames"].size(), 30u);
  for (int k = 0; k < 30; ++k) EXPECT_EQ(j["frames"][k]["inspection"]["frame"], 100 + k);
  const json end =
      get_json("/api/frames?first=" + std::to_string(reader().last_frame()) + "&count=10");
  EXPECT_EQ(end["frames"].size(), 1u);
  expect_error("/api/frames?first=0&count=241", 400, "count=241");
  expect_error("/api/frames?first=0&count=0", 400, "count=0");
  expect_error("/api/frames?count=3", 400, "'first' is missing");
}

TEST_F(ViewerApiTest, TimelineListsEverySwitchOverBudgetTickAndEvent) {
  const json j = get_json("/api/timeline");
  std::size_t switches_seen = 0;
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    json expected = json::array();
    std::vector<std::int64_t> over;
    reader().for_each_trace(c, [&](const TickTrace& t) {
      for (const RoleSwitch& s : t.switches)
        expected.push_back({{"frame", t.frame_number},
                            {"robot", s.robot_id},
                            {"from", to_string(s.from)},
                            {"to", to_string(s.to)},
                            {"reason", s.reason}});
      if (t.total_ns > kTickBudgetNs) over.push_back(t.frame_number);
    });
    EXPECT_EQ(j["switches"][to_string(c)], expected);
    EXPECT_EQ(j["over_budget"][to_string(c)].get<std::vector<std::int64_t>>(), over);
    switches_seen += expected.size();
  }
  // The match is long enough for the coach to switch roles (else the check above is empty).
  EXPECT_GT(switches_seen, 0u);
  EXPECT_EQ(j["events"].size(), reader().events().size());
  EXPECT_EQ(j["referee"].size(), reader().referee_commands().size());
  EXPECT_TRUE(j["gaps"].empty());
}

TEST_F(ViewerApiTest, TimingGivesEveryFramesTickTime) {
  const json j = get_json("/api/timing");
  EXPECT_EQ(j["budget_us"], 10000);
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    const auto ticks = j["tick_us"][to_string(c)].get<std::vector<std::int64_t>>();
    ASSERT_EQ(static_cast<std::int64_t>(ticks.size()), reader().frame_count());
    reader().for_each_trace(c, [&](const TickTrace& t) {
      EXPECT_EQ(ticks[static_cast<std::size_t>(t.frame_number - reader().first_frame())],
                (t.total_ns + 999) / 1000);
    });
  }
}

TEST_F(ViewerApiTest, RrtRegeneratesTheRecordedTrees) {
  const auto frames = tree_frames(TeamColor::Yellow);
  ASSERT_FALSE(frames.empty());
  const std::int64_t n = frames[frames.size() / 2];
  const json j = get_json("/api/rrt?frame=" + std::to_string(n) + "&team=yellow");
  const json& i = j["inspection"];
  EXPECT_EQ(i["trees_match"], true);
  ASSERT_EQ(i["teams"].size(), 1u);
  int trees = 0;
  for (const json& r : i["teams"][0]["robots"])
    for (const json& c : r["rrt_calls"]) {
      if (c["tree_vertices"].get<int>() <= 1) continue;
      ASSERT_TRUE(c["regenerated_tree"].is_object());
      EXPECT_EQ(c["regenerated_tree"]["vertex_m"].size(), c["tree_vertices"].get<std::size_t>());
      ++trees;
    }
  EXPECT_GT(trees, 0);
  expect_error("/api/rrt?frame=" + std::to_string(n) + "&team=red", 400, "team=red");
}

TEST_F(ViewerApiTest, TreesGiveEveryRolesNodes) {
  const json j = get_json("/api/trees?team=blue");
  const auto config = log_->inspector().config(TeamColor::Blue);
  ASSERT_TRUE(config);
  for (Role role : {Role::Goalkeeper, Role::Main, Role::Assistant}) {
    const json& nodes = j["roles"][to_string(role)]["nodes"];
    ASSERT_EQ(nodes.size(), config->trees[static_cast<int>(role)]->size());
    EXPECT_EQ(nodes[0]["parent"], -1);
    EXPECT_EQ(nodes[0]["name"], config->trees[static_cast<int>(role)]->root().name);
  }
  expect_error("/api/trees", 400, "'team' is missing");
}

TEST_F(ViewerApiTest, PositioningGivesTheSamplesAndTriangles) {
  const json j = get_json("/api/positioning?team=yellow");
  const auto config = log_->inspector().config(TeamColor::Yellow);
  EXPECT_EQ(j["assistant"]["ball_m"].size(), config->assistant_positions->samples().size());
  EXPECT_EQ(j["assistant"]["triangles"].size(), config->assistant_positions->triangles().size());
}

TEST_F(ViewerApiTest, ThePageAndItsFilesAreServedFromTheBinary) {
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(page->body, test::read_file("view/web/index.html"));
  const auto js = client_->Get("/viewer.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->body, test::read_file("view/web/viewer.js"));
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
}

TEST_F(ViewerApiTest, BadFramesAreRefusedWithA4xxJsonError) {
  const std::string last = std::to_string(reader().last_frame());
  expect_error("/api/frame?frame=-1", 404, "outside the log");
  expect_error("/api/frame?frame=" + std::to_string(reader().last_frame() + 1), 404,
               "outside the log (frames 0 to " + last + ")");
  expect_error("/api/frame?frame=99999999999999999999", 400, "not a whole number");
  expect_error("/api/frame?frame=abc", 400, "frame=abc is not a whole number");
  expect_error("/api/frame?frame=1.5", 400, "not a whole number");
  expect_error("/api/frame?frame=", 400, "not a whole number");
  expect_error("/api/frame?frame=%2012", 400, "not a whole number");
  expect_error("/api/frame", 400, "'frame' is missing");
  expect_error("/api/frame?frame=1&frame=2", 400, "given twice");
  expect_error("/api/frame?frame=1&robot=2", 400, "unknown parameter 'robot'");
  expect_error("/api/trees?team=green", 400, "team=green is not 'yellow' or 'blue'");
  expect_error("/api/trees?team=none", 400, "team=none");
  expect_error("/api/nothing", 404, "no such endpoint");
  expect_error("/api/", 404, "no such endpoint");
  expect_error("/api/match?x=1", 400, "unknown parameter 'x'");
}

TEST_F(ViewerApiTest, NoPathReachesOutsideTheAssets) {
  for (const char* url :
       {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/%2E%2E%2FCMakeLists.txt",
        "/web/../index.html", "/..%2f..%2f..%2fetc%2fpasswd", "/view/web/index.html",
        "//etc/passwd", "/%00index.html", "/index.html%00", "/viewer.js/..", "/nothing.js",
        "/api/../../CMakeLists.txt", "/./index.html"}) {
    const auto res = client_->Get(url);
    ASSERT_TRUE(res) << url;
    EXPECT_GE(res->status, 400) << url;
    EXPECT_LT(res->status, 500) << url;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json") << url;
    EXPECT_EQ(res->body.find("root:"), std::string::npos) << url;
    EXPECT_EQ(res->body.find("cmake_minimum_required"), std::string::npos) << url;
    EXPECT_EQ(json::parse(res->body)["status"], res->status) << url;
  }
}

// Found by fuzz/viewer_http_fuzzer: a path or a value of bytes that are not UTF-8 was quoted in
// the error as it was, the JSON of the answer could not be written, and the request got a 500.
TEST_F(ViewerApiTest, BytesThatAreNotUtf8AreQuotedAsQuestionMarks) {
  expect_error("/ap%FF%FFi/timeline", 404, "no such page: /ap??i/timeline");
  expect_error("/api/tim%C3%28ine", 404, "no such endpoint: /api/tim?(ine");
  expect_error("/api/trees?team=%E2%82", 400, "team=?? is not");
  // Cut at 40 bytes inside a two-byte letter: the half letter is a '?' too.
  expect_error("/api/trees?team=" + std::string(39, 'a') + "%C3%A9", 400, "a?...");
}

TEST_F(ViewerApiTest, AHugeQueryIsRefused) {
  // Past what the API reads, and past what the server reads at all: both answer 414 in JSON.
  expect_error("/api/frame?frame=1&" + std::string(2000, 'x') + "=1", 414, "longer than");
  expect_error("/api/frame?frame=" + std::string(100000, '1'), 414, "too long");
  // The server still answers after.
  EXPECT_EQ(get_json("/api/frame?frame=5")["inspection"]["frame"], 5);
}

// Found by fuzz/viewer_http_fuzzer: a request target that is no path (httplib makes "" of
// "#api/frame?frame=0") was cut as if it began with '/', which threw: a 500.
TEST_F(ViewerApiTest, ATargetThatIsNoPathIsNoPage) {
  const ViewerApi api(*source_);
  for (const char* path : {"", "#", "api/frame", "index.html"}) {
    const ApiResponse a = api.get(path, {});
    EXPECT_EQ(a.status, 404) << path;
    EXPECT_EQ(json::parse(a.body)["status"], 404) << path;
  }
}

// Found by fuzz/viewer_http_fuzzer: httplib asked the answer for the ranges of a Range header as
// given, and the server read past the end of a short answer (the sanitizer build saw it). The
// viewer answers whole, whatever range is asked for.
TEST_F(ViewerApiTest, ARangeHeaderIsIgnoredAndTheAnswerIsWhole) {
  for (const char* range : {"bytes=0-99,200-299", "bytes=5000-6000", "bytes=0-10,90000-"}) {
    const auto error = client_->Get("/api/nothing", {{"Range", range}});
    ASSERT_TRUE(error) << range;
    EXPECT_EQ(error->status, 404) << range;
    EXPECT_EQ(json::parse(error->body)["status"], 404) << range;
    const auto page = client_->Get("/viewer.js", {{"Range", range}});
    ASSERT_TRUE(page) << range;
    EXPECT_EQ(page->status, 200) << range;
    EXPECT_EQ(page->body, test::read_file("view/web/viewer.js")) << range;
  }
  // A Range header httplib cannot parse it refuses before the API sees the request: a whole 416.
  const auto bad = client_->Get("/api/match", {{"Range", "bytes=0-99,610-299"}});
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 416);
  EXPECT_EQ(json::parse(bad->body)["status"], 416);
  EXPECT_EQ(get_json("/api/frame?frame=5")["inspection"]["frame"], 5);
}

// A browser asks for brotli; compressing a frame cost 40 ms for bytes that stay on the machine.
TEST_F(ViewerApiTest, AnswersAreSentUncompressed) {
  for (const char* url : {"/api/frame?frame=10", "/viewer.js", "/api/nothing"}) {
    const auto res = client_->Get(url, {{"Accept-Encoding", "gzip, deflate, br"}});
    ASSERT_TRUE(res) << url;
    EXPECT_FALSE(res->has_header("Content-Encoding")) << url;
    EXPECT_EQ(res->get_header_value_count("Content-Type"), 1u) << url;
  }
  EXPECT_EQ(client_->Get("/api/nothing")->body.find("no such endpoint") != std::string::npos, true);
}

TEST_F(ViewerApiTest, OnlyGetIsServed) {
  const auto res = client_->Post("/api/frame?frame=1", "x", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 405);
  EXPECT_EQ(json::parse(res->body)["status"], 405);
}

TEST_F(ViewerApiTest, TwentyClientsAtOnceGetTheirOwnFrames) {
  constexpr int kClients = 20, kRequests = 8;
  // Each frame's answer as one client alone gets it (without the time it took).
  const auto answer = [](const std::string& body) {
    json j = json::parse(body);
    j["inspection"].erase("wall_s");
    return j;
  };
  std::vector<json> expected;
  for (std::int64_t n = 0; n <= reader().last_frame(); n += 37)
    expected.push_back(
        answer(client_->Get(("/api/frame?frame=" + std::to_string(n)).c_str())->body));
  std::atomic<int> wrong{0}, failed{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", server_->port());
      std::mt19937 rng(static_cast<unsigned>(c));
      std::uniform_int_distribution<std::size_t> pick(0, expected.size() - 1);
      for (int k = 0; k < kRequests; ++k) {
        const std::size_t i = pick(rng);
        const auto res = client.Get(("/api/frame?frame=" + std::to_string(i * 37)).c_str());
        if (!res || res->status != 200) {
          ++failed;
          continue;
        }
        if (answer(res->body) != expected[i]) ++wrong;
      }
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(wrong, 0);
}

// Sends `request` on a raw connection, reads `read_bytes` of the answer, and hangs up.
void hang_up_after(int port, const std::string& request, std::size_t read_bytes) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(send(fd, request.data(), request.size(), MSG_NOSIGNAL),
            static_cast<ssize_t>(request.size()));
  std::string got(read_bytes, '\0');
  if (read_bytes > 0) {
    EXPECT_GT(recv(fd, got.data(), got.size(), MSG_WAITALL), 0);
  }
  close(fd);
}

TEST_F(ViewerApiTest, AClientHangingUpMidAnswerHarmsNothing) {
  // The biggest answer: 240 frames, a few megabytes, of which the client reads 100 bytes.
  for (int k = 0; k < 5; ++k)
    hang_up_after(server_->port(), "GET /api/frames?first=0&count=240 HTTP/1.1\r\nHost: x\r\n\r\n",
                  100);
  // And a request cut off before its end.
  hang_up_after(server_->port(), "GET /api/frame?fra", 0);
  const json j = get_json("/api/frames?first=10&count=2");
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["frames"][1]["inspection"]["frame"], 11);
}

TEST_F(ViewerApiTest, TheLogIsNeverModified) {
  const auto before = std::filesystem::last_write_time(path());
  for (const char* url : {"/", "/api/match", "/api/frame?frame=3", "/api/frames?first=0&count=5",
                          "/api/timeline", "/api/timing", "/api/trees?team=yellow",
                          "/api/positioning?team=blue", "/api/frame?frame=x"})
    ASSERT_TRUE(client_->Get(url)) << url;
  const auto frames = tree_frames(TeamColor::Blue);
  ASSERT_FALSE(frames.empty());
  ASSERT_TRUE(client_->Get(("/api/rrt?frame=" + std::to_string(frames.front())).c_str()));
  server_->stop();
  EXPECT_EQ(test::read_file(path()), *bytes_);
  EXPECT_EQ(std::filesystem::last_write_time(path()), before);
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    EXPECT_FALSE(std::filesystem::exists(path() + suffix)) << suffix;
}

// A log with frames lost (their rows gone, as damage leaves them): the timeline lists the gap, a
// lost frame is a 404 that says so, and the frames around it are served.
TEST_F(ViewerApiTest, FramesLostToDamageAreGaps) {
  const std::string damaged = dir_->file("damaged.vsslog");
  std::filesystem::copy_file(path(), damaged, std::filesystem::copy_options::overwrite_existing);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(damaged.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DELETE FROM frames WHERE frame BETWEEN 100 AND 109", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  FixedLog log(LoadedLog::open(damaged));
  const ViewerApi api(log);
  const json tl = json::parse(api.get("/api/timeline", {}).body);
  EXPECT_EQ(tl["gaps"], json::parse("[[100, 109]]"));
  const ApiResponse lost = api.get("/api/frame", {{"frame", "105"}});
  EXPECT_EQ(lost.status, 404);
  EXPECT_NE(lost.body.find("lost to damage"), std::string::npos) << lost.body;
  EXPECT_EQ(api.get("/api/rrt", {{"frame", "100"}}).status, 404);
  EXPECT_EQ(api.get("/api/frame", {{"frame", "110"}}).status, 200);
  const json run = json::parse(api.get("/api/frames", {{"first", "95"}, {"count", "20"}}).body);
  ASSERT_EQ(run["frames"].size(), 10u);
  EXPECT_EQ(run["frames"][4]["inspection"]["frame"], 99);
  EXPECT_EQ(run["frames"][5]["inspection"]["frame"], 110);
}

}  // namespace
}  // namespace vsss::view
