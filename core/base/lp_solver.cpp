#include "core/base/lp_solver.h"

#include <ClpConfig.h>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

namespace mw {

namespace {

class ClpBackend final : public LpSolver {
public:
  explicit ClpBackend(const LinearProgram& lp) : n_(lp.variableCount()) {
    // Column-major packed matrix from the row triplets.
    std::vector<int> rowIdx, colIdx;
    std::vector<double> vals;
    for (size_t r = 0; r < lp.rows.size(); ++r)
      for (const auto& t : lp.rows[r].terms) {
        if (t.second == 0.0) continue;
        rowIdx.push_back(int(r));
        colIdx.push_back(t.first);
        vals.push_back(t.second);
      }
    CoinPackedMatrix m(true, rowIdx.data(), colIdx.data(), vals.data(), CoinBigIndex(vals.size()));
    m.setDimensions(lp.rowCount(), n_);
    std::vector<double> rl(lp.rows.size()), ru(lp.rows.size());
    for (size_t r = 0; r < lp.rows.size(); ++r) {
      rl[r] = lp.rows[r].lower <= -kLpInf ? -COIN_DBL_MAX : lp.rows[r].lower;
      ru[r] = lp.rows[r].upper >= kLpInf ? COIN_DBL_MAX : lp.rows[r].upper;
    }
    std::vector<double> cl(lp.colLower), cu(lp.colUpper), obj(size_t(n_), 0.0);
    for (auto& v : cl)
      if (v <= -kLpInf) v = -COIN_DBL_MAX;
    for (auto& v : cu)
      if (v >= kLpInf) v = COIN_DBL_MAX;
    model_.setLogLevel(0);
    model_.loadProblem(m, cl.data(), cu.data(), obj.data(), rl.data(), ru.data());
    model_.setOptimizationDirection(-1.0); // maximize
  }

  LpSolution maximize(const std::vector<double>& objective) override {
    for (int j = 0; j < n_; ++j)
      model_.setObjectiveCoefficient(j, j < int(objective.size()) ? objective[size_t(j)] : 0.0);
    model_.primal(); // warm-started from the previous basis
    LpSolution s;
    if (model_.isProvenOptimal())
      s.status = LpStatus::Optimal;
    else if (model_.isProvenPrimalInfeasible())
      s.status = LpStatus::Infeasible;
    else if (model_.isProvenDualInfeasible())
      s.status = LpStatus::Unbounded;
    else
      s.status = LpStatus::Failed;
    if (s.status == LpStatus::Optimal) {
      s.objective = model_.objectiveValue();
      const double* x = model_.primalColumnSolution();
      s.x.assign(x, x + n_);
    }
    return s;
  }

private:
  int n_;
  ClpSimplex model_;
};

} // namespace

std::unique_ptr<LpSolver> createLpSolver(const LinearProgram& lp) { return std::make_unique<ClpBackend>(lp); }
bool lpAvailable() { return true; }
const char* lpBackendName() {
#ifdef CLP_VERSION
  return "Clp " CLP_VERSION;
#else
  return "Clp";
#endif
}

} // namespace mw
