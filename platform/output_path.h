// The one rule for what a command may find where it writes an output (a match log, a PNG, a
// video, a report's files): nothing, or, when the user said --force, a regular file, which is
// then replaced. A directory, a device node, a FIFO, a socket or a symbolic link at the path is
// never removed nor replaced, even with --force: what is there may be anything, and only a
// regular file is known to be an earlier output. A symbolic link is refused rather than followed,
// since replacing it would either destroy the link or write through it into a file the user did
// not name. Every check throws std::runtime_error whose message starts with the option and the
// path ("--out a.vsslog: exists; use --force to replace it"), so the user knows what to change.
#pragma once
#include <string>
#include <vector>

namespace vsss {

struct OutputTarget {
  std::string option;  // what named the path, for messages: "--out", "--record"
  std::string path;
  bool force = false;  // a regular file at the path (and at its companions) may be replaced
  // Files that belong with the output, as suffixes of its path: SQLite's "-wal", "-shm" and
  // "-journal" beside a match log. They obey the same rule and go when the output is replaced,
  // so that a new log never opens with an old log's journal.
  std::vector<std::string> companions;
};

// Throws unless `t` may be written: the path is empty; something is at the path or at a
// companion and force is off; what is there is not a regular file (force or not).
void check_output_file(const OutputTarget& t);

// check_output_file, then with force removes the regular files there, and creates the file,
// empty, with O_EXCL: a file that appears between the check and the creation is an error, never
// overwritten.
void claim_output_file(const OutputTarget& t);

// The name an output has until it is complete: PATH.partial; or, for a writer that chooses the
// format by the name's extension (OpenCV's video writer), ".partial" before the extension
// (clip.partial.avi).
enum class PartialName { Suffix, BeforeExtension };
std::string partial_path(const std::string& path, PartialName name = PartialName::Suffix);

// Claims partial_path(t.path, name) and its companions as claim_output_file does (a partial
// file left by an interrupted run holds its output: it is replaced only with force), naming `t`
// in messages; returns the partial path.
std::string claim_partial_file(const OutputTarget& t, PartialName name = PartialName::Suffix);

// Renames the complete file `written` (in t.path's directory) onto t.path. The path is checked
// again first, since something may have appeared there meanwhile; without force the rename
// never replaces anything (RENAME_NOREPLACE, or a hard link where the file system lacks it).
// With force the regular companions of t.path go first. On any error `written` is left where it
// is and the message names it.
void publish_output_file(const std::string& written, const OutputTarget& t);

// Removes a file this program created and will not publish (a failed render's partial), and
// its companions: regular files only; an error is ignored.
void discard_output_file(const std::string& path,
                         const std::vector<std::string>& companions = {}) noexcept;

// A directory output: nothing at the path (it will be created), an empty directory, or, with
// force, a directory with entries (the files written replace only theirs, each checked as
// check_output_file with force). Anything else at the path is refused, force or not. A symbolic
// link to a directory is that directory: files are only ever added to it.
void check_output_directory(const OutputTarget& t);

}  // namespace vsss
