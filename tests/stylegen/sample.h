#pragma once
// The fixed-seed samples that run in `make test` (the long run, stylegen_run, goes further).
#include <cstdint>
#include <set>

namespace stylegen {

inline constexpr uint64_t kSampleFirstSeed = 1;
inline constexpr int kSampleSize = 300;
inline constexpr int kSampleShards = 8;  // ctest tests, so `ctest -j` spreads them

inline constexpr uint64_t kPairFirstSeed = 1000001;
inline constexpr int kPairCount = 100;
inline constexpr int kPairShards = 4;

// Image size of every check: small, so the sample stays cheap on a 2-core CI machine.
inline constexpr uint32_t kImageSize = 40;

}  // namespace stylegen
