// hfvc_consumer PROBLEM.json: reads a problem file, solves it and prints the action file.
#include <hfvc/io/action_file.hpp>
#include <hfvc/io/problem_file.hpp>
#include <hfvc/solver.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hfvc_consumer PROBLEM.json\n";
    return 2;
  }
  try {
    const hfvc::Problem problem = hfvc::io::read_problem_file(argv[1]);
    hfvc::Solver solver(problem);
    hfvc::Action action = solver.make_action();
    const hfvc::Status status = solver.solve(problem, action);
    std::cout << hfvc::io::format_action(action);
    return status == hfvc::Status::kSolved ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "hfvc_consumer: " << e.what() << '\n';
    return 2;
  }
}
