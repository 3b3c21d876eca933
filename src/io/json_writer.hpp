/// @file
/// @brief Private to hfvc::io: writes one flat JSON object, one key per line, matrices one row per
/// line, doubles in nlohmann's shortest round-trip form (they read back bit for bit).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hfvc::io::detail {

/// Builds the text of one JSON object. Every number must be finite (JSON has no NaN or Inf): a
/// non-finite one throws std::invalid_argument naming the key and the entry.
class JsonObjectWriter {
 public:
  JsonObjectWriter() { out_ << '{'; }

  void add_string(std::string_view key, std::string_view value) {
    begin(key);
    out_ << nlohmann::json(std::string(value))
                .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  void add_int(std::string_view key, long long value) {
    begin(key);
    out_ << value;
  }
  void add_number(std::string_view key, double value) {
    begin(key);
    out_ << number(value, key);
  }
  /// A flat array of the entries of @p x (a vector).
  template <typename Derived>
  void add_vector(std::string_view key, const Eigen::DenseBase<Derived>& x) {
    begin(key);
    out_ << '[';
    for (Eigen::Index i = 0; i < x.size(); ++i) out_ << (i ? ", " : "") << number(x(i), key, i);
    out_ << ']';
  }
  /// An array of rows; `[]` when @p M has no rows.
  template <typename Derived>
  void add_matrix(std::string_view key, const Eigen::DenseBase<Derived>& M) {
    begin(key);
    if (M.rows() == 0) {
      out_ << "[]";
      return;
    }
    out_ << '[';
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      out_ << (i ? ",\n    [" : "\n    [");
      for (Eigen::Index j = 0; j < M.cols(); ++j)
        out_ << (j ? ", " : "") << number(M(i, j), key, i, j);
      out_ << ']';
    }
    out_ << "\n  ]";
  }

  /// The finished object text, ending with a newline.
  std::string finish() {
    out_ << "\n}\n";
    return out_.str();
  }

 private:
  void begin(std::string_view key) {
    out_ << (first_ ? "\n  " : ",\n  ") << nlohmann::json(std::string(key)).dump() << ": ";
    first_ = false;
  }
  /// @p x as JSON; @p i and @p j (when >= 0) index the entry for the error message.
  static std::string number(double x, std::string_view key, Eigen::Index i = -1,
                            Eigen::Index j = -1) {
    if (!std::isfinite(x)) {
      std::string where(key);
      if (i >= 0) where += "[" + std::to_string(i) + "]";
      if (j >= 0) where += "[" + std::to_string(j) + "]";
      throw std::invalid_argument(where + ": not a finite number");
    }
    return nlohmann::json(x).dump();
  }

  std::ostringstream out_;
  bool first_ = true;
};

}  // namespace hfvc::io::detail
