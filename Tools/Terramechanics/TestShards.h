// TestShards.h: physics_tests run as GoogleTest shards in parallel child processes, one per core.
// `physics_tests` with no argument starts ACRES_TEST_JOBS children (default: the number of cores, at most 8) of
// its own executable with GTEST_TOTAL_SHARDS and GTEST_SHARD_INDEX set (each test runs in exactly one shard;
// GoogleTest assigns them round-robin), prints each child's output in shard order, and ends on the summed
// "N passed, M failed" line. A child killed by a signal, or one that prints no summary line, counts as a failure.
// ACRES_TEST_JOBS=1, any argument (a --gtest_filter, say) or a GTEST_TOTAL_SHARDS already set runs in-process.
#pragma once

namespace Acres::Tests
{
/// True when this run of physics_tests (Argc, and the environment) should run as parallel shards.
bool ShouldRunAsShards(int Argc);

/// Runs the shards (children of Self, the path of this executable) and returns the exit status of the whole run.
int RunAsShards(const char* Self);
} // namespace Acres::Tests
