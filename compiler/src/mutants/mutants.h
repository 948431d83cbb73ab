#pragma once
// Deliberate compiler faults for the mutant run (tests/mutants/, docs/independent-checks.md):
// the checks must fail for every one of them. They exist only in a build configured with
// -DSTYLC_MUTANTS=ON (make mutants); there STYLC_MUTANT=NAME switches one on at run time. In
// every other build mutant() is a constant false and the faulty branches compile away.
//
// A hook reads `if (mutant("name")) { the fault }` at the place the fault belongs; the table of
// names, stages and descriptions is mutants.cpp.

namespace stylc {

#ifdef STYLC_MUTANTS
// True when STYLC_MUTANT names this mutant. An unknown name in STYLC_MUTANT stops the process
// (exit 3), so a misspelt mutant cannot pass as one the checks miss.
bool mutant(const char* name);
#else
constexpr bool mutant(const char*) { return false; }
#endif

}  // namespace stylc
