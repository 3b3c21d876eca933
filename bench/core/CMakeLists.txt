hfvc_add_benchmark(bench_solver SOURCES bench_solver.cpp LIBS hfvc::io)
