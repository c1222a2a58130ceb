// Staged outputs (platform/staged_output_file.h, staged_output_directory.h): the final name only
// ever holds a complete output; an unfinished one is removed or kept as asked; a report's
// directory keeps every file that is not the report's, and is left as it was when a file of the
// report may not be written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "platform/staged_output_directory.h"
#include "platform/staged_output_file.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace vsss {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::read_file;
using test::write_file;

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(StagedOutputFile, WrittenUnderPartialThenRenamed) {
  test::TempDir dir;
  const std::string p = dir / "a.png";
  StagedOutputFile out({"--out", p, false, {}}, StagedOutputFile::Unfinished::Remove);
  EXPECT_EQ(out.path(), p + ".partial");
  EXPECT_TRUE(fs::exists(out.path()));
  EXPECT_FALSE(fs::exists(p));
  write_file(out.path(), "image");
  out.publish();
  EXPECT_EQ(read_file(p), "image");
  EXPECT_FALSE(fs::exists(p + ".partial"));
}

TEST(StagedOutputFile, UnfinishedIsRemovedOrKeptAndTheOldOutputStays) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  write_file(p, "old");
  {
    StagedOutputFile out({"--out", p, true, {}}, StagedOutputFile::Unfinished::Remove);
    write_file(out.path(), "half");
  }
  EXPECT_FALSE(fs::exists(p + ".partial"));
  EXPECT_EQ(read_file(p), "old");
  {
    StagedOutputFile out({"--out", p, true, {}}, StagedOutputFile::Unfinished::Keep);
    write_file(out.path(), "half");
  }
  EXPECT_EQ(read_file(p + ".partial"), "half");
  EXPECT_EQ(read_file(p), "old");
}

TEST(StagedOutputFile, RefusedBeforeAnythingIsCreated) {
  test::TempDir dir;
  const std::string p = dir / "a.png";
  write_file(p, "old");
  EXPECT_THROW(StagedOutputFile({"--out", p, false, {}}, StagedOutputFile::Unfinished::Remove),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(p + ".partial"));
  EXPECT_EQ(read_file(p), "old");
}

TEST(StagedOutputFile, VideoNameKeepsItsExtension) {
  test::TempDir dir;
  StagedOutputFile out({"--out", dir / "clip.avi", false, {}}, StagedOutputFile::Unfinished::Remove,
                       PartialName::BeforeExtension);
  EXPECT_EQ(out.path(), dir / "clip.partial.avi");
}

TEST(StagedOutputDirectory, CreatesTheDirectoryAndMovesTheFilesIn) {
  test::TempDir dir;
  const std::string p = dir / "report";
  {
    StagedOutputDirectory out({"--out", p, false, {}});
    EXPECT_THAT(out.path(), HasSubstr(p + "/partial-"));
    write_file(out.path() + "/index.html", "page");
    write_file(out.path() + "/a.csv", "table");
    EXPECT_EQ(out.publish(), (std::vector<std::string>{"a.csv", "index.html"}));
  }
  EXPECT_EQ(entries(p), (std::vector<std::string>{".vsss-files", "a.csv", "index.html"}));
  EXPECT_EQ(read_file(p + "/index.html"), "page");
  EXPECT_EQ(read_file(p + "/.vsss-files"), "a.csv\nindex.html\n");
}

TEST(StagedOutputDirectory, FailedRunLeavesNothing) {
  test::TempDir dir;
  const std::string p = dir / "report";
  {
    StagedOutputDirectory out({"--out", p, false, {}});
    write_file(out.path() + "/index.html", "page");
  }
  EXPECT_FALSE(fs::exists(p));  // created for the run, removed with it
  fs::create_directory(p);
  {
    StagedOutputDirectory out({"--out", p, false, {}});
    write_file(out.path() + "/index.html", "page");
  }
  EXPECT_TRUE(entries(p).empty());  // the user's directory stays, empty as it was
}

TEST(StagedOutputDirectory, NonEmptyNeedsForceAndKeepsOtherFiles) {
  test::TempDir dir;
  const std::string p = dir / "report";
  fs::create_directory(p);
  write_file(p + "/notes.txt", "mine");
  write_file(p + "/index.html", "old page");
  EXPECT_THROW(StagedOutputDirectory({"--out", p, false, {}}), std::runtime_error);
  EXPECT_EQ(entries(p), (std::vector<std::string>{"index.html", "notes.txt"}));
  StagedOutputDirectory out({"--out", p, true, {}});
  write_file(out.path() + "/index.html", "new page");
  out.publish();
  EXPECT_EQ(entries(p), (std::vector<std::string>{".vsss-files", "index.html", "notes.txt"}));
  EXPECT_EQ(read_file(p + "/index.html"), "new page");
  EXPECT_EQ(read_file(p + "/notes.txt"), "mine");
}

// A --force run into the directory of an earlier one: the earlier run's files that this one does
// not write again go (a report of fewer goals keeps no snapshot of the earlier one's last goal);
// the user's files stay, and so does whatever the list names that is not a plain file of DIR.
TEST(StagedOutputDirectory, ForceRemovesWhatTheEarlierRunWroteAndThisOneDoesNot) {
  test::TempDir dir;
  const std::string p = dir / "report";
  {
    StagedOutputDirectory out({"--out", p, false, {}});
    write_file(out.path() + "/index.html", "page 1");
    write_file(out.path() + "/goal_1.png", "1");
    write_file(out.path() + "/goal_2.png", "2");
    out.publish();
  }
  write_file(p + "/notes.txt", "mine");
  {
    StagedOutputDirectory out({"--out", p, true, {}});
    write_file(out.path() + "/index.html", "page 2");
    write_file(out.path() + "/goal_1.png", "1 again");
    EXPECT_EQ(out.publish(), (std::vector<std::string>{"goal_1.png", "index.html"}));
  }
  EXPECT_EQ(entries(p),
            (std::vector<std::string>{".vsss-files", "goal_1.png", "index.html", "notes.txt"}));
  EXPECT_EQ(read_file(p + "/goal_1.png"), "1 again");

  // A list edited to name other things: only plain files of DIR that it names go.
  fs::create_directory(p + "/figures");
  write_file(dir / "outside.txt", "outside");
  write_file(p + "/.hidden", "hidden");
  write_file(p + "/.vsss-files", "figures\n../outside.txt\n.hidden\ngoal_1.png\nindex.html\n");
  {
    StagedOutputDirectory out({"--out", p, true, {}});
    write_file(out.path() + "/index.html", "page 3");
    out.publish();
  }
  EXPECT_EQ(entries(p), (std::vector<std::string>{".hidden", ".vsss-files", "figures", "index.html",
                                                  "notes.txt"}));
  EXPECT_EQ(read_file(dir / "outside.txt"), "outside");
  EXPECT_EQ(read_file(p + "/.vsss-files"), "index.html\n");
}

TEST(StagedOutputDirectory, OneFileThatMayNotBeReplacedStopsThemAll) {
  test::TempDir dir;
  const std::string p = dir / "report";
  fs::create_directories(p + "/index.html");  // a directory where the report writes a file
  write_file(p + "/a.csv", "old table");
  StagedOutputDirectory out({"--out", p, true, {}});
  write_file(out.path() + "/a.csv", "new table");
  write_file(out.path() + "/index.html", "page");
  try {
    out.publish();
    ADD_FAILURE() << "published over a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(p + "/index.html: is a directory"));
    EXPECT_THAT(e.what(), HasSubstr("nothing was written into " + p));
  }
  EXPECT_EQ(entries(p), (std::vector<std::string>{"a.csv", "index.html"}));
  EXPECT_EQ(read_file(p + "/a.csv"), "old table");
  EXPECT_TRUE(fs::is_directory(p + "/index.html"));
}

TEST(StagedOutputDirectory, SomethingElseThanADirectoryIsRefused) {
  test::TempDir dir;
  const std::string file = dir / "report";
  write_file(file, "x");
  EXPECT_THROW(StagedOutputDirectory({"--out", file, true, {}}), std::runtime_error);
  EXPECT_EQ(read_file(file), "x");
}

// Ctrl-C while a report is being written: the staged files go, the program exits 130, and an
// existing directory is left with only what it held (no partial-XXXXXX in it). The signal comes
// while files are still being written, from the program itself, so the moment is certain. The
// death tests fork without re-running the test (GoogleTest's "fast" style), so the child writes
// into this test's directory.
TEST(StagedOutputDirectory, InterruptedRunLeavesTheDirectoryAsItWas) {
  test::TempDir dir;
  const std::string p = dir / "report";
  fs::create_directory(p);
  write_file(p + "/notes.txt", "mine");
  EXPECT_EXIT(
      {
        StagedOutputDirectory out({"--out", p, true, {}});
        write_file(out.path() + "/index.html", "half");
        ::kill(::getpid(), SIGINT);
        // Still writing when the signal is taken: the cleanup must win against this.
        for (int i = 0;; ++i) write_file(out.path() + "/f" + std::to_string(i % 50), "more");
      },
      ::testing::ExitedWithCode(128 + SIGINT), "interrupted; nothing was written into");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(p)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"notes.txt"});
  EXPECT_EQ(read_file(p + "/notes.txt"), "mine");

  // A directory the run created is removed with it.
  const std::string fresh = dir / "fresh";
  EXPECT_EXIT(
      {
        StagedOutputDirectory out({"--out", fresh, false, {}});
        ::kill(::getpid(), SIGTERM);
        for (;;) write_file(out.path() + "/x", "more");
      },
      ::testing::ExitedWithCode(128 + SIGTERM), "");
  EXPECT_FALSE(fs::exists(fresh));
}

// Published before the signal: the report stays whole, and the program still exits for it.
TEST(StagedOutputDirectory, ASignalAfterPublishingKeepsTheOutput) {
  test::TempDir dir;
  const std::string p = dir / "report";
  EXPECT_EXIT(
      {
        StagedOutputDirectory out({"--out", p, false, {}});
        write_file(out.path() + "/index.html", "whole");
        out.publish();
        ::kill(::getpid(), SIGTERM);
        for (;;) ::pause();  // until the signal's thread exits
      },
      ::testing::ExitedWithCode(128 + SIGTERM), "");
  EXPECT_EQ(read_file(p + "/index.html"), "whole");
}

}  // namespace
}  // namespace vsss
