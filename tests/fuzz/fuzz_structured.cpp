// libFuzzer target with a structure-aware mutator from the style generator's grammar
// (tests/stylegen): besides libFuzzer's byte mutations, a mutation may
//   - replace the input by a fresh style the generator derives from the mutation's seed (every
//     feature of the format, valid by construction),
//   - replace one line by the generated style's line with the same key (another behavior
//     expression, another frequency, another blend mode: valid pieces in a new context), or
//   - insert a line of a generated style at a random place (a key where it does not belong).
// So most units are near-valid styles that reach the resolver, the lowering, the transforms and
// the writers, where byte mutations of YAML rarely get. The contract is the front end's
// (fuzz_contract.h), so glslang does not slow it down; fuzz_compile.cpp covers the back end.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_contract.h"
#include "style_generator.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// "  - { behavior: x }" -> "behavior"; "frequency: 6" -> "frequency"; "" when the line has none.
std::string key_of(const std::string& line) {
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return "";
  size_t begin = line.find_last_of(" {,-", colon);
  begin = begin == std::string::npos ? 0 : begin + 1;
  return begin < colon ? line.substr(begin, colon - begin) : "";
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
  return out;
}

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
  stylegen::Rng rng(seed);
  const int choice = static_cast<int>(rng.next() % 4);
  if (choice == 3 && size > 0) return LLVMFuzzerMutate(data, size, max_size);
  const std::string generated = stylegen::to_yaml(stylegen::generate(rng.next()));
  std::string out;
  if (choice == 0 || size == 0) {
    out = generated;
  } else {
    std::vector<std::string> lines = lines_of(std::string(reinterpret_cast<const char*>(data), size));
    const std::vector<std::string> donor = lines_of(generated);
    const size_t at = rng.next() % lines.size();
    if (choice == 1) {
      // The donor's line with this line's key, if it has one; else any donor line.
      const std::string key = key_of(lines[at]);
      std::vector<size_t> same;
      for (size_t i = 0; i < donor.size(); ++i)
        if (!key.empty() && key_of(donor[i]) == key) same.push_back(i);
      lines[at] = donor[same.empty() ? rng.next() % donor.size() : same[rng.next() % same.size()]];
    } else {
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), donor[rng.next() % donor.size()]);
    }
    out = joined(lines);
  }
  if (out.size() > max_size) out.resize(max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string broken = stylc::fuzz::check_front_end_contract(std::string(reinterpret_cast<const char*>(data), size));
  if (!broken.empty()) {
    std::fprintf(stderr, "stylc structured fuzz contract broken: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}
