// The one include of every core test. Test bodies are written once in GoogleTest's
// dialect (TEST, EXPECT_*, ASSERT_*) and run twice: under GoogleTest on the host, and
// under minitest (tests/support/minitest.h) on the Cortex-M7 in QEMU, where GoogleTest
// cannot run. Use only the macros minitest provides.
#pragma once

#if defined(TACTUS_MINITEST)
#include "tests/support/minitest.h"
#else
#include <gtest/gtest.h>
#endif
