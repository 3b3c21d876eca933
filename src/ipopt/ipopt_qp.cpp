#include "ipopt_qp.hpp"

#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hfvc::ipopt_detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt status";
}

/// The QP as Ipopt's TNLP: sparse triplets of the nonzero entries of J and of diag(q).
class QpTnlp final : public Ipopt::TNLP {
 public:
  explicit QpTnlp(const IpoptQp& qp) : qp_(qp) {
    for (Eigen::Index j = 0; j < qp.J.cols(); ++j)
      for (Eigen::Index i = 0; i < qp.J.rows(); ++i)
        if (qp.J(i, j) != 0.0) {
          jac_rows_.push_back(static_cast<Index>(i));
          jac_cols_.push_back(static_cast<Index>(j));
        }
    for (Eigen::Index i = 0; i < qp.q.size(); ++i)
      if (qp.q(i) != 0.0) hess_.push_back(static_cast<Index>(i));
  }

  const Eigen::VectorXd& x() const { return x_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(qp_.J.cols());
    m = static_cast<Index>(qp_.J.rows());
    nnz_jac_g = static_cast<Index>(jac_rows_.size());
    nnz_h_lag = static_cast<Index>(hess_.size());
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    Eigen::Map<Eigen::VectorXd>(x_l, n) = qp_.x_l;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = qp_.x_u;
    Eigen::Map<Eigen::VectorXd>(g_l, m) = qp_.g_l;
    Eigen::Map<Eigen::VectorXd>(g_u, m) = qp_.g_u;
    return true;
  }
  bool get_starting_point(Index n, bool /*init_x*/, Number* x, bool /*init_z*/, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool /*init_lambda*/,
                          Number* /*lambda*/) override {
    // The given point or the origin, moved into the variable bounds (Ipopt then pushes it into
    // their interior).
    const Eigen::VectorXd start = qp_.x0.size() == n ? qp_.x0 : Eigen::VectorXd::Zero(n);
    Eigen::Map<Eigen::VectorXd>(x, n) = start.cwiseMax(qp_.x_l).cwiseMin(qp_.x_u);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool /*new_x*/, Number& obj_value) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    obj_value = 0.5 * v.dot(qp_.q.cwiseProduct(v)) + qp_.c.dot(v);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = qp_.q.cwiseProduct(v) + qp_.c;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index m, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = qp_.J * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Index /*m*/, Index nele_jac,
                  Index* iRow, Index* jCol, Number* values) override {
    for (Index k = 0; k < nele_jac; ++k) {
      if (values == nullptr) {
        iRow[k] = jac_rows_[k];
        jCol[k] = jac_cols_[k];
      } else {
        values[k] = qp_.J(jac_rows_[k], jac_cols_[k]);
      }
    }
    return true;
  }
  bool eval_h(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* /*lambda*/, bool /*new_lambda*/, Index nele_hess, Index* iRow,
              Index* jCol, Number* values) override {
    for (Index k = 0; k < nele_hess; ++k) {
      if (values == nullptr) {
        iRow[k] = jCol[k] = hess_[k];
      } else {
        values[k] = obj_factor * qp_.q(hess_[k]);
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                         const Number* /*z_L*/, const Number* /*z_U*/, Index /*m*/,
                         const Number* /*g*/, const Number* /*lambda*/, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const IpoptQp& qp_;
  std::vector<Index> jac_rows_, jac_cols_, hess_;
  Eigen::VectorXd x_;
};

}  // namespace

IpoptQpRunner::IpoptQpRunner(const IpoptOptions& options) : app_(IpoptApplicationFactory()) {
  Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
  opts->SetStringValue("sb", "yes");
  opts->SetIntegerValue("print_level", 0);
  opts->SetNumericValue("tol", options.tolerance);
  opts->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  opts->SetIntegerValue("max_iter", options.max_iterations);
  opts->SetStringValue("hessian_constant", "yes");
  opts->SetStringValue("jac_c_constant", "yes");
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("mu_strategy", "adaptive");
  std::istringstream no_options_file;  // an empty stream: Ipopt does not look for ipopt.opt
  if (app_->Initialize(no_options_file) != Ipopt::Solve_Succeeded)
    throw std::runtime_error("Ipopt: the application could not be initialized");
}

IpoptQpResult IpoptQpRunner::solve(const IpoptQp& qp) {
  Ipopt::SmartPtr<QpTnlp> tnlp = new QpTnlp(qp);
  const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  IpoptQpResult result;
  result.x = tnlp->x();
  if (Ipopt::IsValid(app_->Statistics())) result.iterations = app_->Statistics()->IterationCount();
  result.return_status = static_cast<int>(status);
  result.status_name = status_name(status);
  result.succeeded =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return result;
}

}  // namespace hfvc::ipopt_detail
