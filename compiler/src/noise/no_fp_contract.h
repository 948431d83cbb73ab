// Included by each noise evaluator after its standard headers: the lattice split relies on
// hi = x * f being rounded on its own and lo = fma(x, f, -hi) being its exact error. A compiler
// that fused x * f into a later addition (GCC does by default in C++ when the target has FMA)
// would silently break the agreement with the GLSL, where the same variables are `precise`.
// (No include guard: the pragma must reach every translation unit that includes it.)
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
