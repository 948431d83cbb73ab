#include "bench/timing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/markdown.h"

namespace bench {

Timing summarize(std::vector<double> samples) {
  Timing t;
  t.samples = samples;
  if (samples.empty()) return t;
  std::sort(samples.begin(), samples.end());
  const size_t n = samples.size();
  t.min = samples.front();
  t.max = samples.back();
  t.median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  return t;
}

std::vector<Timing> measure_interleaved(const std::vector<std::function<double()>>& candidates, int repeats,
                                        int warmup) {
  for (int r = 0; r < warmup; ++r)
    for (const auto& c : candidates) c();
  std::vector<std::vector<double>> samples(candidates.size());
  // Odd rounds run the candidates in reverse (A B, B A, A B, ...), so a load that rises or falls
  // steadily during a round favours none of them.
  for (int r = 0; r < repeats; ++r)
    for (size_t k = 0; k < candidates.size(); ++k) {
      const size_t i = r % 2 ? candidates.size() - 1 - k : k;
      samples[i].push_back(candidates[i]());
    }
  std::vector<Timing> out;
  for (auto& s : samples) out.push_back(summarize(std::move(s)));
  return out;
}

Timing ratio_spread(const Timing& a, const Timing& b) {
  if (a.samples.size() != b.samples.size()) throw std::invalid_argument("ratio_spread: series of different lengths");
  std::vector<double> r;
  for (size_t i = 0; i < a.samples.size(); ++i)
    if (a.samples[i] > 0) r.push_back(b.samples[i] / a.samples[i]);
  return summarize(std::move(r));
}

RatioCi ratio_ci(const Timing& a, const Timing& b) {
  std::vector<double> r = ratio_spread(a, b).samples;
  std::sort(r.begin(), r.end());
  RatioCi ci;
  ci.n = r.size();
  if (r.empty()) return ci;
  ci.median = summarize(r).median;
  const double half = 0.98 * std::sqrt(double(r.size()));
  const long lo = std::max(0L, long(std::floor(double(r.size()) / 2 - half)));
  const long hi = std::min(long(r.size()) - 1, long(std::ceil(double(r.size()) / 2 + half)) - 1);
  ci.lo = r[size_t(lo)];
  ci.hi = r[size_t(std::max(lo, hi))];
  return ci;
}

std::string ci_text(const RatioCi& c, int decimals) {
  return fixed(c.median, decimals) + "x (95 % CI " + fixed(c.lo, decimals) + " – " + fixed(c.hi, decimals) + ", " +
         std::to_string(c.n) + " rounds)";
}

std::string verdict(const RatioCi& c, double goal, bool at_least) {
  const bool all = at_least ? c.lo >= goal : c.hi <= goal, none = at_least ? c.hi < goal : c.lo > goal;
  return all ? "met" : none ? "not met" : "undecided (within this run's noise)";
}

}  // namespace bench
