# The Ipopt back end, the random-problem generator and the guarantee/cross-check suites.
# Needs hfvc::ipopt (HFVC_WITH_IPOPT) for the independent optimum and hfvc::io for the paper files.
if(NOT TARGET hfvc::ipopt OR NOT TARGET hfvc::io)
  message(STATUS "test/crosscheck: skipped (needs hfvc::ipopt and hfvc::io)")
  return()
endif()
hfvc_add_gtest(test_crosscheck
  SOURCES test_ipopt_force_solver.cpp test_random_problem.cpp test_guarantees.cpp
    test_crosscheck.cpp
  LIBS hfvc::ipopt hfvc::io)
if(TARGET hfvc::nlopt)
  hfvc_add_gtest(test_nlopt_polish SOURCES test_nlopt_polish.cpp LIBS hfvc::nlopt hfvc::io)
endif()
