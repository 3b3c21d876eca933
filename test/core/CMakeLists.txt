hfvc_add_gtest(test_core
  SOURCES test_problem.cpp test_qr.cpp test_dense_qp.cpp test_solver.cpp test_no_malloc.cpp)
