# Google Benchmark programs; scripts/bench.sh runs them and writes bench/RESULTS.md.
# Point labelling (PointLabeller exact and grid), N = 10^3..10^6, mean degree 4 and 10.
herdsim_add_bench(bench_point_labelling SOURCES point_labelling_bench.cpp DEPS flockid)
