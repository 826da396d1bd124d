// The project's one linear-programming interface: the immobilization analysis and the Chebyshev
// centre of half-space intersections (core/geometry/convex_hull.cpp). The backend is COIN-OR Clp
// (coinor-libclp-dev, a required dependency). There is no home-made simplex.
//
// A problem is built once (variables with bounds, sparse rows with bounds) and then solved for
// several objectives: the solver keeps its basis between solves (warm start), which is what the
// immobilization test needs (up to 12 objectives per part over the same constraints).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mw {

constexpr double kLpInf = 1e30; // "no bound"

struct LinearProgram {
  std::vector<double> colLower, colUpper;
  struct Row {
    std::vector<std::pair<int, double>> terms; // (variable, coefficient)
    double lower = -kLpInf, upper = kLpInf;
  };
  std::vector<Row> rows;

  int addVariable(double lower, double upper) {
    colLower.push_back(lower);
    colUpper.push_back(upper);
    return int(colLower.size()) - 1;
  }
  void addRow(std::vector<std::pair<int, double>> terms, double lower, double upper) {
    rows.push_back(Row{std::move(terms), lower, upper});
  }
  int variableCount() const { return int(colLower.size()); }
  int rowCount() const { return int(rows.size()); }
};

enum class LpStatus { Optimal, Infeasible, Unbounded, Failed };

struct LpSolution {
  LpStatus status = LpStatus::Failed;
  double objective = 0.0;
  std::vector<double> x;
};

class LpSolver {
public:
  virtual ~LpSolver() = default;
  // Maximizes objective . x over the problem (objective sized variableCount(); missing entries 0).
  virtual LpSolution maximize(const std::vector<double>& objective) = 0;
};

// Never nullptr (Clp is always built in).
std::unique_ptr<LpSolver> createLpSolver(const LinearProgram& lp);
bool lpAvailable();          // true; kept for the analyses' "unavailable" reports
const char* lpBackendName(); // "Clp 1.17.x"

} // namespace mw
