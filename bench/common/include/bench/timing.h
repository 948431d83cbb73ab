#pragma once
// Timing statistics. lavapipe runs on the same (shared, noisy) CPU cores as everything else,
// so a comparison is measured in one run with the candidates interleaved (A B A B ...): drift
// of the machine's load then hits every candidate alike.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bench {

struct Timing {
  double min = 0, median = 0, max = 0;  // ms
  std::vector<double> samples;          // in measurement order
};

// Statistics of samples (median of an even count: the mean of the middle two).
Timing summarize(std::vector<double> samples);

// Calls each candidate `warmup` rounds (discarded), then `repeats` rounds, one call of every
// candidate per round, odd rounds in reverse order (A B, B A, ...); each call returns one time
// in ms. Timing::samples[k] of every candidate come from the same round k.
std::vector<Timing> measure_interleaved(const std::vector<std::function<double()>>& candidates, int repeats,
                                        int warmup = 1);

// Per-round ratios b[i] / a[i] of two interleaved series (same length), summarized: a noise
// band for the ratio of medians.
Timing ratio_spread(const Timing& a, const Timing& b);

// The median of the per-round ratios b[i] / a[i] and a distribution-free 95 % confidence
// interval for it (the order statistics at ranks n/2 -+ 0.98 sqrt(n)): on a machine shared with
// other work single ratios scatter widely, their median much less.
struct RatioCi {
  double median = 0, lo = 0, hi = 0;
  size_t n = 0;
};
RatioCi ratio_ci(const Timing& a, const Timing& b);
// "1.234x (95 % CI 1.200 – 1.250, 15 rounds)"
std::string ci_text(const RatioCi& c, int decimals);
// Against a goal on the ratio (at_least: ratio >= goal; else ratio <= goal): "met" when the
// whole interval meets it, "not met" when none of it does, else "undecided (...)".
std::string verdict(const RatioCi& c, double goal, bool at_least);

}  // namespace bench
