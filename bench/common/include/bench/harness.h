#pragma once
// bench/common: the shared harness of the benchmarks behind docs/accuracy-vs-time.md.
//
// How a study uses it (bench/knobs/knobs_main.cpp is the full example):
//
//   bench::Options opt = bench::parse_options(argc, argv, "usage text");   // --styles --size ...
//   bench::Scene scene(opt.mesh);            // sets LP_NUM_THREADS, Context, mesh, camera (30, 20)
//   auto base = bench::compile_style(path);                        // default quality
//   auto knob = bench::compile_style(path, {"acos=approx", "acos_degree=2"});
//   bench::StyleRun a(scene, std::move(base), opt.width, opt.height);   // renders once (JIT)
//   bench::StyleRun b(scene, std::move(knob), opt.width, opt.height);
//   bench::Reference ref = bench::make_reference(a);     // double precision, on a's G-buffer
//   bench::ErrorStats e = bench::measure_error(b.output8(), ref);   // 8-bit output vs reference
//   auto t = bench::measure_interleaved({[&] { return a.time_once(); },
//                                        [&] { return b.time_once(); }}, opt.repeats, opt.warmup);
//   double ratio = t[1].median / t[0].median;                  // same run, drift cancels
//   bench::spirv_instructions(b.compiled());                   // summed over passes
//   bench::markdown_table(...), bench::write_plot_png(...), bench::describe_machine(scene.context())
//
// Every study writes its fragment (e.g. knobs.md) and PNGs into --out DIR;
// scripts/measure-accuracy.sh assembles them. Figures are measured, never typed in.
#include "bench/compile.h"
#include "bench/error_metrics.h"
#include "bench/machine.h"
#include "bench/markdown.h"
#include "bench/options.h"
#include "bench/plot.h"
#include "bench/scene.h"
#include "bench/timing.h"
