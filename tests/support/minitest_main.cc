// The test runner's entry point, in its own archive member: an image with a main of its
// own (a report such as motion_cost_m7) links the harness without it.
#include "tests/support/minitest.h"

int main(int argc, char** argv) { return minitest::RunAll(argc, argv); }
