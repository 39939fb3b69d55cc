// Deliberately allocates, so that building this image must fail the no-heap check
// (ctest m7.no_heap_check_bites). It is never flashed or run.
#include <cstdlib>

namespace {
int* volatile g_keep = nullptr;
}

int main(int, char**) {
  g_keep = new int(42);
  void* volatile p = std::malloc(64);
  std::free(p);
  delete g_keep;
  return 0;
}
