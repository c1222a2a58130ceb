// A program with one error of the kind named by its argument, for finding_log_test.sh: the
// sanitizer build must report it and log its summary (finding_log.cpp).
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

void* volatile kept = nullptr;  // volatile: what is stored here is not optimised away

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  volatile int big = INT_MAX;  // volatile: no warning, no folding at compile time
  if (std::strcmp(argv[1], "signed-overflow") == 0) std::printf("%d\n", big + 1);
  if (std::strcmp(argv[1], "float-cast-overflow") == 0) {
    volatile double huge = 1e300;
    std::printf("%d\n", static_cast<int>(huge));
  }
  if (std::strcmp(argv[1], "heap-buffer-overflow") == 0) {
    char* p = static_cast<char*>(std::malloc(4));
    std::memset(p, 'x', 4);  // no terminating zero: strlen reads past the block
    std::printf("%zu\n", std::strlen(p));
    std::free(p);
  }
  if (std::strcmp(argv[1], "leak") == 0) {
    kept = std::malloc(10);
    kept = nullptr;
  }
  return 0;
}
