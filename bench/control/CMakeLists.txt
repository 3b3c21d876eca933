# Timing of update(), the control step and the EGM turnaround against the robot emulator.
if(TARGET hfvc::sim_abb)
  hfvc_add_benchmark(bench_control SOURCES bench_control.cpp LIBS hfvc::control hfvc::sim_abb)
endif()
