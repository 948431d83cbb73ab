#pragma once
// The mutants of this build (mutants.cpp), for stylc_mutants.

namespace stylc {

struct MutantInfo {
  const char* name;
  const char* where;  // the file under compiler/src/ that holds the hook
  const char* fault;
};
extern const MutantInfo kMutants[];
extern const int kMutantCount;

}  // namespace stylc
