// Linked into every program of the sanitizer build (cmake/sanitizers.cmake). Every ASan, LSan and
// UBSan report ends with a summary line, which the runtime hands to this hook instead of printing
// it: the hook prints it as the runtime would, and appends it, with the program's pid and command
// line, to the file VSSS_SANITIZER_FINDINGS names. A test that runs a program with its stderr
// discarded and expects it to fail would pass on a sanitizer's abort; this file cannot be
// discarded, and the suite's last test (sanitizers.no_findings) fails when it holds anything.
// Only system calls here: the hook runs inside the sanitizer's report, with its locks held.
#include <fcntl.h>
#include <sanitizer/common_interface_defs.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace {

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

// Appends text to line (at used), keeping room for the final newline.
void append(char* line, std::size_t capacity, std::size_t& used, const char* text, std::size_t n) {
  const std::size_t room = capacity - 1 - used;
  if (n > room) n = room;
  std::memcpy(line + used, text, n);
  used += n;
}

}  // namespace

extern "C" void __sanitizer_report_error_summary(const char* summary) {
  write_all(2, summary, std::strlen(summary));
  write_all(2, "\n", 1);
  const char* path = std::getenv("VSSS_SANITIZER_FINDINGS");
  if (!path || !*path) return;

  char line[8192];
  std::size_t used = 0;
  char pid[24];
  std::size_t digits = 0;
  for (long p = static_cast<long>(::getpid()); p > 0 && digits < sizeof pid; p /= 10)
    pid[sizeof pid - 1 - digits++] = static_cast<char>('0' + p % 10);
  append(line, sizeof line, used, "pid ", 4);
  append(line, sizeof line, used, pid + sizeof pid - digits, digits);
  append(line, sizeof line, used, ": ", 2);
  // The command line, its arguments separated by spaces.
  char args[4096];
  ssize_t n = 0;
  if (const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC); fd >= 0) {
    n = ::read(fd, args, sizeof args);
    ::close(fd);
  }
  for (ssize_t i = 0; i < n; ++i)
    if (args[i] == '\0') args[i] = ' ';
  if (n > 0) append(line, sizeof line, used, args, static_cast<std::size_t>(n - 1));
  append(line, sizeof line, used, "\n    ", 5);
  append(line, sizeof line, used, summary, std::strlen(summary));
  line[used++] = '\n';

  const int fd = ::open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;
  write_all(fd, line, used);  // one write: lines of programs running side by side stay whole
  ::close(fd);
}
