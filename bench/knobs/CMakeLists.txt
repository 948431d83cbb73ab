# stylc_bench_knobs: every example style at every knob setting, time ratio against the default measured
# in the same run, error against the double-precision reference, SPIR-V count; knobs.md and one
# Pareto plot per style (scripts/measure-accuracy.sh runs it).
add_executable(stylc_bench_knobs knobs_main.cpp knob_table.cpp)
target_link_libraries(stylc_bench_knobs PRIVATE stylc_bench_common)
