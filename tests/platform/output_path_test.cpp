// The output rule (platform/output_path.h): nothing at the path, or with force a regular file;
// a directory, a FIFO or a symbolic link is refused and left exactly as it was, force or not; an
// empty path is an error; a rename never replaces what appeared meanwhile without force.
#include "platform/output_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace vsss {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::read_file;
using test::write_file;

// The message of what `f` throws, or "" when it throws nothing.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputPath, NothingThereMayBeWritten) {
  test::TempDir dir;
  EXPECT_EQ(error_of([&] { check_output_file({"--out", dir / "a.vsslog", false, {"-wal"}}); }), "");
}

TEST(OutputPath, EmptyPathIsAnError) {
  for (bool force : {false, true})
    EXPECT_EQ(error_of([&] {
                check_output_file({"--out", "", force, {}});
              }),
              "--out: the path is empty");
  EXPECT_EQ(error_of([&] {
              claim_partial_file({"--record", "", true, {}});
            }),
            "--record: the path is empty");
  EXPECT_EQ(error_of([&] {
              check_output_directory({"--out", "", true, {}});
            }),
            "--out: the path is empty");
}

TEST(OutputPath, ExistingFileNeedsForce) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  write_file(p, "old log");
  EXPECT_EQ(error_of([&] {
              check_output_file({"--out", p, false, {}});
            }),
            "--out " + p + ": exists; use --force to replace it");
  EXPECT_EQ(error_of([&] {
              claim_output_file({"--out", p, false, {}});
            }),
            "--out " + p + ": exists; use --force to replace it");
  EXPECT_EQ(read_file(p), "old log");
  EXPECT_EQ(error_of([&] { check_output_file({"--out", p, true, {}}); }), "");
}

TEST(OutputPath, ACompanionCountsAsTheOutput) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  write_file(p + "-wal", "old journal");
  EXPECT_THAT(error_of([&] {
                check_output_file({"--out", p, false, {"-shm", "-wal"}});
              }),
              HasSubstr(p + "-wal exists; use --force"));
  // With force it goes with the file it belonged to, so that the new file has no old journal.
  claim_output_file({"--out", p, true, {"-shm", "-wal"}});
  EXPECT_FALSE(fs::exists(p + "-wal"));
  EXPECT_EQ(fs::file_size(p), 0u);
}

TEST(OutputPath, ForceReplacesARegularFileOnly) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  write_file(p, "old log");
  claim_output_file({"--out", p, true, {}});
  EXPECT_EQ(read_file(p), "");
}

// Something that is not a regular file, at the path or at a companion: refused whatever force
// says, with a message naming what it is, and left as it was.
void expect_refused_and_untouched(const std::string& p, const std::string& what,
                                  const std::string& at) {
  struct stat before {};
  ASSERT_EQ(::lstat(at.c_str(), &before), 0);
  for (bool force : {false, true}) {
    const OutputTarget t{"--out", p, force, {"-wal"}};
    for (auto* f : {&check_output_file, &claim_output_file}) {
      const std::string e = error_of([&] { f(t); });
      EXPECT_THAT(e, HasSubstr("--out " + p + ": "));
      EXPECT_THAT(e, HasSubstr("is " + what + "; only a regular file is ever replaced"));
    }
  }
  struct stat after {};
  ASSERT_EQ(::lstat(at.c_str(), &after), 0);
  EXPECT_EQ(after.st_mode, before.st_mode);
  EXPECT_EQ(after.st_ino, before.st_ino);
}

TEST(OutputPath, DirectoryIsNeverReplaced) {
  test::TempDir dir;
  const std::string p = dir / "out";
  fs::create_directory(p);
  write_file(p + "/inside", "x");
  expect_refused_and_untouched(p, "a directory", p);
  EXPECT_EQ(read_file(p + "/inside"), "x");
}

TEST(OutputPath, FifoIsNeverReplaced) {
  test::TempDir dir;
  const std::string p = dir / "fifo";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  expect_refused_and_untouched(p, "a FIFO", p);
}

TEST(OutputPath, SymbolicLinkIsNeverFollowedNorReplaced) {
  test::TempDir dir;
  const std::string target = dir / "target.vsslog", link = dir / "link.vsslog";
  write_file(target, "someone's log");
  fs::create_symlink(target, link);
  expect_refused_and_untouched(link, "a symbolic link", link);
  EXPECT_EQ(read_file(target), "someone's log");
  // A dangling one too: creating through it would make a file the user did not name.
  fs::remove(target);
  expect_refused_and_untouched(link, "a symbolic link", link);
  EXPECT_FALSE(fs::exists(target));
}

TEST(OutputPath, CompanionThatIsADirectoryIsRefused) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  fs::create_directory(p + "-wal");
  expect_refused_and_untouched(p, "a directory", p + "-wal");
}

TEST(OutputPath, PartialNames) {
  EXPECT_EQ(partial_path("logs/a.vsslog"), "logs/a.vsslog.partial");
  EXPECT_EQ(partial_path("logs/a.avi", PartialName::BeforeExtension), "logs/a.partial.avi");
  EXPECT_EQ(partial_path("x.d/clip", PartialName::BeforeExtension), "x.d/clip.partial");
  EXPECT_EQ(partial_path(".clip", PartialName::BeforeExtension), ".clip.partial");
}

TEST(OutputPath, PartialLeftByAnInterruptedRunNeedsForce) {
  test::TempDir dir;
  const std::string p = dir / "a.vsslog";
  write_file(p + ".partial", "half a match");
  const std::string e = error_of([&] { claim_partial_file({"--out", p, false, {}}); });
  EXPECT_THAT(e, HasSubstr("--out " + p + ": " + p + ".partial exists"));
  EXPECT_THAT(e, HasSubstr("use --force to replace it"));
  EXPECT_EQ(read_file(p + ".partial"), "half a match");
  EXPECT_EQ(claim_partial_file({"--out", p, true, {}}), p + ".partial");
  EXPECT_EQ(read_file(p + ".partial"), "");
}

TEST(OutputPath, PublishNeverReplacesWhatAppearedWithoutForce) {
  test::TempDir dir;
  const std::string p = dir / "a.png", written = dir / "a.png.partial";
  write_file(written, "new");
  write_file(p, "appeared meanwhile");
  const std::string e = error_of([&] { publish_output_file(written, {"--out", p, false, {}}); });
  EXPECT_THAT(e, HasSubstr("--out " + p + ": exists"));
  EXPECT_THAT(e, HasSubstr("the new output is kept as " + written));
  EXPECT_EQ(read_file(p), "appeared meanwhile");
  EXPECT_EQ(read_file(written), "new");
  publish_output_file(written, {"--out", p, true, {}});
  EXPECT_EQ(read_file(p), "new");
  EXPECT_FALSE(fs::exists(written));
}

TEST(OutputPath, PublishOntoNothing) {
  test::TempDir dir;
  const std::string p = dir / "a.png", written = dir / "a.png.partial";
  write_file(written, "new");
  publish_output_file(written, {"--out", p, false, {}});
  EXPECT_EQ(read_file(p), "new");
  EXPECT_FALSE(fs::exists(written));
}

TEST(OutputPath, PublishRefusesADirectoryThatAppeared) {
  test::TempDir dir;
  const std::string p = dir / "a.png", written = dir / "a.png.partial";
  write_file(written, "new");
  fs::create_directory(p);
  EXPECT_THAT(error_of([&] {
                publish_output_file(written, {"--out", p, true, {}});
              }),
              HasSubstr("is a directory"));
  EXPECT_TRUE(fs::is_directory(p));
  EXPECT_EQ(read_file(written), "new");
}

TEST(OutputPath, DirectoryOutput) {
  test::TempDir dir;
  const std::string p = dir / "report";
  check_output_directory({"--out", p, false, {}});  // absent: fine
  fs::create_directory(p);
  check_output_directory({"--out", p, false, {}});  // empty: fine
  write_file(p + "/notes.txt", "mine");
  EXPECT_THAT(error_of([&] {
                check_output_directory({"--out", p, false, {}});
              }),
              HasSubstr("--out " + p + ": is a directory with entries in it; use --force"));
  check_output_directory({"--out", p, true, {}});
  const std::string file = dir / "file";
  write_file(file, "x");
  EXPECT_THAT(error_of([&] {
                check_output_directory({"--out", file, true, {}});
              }),
              HasSubstr("is a file, not a directory"));
  const std::string fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(error_of([&] {
                check_output_directory({"--out", fifo, true, {}});
              }),
              HasSubstr("is a FIFO, not a directory"));
}

}  // namespace
}  // namespace vsss
