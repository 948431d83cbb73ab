// stylc_mutants: prints this build's mutant table as tab-separated name, file, fault.
#include <cstdio>

#include "mutants/mutant_table.h"

int main() {
  for (int i = 0; i < stylc::kMutantCount; ++i)
    std::printf("%s\t%s\t%s\n", stylc::kMutants[i].name, stylc::kMutants[i].where, stylc::kMutants[i].fault);
}
