#include "libopt/freed_memory.h"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <catch2/catch.hpp>

// gcc defines __SANITIZE_ADDRESS__ under -fsanitize=address; clang tells
// through __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LIBOPT_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define LIBOPT_TEST_ASAN 1
#endif

TEST_CASE("keep_freed_memory keeps a freed large block in the heap for the next one") {
  const libopt::FreedMemoryReport r = libopt::keep_freed_memory();
#if defined(__GLIBC__) && !defined(LIBOPT_TEST_ASAN)
  // glibc's own malloc (the sanitizers replace it and ignore mallopt).
  REQUIRE(r.applied);
  CHECK(r.mmap_threshold_bytes == 32L << 20);
  CHECK(r.trim_threshold_bytes == 1L << 30);
  // 8 MiB: above glibc's default mmap threshold (128 KiB, at most 32 MiB
  // when it adapts), so by default it would get its own mapping and go back
  // to the system when freed.
  constexpr size_t kBytes = 8u << 20;
  const struct mallinfo2 before = mallinfo2();
  char* block = static_cast<char*>(std::malloc(kBytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, kBytes);
  const struct mallinfo2 holding = mallinfo2();
  CHECK(holding.hblkhd == before.hblkhd);        // not a mapping of its own
  // but heap in use (the heap need not grow: earlier frees may have left room)
  CHECK(holding.uordblks >= before.uordblks + kBytes);
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.arena == holding.arena);  // the heap was not trimmed
  CHECK(after.fordblks >= kBytes);      // and the block is free for reuse
#else
  CHECK_FALSE(r.applied);
  CHECK(r.mmap_threshold_bytes == 0);
  CHECK(r.trim_threshold_bytes == 0);
#endif
}
